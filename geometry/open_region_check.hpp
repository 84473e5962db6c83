#pragma once
// The open boundaries' buffers ([[inflow]], [[outflow]] with a velocity; libsph/open/): a box with
// min < max inside the domain, a velocity along one axis, at least the kernel support 2h long
// along it (the fluid beside the buffer sees a full kernel of particles moving at U), apart from
// each other and from the outflow regions; an inflow's box filled by a [[fluid]] box (its
// particles are the lattice the inflow copies). Otherwise refused naming the entry.
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/vec_format.hpp"
#include "params/case_input.hpp"
#include "params/input_error.hpp"
#include "placement_checks.hpp"

namespace sph {

template <int D>
void check_open_regions(const CaseInput& in) {
  const double h = in["resolution"].real("h");
  const ParamSet& dom = in["domain"];
  const Vec<D> dlo = dom.vec<D>("min"), dhi = dom.vec<D>("max");
  struct Box {
    const ParamSet* e;
    std::string section;
    Vec<D> lo, hi;
  };
  std::vector<Box> seen;
  auto check = [&](const ParamSet& e, const std::string& section, bool held) {
    const auto [lo, hi] = box_corners<D>(e);
    for (const Box& b : seen)
      if (placement::overlap<D>(lo, hi, b.lo, b.hi))
        throw InputError(fmt::format("{}: the {} box [{}] - [{}] overlaps the [{}] box of line {}; allowed: open "
                                     "boundaries apart from each other", e.where("min"), section,
                                     format_coords(lo, D), format_coords(hi, D), b.section, b.e->get("min").line));
    seen.push_back({&e, section, lo, hi});
    if (!held) return;
    if (!placement::inside<D>(lo, hi, dlo, dhi))
      throw InputError(fmt::format("{}: the {} box [{}] - [{}] is not inside the domain [{}] - [{}]", e.where("max"),
                                   section, format_coords(lo, D), format_coords(hi, D), format_coords(dlo, D),
                                   format_coords(dhi, D)));
    const Vec<D> u = e.vec<D>("velocity");
    int axis = -1, nonzero = 0;
    for (int d = 0; d < D; ++d)
      if (u[d] != 0) axis = d, ++nonzero;
    if (nonzero != 1)
      throw InputError(fmt::format("{} = [{}]: {} non-zero components; allowed: a velocity along one axis (one "
                                   "non-zero component, e.g. [{}])", e.where("velocity"), format_coords(u, D), nonzero,
                                   D == 2 ? "0.3, 0" : "0.3, 0, 0"));
    const char* axes = "xyz";
    if (hi[axis] - lo[axis] < 2 * h * (1 - 1e-9))
      throw InputError(fmt::format("{}: the {} box is {:g} m long along {}, the axis of its velocity; allowed: at least "
                                   "the kernel support 2h = {:g} m (resolution.h = {:g} m)", e.where("max"), section,
                                   hi[axis] - lo[axis], axes[axis], 2 * h, h));
    if (section != "inflow") return;
    bool filled = false;
    for (const ParamSet& f : in.list("fluid")) filled = filled || placement::overlap<D>(lo, hi, f.vec<D>("min"), f.vec<D>("max"));
    if (!filled)
      throw InputError(fmt::format("{}: the inflow box [{}] - [{}] holds no fluid; allowed: a box that a [[fluid]] box "
                                   "fills (the inflow copies its particles' lattice)", e.where("min"),
                                   format_coords(lo, D), format_coords(hi, D)));
  };
  for (const ParamSet& e : in.list("inflow")) check(e, "inflow", true);
  for (const ParamSet& e : in.list("outflow")) check(e, "outflow", e.has("velocity"));
}

}  // namespace sph
