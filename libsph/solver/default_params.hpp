#pragma once
// Solver parameters without a case file (tests): those of a case that sets only h, every other
// key at its schema default and r0, D resolved by their rules, in an unbounded domain. A
// caller then changes what it needs, as a case file or --set would.
#include "params/case_schema.hpp"
#include "params/default_case.hpp"
#include "params/derived_params.hpp"
#include "solver/setup.hpp"

namespace sph {

// fluid_height: H of D = 5 g H (at least dx).
template <int D>
SolverParams<D> default_solver_params(double h, double fluid_height = 0.0) {
  const CaseInput in = default_case(case_schema(), D, h, /*t_end, not a solver parameter:*/ 1.0);
  const double dx = lattice_spacing(in["resolution"]);
  return solver_params<D>(in, dx, repulsion_constants(in["physics"], dx, fluid_height));
}

}  // namespace sph
