#pragma once
// Where a blow-up happened, from the run's data (issue 20): the fluid particle that went wrong
// and what is around it within the kernel support 2h: a wall (and whether the fluid started
// further than r0 from it: a gap the water falls into), the boundary particles of a part, a
// body, or no boundary and few fluid neighbours (a free jet or splash). sphrun states it as the
// blow-up's cause instead of a guess from the parameters.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/vec_format.hpp"
#include "solver/solver_state.hpp"

namespace sph {

// Per wall, the smallest distance from a fluid particle to it in front of it (plane walls only;
// +inf for a patch, an inactive wall or no fluid): taken at the start of a run, it shows a wall
// the fluid box did not reach to r0 (the gap sphgeom warns of).
template <int D>
std::vector<double> fluid_wall_gaps(const SolverState<D>& s) {
  std::vector<double> gap(s.walls.size(), std::numeric_limits<double>::infinity());
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    const auto& wall = s.walls[w];
    if (!wall.active || wall.type != AnalyticWall<D>::Type::Plane) continue;
    for (std::size_t i = 0; i < s.fluid_count(); ++i) {
      const double d = (s.P.pos(i) - wall.point).dot(wall.normal);
      if (d > 0 && d < gap[w]) gap[w] = d;
    }
  }
  return gap;
}

struct BlowupSite {
  enum class Kind { Gap, Wall, Body, Part, FreeJet, Bulk, Unknown };
  Kind kind = Kind::Unknown;
  std::int64_t id = -1;  // the fluid particle's id
  std::string text;      // what is around it, as a sentence for the cause line
};

namespace blowup_detail {
// The fluid particle that went wrong: the first (in the solver's order) that fails the solver's
// own check (state_check.cpp: a non-finite value, a density more than 30 % from rho0, outside
// the domain or behind a wall), so the particle its message names; else (a stop by the stability
// guard) the one with the largest density deviation. Index, or fluid_count() if there is no fluid.
template <int D>
std::size_t worst_particle(const SolverState<D>& s) {
  const std::size_t n = s.fluid_count();
  std::size_t worst = n;
  double dev = -1;
  for (std::size_t i = 0; i < n; ++i) {
    bool finite = std::isfinite(s.P.rho[i]);
    for (int d = 0; d < D; ++d) finite = finite && std::isfinite(s.P.x[d][i]) && std::isfinite(s.P.v[d][i]);
    if (!finite) return i;
    const double e = std::abs(s.P.rho[i] / s.prm.rho0 - 1);
    const Vec<D> r = s.P.pos(i);
    bool bad = e > 0.3;
    for (int d = 0; d < D; ++d) bad = bad || r[d] < s.prm.dom_min[d] || r[d] > s.prm.dom_max[d];
    for (const auto& w : s.walls) bad = bad || w.behind(r, 0.5 * s.prm.dx);
    if (bad) return i;
    if (e > dev) dev = e, worst = i;
  }
  return worst;
}
}  // namespace blowup_detail

