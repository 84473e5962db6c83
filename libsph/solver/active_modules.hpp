#pragma once
// What a run models, derived from its case: the solver enables a module only when the scene has
// it (a body loop only with [[body]], outflow compaction only with [[outflow]], the wall loop
// only with analytic walls, density diffusion only with physics.delta > 0), and sphrun's log
// lists the modules, active and inactive (one line each: "active: ...", "inactive: ...").
#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "body/body_motion.hpp"
#include "params/case_input.hpp"
#include "solver/runner.hpp"
#include "solver/solver_state.hpp"

namespace sph {

struct ActiveModule {
  std::string name;
  bool active = false;
  std::string detail;  // what it is in this case ("" when inactive)
};

template <int D>
std::vector<ActiveModule> active_modules(const SolverState<D>& sim, const CaseInput& in, const RunOptions& opt) {
  std::vector<ActiveModule> m;
  auto add = [&](std::string name, bool on, std::string detail) { m.push_back({std::move(name), on, on ? detail : ""}); };
  const std::size_t nf = sim.P.count(Kind::Fluid), nb = sim.P.count(Kind::Boundary), nbody = sim.P.count(Kind::Body);
  add("dimension", true, fmt::format("{}D{}", D, D == 2 ? " (per unit width)" : ""));
  add("kernel", true, fmt::format("{} (support 2h, h = {:g} m, h/dx = {:g})", kernel_name(sim.prm.kernel), sim.prm.h, sim.prm.h / sim.prm.dx));
  add("fluid", true, fmt::format("{} particles", nf));
  std::size_t planes = 0, patches = 0, gates = 0;
  for (const auto& w : sim.walls) {
    gates += w.gate;
    if (w.gate && sim.prm.boundary == BoundaryKind::Dummy) continue;  // a gate of dummy particles
    (w.type == AnalyticWall<D>::Type::Plane ? planes : patches)++;
  }
  add("analytic walls", planes + patches > 0, fmt::format("{} ({} planes, {} patches)", planes + patches, planes, patches));
  add("wall particles", nb > 0,
      fmt::format("{} boundary particles ({})", nb,
                  sim.prm.boundary == BoundaryKind::Dummy ? "dummy, Adami et al. 2012" : "repulsive, eq. 6"));
  std::string bodies;
  for (const auto& b : sim.bodies)
    bodies += fmt::format("{}'{}' {:g} {} {}", bodies.empty() ? "" : ", ", b.name, b.mass, D == 2 ? "kg/m" : "kg",
                          b.motion && b.motion->prescribed()
                              ? fmt::format("prescribed ({})", b.motion->name())
                              : b.free[up_axis<D>()] && !b.free[0] ? "vertical" : (b.free[0] ? "translation" : "fixed"));
  add("rigid bodies", !sim.bodies.empty(), fmt::format("{} ({} particles): {}", sim.bodies.size(), nbody, bodies));
  add("gates", gates > 0, fmt::format("{} (removed at t = 0)", gates));
  const char* axes[] = {"x", "y", "z"};
  add("symmetry plane", sim.prm.mirror.on(),
      fmt::format("{} = {:g} (the side below simulated, ghosts beyond; forces of a part with its mirror image)",
                  axes[std::max(0, sim.prm.mirror.axis)], sim.prm.mirror.at));
  add("outflow", !opt.outflow.empty(), fmt::format("{} region(s)", opt.outflow.size()));
  std::size_t inflows = 0;
  for (const auto& r : sim.prm.open) inflows += r.inflow();
  add("inflow", inflows > 0, fmt::format("{} buffer(s), particles created as they enter", inflows));
  add("velocity outlet", sim.prm.open.size() > inflows, fmt::format("{} buffer(s)", sim.prm.open.size() - inflows));
  std::size_t force = 0, probe = 0, gauge = 0, pressure = 0;
  for (const ParamSet& e : in.list("monitor")) {
    const std::string& t = e.str("type");
    (t == "force" ? force : t == "probe" ? probe : t == "pressure" ? pressure : gauge)++;
  }
  add("monitors", force + probe + gauge + pressure > 0,
      fmt::format("{} force, {} probe, {} gauge, {} pressure", force, probe, gauge, pressure));
  add("delta-SPH", sim.prm.delta > 0, fmt::format("delta = {:g}", sim.prm.delta));
  add("XSPH", sim.prm.epsilon > 0, fmt::format("epsilon = {:g}", sim.prm.epsilon));
  add("artificial viscosity", sim.prm.alpha > 0, fmt::format("alpha = {:g}", sim.prm.alpha));
  add("damping phase", opt.damping, fmt::format("alpha {:g}, {:g}-{:g} s", opt.damp_alpha, opt.damp_min, opt.damp_max));
  add("fixed time step", sim.prm.dt_fixed > 0, fmt::format("dt = {:g} s", sim.prm.dt_fixed));
  add("time scheme", true,
      sim.prm.scheme == TimeScheme::Verlet
          ? fmt::format("verlet (one pair pass per step, every {}th from v(n); the damping phase: leapfrog)",
                        sim.prm.verlet_steps)
          : std::string("leapfrog (kick-drift-kick, two pair passes per step)"));
  add("absorbing zones", !opt.absorbers.empty(), fmt::format("{} zone(s)", opt.absorbers.size()));
  return m;
}

// The two log lines: "active: name (detail); ..." and "inactive: name, ...".
inline std::string format_active_modules(const std::vector<ActiveModule>& m) {
  std::string on, off;
  for (const auto& e : m) {
    if (e.active)
      on += fmt::format("{}{} {}", on.empty() ? "" : "; ", e.name, e.detail);
    else
      off += fmt::format("{}{}", off.empty() ? "" : ", ", e.name);
  }
  return "active: " + on + "\ninactive: " + (off.empty() ? "none" : off);
}

}  // namespace sph
