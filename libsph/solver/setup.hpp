#pragma once
// From a case (its parameters and particles) to a ready solver and run options.
#include "io/case_file.hpp"
#include "params/case_input.hpp"
#include "params/derived_params.hpp"
#include "solver/run_options.hpp"
#include "solver/solver_params.hpp"
#include "symmetry/symmetry_input.hpp"

namespace sph {

// An [[inflow]] or velocity [[outflow]] entry (checked by sphgeom: geometry/open_region_check.hpp).
template <int D>
OpenRegion<D> open_region(const ParamSet& e, typename OpenRegion<D>::Kind kind) {
  OpenRegion<D> r;
  r.kind = kind;
  r.lo = e.vec<D>("min");
  r.hi = e.vec<D>("max");
  const Vec<D> u = e.vec<D>("velocity");
  for (int d = 0; d < D; ++d)
    if (u[d] != 0) r.axis = d;
  r.speed = u[r.axis];
  r.ramp.T = e.real("ramp");
  return r;
}

// The solver's numbers: the case's keys, with the lattice spacing dx and the constants of eq. (6)
// as resolved (params/derived_params.hpp).
template <int D>
SolverParams<D> solver_params(const CaseInput& in, double dx, const RepulsionConstants& rep) {
  SolverParams<D> p;
  p.h = in["resolution"].real("h");
  p.dx = dx;
  p.g = in["physics"].real("g");
  p.rho0 = in["physics"].real("rho0");
  p.c = in["physics"].real("c");
  p.alpha = in["physics"].real("alpha");
  p.epsilon = in["physics"].real("epsilon");
  p.delta = in["physics"].real("delta");
  p.D_rep = rep.D;
  p.r0 = rep.r0;
  p.cfl = in["time"].real("cfl");
  p.force_factor = in["time"].real("force_factor");
  p.dt_fixed = in["time"].real("dt");
  p.scheme = time_scheme(in["time"].str("scheme"));
  p.verlet_steps = static_cast<int>(in["time"].integer("verlet_steps"));
  p.dom_min = in["domain"].vec<D>("min");
  p.dom_max = in["domain"].vec<D>("max");
  p.kernel = kernel_kind(in["physics"].str("kernel"));
  p.boundary = boundary_kind(in["physics"].str("boundary"));
  p.mirror = mirror_plane<D>(in["domain"]);
  for (const auto& e : in.list("inflow")) p.open.push_back(open_region<D>(e, OpenRegion<D>::Kind::Inflow));
  for (const auto& e : in.list("outflow"))
    if (e.has("velocity")) p.open.push_back(open_region<D>(e, OpenRegion<D>::Kind::Outlet));
  return p;
}

// ... of a case built by sphgeom: dx, r0 and D as it resolved them and kept in the case file.
template <int D>
SolverParams<D> solver_params(const CaseInput& in, const CaseData<D>& c) {
  return solver_params<D>(in, c.dx, RepulsionConstants{c.r0, c.D_rep});
}

inline RunOptions run_options(const CaseInput& in) {
  RunOptions o;
  o.t_end = in["time"].real("end");
  o.out_interval = in["output"].real("interval");
  o.damping_frames = in["output"].flag("damping_frames");
  o.damping = in["damping"].flag("enabled");
  o.damp_alpha = in["damping"].real("alpha");
  o.damp_min = in["damping"].real("min_time");
  o.damp_max = in["damping"].real("max_time");
  o.damp_vtol = in["damping"].real("v_tol");
  o.damp_atol = in["damping"].real("a_tol");
  o.damp_relax = in["damping"].real("relaxation");
  o.fields = in["output"].strs("fields");
  o.compression = static_cast<int>(in["output"].integer("compression"));
  o.checkpoint_steps = static_cast<std::int64_t>(in["checkpoint"].integer("every_steps"));
  o.checkpoint_wall_s = 60.0 * in["checkpoint"].real("every_minutes");
  for (const auto& e : in.list("outflow"))
    if (!e.has("velocity")) o.outflow.emplace_back(e.get("min").vecs.at(0), e.get("max").vecs.at(0));
  for (const auto& e : in.list("absorber")) {
    const std::string& dir = e.str("direction");  // "+x", "-x", ...
    o.absorbers.push_back({e.get("min").vecs.at(0), e.get("max").vecs.at(0), dir[1] - 'x', dir[0] == '+' ? 1 : -1,
                           e.real("rate")});
  }
  return o;
}

}  // namespace sph
