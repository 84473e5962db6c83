#include "io/csv_check.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "params/input_error.hpp"

namespace sph {

CsvSummary check_series_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open", path));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.empty()) throw InputError(fmt::format("{}: empty file (no header line)", path));
  if (text.back() != '\n') {
    const std::size_t lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    throw InputError(fmt::format("{}:{}: the last line is incomplete (no newline at the end): the file was cut off "
                                 "while it was written; restart the run (sphrun --restart) to repair it",
                                 path, lines + 1));
  }
  CsvSummary s;
  std::size_t pos = 0, line_no = 0;
  double prev = -INFINITY;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    const std::size_t cols = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
    if (line_no == 1) {
      s.header = line;
      s.columns = cols;
      if (line.rfind("time_s,", 0) != 0)
        throw InputError(fmt::format("{}:1: not a time series of sphrun (the header must start with 'time_s,'; it "
                                     "is '{}')", path, line));
      continue;
    }
    if (cols != s.columns)
      throw InputError(fmt::format("{}:{}: {} columns, the header has {}", path, line_no, cols, s.columns));
    const std::string first = line.substr(0, line.find(','));
    char* stop = nullptr;
    errno = 0;
    const double t = std::strtod(first.c_str(), &stop);
    if (first.empty() || *stop != '\0' || errno != 0 || !std::isfinite(t))
      throw InputError(fmt::format("{}:{}: time '{}' is not a number", path, line_no, first));
    if (t < prev)
      throw InputError(fmt::format("{}:{}: time goes back from {} to {} s: the series is inconsistent (rows "
                                   "repeated or out of order)", path, line_no, prev, t));
    if (s.rows++ == 0) s.t_first = t;
    s.t_last = prev = t;
  }
  return s;
}

}  // namespace sph
