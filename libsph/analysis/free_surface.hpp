#pragma once
// Free-surface elevation eta at horizontal positions (Fig. 1e, Fig. 3). Method: the
// kernel-interpolated fluid fraction C(r) = sum_j (m_j / rho_j) W(|r - r_j|) (C = 1 inside
// the fluid, 0 outside) is scanned downwards along the vertical through the position; eta is
// the highest point where C >= 0.5. A lone droplet or a thin spray sheet (C < 0.5 even at its
// particles) is not counted as surface, and the result does not depend on where the top
// particles sit within their spacing.
#include <algorithm>
#include <cmath>
#include <vector>

#include "io/frame.hpp"
#include "kernel/cubic_spline.hpp"

namespace sph {

class FreeSurface {
 public:
  explicit FreeSurface(const Frame& f) : f_(f), D_(f.dim), h_(f.h > 0 ? f.h : f.dx) {
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.kind[i] == 0) fluid_.push_back(i);
  }

  // Surface height at horizontal position xh (x in 2D; (x, y) in 3D). NaN where there is no fluid.
  double eta(const double* xh) const {
    const double R = 2.0 * h_;
    std::vector<std::size_t> near;
    double top = -1e300;
    for (auto i : fluid_) {
      double d2 = 0;
      for (int d = 0; d < D_ - 1; ++d) d2 += (f_.x[i * D_ + d] - xh[d]) * (f_.x[i * D_ + d] - xh[d]);
      if (d2 < R * R) {
        near.push_back(i);
        top = std::max(top, f_.x[i * D_ + D_ - 1]);
      }
    }
    if (near.empty()) return std::nan("");
    const double dz = 0.05 * (f_.dx > 0 ? f_.dx : h_);
    double prev_z = top + R, prev_c = 0.0;
    for (double z = top + R; z > top - 50 * R; z -= dz) {
      const double c = fraction(xh, z, near);
      if (c >= 0.5) {  // linear interpolation between the last two samples
        return prev_c < 0.5 && c > prev_c ? z + (prev_z - z) * (c - 0.5) / (c - prev_c) : z;
      }
      prev_z = z;
      prev_c = c;
    }
    return std::nan("");
  }

  double eta_x(double x) const { return eta(&x); }

 private:
  const Frame& f_;
  int D_;
  double h_;
  std::vector<std::size_t> fluid_;

  double fraction(const double* xh, double z, const std::vector<std::size_t>& near) const {
    double c = 0;
    for (auto i : near) {
      double r2 = 0;
      for (int d = 0; d < D_ - 1; ++d) r2 += (f_.x[i * D_ + d] - xh[d]) * (f_.x[i * D_ + d] - xh[d]);
      r2 += (f_.x[i * D_ + D_ - 1] - z) * (f_.x[i * D_ + D_ - 1] - z);
      const double r = std::sqrt(r2);
      const double w = D_ == 2 ? CubicSpline<2>(h_).W(r) : CubicSpline<3>(h_).W(r);
      c += f_.m[i] / f_.rho[i] * w;
    }
    return c;
  }
};

}  // namespace sph
