#pragma once
// Halving a symmetric case at its mirror plane ([domain] symmetry_axis, symmetry_at;
// symmetry/mirror_plane.hpp): the particles beyond the plane are dropped, those on it carry half
// their mass (their ghost the other half), and a boundary particle of the repulsive model within
// a quarter spacing of the plane is put on it (else it and its ghost would stand closer than the
// spacing). The fluid lattice is shifted (lattice_shift) so that the plane lies on a row or
// midway between two: the rows and their ghosts then form one lattice.
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "core/particles.hpp"
#include "symmetry/mirror_plane.hpp"

namespace sph {

// The smallest shift s >= 0 (below dx/2) that puts `at` a whole number of dx/2 from origin + s:
// toward the plane, so that the rows move off the wall at origin's side by less than dx/2 (a shift
// away would drop the first row and widen the gap by dx + s).
inline double lattice_shift(double origin, double at, double dx) {
  const double half = 0.5 * dx;
  const double r = (at - origin) / half;
  const double s = (r - std::floor(r + 1e-9)) * half;
  return s < 1e-9 * dx ? 0.0 : s;
}

struct SymmetryCut {
  std::size_t fluid_dropped = 0, boundary_dropped = 0, fluid_on_plane = 0, boundary_on_plane = 0, snapped = 0;
  std::string text(const char* axis, double at) const {
    return fmt::format("symmetry plane {} = {:g}: the side {} <= {:g} kept; dropped {} fluid and {} boundary "
                       "particles beyond it; {} fluid and {} boundary particles on the plane at half mass{}\n",
                       axis, at, axis, at, fluid_dropped, boundary_dropped, fluid_on_plane, boundary_on_plane,
                       snapped ? fmt::format(" ({} moved onto it, from within a quarter spacing)", snapped) : "");
  }
};

// massless_walls: the boundary particles carry no mass in the equations (the repulsive model):
// theirs is kept, and those within ds/4 of the plane are moved onto it.
template <int D>
SymmetryCut cut_at_plane(Particles<D>& P, const MirrorPlane<D>& m, bool massless_walls, double ds) {
  SymmetryCut r;
  const int a = m.axis;
  const double tol = 1e-6 * ds;
  std::vector<std::uint32_t> keep;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool fluid = P.kind[i] == static_cast<std::uint8_t>(Kind::Fluid);
    double& x = P.x[a][i];
    if (!fluid && massless_walls && std::abs(x - m.at) > tol && std::abs(x - m.at) < 0.25 * ds) {
      x = m.at;
      ++r.snapped;
    }
    if (x > m.at + tol) {
      ++(fluid ? r.fluid_dropped : r.boundary_dropped);
      continue;
    }
    if (x >= m.at - tol) {
      x = m.at;
      ++(fluid ? r.fluid_on_plane : r.boundary_on_plane);
      if (fluid || !massless_walls) P.m[i] *= 0.5;
    }
    keep.push_back(static_cast<std::uint32_t>(i));
  }
  P.permute(keep);
  for (std::size_t i = 0; i < P.size(); ++i) P.id[i] = static_cast<std::int64_t>(i);
  return r;
}

}  // namespace sph
