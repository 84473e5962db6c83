#pragma once
// Placement checks of sphgeom (issue 20): what a case declares must make sense where it is put.
// A case with no fluid; a rigid body outside the domain, through a plane wall or overlapping
// another body or a solid box; a probe or gauge outside the domain or without a point, a probe
// inside a solid; an outflow that covers all the fluid. Each refusal names the entry
// (file:line: [section] key) and what is allowed.
#include <string>
#include <utility>

#include <fmt/format.h>

#include "core/vec.hpp"
#include "core/vec_format.hpp"
#include "params/case_input.hpp"
#include "params/input_error.hpp"

namespace sph {

namespace placement {

template <int D>
std::string str(const Vec<D>& v) {
  return format_coords(v, D);
}

template <int D>
bool inside(const Vec<D>& lo, const Vec<D>& hi, const Vec<D>& olo, const Vec<D>& ohi) {
  return (lo.array() >= olo.array()).all() && (hi.array() <= ohi.array()).all();
}

// boxes that share more than a face (a positive volume)
template <int D>
bool overlap(const Vec<D>& alo, const Vec<D>& ahi, const Vec<D>& blo, const Vec<D>& bhi) {
  return (alo.array() < bhi.array()).all() && (blo.array() < ahi.array()).all();
}

}  // namespace placement

// The corners (min, max) of a box entry, refused naming the entry unless max exceeds min in every
// coordinate.
template <int D>
std::pair<Vec<D>, Vec<D>> box_corners(const ParamSet& e) {
  const Vec<D> lo = e.vec<D>("min"), hi = e.vec<D>("max");
  for (int d = 0; d < D; ++d)
    if (!(hi[d] > lo[d])) throw InputError(e.where("max") + ": must exceed 'min' in every coordinate");
  return {lo, hi};
}

inline void check_has_fluid(const CaseInput& in) {
  if (in.list("fluid").empty())
    throw InputError(fmt::format("{}: the case has no [[fluid]] entry, so there is nothing to simulate; declare a "
                                 "[[fluid]] box (min, max) inside the domain", in.file));
}

// Bodies inside the domain, in front of every plane wall, apart from each other and from solid boxes.
template <int D>
void check_bodies(const CaseInput& in) {
  using placement::str;
  const Vec<D> dlo = in["domain"].vec<D>("min"), dhi = in["domain"].vec<D>("max");
  const auto& bodies = in.list("body");
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const ParamSet& b = bodies[k];
    const Vec<D> lo = b.vec<D>("min"), hi = b.vec<D>("max");
    if (!placement::inside<D>(lo, hi, dlo, dhi))
      throw InputError(fmt::format("{}: the body '{}' [{}] - [{}] is not inside the domain [{}] - [{}]; allowed: a "
                                   "body within [domain] min, max", b.where("min"), b.str("tag"), str<D>(lo),
                                   str<D>(hi), str<D>(dlo), str<D>(dhi)));
    for (const ParamSet& w : in.list("wall")) {
      if (w.str("type") != "plane") continue;
      const Vec<D> n = w.vec<D>("normal"), p = w.vec<D>("point");
      if (n.norm() < 1e-12) continue;  // refused with its own message when the walls are built
      double deepest = 0;  // how far the body's deepest corner lies behind the plane
      for (int c = 0; c < (1 << D); ++c) {
        Vec<D> corner;
        for (int d = 0; d < D; ++d) corner[d] = (c >> d) & 1 ? hi[d] : lo[d];
        deepest = std::max(deepest, -(corner - p).dot(n.normalized()));
      }
      if (deepest > 1e-9 * (dhi - dlo).norm())
        throw InputError(fmt::format("{}: the body '{}' [{}] - [{}] reaches {:g} m through the wall of {} = [{}] "
                                     "(normal [{}]); allowed: a body on the fluid side of every plane wall",
                                     b.where("min"), b.str("tag"), str<D>(lo), str<D>(hi), deepest, w.where("point"),
                                     str<D>(p), str<D>(n)));
    }
    for (std::size_t j = 0; j < k; ++j) {
      const ParamSet& o = bodies[j];
      if (placement::overlap<D>(lo, hi, o.vec<D>("min"), o.vec<D>("max")))
        throw InputError(fmt::format("{}: the body '{}' [{}] - [{}] overlaps the body '{}' [{}] - [{}] of {}; "
                                     "allowed: bodies that touch at most", b.where("min"), b.str("tag"), str<D>(lo),
                                     str<D>(hi), o.str("tag"), str<D>(o.vec<D>("min")), str<D>(o.vec<D>("max")),
                                     o.where("min")));
    }
    for (const ParamSet& o : in.list("box"))
      if (placement::overlap<D>(lo, hi, o.vec<D>("min"), o.vec<D>("max")))
        throw InputError(fmt::format("{}: the body '{}' [{}] - [{}] overlaps the solid box '{}' [{}] - [{}] of {}; "
                                     "allowed: a body that touches a box at most", b.where("min"), b.str("tag"),
                                     str<D>(lo), str<D>(hi), o.str("tag"), str<D>(o.vec<D>("min")),
                                     str<D>(o.vec<D>("max")), o.where("min")));
  }
}

