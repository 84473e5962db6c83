#pragma once
// The size of a run's output against the free disk space, before anything is written: a run that
// would not fit is refused (OutputError, exit 2) naming what it would write and what is free.
#include <string>

#include <fmt/format.h>

#include "io/checkpoint.hpp"
#include "io/output_error.hpp"
#include "io/run_dir.hpp"
#include "solver/output_budget.hpp"
#include "solver/run_options.hpp"

namespace sph {

struct DiskBudget {
  OutputBudget budget;
  double free = 0;    // bytes free for the run (with those of an earlier run's outputs it replaces)
  std::string where;  // the folder measured
};

template <int D>
DiskBudget check_disk_budget(const CaseInput& in, const RunOptions& opt, const SolverState<D>& sim,
                             const RunState* resume, const std::string& run_dir) {
  DiskBudget b;
  b.budget = estimate_output(in, opt, sim.P.size(), D, sim.bodies.size(), checkpoint_bytes(sim), resume);
  b.free = free_bytes(run_dir, &b.where);
  if (!resume) b.free += bytes_under(run_outputs(run_dir));  // an earlier run's, deleted before this one writes
  if (b.budget.total() > b.free)
    throw OutputError(fmt::format("{}: not enough disk space: the run would write {}, and {} is free in {}; "
                                  "free space, or write less (output.interval, output.fields, checkpoint.keep)",
                                  run_dir, b.budget.describe(), human_bytes(b.free), b.where));
  return b;
}

}  // namespace sph
