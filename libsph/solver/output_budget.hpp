#pragma once
// The size of a run's output, stated before it starts (issue 9): frames x bytes per frame
// (uncompressed, so an upper bound), the checkpoints on disk at once (keep + the one being
// written), and the CSV series (monitors, bodies.csv, energy.csv, from an estimate of the
// step count); and the free space of the disk that will hold it.
#include <string>
#include <vector>

#include "params/case_input.hpp"
#include "solver/run_state.hpp"
#include "solver/runner.hpp"

namespace sph {

struct OutputBudget {
  double frames = 0, frame_bytes = 0;
  double checkpoints = 0, checkpoint_bytes = 0;
  double csv_bytes = 0;
  double total() const { return frames * frame_bytes + checkpoints * checkpoint_bytes + csv_bytes; }
  std::string describe() const;  // "about 12.3 MB: 21 frames x 0.52 MB (...), 3 checkpoints x ..., CSV ..."
};

// Estimate for a run of n particles (dim D) with these options, from its start or (resume) from
// a checkpoint's state; bodies: rigid bodies; ckpt_bytes: the size of one checkpoint.
OutputBudget estimate_output(const CaseInput& in, const RunOptions& o, std::size_t n, int dim, std::size_t bodies,
                             double ckpt_bytes, const RunState* resume);

// Bytes free for an unprivileged user on the file system of `dir` (or of its nearest existing
// parent when it does not exist yet); `where` gets the path measured.
double free_bytes(const std::string& dir, std::string* where = nullptr);
// Bytes of the files under `paths` (directories recursively; missing ones count 0).
double bytes_under(const std::vector<std::string>& paths);

std::string human_bytes(double b);  // "532 kB", "1.2 GB"

}  // namespace sph
