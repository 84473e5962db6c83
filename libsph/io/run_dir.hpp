#pragma once
// The files of an sphrun output directory that a run writes: frames/, checkpoints/, monitors/,
// energy.csv, bodies.csv (run.log aside). A fresh start deletes those of an earlier run, so they
// never mix with the new one's; a restart deletes the frames written after its checkpoint.
#include <cstdint>
#include <string>
#include <vector>

namespace sph {

std::vector<std::string> run_outputs(const std::string& run_dir);  // the paths above
void remove_run_outputs(const std::string& run_dir);
// Delete frames/frame_N.h5 for N >= first, and any "<name>.tmp" of an interrupted write.
void remove_frames_from(const std::string& run_dir, std::int64_t first);

}  // namespace sph
