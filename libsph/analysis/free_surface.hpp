#pragma once
// Free-surface elevation eta at horizontal positions (Fig. 1e, Fig. 3, water-level gauges).
// Method: the kernel-interpolated fluid fraction C(r) = sum_j (m_j / rho_j) W(|r - r_j|)
// (C = 1 inside the fluid, 0 outside) is scanned downwards along the vertical through the
// position; eta is the highest point where C >= 0.5. A lone droplet or a thin spray sheet
// (C < 0.5 even at its particles) is not counted as surface, and the result does not depend on
// where the top particles sit within their spacing.
//
// The method works on a FluidCloud (flat positions and volumes of the fluid particles), made
// from a frame (sphpost) or from the solver's particle arrays (the gauge monitor).
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/particles.hpp"
#include "io/frame.hpp"
#include "kernel/cubic_spline.hpp"

namespace sph {

// Fluid particles as flat arrays: x[i * dim + d] and the volume m / rho.
struct FluidCloud {
  int dim = 2;
  double h = 0, dx = 0;
  std::vector<double> x, vol;
  std::size_t size() const { return vol.size(); }
};

inline FluidCloud fluid_cloud(const Frame& f) {
  f.require({"x", "kind", "rho", "mass"}, "the free-surface analysis (sphpost surface, wave)");
  FluidCloud c;
  c.dim = f.dim;
  c.h = f.h > 0 ? f.h : f.dx;
  c.dx = f.dx > 0 ? f.dx : c.h;
  const int D = f.dim;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.kind[i] != 0) continue;
    for (int d = 0; d < D; ++d) c.x.push_back(f.x[i * D + d]);
    c.vol.push_back(f.m[i] / f.rho[i]);
  }
  return c;
}

// The fluid particles of the solver's arrays; with xh (horizontal position), only those within
// the kernel support 2h of the vertical through it (all that eta(xh) uses).
template <int D>
FluidCloud fluid_cloud(const Particles<D>& P, double h, double dx, const double* xh = nullptr) {
  FluidCloud c;
  c.dim = D;
  c.h = h;
  c.dx = dx > 0 ? dx : h;
  const double R2 = 4.0 * h * h;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != static_cast<std::uint8_t>(Kind::Fluid)) continue;
    if (xh) {
      double d2 = 0;
      for (int d = 0; d < D - 1; ++d) d2 += (P.x[d][i] - xh[d]) * (P.x[d][i] - xh[d]);
      if (d2 >= R2) continue;
    }
    for (int d = 0; d < D; ++d) c.x.push_back(P.x[d][i]);
    c.vol.push_back(P.m[i] / P.rho[i]);
  }
  return c;
}

class FreeSurface {
 public:
  explicit FreeSurface(const Frame& f) : FreeSurface(fluid_cloud(f)) {}
  explicit FreeSurface(FluidCloud c) : c_(std::move(c)), D_(c_.dim), h_(c_.h), w2_(h_), w3_(h_) {}

  // Surface height at horizontal position xh (x in 2D; (x, y) in 3D): the highest point where C
  // reaches `threshold` (0.5: the definition of sphpost surface). NaN where there is no fluid.
  double eta(const double* xh, double threshold = 0.5) const {
    const double R = 2.0 * h_;
    std::vector<std::size_t> near;
    double top = -1e300;
    for (std::size_t i = 0; i < c_.size(); ++i) {
      double d2 = 0;
      for (int d = 0; d < D_ - 1; ++d) d2 += (c_.x[i * D_ + d] - xh[d]) * (c_.x[i * D_ + d] - xh[d]);
      if (d2 < R * R) {
        near.push_back(i);
        top = std::max(top, c_.x[i * D_ + D_ - 1]);
      }
    }
    if (near.empty()) return std::nan("");
    const double dz = 0.05 * c_.dx;
    double prev_z = top + R, prev_c = 0.0;
    for (double z = top + R; z > top - 50 * R; z -= dz) {
      const double c = fraction(xh, z, near);
      if (c >= threshold) {  // linear interpolation between the last two samples
        return prev_c < threshold && c > prev_c ? z + (prev_z - z) * (c - threshold) / (c - prev_c) : z;
      }
      prev_z = z;
      prev_c = c;
    }
    return std::nan("");
  }

  // eta at x (2D), or at (x, y) in 3D (a 3D frame needs both coordinates)
  double eta_x(double x, double y = 0.0) const {
    const double xh[2] = {x, y};
    return eta(xh);
  }

 private:
  FluidCloud c_;
  int D_;
  double h_;
  CubicSpline<2> w2_;  // built once: fraction() is the inner loop of the vertical scan
  CubicSpline<3> w3_;

  double fraction(const double* xh, double z, const std::vector<std::size_t>& near) const {
    double c = 0;
    for (auto i : near) {
      double r2 = 0;
      for (int d = 0; d < D_ - 1; ++d) r2 += (c_.x[i * D_ + d] - xh[d]) * (c_.x[i * D_ + d] - xh[d]);
      r2 += (c_.x[i * D_ + D_ - 1] - z) * (c_.x[i * D_ + D_ - 1] - z);
      const double r = std::sqrt(r2);
      const double w = D_ == 2 ? w2_.W(r) : w3_.W(r);
      c += c_.vol[i] * w;
    }
    return c;
  }
};

}  // namespace sph
