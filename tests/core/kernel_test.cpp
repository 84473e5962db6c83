// Kernels: normalisation (integral of W = 1), zero gradient sum on a lattice, gradient = dW/dr.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/cubic_spline.hpp"
#include "kernel/wendland_c2.hpp"

namespace {

template <class K, int D>
double lattice_sum(const K& k, double dx, double& gx, double& gy) {
  const int n = static_cast<int>(std::ceil(2.0 * k.h / dx)) + 1;
  double s = 0;
  gx = gy = 0;
  const double off = 0.3 * dx;  // evaluation point off the lattice
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int l = (D == 3 ? -n : 0); l <= (D == 3 ? n : 0); ++l) {
        const double x = i * dx - off, y = j * dx - 0.7 * off, z = l * dx;
        const double r = std::sqrt(x * x + y * y + z * z);
        const double v = D == 2 ? dx * dx : dx * dx * dx;
        s += v * k.W(r);
        gx += v * k.dW_over_r(r) * x;
        gy += v * k.dW_over_r(r) * y;
      }
  return s;
}

template <class K, int D>
void check_kernel() {
  const double h = 0.01;
  K k(h);
  // normalisation on a fine lattice; gradient sum of a symmetric lattice around a point: zero
  double gx, gy;
  const double s = lattice_sum<K, D>(k, h / 20, gx, gy);
  EXPECT_NEAR(s, 1.0, 2e-3) << K::name << " " << D << "D";
  EXPECT_NEAR(gx * h, 0.0, 1e-2) << K::name;
  EXPECT_NEAR(gy * h, 0.0, 1e-2) << K::name;
  // gradient of the symmetric lattice centred on a particle vanishes exactly
  double sx = 0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) {
      const double x = i * h, y = j * h, r = std::hypot(x, y);
      if (r > 0) sx += k.dW_over_r(r) * x;
    }
  EXPECT_NEAR(sx * h * h / k.norm, 0.0, 1e-12);
  // compact support and dW/dr matches a finite difference of W
  EXPECT_EQ(k.W(2.0 * h), 0.0);
  EXPECT_EQ(k.W(2.5 * h), 0.0);
  for (double q : {0.1, 0.5, 0.9, 1.0, 1.3, 1.9}) {
    const double r = q * h, e = 1e-7 * h;
    const double fd = (k.W(r + e) - k.W(r - e)) / (2 * e);
    EXPECT_NEAR(k.dW_over_r(r) * r, fd, 1e-5 * std::abs(k.W(0)) / h) << K::name << " q=" << q;
  }
  EXPECT_GT(k.W(0), k.W(0.5 * h));
}

}  // namespace

TEST(Kernel, CubicSpline2D) { check_kernel<sph::CubicSpline<2>, 2>(); }
TEST(Kernel, CubicSpline3D) { check_kernel<sph::CubicSpline<3>, 3>(); }
TEST(Kernel, WendlandC2_2D) { check_kernel<sph::WendlandC2<2>, 2>(); }
TEST(Kernel, WendlandC2_3D) { check_kernel<sph::WendlandC2<3>, 3>(); }
