#pragma once
// The run of a case: the damping phase (Section 2.4), then the time loop to time.end with
// frames at the output interval, the progress line, and a stop on blow-up that keeps the
// last good frame.
#include <filesystem>
#include <functional>
#include <string>

#include "io/frame.hpp"
#include "solver/progress.hpp"
#include "solver/simulation.hpp"

namespace sph {

struct RunOptions {
  double t_end = 1.0, out_interval = 0.05;
  bool damping = true, damping_frames = false;
  double damp_alpha = 0.5, damp_min = 0.2, damp_max = 2.0, damp_vtol = 2e-3, damp_relax = 20.0;
  double damp_atol = 0.1;  // largest fluid acceleration at static equilibrium [m/s^2]; 0 = RMS speed only
  bool progress = true;
  std::string out_dir;  // frames go to out_dir/frames/frame_NNNNNN.h5; empty: no frames
  std::vector<std::pair<std::vector<double>, std::vector<double>>> outflow;  // boxes (min, max)
};

struct RunResult {
  bool ok = true;
  std::string error;
  double damping_time = 0, damp_end_rms = 0, damp_end_accel = 0;
  bool damp_equilibrium = false;  // the damping phase ended at static equilibrium (not at its longest time)
  long long damping_steps = 0, steps = 0;
  int frames = 0;
  double wall = 0;
  std::size_t removed = 0;    // fluid particles removed by outflow
  double removed_mass = 0.0;
};

template <int D, class K>
Frame to_frame(const Simulation<D, K>& s) {
  Frame f;
  f.dim = D;
  f.time = s.time;
  f.step = s.steps;
  const auto& P = s.P;
  const std::size_t n = P.size();
  f.x.resize(n * D);
  f.v.resize(n * D);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) {
      f.x[i * D + d] = P.x[d][i];
      f.v[i * D + d] = P.v[d][i];
    }
  f.rho = P.rho;
  f.p = P.p;
  f.m = P.m;
  f.h = s.prm.h;
  f.dx = s.prm.dx;
  f.id = P.id;
  f.kind = P.kind;
  f.tag = P.tag;
  f.tag_names = s.tag_names;
  return f;
}

template <int D, class K>
struct RunHooks {
  std::function<void(const Simulation<D, K>&)> on_step;   // after every step of the main phase (monitors)
  std::function<void(const Simulation<D, K>&)> on_frame;  // after every frame (main phase)
};

template <int D, class K>
RunResult run_case(Simulation<D, K>& sim, const RunOptions& o, const RunHooks<D, K>& hooks = {}) {
  RunResult res;
  Progress prog(o.progress);
  int frame_no = 0;
  auto write = [&]() {
    if (o.out_dir.empty()) return;
    const auto dir = std::filesystem::path(o.out_dir) / "frames";
    std::filesystem::create_directories(dir);
    write_frame((dir / fmt::format("frame_{:06d}.h5", frame_no++)).string(), to_frame(sim));
    ++res.frames;
    if (hooks.on_frame && sim.time >= 0) hooks.on_frame(sim);
  };
  auto fail = [&](const std::string& why) {
    res.ok = false;
    res.error = why;
    prog.done();
    res.wall = prog.elapsed();
    return res;
  };

  if (o.damping) {
    const double alpha_normal = sim.alpha;
    sim.alpha = o.damp_alpha;
    sim.time = -o.damp_max;  // damping runs in negative time; reset to 0 when it ends
    const double t0 = sim.time;
    double next = t0;
    // Static equilibrium (Section 2.4): slow fluid AND balanced forces. A small RMS speed alone
    // is also met at the turning point of a slow oscillation (the bounce of the water on the
    // repulsive bed, a sloshing mode), when the potential energy is largest. The forces are
    // those the fluid will feel once released, with the normal viscosity: with the large one,
    // viscous drag can balance a pressure imbalance that a creeping particle still carries.
    // Checked every kCheckInterval of simulated time (two extra rate evaluations each).
    // Measured in a 2D tank (h = 0.01) with Wendland C2: stopped at the first small RMS speed
    // (0.25 s), 2.0 % of sqrt(g d) after release; with a_tol = 0.1 m/s^2 (1.05 s), 0.22 %.
    constexpr double kCheckInterval = 0.01;  // [s]
    double next_check = t0;
    auto settled = [&] {
      if (sim.rms_speed() >= o.damp_vtol) return false;
      if (o.damp_atol <= 0) return true;
      if (sim.time < next_check) return false;
      next_check = sim.time + kCheckInterval;
      sim.alpha = alpha_normal;
      sim.compute_rates();
      const double a = sim.max_accel();
      sim.alpha = o.damp_alpha;
      sim.compute_rates();
      return a < o.damp_atol;
    };
    while (true) {
      const double elapsed = sim.time - t0;
      if (elapsed >= o.damp_min && settled()) {
        res.damp_equilibrium = true;
        break;
      }
      if (elapsed >= o.damp_max) break;
      if (o.damping_frames && sim.time >= next - 1e-12) {
        write();
        next += o.out_interval;
      }
      const double dt = std::min(sim.stable_dt(), o.damp_max - elapsed + 1e-12);
      sim.step(dt);
      if (o.damp_relax > 0) sim.scale_fluid_velocity(std::exp(-o.damp_relax * dt));
      ++res.damping_steps;
      if (auto bad = sim.check_state()) return fail("during the damping phase: " + *bad);
      prog.update("damping", elapsed, o.damp_max, sim.steps, sim.P.size());
    }
    res.damping_time = sim.time - t0;
    sim.alpha = alpha_normal;
    sim.compute_rates();  // rates with the normal viscosity
    res.damp_end_rms = sim.rms_speed();
    res.damp_end_accel = sim.max_accel();
  }
  sim.release_bodies();
  sim.open_gates();
  sim.time = 0.0;
  double next_out = 0.0;
  write();
  next_out += o.out_interval;
  const long long start_steps = sim.steps;
  while (sim.time < o.t_end - 1e-12) {
    double dt = sim.stable_dt();
    if (sim.time + dt > next_out) dt = std::max(next_out - sim.time, 1e-12);  // land on output times
    sim.step(dt);
    if (!o.outflow.empty()) {
      double mass = 0;
      res.removed += sim.remove_fluid_if([&](std::size_t i) {
        for (const auto& [lo, hi] : o.outflow) {
          bool in = true;
          for (int d = 0; d < D; ++d) in = in && sim.P.x[d][i] >= lo[d] && sim.P.x[d][i] <= hi[d];
          if (in) {
            mass += sim.P.m[i];
            return true;
          }
        }
        return false;
      });
      res.removed_mass += mass;
    }
    if (auto bad = sim.check_state()) return fail(*bad);
    if (hooks.on_step) hooks.on_step(sim);
    if (sim.time >= next_out - 1e-12) {
      write();
      next_out += o.out_interval;
    }
    prog.update("run", sim.time, o.t_end, sim.steps, sim.P.size());
  }
  prog.update("run", sim.time, o.t_end, sim.steps, sim.P.size(), true);
  prog.done();
  res.steps = sim.steps - start_steps;
  res.wall = prog.elapsed();
  return res;
}

}  // namespace sph
