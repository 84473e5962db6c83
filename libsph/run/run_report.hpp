#pragma once
// The end of a run in run.log: the damping phase's summary, the stability guard's, then either the
// blow-up (its cause, the last good frame), the stop on a signal, or the figures of a finished
// run (steps, wall time per phase, the bench line and RUN/perf.csv, the fluid-mass ledger).
#include <sys/resource.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <omp.h>

#include "io/output_target.hpp"
#include "run/run_log.hpp"
#include "solver/diagnostics.hpp"
#include "solver/runner.hpp"
#include "solver/simulation.hpp"
#include "solver/stability_guard.hpp"
#include "solver/stop_request.hpp"

namespace sph {

enum class RunOutcome { Done, BlowUp, Stopped };

// How to go on after a stop, for its message.
struct RunOrigin {
  std::string case_file, out_dir;
};

// sim: this process's solver (its memory, its pairs per particle); whole: the run's state (a
// distributed run's gathered one, else sim).
template <int D>
RunOutcome report_run(const RunResult& r, const RunOptions& opt, const Simulation<D>& sim,
                      const SolverState<D>& whole, const StabilityGuard<D>& guard, double mass0, const std::string& last_checkpoint,
                      const RunOrigin& origin, RunLog& log) {
  if (opt.damping && whole.time >= 0)
    log.say(fmt::format("damping phase: {:.3f} s in {} steps; at its end RMS speed {:.2e} m/s, largest acceleration "
                        "{:.3g} m/s^2: {}", r.damping_time, r.damping_steps, r.damp_end_rms, r.damp_end_accel,
                        r.damp_equilibrium ? "static equilibrium (damping.v_tol and a_tol met)"
                                           : "stopped at damping.max_time before static equilibrium"));
  log.say(guard.summary());
  for (const auto& b : whole.bodies)  // the energy a wave maker fed in (the guard's budget counts it as input)
    if (b.motion && b.motion->prescribed())
      log.say(fmt::format("body '{}' ({}): work done on the fluid {:.6g} J{}", b.name, b.motion->name(), b.work_in,
                          D == 2 ? "/m" : ""));
  if (!r.ok) {
    log.say_always("error: numerical blow-up: " + r.error);
    log.say_always("cause: " + guard.cause(sim));
    log.say(r.frames > 0 ? fmt::format("the last good frame is frame {} of {}", r.frames - 1, origin.out_dir)
                         : std::string("no frame was written (the run stopped before t = 0)"));
    return RunOutcome::BlowUp;
  }
  if (r.interrupted) {  // on stderr even with --quiet
    log.say_always(fmt::format("interrupted by {} at t = {:.6f} s (step {}): checkpoint {} written; go on with: "
                               "sphrun {} -o {} --restart", stop_signal_name(), whole.time, whole.steps, last_checkpoint,
                               origin.case_file, origin.out_dir));
    return RunOutcome::Stopped;
  }
  const PhaseTimes& t = whole.timing;
  // r.wall covers both phases: the throughput counts the steps of both
  const double steps = static_cast<double>(r.steps + r.damping_steps);
  const double ps = steps * whole.P.size() / std::max(r.wall, 1e-9);
  log.say(fmt::format("done: {} steps to t = {:.4f} s, {} frames, wall {:.1f} s, {:.3g} particle-steps/s", r.steps,
                      whole.time, r.frames, r.wall, ps));
  log.say(fmt::format("time per phase: neighbours {:.1f} s, forces {:.1f} s, integration {:.1f} s, output {:.1f} s",
                      t.neighbours, t.forces, t.integration, r.output_s));
  const double npp = static_cast<double>(sim.pair_count) / std::max<std::size_t>(sim.fluid_count(), 1);
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  const double peak_mb = ru.ru_maxrss / 1024.0;  // kB on Linux
  const double other = std::max(r.wall - t.neighbours - t.forces - t.integration - r.output_s, 0.0);
  // pairs per second of fluid particles (boundary particles take part in no pair of eqs. 1-3)
  const double pairs_s = npp * static_cast<double>(whole.fluid_count()) * steps / std::max(r.wall, 1e-9);
  const double bpp = double(sim.memory_bytes()) / sim.P.size();
  log.say(fmt::format("bench: particles {} neighbours_per_particle {:.1f} steps {} wall_s {:.3f} particle_steps_per_s "
                      "{:.4g} pair_interactions_per_s {:.4g} bytes_per_particle {:.0f} peak_rss_MB {:.1f}",
                      whole.P.size(), npp, r.steps, r.wall, ps, pairs_s, bpp, peak_mb));
  {  // the same figures, machine-readable (make bench collects them)
    std::ofstream perf = open_output_stream((std::filesystem::path(origin.out_dir) / "perf.csv").string(), false);
    perf << "threads,particles,fluid_particles,neighbours_per_particle,steps,wall_s,particle_steps_per_s,"
            "pair_interactions_per_s,neighbour_s,forces_s,integration_s,output_s,other_s,peak_rss_MB,bytes_per_particle\n";
    perf << fmt::format("{},{},{},{:.2f},{},{:.3f},{:.4g},{:.4g},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.1f},{:.1f}\n",
                        omp_get_max_threads(), whole.P.size(), whole.fluid_count(), npp, r.steps, r.wall, ps, pairs_s,
                        t.neighbours, t.forces, t.integration, r.output_s, other, peak_mb, bpp);
  }
  log.say(fmt::format("fluid mass: initial {:.6e} + created by inflow {:.6e} ({} particles) = present {:.6e} + "
                      "removed by outflow {:.6e} ({} particles); unaccounted {:.3e}", mass0, r.added_mass, r.added,
                      fluid_mass(sim), r.removed_mass, r.removed, mass0 + r.added_mass - fluid_mass(sim) - r.removed_mass));
  return RunOutcome::Done;
}

}  // namespace sph
