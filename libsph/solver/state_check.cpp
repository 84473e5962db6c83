#include "solver/state_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include <fmt/format.h>

#include "core/vec_format.hpp"
#include "solver/diagnostics.hpp"

namespace sph {

template <int D>
std::optional<std::string> check_state(const SolverState<D>& s) {
  constexpr double kFiniteMax = std::numeric_limits<double>::max();
  const auto& P = s.P;
  const auto& prm = s.prm;
  const auto& walls = s.walls;
  const double time = s.time;
  // a parallel, vectorised scan for the first suspicious particle (branch-free: the planes
  // of the active plane walls, up to kScanPlanes of them, as normal and offset; the other
  // walls are checked particle by particle below), then the serial check of it
  constexpr int kScanPlanes = 16;
  std::array<std::array<double, D + 1>, kScanPlanes> plane;
  int planes = 0;
  bool more_walls = false;
  for (const auto& w : walls) {
    if (!w.active || w.type != AnalyticWall<D>::Type::Plane) continue;
    if (planes == kScanPlanes) {
      more_walls = true;
      break;
    }
    for (int d = 0; d < D; ++d) plane[planes][d] = w.normal[d];
    plane[planes++][D] = w.point.dot(w.normal) - 0.5 * prm.dx;
  }
  const std::size_t n = s.fluid_count();
  std::size_t first = n;
  const double rho_lo = 0.7 * prm.rho0, rho_hi = 1.3 * prm.rho0;
  const double* rho = P.rho.data();
  std::array<const double*, D> x, v;
  for (int d = 0; d < D; ++d) x[d] = P.x[d].data(), v[d] = P.v[d].data();
  constexpr std::size_t B = 256;  // particles per block: each test is one vectorised loop over it
  const std::size_t blocks = (n + B - 1) / B;
#pragma omp parallel for reduction(min : first) schedule(static) if (n > kParallelMin)
  for (std::size_t blk = 0; blk < blocks; ++blk) {
    const std::size_t b = blk * B, m = std::min(B, n - b);
    alignas(64) std::int32_t ok[B];
#pragma omp simd
    for (std::size_t l = 0; l < m; ++l) ok[l] = (rho[b + l] >= rho_lo) & (rho[b + l] <= rho_hi);  // false for NaN
    for (int d = 0; d < D; ++d) {
      const double* xd = x[d] + b;
      const double* vd = v[d] + b;
      const double lo = prm.dom_min[d], hi = prm.dom_max[d];
#pragma omp simd
      for (std::size_t l = 0; l < m; ++l) ok[l] &= (xd[l] >= lo) & (xd[l] <= hi) & (std::abs(vd[l]) <= kFiniteMax);
    }
    const double* x0 = x[0] + b;
    const double* x1 = x[1] + b;
    const double* x2 = x[D - 1] + b;
    for (int k = 0; k < planes; ++k) {
      const double n0 = plane[k][0], n1 = plane[k][1], n2 = plane[k][D - 1], off = plane[k][D];
#pragma omp simd
      for (std::size_t l = 0; l < m; ++l) {
        double s = x0[l] * n0 + x1[l] * n1 - off;
        if constexpr (D == 3) s += x2[l] * n2;
        ok[l] &= s >= 0.0;
      }
    }
    if (!s.halo.empty())  // a distributed run's halo copies: their owners check them
      for (std::size_t l = 0; l < m; ++l) ok[l] |= s.halo[b + l] != 0;
    std::int32_t all = 1;
#pragma omp simd reduction(& : all)
    for (std::size_t l = 0; l < m; ++l) all &= ok[l];
    if (!all)
      for (std::size_t l = 0; l < m; ++l)
        if (!ok[l]) {
          first = std::min(first, b + l);
          break;
        }
  }
  if (more_walls)  // beyond kScanPlanes plane walls: the rest particle by particle
    for (std::size_t i = 0; i < first; ++i)
      for (const auto& w : walls)
        if (s.halo.empty() || !s.halo[i])
          if (w.behind(P.pos(i), 0.5 * prm.dx)) {
            first = i;
            break;
          }
  for (std::size_t i = first; i < n; ++i) {
    if (!s.halo.empty() && s.halo[i]) continue;
    bool finite = std::isfinite(P.rho[i]);
    for (int d = 0; d < D; ++d) finite = finite && std::isfinite(P.x[d][i]) && std::isfinite(P.v[d][i]);
    if (!finite)
      return fmt::format("particle {} has a non-finite position, velocity or density at t = {:.6f} s", P.id[i], time);
    const double ratio = P.rho[i] / prm.rho0;
    if (ratio < 0.7 || ratio > 1.3)
      return fmt::format("particle {} has density {:.1f} kg/m^3 ({:+.0f} % from rho0) at t = {:.6f} s: the "
                         "pressure field has blown up ({}, or raise physics.c or physics.alpha)",
                         P.id[i], P.rho[i], 100 * (ratio - 1), time,
                         prm.dt_fixed > 0 ? "reduce the fixed time.dt" : "reduce time.cfl");
    const Vec<D> r = P.pos(i);
    for (int d = 0; d < D; ++d)
      if (r[d] < prm.dom_min[d] || r[d] > prm.dom_max[d])
        return fmt::format("fluid particle {} left the domain at ({}) at t = {:.6f} s", P.id[i], format_position<D>(r), time);
    for (std::size_t w = 0; w < walls.size(); ++w)
      if (walls[w].behind(r, 0.5 * prm.dx))
        return fmt::format("fluid particle {} went through wall {} ('{}') at ({}) at t = {:.6f} s; raise "
                           "physics.D or reduce time.cfl", P.id[i], w, s.tag_label(walls[w].tag), format_position<D>(r), time);
  }
  return std::nullopt;
}

template std::optional<std::string> check_state<2>(const SolverState<2>&);
template std::optional<std::string> check_state<3>(const SolverState<3>&);

}  // namespace sph
