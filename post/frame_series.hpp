#pragma once
// The frames of one sphrun output directory, and their export to ParaView.
#include <string>
#include <vector>

#include "io/frame_list.hpp"

namespace sph::post {

using sph::list_frames;  // io/frame_list.hpp

// Writes OUT_DIR/frame_NNNNNN.vtu for each frame of RUN_DIR (same stem as the .h5 file) and
// OUT_DIR/series.pvd (the time series, for ParaView), creating OUT_DIR if needed. With
// fluid_only, only fluid particles (kind 0) are written. Each frame is read and checked
// before anything is written for it: a missing, truncated or inconsistent frame stops the
// export with sph::InputError naming the frame file; no .vtu is left for that frame (a stale
// one from an earlier export is removed) and series.pvd is not written. Progress goes to
// stderr every few seconds for long series.
void export_vtk(const std::string& run_dir, const std::string& out_dir, bool fluid_only);

}  // namespace sph::post
