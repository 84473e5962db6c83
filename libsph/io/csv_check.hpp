#pragma once
// The check sphpost makes of a time-series CSV of a run (monitors/NAME.csv, bodies.csv,
// energy.csv) before it uses one: a header, every line complete (the last one ends with a
// newline), the same number of columns on every row, and a time column (the first) that never
// decreases. A series that fails is refused with the file and line (issue 9: a truncated or
// inconsistent output is not plotted).
#include <cstddef>
#include <string>

namespace sph {

struct CsvSummary {
  std::string header;
  std::size_t columns = 0, rows = 0;
  double t_first = 0, t_last = 0;  // time column of the first and last rows (0 when there is none)
};

// Throws InputError "PATH:LINE: ..." on the first problem.
CsvSummary check_series_csv(const std::string& path);

}  // namespace sph
