#include "body/motion_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "params/input_error.hpp"

namespace sph {

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

bool number(const std::string& f, double& v) {
  if (f.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(f.c_str(), &end);
  return end == f.c_str() + f.size() && errno == 0;
}

}  // namespace

MotionTable parse_motion_table(const std::string& text, const std::string& name) {
  MotionTable m;
  std::istringstream in(text);
  int line = 0;
  bool first = true;
  for (std::string l; std::getline(in, l);) {
    ++line;
    if (const auto h = l.find('#'); h != std::string::npos) l.erase(h);
    if (trim(l).empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(trim(c));
    if (!l.empty() && l.back() == ',') f.push_back("");
    if (f.size() != 2)
      throw InputError(fmt::format("{}:{}: expected 2 columns (t [s], s [m]) separated by a comma, got {}", name, line,
                                   f.size()));
    double v[2] = {0.0, 0.0};
    const bool ok0 = number(f[0], v[0]), ok1 = number(f[1], v[1]);
    if (first && !ok0 && !ok1 && !f[0].empty() && !f[1].empty()) {  // a header row
      first = false;
      continue;
    }
    first = false;
    for (int c = 0; c < 2; ++c) {
      if (!(c == 0 ? ok0 : ok1))
        throw InputError(fmt::format("{}:{}: column {} ({}): '{}' is not a number; allowed: a finite number", name,
                                     line, c + 1, c == 0 ? "t [s]" : "s [m]", f[c]));
      if (!std::isfinite(v[c]))
        throw InputError(fmt::format("{}:{}: column {} ({}): {} is not finite; allowed: a finite number", name, line,
                                     c + 1, c == 0 ? "t [s]" : "s [m]", f[c]));
    }
    if (!m.t.empty() && !(v[0] > m.t.back()))
      throw InputError(fmt::format("{}:{}: column 1 (t [s]): t = {:g} after t = {:g}; allowed: times strictly "
                                   "increasing", name, line, v[0], m.t.back()));
    m.t.push_back(v[0]);
    m.s.push_back(v[1]);
  }
  if (m.t.size() < 2)
    throw InputError(fmt::format("{}: {} row{} of (t, s); allowed: 2 rows or more", name, m.t.size(),
                                 m.t.size() == 1 ? "" : "s"));
  return m;
}

MotionTable read_motion_table(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(fmt::format("{}: cannot be read (a CSV of t, s rows)", path));
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_motion_table(ss.str(), path);
}

}  // namespace sph
