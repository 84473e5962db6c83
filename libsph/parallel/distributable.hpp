#pragma once
// What a distributed run (several MPI ranks) supports so far, checked before it starts: a case
// with what it does not is refused naming the key, so that no run gives a wrong answer. The
// slab exchange (slab_exchange.hpp) carries the fluid; bodies, open boundaries, outflows,
// absorbers, symmetry planes, dummy walls and the group forces of force monitors still need
// their sums across ranks.
#include <string>

#include <fmt/format.h>

#include "io/case_file.hpp"
#include "params/case_input.hpp"
#include "params/input_error.hpp"
#include "solver/run_options.hpp"
#include "solver/setup.hpp"

namespace sph {

template <int D>
void check_distributable(const CaseInput& in, const CaseData<D>& cd, const RunOptions& opt, bool restart, int ranks) {
  auto refuse = [&](const std::string& what) {
    throw InputError(fmt::format("{}: {} is not supported on several MPI ranks yet ({} ranks asked); run it on one "
                                 "(without mpiexec)", cd.source_file, what, ranks));
  };
  if (restart) refuse("--restart");
  if (!cd.bodies.empty()) refuse("a [[body]] (rigid or prescribed motion)");
  if (!opt.outflow.empty()) refuse("an [[outflow]]");
  if (!opt.absorbers.empty()) refuse("an [[absorber]]");
  if (!in.list("inflow").empty()) refuse("an [[inflow]]");
  for (const ParamSet& m : in.list("monitor"))
    if (m.str("type") == "force") refuse(fmt::format("[[monitor]] '{}' of type = \"force\"", m.str("name")));
  const SolverParams<D> p = solver_params<D>(in, cd);
  if (p.mirror.on()) refuse("domain.symmetry_axis (a symmetry plane)");
  if (p.boundary == BoundaryKind::Dummy) refuse("physics.boundary = \"dummy\"");
  if (!p.open.empty()) refuse("an open boundary");
}

}  // namespace sph
