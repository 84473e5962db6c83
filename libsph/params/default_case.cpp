#include "params/default_case.hpp"

#include <fmt/format.h>

namespace sph {

CaseInput default_case(const Schema& schema, int dim, double h, double t_end) {
  const std::string lo = dim == 2 ? "[-1e30, -1e30]" : "[-1e30, -1e30, -1e30]";
  const std::string hi = dim == 2 ? "[1e30, 1e30]" : "[1e30, 1e30, 1e30]";
  // {} writes the shortest text that reads back to the same double
  const std::string text = fmt::format("[case]\ndim = {}\n[resolution]\nh = {}\n[time]\nend = {}\n"
                                       "[domain]\nmin = {}\nmax = {}\n", dim, h, t_end, lo, hi);
  return parse_case_text(text, "<default case>", schema);
}

}  // namespace sph
