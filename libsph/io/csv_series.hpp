#pragma once
// A time series written as CSV, one complete line at a time: each row goes to the file in a
// single write(2) as soon as it is made, so a killed run leaves only complete lines, and a
// row that cannot be written in full (disk full) is cut off again and reported (OutputError).
// Its mark (bytes and lines so far) goes into checkpoints; on a restart the file is cut back
// to the mark and appended to, so the series has no gap and no duplicate (issue 9).
#include <cstdint>
#include <string>
#include <vector>

namespace sph {

struct SeriesMark {
  std::string file;         // path relative to the run directory, e.g. "monitors/gauge.csv"
  std::uint64_t bytes = 0;  // size of the file at the mark
  std::uint64_t lines = 0;  // complete lines (with the header) at the mark
};

class CsvSeries {
 public:
  CsvSeries() = default;
  // Create (truncate) `path` and write the header line; with `append`, open an existing file
  // (already cut back to its mark by restore_series) and go on after its last line.
  CsvSeries(const std::string& path, const std::string& header, bool append = false);
  CsvSeries(CsvSeries&& o) noexcept;
  CsvSeries& operator=(CsvSeries&& o) noexcept;
  CsvSeries(const CsvSeries&) = delete;
  CsvSeries& operator=(const CsvSeries&) = delete;
  ~CsvSeries();

  bool is_open() const { return fd_ >= 0; }
  void row(const std::string& line);  // appends line + '\n'
  const std::string& path() const { return path_; }
  std::uint64_t bytes() const { return bytes_; }
  std::uint64_t lines() const { return lines_; }
  SeriesMark mark(const std::string& run_dir) const;  // file relative to run_dir

 private:
  void write_all(const std::string& s);
  int fd_ = -1;
  std::string path_;
  std::uint64_t bytes_ = 0, lines_ = 0;
};

// Cut every series file of `run_dir` back to its mark. Throws InputError naming the file when
// its path is not relative and inside `run_dir` (each part a valid name, params/name_rule.hpp,
// and none a symlink: a tampered checkpoint cuts nothing elsewhere), or when one is missing,
// shorter than its mark, or does not hold exactly mark.lines lines up to it (the output was
// changed since the checkpoint).
void restore_series(const std::string& run_dir, const std::vector<SeriesMark>& marks);

}  // namespace sph
