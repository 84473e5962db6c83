#pragma once
// What a distributed run (several MPI ranks) supports so far, checked before it starts: a case
// with what it does not is refused naming the key, so that no run gives a wrong answer. The
// slab exchange (slab_exchange.hpp) carries the fluid, the group forces (eq. 8) are summed over
// the ranks (group_sums.hpp), every rank moves the bodies alike; an outflow removes each rank's
// particles and copies alike (its ledger counts the own ones); a symmetry plane's ghosts are of
// the particles near it, which the halo holds. Hinged bodies (their moment), open boundaries and
// absorbers (the particles an inflow creates, the absorber's damping), and dummy walls (their own
// passes over the fluid) are not distributed yet.
#include <string>

#include <fmt/format.h>

#include "body/body_motion.hpp"
#include "io/case_file.hpp"
#include "params/case_input.hpp"
#include "params/input_error.hpp"
#include "solver/run_options.hpp"
#include "solver/setup.hpp"

namespace sph {

template <int D>
void check_distributable(const CaseInput& in, const CaseData<D>& cd, const RunOptions& opt, int ranks) {
  auto refuse = [&](const std::string& what) {
    throw InputError(fmt::format("{}: {} is not supported on several MPI ranks yet ({} ranks asked); run it on one "
                                 "(without mpiexec)", cd.source_file, what, ranks));
  };
  for (const auto& b : cd.bodies)
    if (b.motion && b.motion->hinge()) refuse(fmt::format("[[body]] '{}' with a hinged motion", b.name));
  if (!opt.absorbers.empty()) refuse("an [[absorber]]");
  if (!in.list("inflow").empty()) refuse("an [[inflow]]");
  const SolverParams<D> p = solver_params<D>(in, cd);
  if (p.boundary == BoundaryKind::Dummy) refuse("physics.boundary = \"dummy\"");
  if (!p.open.empty()) refuse("an open boundary");
}

}  // namespace sph