// The site of a blow-up: particle `id` (or, with id < 0 or not found, the worst one), and
// `gaps0` from fluid_wall_gaps at the start of the run (empty: not known).
template <int D>
BlowupSite classify_blowup_site(const SolverState<D>& s, const std::vector<double>& gaps0, std::int64_t id = -1) {
  BlowupSite site;
  const std::size_t n = s.fluid_count();
  std::size_t i = n;
  for (std::size_t k = 0; id >= 0 && k < n; ++k)
    if (s.P.id[k] == id) i = k;
  if (i == n) i = blowup_detail::worst_particle(s);
  if (i == n) {
    site.text = "no fluid particle to locate the blow-up at";
    return site;
  }
  site.id = s.P.id[i];
  const Vec<D> r = s.P.pos(i);
  if (!r.allFinite()) {
    site.text = fmt::format("fluid particle {} has a non-finite position: where it went wrong is not known", site.id);
    return site;
  }
  const double support = 2 * s.prm.h, dx = s.prm.dx, r0 = s.prm.r0;
  const std::string at = fmt::format("fluid particle {} at ({})", site.id, format_position<D>(r));
  // the nearest wall, boundary particle of a part, and body particle; the fluid neighbours
  double wall_d = std::numeric_limits<double>::infinity(), part_d = wall_d, body_d = wall_d;
  std::size_t wall = 0, part = 0, body = 0;
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    if (!s.walls[w].active) continue;
    Vec<D> nrm;
    const double d = std::abs(s.walls[w].distance(r, nrm));
    if (d < wall_d) wall_d = d, wall = w;
  }
  int neighbours = 0;
  for (std::size_t k = 0; k < s.P.size(); ++k) {
    if (k == i) continue;
    const double d = (s.P.pos(k) - r).norm();
    if (k < n) neighbours += d < support;
    else if (k < s.static_end() && d < part_d) part_d = d, part = k;
    else if (k >= s.static_end() && d < body_d) body_d = d, body = k;
  }
  if (wall_d < support) {
    const auto& w = s.walls[wall];
    const std::string name = fmt::format("the wall '{}' (point ({}), normal ({}))", s.tag_label(w.tag),
                                         format_coords(w.point, D), format_coords(w.normal, D));
    const double g = wall < gaps0.size() ? gaps0[wall] : std::numeric_limits<double>::infinity();
    if (g > r0 + 0.25 * dx && g < r0 + support) {
      site.kind = BlowupSite::Kind::Gap;
      site.text = fmt::format(
          "{} is {:.3g} m from {}, where the fluid started {:.3g} m from the wall, {:.3g} m more than r0 = {:g} m: the "
          "water fell into that gap and was thrown along the wall; make the fluid box a whole number of dx = {:g} m "
          "long up to that wall (sphgeom warns of such a gap)",
          at, wall_d, name, g, g - r0, r0, dx);
      return site;
    }
    site.kind = BlowupSite::Kind::Wall;
    site.text = fmt::format("{} is {:.3g} m from {} ({} fluid neighbours within 2h)", at, wall_d, name, neighbours);
    if (body_d >= support && part_d >= support) return site;
  }
  if (body_d < support) {
    const std::int32_t tag = s.P.tag[body];
    std::string name = s.tag_label(tag);
    for (const auto& b : s.bodies)
      if (b.tag == tag) name = b.name;
    site.kind = BlowupSite::Kind::Body;
    site.text = fmt::format("{} is {:.3g} m from the body '{}' ({} fluid neighbours within 2h)", at, body_d, name,
                            neighbours);
    return site;
  }
  if (part_d < support) {
    site.kind = BlowupSite::Kind::Part;
    site.text = fmt::format("{} is {:.3g} m from the boundary particles of '{}' ({} fluid neighbours within 2h)", at,
                            part_d, s.tag_label(s.P.tag[part]), neighbours);
    return site;
  }
  if (site.kind == BlowupSite::Kind::Wall) return site;
  // a full neighbourhood on the lattice: the lattice points within 2h of a particle
  const double full = D == 2 ? M_PI * support * support / (dx * dx) : 4.0 / 3.0 * M_PI * std::pow(support / dx, 3);
  double speed = 0;
  for (int d = 0; d < D; ++d) speed += s.P.v[d][i] * s.P.v[d][i];
  if (neighbours < 0.4 * full) {
    site.kind = BlowupSite::Kind::FreeJet;
    site.text = fmt::format("{} has {} fluid neighbours within 2h (about {:.0f} in the bulk) and no wall, part or body "
                            "within 2h: a free jet or splash, at {:.3g} m/s", at, neighbours, full, std::sqrt(speed));
    return site;
  }
  site.kind = BlowupSite::Kind::Bulk;
  site.text = fmt::format("{} is inside the fluid ({} neighbours within 2h), {:.3g} m from the nearest wall", at,
                          neighbours, wall_d);
  return site;
}

}  // namespace sph
