#pragma once
// Cropping a case to the region a scene needs ([domain] crop_min, crop_max), as the paper
// shortens its tank (Section 6 starts it at x = 2 m): the fluid and boundary particles outside
// the box are dropped after the case is built, so that what stays is exactly what the full case
// has there (fluid chopped by every boundary, the cropped ones included). Analytic walls stay.
// A rigid body must lie inside the box (a body cannot be cut), or, fixed, wholly outside it: then
// it is dropped with its particles.
#include <array>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/particles.hpp"

namespace sph {

template <int D>
struct CropResult {
  bool active = false;
  Vec<D> lo = Vec<D>::Zero(), hi = Vec<D>::Zero();
  std::size_t fluid_before = 0, boundary_before = 0, fluid_dropped = 0, boundary_dropped = 0;
  std::array<std::size_t, 2 * D> fluid_by_face{};  // dropped fluid by face: 2d = below lo[d], 2d+1 = above hi[d]
  std::vector<std::string> bodies_dropped;          // fixed bodies wholly outside the box

  std::string text() const {
    if (!active) return "";
    std::string lo_s, hi_s;
    for (int d = 0; d < D; ++d) {
      lo_s += fmt::format("{}{:g}", d ? ", " : "", lo[d]);
      hi_s += fmt::format("{}{:g}", d ? ", " : "", hi[d]);
    }
    const auto pct = [](std::size_t a, std::size_t b) { return b ? 100.0 * a / b : 0.0; };
    return fmt::format("crop [{}] - [{}]: dropped {} of {} fluid particles ({:.1f} %) and {} of {} boundary particles "
                       "({:.1f} %); kept {} particles\n",
                       lo_s, hi_s, fluid_dropped, fluid_before, pct(fluid_dropped, fluid_before), boundary_dropped,
                       boundary_before, pct(boundary_dropped, boundary_before),
                       fluid_before + boundary_before - fluid_dropped - boundary_dropped) +
           (bodies_dropped.empty() ? std::string()
                                   : fmt::format("crop: dropped the fixed bodies outside the box: {}\n",
                                                 fmt::join(bodies_dropped, ", ")));
  }
};

// Drops the fluid and boundary particles outside [lo, hi] and numbers the rest 0..n-1 again.
template <int D>
CropResult<D> crop_particles(Particles<D>& P, const Vec<D>& lo, const Vec<D>& hi) {
  CropResult<D> r;
  r.active = true;
  r.lo = lo;
  r.hi = hi;
  std::vector<std::uint32_t> keep;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool fluid = P.kind[i] == static_cast<std::uint8_t>(Kind::Fluid);
    (fluid ? r.fluid_before : r.boundary_before)++;
    int face = -1;
    for (int d = 0; d < D && face < 0; ++d) {
      if (P.x[d][i] < lo[d]) face = 2 * d;
      else if (P.x[d][i] > hi[d]) face = 2 * d + 1;
    }
    if (face < 0) {
      keep.push_back(static_cast<std::uint32_t>(i));
      continue;
    }
    if (fluid) {
      ++r.fluid_dropped;
      ++r.fluid_by_face[face];
    } else {
      ++r.boundary_dropped;
    }
  }
  P.permute(keep);
  for (std::size_t i = 0; i < P.size(); ++i) P.id[i] = static_cast<std::int64_t>(i);
  return r;
}

}  // namespace sph
