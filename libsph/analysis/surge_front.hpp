#pragma once
// Surge front of a dam break: the largest horizontal (x) position of the fluid particles in
// the bottom layer (height below `layer` above the lowest fluid particle's bed level z = 0).
// Taking the bottom layer leaves out spray thrown ahead above the bed.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "io/frame.hpp"

namespace sph {

inline double surge_front(const Frame& f, double layer) {
  const int D = f.dim;
  double xf = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.kind[i] == 0 && f.x[i * D + D - 1] < layer) xf = std::max(xf, f.x[i * D]);
  return xf;
}

// Comparison of a simulated front curve Z(T) (T = t sqrt(2g/a), Z = front / a, T increasing)
// with measured points. The experiments of Martin & Moyce (1952) and Koshizuka & Oka (1996) do
// not release the column at one instant (a diaphragm, a gate lifted), so their t = 0 need not
// be the instant the simulated column is released: with a time origin t0 (in units of T) the
// simulated front at the measured T_k is Z(T_k - t0).
using FrontCurve = std::vector<std::pair<double, double>>;  // (T, Z)

struct FrontComparison {
  double t0 = 0;  // time origin of the measurements, in units of T
  double worst = std::numeric_limits<double>::infinity();  // largest |Z_sim - Z_ref| / Z_ref
  double rms = std::numeric_limits<double>::infinity();    // RMS of the relative deviations
  int points = 0;                                         // measured points compared
};

// Z(T) by linear interpolation; NaN outside the curve.
inline double front_at(const FrontCurve& c, double T) {
  if (c.empty() || T < c.front().first || T > c.back().first) return std::nan("");
  auto it = std::lower_bound(c.begin(), c.end(), T, [](const auto& p, double t) { return p.first < t; });
  if (it == c.begin()) return it->second;
  const auto& [T1, Z1] = *it;
  const auto& [T0, Z0] = *(it - 1);
  return T1 > T0 ? Z0 + (Z1 - Z0) * (T - T0) / (T1 - T0) : Z1;
}

// The deviations at the measured points with T_lo <= T_k <= T_hi, for a given time origin.
inline FrontComparison compare_front(const FrontCurve& sim, const FrontCurve& ref, double T_lo, double T_hi,
                                     double t0 = 0.0) {
  FrontComparison out;
  out.t0 = t0;
  double worst = 0, sum2 = 0;
  for (const auto& [T, Z] : ref) {
    if (T < T_lo || T > T_hi) continue;
    const double z = front_at(sim, T - t0);
    if (std::isnan(z)) return {t0};  // the curve does not cover a point: no comparison
    const double rel = (z - Z) / Z;
    worst = std::max(worst, std::abs(rel));
    sum2 += rel * rel;
    ++out.points;
  }
  if (out.points == 0) return out;
  out.worst = worst;
  out.rms = std::sqrt(sum2 / out.points);
  return out;
}

// The time origin t0 in [0, t0_max] (scanned in steps of dt) of least RMS relative deviation.
inline FrontComparison fit_front_time_origin(const FrontCurve& sim, const FrontCurve& ref, double T_lo, double T_hi,
                                             double t0_max, double dt = 0.005) {
  FrontComparison best;
  for (int k = 0; k * dt <= t0_max + 1e-12; ++k) {
    const auto c = compare_front(sim, ref, T_lo, T_hi, k * dt);
    if (c.points > 0 && c.rms < best.rms) best = c;
  }
  return best;
}

}  // namespace sph
