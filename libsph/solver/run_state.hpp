#pragma once
// Where a run stands between two steps, beyond the solver's own state: the phase (damping or
// main), the next frame time and number, the outflow and inflow ledger and the damping-phase summary.
// run_case() keeps it, hands it to the checkpoint hook, and resumes from it (sphrun --restart).
#include <cstddef>
#include <cstdint>

namespace sph {

struct RunState {
  enum class Phase : int { Damping = 0, Main = 1 };
  Phase phase = Phase::Damping;
  double damp_t0 = 0;          // simulated time at which the damping phase started (negative)
  double damp_next_check = -1e300;  // simulated time of the next static-equilibrium check (runner.hpp)
  bool damp_equilibrium = false;    // the damping phase ended at static equilibrium
  double alpha_normal = 0;     // viscosity of the main phase (restored when damping ends)
  double next_out = 0;         // time of the next frame (damping frames, or main phase)
  std::int64_t frame_no = 0;   // number of the next frame file (= frames written so far)
  std::int64_t damping_steps = 0, main_start_steps = 0;  // steps of the damping phase; sim.steps at t = 0
  double damping_time = 0, damp_end_rms = 0, damp_end_accel = 0;  // damping summary (for run.log)
  std::int64_t removed = 0;    // fluid particles removed by outflow
  double removed_mass = 0.0;   // their mass
  std::int64_t added = 0;      // fluid particles created by inflows
  double added_mass = 0.0;     // their mass
};

}  // namespace sph
