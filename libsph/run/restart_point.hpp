#pragma once
// The restart of a run (sphrun --restart): the newest checkpoint of RUN that reads back is
// restored into the solver (older ones are tried when it is unreadable, a note for each), after
// checking that it was written for this case file and these run parameters (only the keys the
// schema lets a restart change may differ).
#include <string>
#include <vector>

#include <fmt/format.h>

#include "io/checkpoint.hpp"
#include "io/checkpoint_list.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"
#include "params/param_scope.hpp"

namespace sph {

struct RestartPoint {
  CheckpointMeta meta;
  std::string path;
  std::vector<std::string> notes;  // checkpoints passed over, and why
};

template <int D>
RestartPoint restart_from(const std::string& run_dir, const std::string& case_file, Simulation<D>& sim,
                          const std::string& case_id, const std::string& params) {
  const auto all = list_checkpoints(run_dir);
  if (all.empty())
    throw InputError(fmt::format("{}: no checkpoint to restart from (checkpoint_*.h5); run without --restart, "
                                 "or with checkpoint.every_steps / every_minutes set",
                                 checkpoint_dir(run_dir)));
  RestartPoint r;
  std::string why;
  for (auto it = all.rbegin(); it != all.rend() && r.path.empty(); ++it) {
    try {
      r.meta = read_checkpoint(*it, sim);
      r.path = *it;
    } catch (const InputError& e) {
      r.notes.push_back(fmt::format("warning: checkpoint not used: {}", e.what()));
      why += fmt::format("\n  {}", e.what());
    }
  }
  if (r.path.empty()) throw InputError(fmt::format("{}: no readable checkpoint:{}", checkpoint_dir(run_dir), why));
  if (r.meta.case_id != case_id)
    throw InputError(fmt::format("{}: written for another case file (or other sphgeom --set values) than {}; "
                                 "restart with the case file the run was started with", r.path, case_file));
  if (const std::string ch = parameter_changes(r.meta.parameters, params); !ch.empty())
    throw InputError(fmt::format("{}: the run parameters differ from the checkpoint's: {}; a restart may "
                                 "change only {} (give the --set options of the first start)", r.path, ch,
                                 keys_allowed(case_schema(), ParamScope::Restart)));
  return r;
}

}  // namespace sph
