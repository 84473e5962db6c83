#pragma once
// Block penetration Z(t) and sinking velocity V(t) from sphrun's bodies.csv, against the
// Monaghan & Kos scaling of eq. (11) (Fig. 2). Z is the thickness of water beneath the block
// (its bottom height above the floor), V its downward speed.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/solitary_wave.hpp"
#include "params/input_error.hpp"

namespace sph {

struct BlockSample {
  double time, Z, V;
  bool stopped = false;  // the body has stopped within 2h of the floor (Section 2.3)
};

// Reads the samples of body `name` (all bodies if empty) from bodies.csv.
inline std::vector<BlockSample> read_block_motion(const std::string& path, const std::string& name, double floor) {
  std::ifstream f(path);
  if (!f) throw InputError(fmt::format("{}: cannot open (was the run made with a [[body]]?)", path));
  std::string header;
  std::getline(f, header);
  std::vector<std::string> cols;
  {
    std::stringstream ss(header);
    for (std::string c; std::getline(ss, c, ',');) cols.push_back(c);
  }
  auto col = [&](const std::string& a, const std::string& b) {
    for (std::size_t k = 0; k < cols.size(); ++k)
      if (cols[k] == a || cols[k] == b) return static_cast<int>(k);
    return -1;
  };
  const bool three_d = col("pos_z", "pos_z") >= 0;
  const int is = col("stopped", "");
  const int iz = three_d ? col("pos_z", "") : col("pos_y", "");
  const int iv = three_d ? col("vel_z", "") : col("vel_y", "");
  if (iz < 0 || iv < 0 || cols.size() < 3 || cols[0] != "time_s")
    throw InputError(fmt::format("{}: not a bodies.csv written by sphrun (header: {})", path, header));
  std::vector<BlockSample> out;
  int line_no = 1;
  for (std::string line; std::getline(f, line);) {
    ++line_no;
    std::vector<std::string> v;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) v.push_back(c);
    if (v.size() != cols.size())
      throw InputError(fmt::format("{}:{}: {} fields, expected {} (truncated file?)", path, line_no, v.size(), cols.size()));
    if (!name.empty() && v[1] != name) continue;
    out.push_back({std::stod(v[0]), std::stod(v[iz]) - floor, -std::stod(v[iv]), is >= 0 && v[is] == "1"});
  }
  return out;
}

// RMS of (V - V_eq11) / sqrt(g d) over the samples with Z/d in (z_lo, z_hi) while the body moves
// (once stopped at 2h its Z stays put and V = 0: those samples are not the sinking of eq. 11).
inline double block_rms_deviation(const std::vector<BlockSample>& s, double d, double g, double mass_per_width,
                                  double rho, double L, double z_lo = 0.05, double z_hi = 0.999) {
  double sum = 0;
  int n = 0;
  for (const auto& b : s) {
    const double zd = b.Z / d;
    if (zd <= z_lo || zd >= z_hi || b.stopped) continue;
    const double e = b.V / std::sqrt(g * d) - solitary::sinking_velocity(zd, mass_per_width, rho, L);
    sum += e * e;
    ++n;
  }
  return n ? std::sqrt(sum / n) : std::nan("");
}

}  // namespace sph
