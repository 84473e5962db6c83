#pragma once
// The runner's checkpoint hook: the solver, the run state, the series' marks and the monitors'
// clocks into RUN/checkpoints/checkpoint_STEP.h5, the oldest pruned to checkpoint.keep, a line in
// run.log for each.
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "io/checkpoint.hpp"
#include "io/checkpoint_list.hpp"
#include "io/run_dir.hpp"
#include "solver/output_budget.hpp"
#include "run/run_log.hpp"
#include "run/run_series.hpp"

namespace sph {

// What every checkpoint of the run carries besides its state.
struct CheckpointIdentity {
  double mass0 = 0;         // fluid mass at the start of the run
  std::string case_id;      // case_fingerprint()
  std::string parameters;   // run_parameters()
};

// last: the path of the newest checkpoint written, kept up to date (for the stop message).
template <int D>
void attach_checkpoints(RunHooks<D>& hooks, const std::string& run_dir, const CheckpointIdentity& id, int keep,
                        int deflate, const RunSeries<D>& series, RunLog& log, std::string& last) {
  hooks.checkpoint = [&, run_dir, id, keep, deflate](const SolverState<D>& s, const RunState& st) {
    namespace fs = std::filesystem;
    CheckpointMeta m;
    m.run = st;
    m.mass0 = id.mass0;
    m.case_id = id.case_id;
    m.parameters = id.parameters;
    series.mark(m);
    fs::create_directories(checkpoint_dir(run_dir));
    const std::string path = checkpoint_path(run_dir, s.steps);
    write_checkpoint(path, s, m, deflate);
    prune_checkpoints(run_dir, keep);
    last = path;
    std::error_code ec;
    log.note(fmt::format("checkpoint {} at t = {:.6f} s, step {} ({})", path, s.time, s.steps,
                         human_bytes(static_cast<double>(fs::file_size(path, ec)))));
  };
}

}  // namespace sph
