#include "io/csv_series.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "io/output_error.hpp"
#include "params/input_error.hpp"
#include "params/name_rule.hpp"

namespace sph {

namespace fs = std::filesystem;

namespace {
// Lines ('\n') in the first `limit` bytes of a file; `bytes` gets how many were read, `last`
// the last byte read ('\n' for an empty file).
std::uint64_t count_lines(const fs::path& p, std::uint64_t limit, std::uint64_t& bytes, char& last) {
  std::ifstream in(p, std::ios::binary);
  std::vector<char> buf(1 << 20);
  std::uint64_t lines = 0;
  bytes = 0;
  last = '\n';
  while (bytes < limit && in) {
    in.read(buf.data(), static_cast<std::streamsize>(std::min<std::uint64_t>(buf.size(), limit - bytes)));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    lines += static_cast<std::uint64_t>(std::count(buf.begin(), buf.begin() + got, '\n'));
    last = buf[got - 1];
    bytes += got;
  }
  return lines;
}
}  // namespace

CsvSeries::CsvSeries(const std::string& path, const std::string& header, bool append) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | (append ? 0 : O_TRUNC) | O_CLOEXEC | O_NOFOLLOW, 0644);
  // O_NOFOLLOW: a symlink planted in the output folder does not take the rows elsewhere
  if (fd_ < 0)
    throw OutputError(fmt::format("{}: cannot open for writing: {}", path,
                                  errno == ELOOP ? "it is a symbolic link (remove it)" : std::strerror(errno)));
  if (!append) {
    row(header);
    return;
  }
  char last = '\n';
  lines_ = count_lines(path, UINT64_MAX, bytes_, last);
  if (last != '\n')
    throw InputError(fmt::format("{}: the last line is incomplete; cut the file back to its checkpoint first", path));
  if (::lseek(fd_, static_cast<off_t>(bytes_), SEEK_SET) < 0)
    throw OutputError(fmt::format("{}: cannot seek: {}", path, std::strerror(errno)));
  if (bytes_ == 0) row(header);
}

CsvSeries::CsvSeries(CsvSeries&& o) noexcept
    : fd_(o.fd_), path_(std::move(o.path_)), bytes_(o.bytes_), lines_(o.lines_) {
  o.fd_ = -1;
}

CsvSeries& CsvSeries::operator=(CsvSeries&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    path_ = std::move(o.path_);
    bytes_ = o.bytes_;
    lines_ = o.lines_;
    o.fd_ = -1;
  }
  return *this;
}

CsvSeries::~CsvSeries() {
  if (fd_ >= 0) ::close(fd_);
}

void CsvSeries::write_all(const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t w = ::write(fd_, s.data() + done, s.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      const int e = w < 0 ? errno : ENOSPC;
      // leave the file as it was: complete lines only
      if (::ftruncate(fd_, static_cast<off_t>(bytes_)) == 0) ::lseek(fd_, static_cast<off_t>(bytes_), SEEK_SET);
      throw OutputError(fmt::format("{}: cannot write: {}", path_, std::strerror(e)));
    }
    done += static_cast<std::size_t>(w);
  }
  bytes_ += s.size();
}

void CsvSeries::row(const std::string& line) {
  if (fd_ < 0) throw std::logic_error("CsvSeries::row on a closed series");
  write_all(line + '\n');
  ++lines_;
}

SeriesMark CsvSeries::mark(const std::string& run_dir) const {
  return {fs::relative(path_, run_dir).generic_string(), bytes_, lines_};
}

void restore_series(const std::string& run_dir, const std::vector<SeriesMark>& marks) {
  for (const auto& m : marks) {  // check them all before cutting any
    // a path relative to RUN and inside it, each part a valid name, no part a symlink: a
    // tampered mark cannot cut a file elsewhere
    const fs::path rel(m.file);
    if (rel.empty() || rel.is_absolute())
      throw InputError(fmt::format("{}: the checkpoint names the series '{}', not a path relative to the run", run_dir,
                                   m.file));
    fs::path q(run_dir);
    std::error_code ec;
    for (const auto& part : rel) {
      if (const std::string why = name_problem(part.string()); !why.empty())
        throw InputError(fmt::format("{}: the checkpoint names the series '{}', which is refused ('{}': {})", run_dir,
                                     m.file, part.string(), why));
      q /= part;
      if (fs::is_symlink(fs::symlink_status(q, ec)))
        throw InputError(fmt::format("{}: a symbolic link; a restart does not cut a file through a link in the "
                                     "output folder: remove it", q.string()));
    }
    const fs::path p = fs::path(run_dir) / m.file;
    if (fs::exists(fs::symlink_status(p, ec)) && !fs::is_regular_file(fs::symlink_status(p, ec)))
      throw InputError(fmt::format("{}: not a regular file; the output directory was changed since the checkpoint",
                                   p.string()));
    const auto size = fs::file_size(p, ec);
    if (ec)
      throw InputError(fmt::format("{}: missing, but the checkpoint holds {} lines of it ({} bytes); the output "
                                   "directory was changed since the checkpoint", p.string(), m.lines, m.bytes));
    if (size < m.bytes)
      throw InputError(fmt::format("{}: {} bytes, shorter than the {} bytes it had at the checkpoint; the output "
                                   "directory was changed since the checkpoint", p.string(), size, m.bytes));
    std::uint64_t got = 0;
    char last = '\n';
    const std::uint64_t lines = count_lines(p, m.bytes, got, last);
    if (lines != m.lines || last != '\n')
      throw InputError(fmt::format("{}: its first {} bytes hold {} lines, the checkpoint says {}; the output "
                                   "directory was changed since the checkpoint", p.string(), m.bytes, lines, m.lines));
  }
  for (const auto& m : marks) {
    const fs::path p = fs::path(run_dir) / m.file;
    std::error_code ec;
    fs::resize_file(p, m.bytes, ec);
    if (ec) throw OutputError(fmt::format("{}: cannot cut back to {} bytes: {}", p.string(), m.bytes, ec.message()));
  }
}

}  // namespace sph
