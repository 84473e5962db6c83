#pragma once
// The output folder before a run writes: made if need be; for a restart, the CSV series cut back
// to the checkpoint's marks and the frames and checkpoints written after it removed; for a new
// run, an earlier run's outputs removed (they would mix with this one's).
#include <filesystem>
#include <string>

#include "io/checkpoint.hpp"
#include "io/checkpoint_list.hpp"
#include "io/csv_series.hpp"
#include "io/run_dir.hpp"

namespace sph {

inline void prepare_output_folder(const std::string& run_dir, const CheckpointMeta* restart, std::int64_t steps) {
  std::filesystem::create_directories(run_dir);
  if (restart) {
    restore_series(run_dir, restart->series);
    remove_frames_from(run_dir, restart->run.frame_no);
    remove_checkpoints_after(run_dir, steps);
  } else {
    remove_run_outputs(run_dir);
  }
}

}  // namespace sph