// A probe's point inside the domain; a gauge's horizontal coordinates within the domain's.
template <int D>
void check_monitor_points(const CaseInput& in) {
  using placement::str;
  const Vec<D> dlo = in["domain"].vec<D>("min"), dhi = in["domain"].vec<D>("max");
  for (const ParamSet& m : in.list("monitor")) {
    const std::string type = m.str("type");
    if (type == "force") continue;
    if (!m.has("point"))  // sphrun refused it only once the run had started
      throw InputError(fmt::format("{}: the {} '{}' needs 'point' (the sampling position, {} coordinates)",
                                   m.where("type"), type, m.str("name"), D));
    const Vec<D> p = m.vec<D>("point");
    bool ok = true;
    for (int d = 0; d < D; ++d)
      if (type != "gauge" || d != up_axis<D>()) ok = ok && p[d] >= dlo[d] && p[d] <= dhi[d];
    if (!ok)
      throw InputError(fmt::format("{}: the {} '{}' at [{}] is not inside the domain [{}] - [{}]; allowed: a point "
                                   "within [domain] min, max{}", m.where("point"), type, m.str("name"), str<D>(p),
                                   str<D>(dlo), str<D>(dhi), type == "gauge" ? " (horizontally)" : ""));
    if (type != "probe") continue;
    for (const std::string sec : {"box", "body"})  // inside a solid a probe never sees fluid
      for (const ParamSet& b : in.list(sec))
        if ((p.array() > b.vec<D>("min").array()).all() && (p.array() < b.vec<D>("max").array()).all())
          throw InputError(fmt::format("{}: the probe '{}' at [{}] lies inside the {} '{}' of {}, where there is "
                                       "never fluid; allowed: a point in the fluid or the air", m.where("point"),
                                       m.str("name"), str<D>(p), sec == "box" ? "solid box" : "body", b.str("tag"),
                                       b.where("min")));
  }
}

// An outflow region with min < max that leaves some fluid in the tank.
template <int D>
void check_outflows(const CaseInput& in) {
  using placement::str;
  for (const ParamSet& o : in.list("outflow")) {
    const auto [lo, hi] = box_corners<D>(o);
    bool all = !in.list("fluid").empty();
    for (const ParamSet& f : in.list("fluid"))
      all = all && placement::inside<D>(f.vec<D>("min"), f.vec<D>("max"), lo, hi);
    if (all)
      throw InputError(fmt::format("{}: the outflow region [{}] - [{}] covers every [[fluid]] box and would remove "
                                   "all the fluid in the first step; allowed: an outflow region at an end of the "
                                   "tank, where the water leaves", o.where("min"), str<D>(lo), str<D>(hi)));
  }
}

}  // namespace sph
