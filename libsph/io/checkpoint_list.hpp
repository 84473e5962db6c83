#pragma once
// The checkpoint files of one sphrun output directory: RUN/checkpoints/checkpoint_STEP.h5
// (STEP = the solver's step count, 12 digits), listed oldest first; "<name>.tmp" files of an
// interrupted write are not listed.
#include <cstdint>
#include <string>
#include <vector>

namespace sph {

std::string checkpoint_dir(const std::string& run_dir);
std::string checkpoint_path(const std::string& run_dir, std::int64_t step);
std::vector<std::string> list_checkpoints(const std::string& run_dir);  // empty when there is none
// Delete all but the newest `keep` checkpoints, and any "<name>.tmp" left by a killed write.
void prune_checkpoints(const std::string& run_dir, int keep);
// Delete the checkpoints of a later step than `step` (a restart from an older one).
void remove_checkpoints_after(const std::string& run_dir, std::int64_t step);

}  // namespace sph
