#pragma once
// The frame files of one sphrun output directory, in frame order.
#include <string>
#include <vector>

namespace sph {

// RUN_DIR/frames/frame_*.h5 sorted by the number after "frame_" ("<name>.tmp" files of an
// interrupted write are not listed). Throws InputError naming the directory if it is missing
// or holds no frame file.
std::vector<std::string> list_frames(const std::string& run_dir);

// Frames of one run follow each other in time: throws InputError naming both files when the
// time of `f` (read from `path`) is not after `prev_time` (of `prev_path`).
void check_frame_order(const std::string& path, double time, const std::string& prev_path, double prev_time);

}  // namespace sph
