#pragma once
// What a run does besides the physics: its times, the damping phase, output and checkpoints
// (solver/setup.hpp fills it from the case's parameters).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "io/frame.hpp"

namespace sph {

struct RunOptions {
  double t_end = 1.0, out_interval = 0.05;
  bool damping = true, damping_frames = false;
  double damp_alpha = 0.5, damp_min = 0.2, damp_max = 2.0, damp_vtol = 2e-3, damp_relax = 20.0;
  double damp_atol = 0.1;  // largest fluid acceleration at static equilibrium [m/s^2]; 0 = RMS speed only
  bool progress = true;
  std::string out_dir;  // frames go to out_dir/frames/frame_NNNNNN.h5; empty: no frames
  std::vector<std::pair<std::vector<double>, std::vector<double>>> outflow;  // boxes (min, max)
  std::vector<std::string> fields = frame_fields();  // frame fields (x, id, kind always written)
  int compression = 4;                                // deflate level of the frames (0: none)
  std::int64_t checkpoint_steps = 0;  // a checkpoint every this many steps (sim.steps); 0: none
  double checkpoint_wall_s = 0;       // ... and every this many wall-clock seconds; 0: none
};

}  // namespace sph
