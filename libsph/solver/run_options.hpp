#pragma once
// What the runner (runner.hpp) does with a case: the time loop, the damping phase, frames and
// checkpoints. Filled from a case by run_options() (setup.hpp); the defaults live only in the
// schema (case_schema.cpp), so the members here are only zero-initialised.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "solver/absorbing_zone.hpp"

namespace sph {

struct RunOptions {
  double t_end{}, out_interval{};    // time.end, output.interval [s]
  bool damping{}, damping_frames{};  // damping.enabled, output.damping_frames
  // damping.alpha, min_time, max_time, v_tol, relaxation
  double damp_alpha{}, damp_min{}, damp_max{}, damp_vtol{}, damp_relax{};
  double damp_atol{};  // damping.a_tol: largest fluid acceleration at static equilibrium [m/s^2]; 0 = RMS speed only
  std::vector<std::pair<std::vector<double>, std::vector<double>>> outflow;  // [[outflow]] boxes (min, max)
  std::vector<AbsorbingZone> absorbers;  // [[absorber]] zones (absorbing_zone.hpp)
  std::vector<std::string> fields;  // output.fields (x, id, kind always written)
  int compression{};                // output.compression: deflate level of the frames (0: none)
  std::int64_t checkpoint_steps{};  // checkpoint.every_steps: a checkpoint every this many steps; 0: none
  double checkpoint_wall_s{};       // checkpoint.every_minutes, in wall-clock seconds; 0: none
  // Not case keys: set by the caller (sphrun, tests).
  bool progress = true;  // the progress line on stderr
  std::string out_dir;   // frames go to out_dir/frames/frame_NNNNNN.h5; empty: no frames
};

}  // namespace sph
