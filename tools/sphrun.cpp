// sphrun: run the SPH solver on a case file written by sphgeom; checkpoints, --restart, stop on
// SIGINT/SIGTERM, and the output's size against the free disk space (issue 9).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>

#include "analysis/lattice_stability.hpp"
#include "io/case_file.hpp"
#include "io/checkpoint.hpp"
#include "io/checkpoint_list.hpp"
#include "io/csv_series.hpp"
#include "io/output_error.hpp"
#include "io/run_dir.hpp"
#include "kernel/cubic_spline.hpp"
#include "monitor/monitors.hpp"
#include "kernel/wendland_c2.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"
#include "params/ordered_pairs.hpp"
#include "solver/active_modules.hpp"
#include "solver/output_budget.hpp"
#include "solver/runner.hpp"
#include "solver/setup.hpp"
#include "solver/stability_guard.hpp"
#include "solver/stop_request.hpp"

namespace {

// Exit statuses (also in --help).
constexpr int kExitInput = 1, kExitOutput = 2, kExitInternal = 3, kExitBlowUp = 4, kExitStopped = 5;

struct Cli {
  std::string case_file, out_dir;
  std::vector<std::string> sets;
  int threads = 0;
  bool quiet = false, restart = false;
};

// Sections whose parameters may be changed at run time (the rest shape the particles).
bool run_time_section(const std::string& s) {
  return s.rfind("time.", 0) == 0 || s.rfind("output.", 0) == 0 || s.rfind("damping.", 0) == 0 ||
         s.rfind("checkpoint.", 0) == 0 || s.rfind("physics.alpha", 0) == 0 || s.rfind("physics.epsilon", 0) == 0 ||
         s.rfind("physics.c=", 0) == 0 || s.rfind("physics.kernel", 0) == 0 || s.rfind("physics.g=", 0) == 0 ||
         s.rfind("physics.delta", 0) == 0;
}

// The newest checkpoint of the run that reads back, restored into `sim`; older ones are tried
// when the newest is unreadable (a note for each goes to `notes`).
template <int D, class K>
std::pair<sph::CheckpointMeta, std::string> latest_checkpoint(const std::string& run_dir, sph::Simulation<D, K>& sim,
                                                              std::vector<std::string>& notes) {
  const auto all = sph::list_checkpoints(run_dir);
  if (all.empty())
    throw sph::InputError(fmt::format("{}: no checkpoint to restart from (checkpoint_*.h5); run without --restart, "
                                      "or with checkpoint.every_steps / every_minutes set",
                                      sph::checkpoint_dir(run_dir)));
  std::string why;
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    try {
      return {sph::read_checkpoint(*it, sim), *it};
    } catch (const sph::InputError& e) {
      notes.push_back(fmt::format("warning: checkpoint not used: {}", e.what()));
      why += fmt::format("\n  {}", e.what());
    }
  }
  throw sph::InputError(fmt::format("{}: no readable checkpoint:{}", sph::checkpoint_dir(run_dir), why));
}

template <int D, class K>
int run(const Cli& cli, const sph::CaseInput& in, sph::CaseData<D> cd) {
  namespace fs = std::filesystem;
  const std::string& run_dir = cli.out_dir;
  const fs::path out(run_dir);
  auto prm = sph::solver_params<D>(in, cd);
  sph::RunOptions opt = sph::run_options(in);
  opt.out_dir = run_dir;
  opt.progress = !cli.quiet;
  const std::string case_id = sph::case_fingerprint(cd.source, cd.overrides);
  const std::string params = sph::run_parameters(in, sph::case_schema());

  sph::Simulation<D, K> sim(std::move(cd.particles), cd.walls, prm, cd.tags, cd.bodies);
  double mass0 = sim.fluid_mass();

  // A restart: the checkpoint is restored before anything is written.
  std::vector<std::string> notes;
  std::optional<sph::CheckpointMeta> ck;
  std::string ck_path;
  if (cli.restart) {
    auto [meta, path] = latest_checkpoint(run_dir, sim, notes);
    if (meta.case_id != case_id)
      throw sph::InputError(fmt::format("{}: written for another case file (or other sphgeom --set values) than {}; "
                                        "restart with the case file the run was started with", path, cli.case_file));
    if (const std::string ch = sph::parameter_changes(meta.parameters, params); !ch.empty())
      throw sph::InputError(fmt::format("{}: the run parameters differ from the checkpoint's: {}; a restart may "
                                        "change only time.end and [checkpoint] (give the --set options of the first "
                                        "start)", path, ch));
    ck = std::move(meta);
    ck_path = path;
    mass0 = ck->mass0;
  }
  const sph::RunState* resume = ck ? &ck->run : nullptr;

  // The size of the output, against the free space, before anything is written.
  const sph::OutputBudget budget = sph::estimate_output(in, opt, sim.P.size(), D, sim.bodies.size(),
                                                        sph::checkpoint_bytes(sim), resume);
  std::string where;
  double free = sph::free_bytes(run_dir, &where);
  if (!cli.restart) free += sph::bytes_under(sph::run_outputs(run_dir));  // an earlier run's, deleted below
  if (budget.total() > free)
    throw sph::OutputError(fmt::format("{}: not enough disk space: the run would write {}, and {} is free in {}; "
                                       "free space, or write less (output.interval, output.fields, checkpoint.keep)",
                                       run_dir, budget.describe(), sph::human_bytes(free), where));

  fs::create_directories(out);
  if (ck) {
    sph::restore_series(run_dir, ck->series);
    sph::remove_frames_from(run_dir, ck->run.frame_no);
    sph::remove_checkpoints_after(run_dir, sim.steps);
  } else {
    sph::remove_run_outputs(run_dir);  // stale output of an earlier run would mix with this one's
  }

  std::ofstream log(out / "run.log", ck ? std::ios::app : std::ios::trunc);
  auto say = [&](const std::string& s) {
    log << s << "\n";
    log.flush();
    if (!cli.quiet) std::cerr << s << "\n";
  };
  auto say_always = [&](const std::string& s) {
    say(s);
    if (cli.quiet) std::cerr << "sphrun: " << s << "\n";
  };
  say(fmt::format("sphrun {} ({}D): {}", in["case"].str("name"), D, cli.case_file));
  for (const auto& n : notes) say(n);
  if (ck)
    say(fmt::format("restart from {}: t = {:.6f} s, step {}, {} particles, next frame {}", ck_path, sim.time,
                    sim.steps, sim.P.size(), ck->run.frame_no));
  say(fmt::format("threads: {}{}", omp_get_max_threads(),
                  omp_get_max_threads() == 1 ? " (deterministic: a restart continues bit for bit)" : ""));
  say(sph::format_active_modules(sph::active_modules(sim, in, opt)));
  say(fmt::format("h = {:g} m, dx = {:g} m, c = {:g} m/s, alpha = {:g}, epsilon = {:g}, D = {:g} m^2/s^2, r0 = {:g} m",
                  prm.h, prm.dx, prm.c, prm.alpha, prm.epsilon, prm.D_rep, prm.r0));
  say(fmt::format("output: {}; {} free in {}", budget.describe(), sph::human_bytes(free), where));
  if (auto w = sph::time_step_warning(prm)) say("warning: " + *w);

  {  // can the fluid lattice of this kernel and h/dx stay at rest under the pressure of the column?
    double zlo = 1e300, zhi = -1e300;
    for (std::size_t i = 0; i < sim.fluid_count(); ++i) {
      zlo = std::min(zlo, sim.P.x[D - 1][i]);
      zhi = std::max(zhi, sim.P.x[D - 1][i]);
    }
    const double p_bed = prm.rho0 * prm.g * std::max(zhi - zlo + prm.dx, prm.dx);
    const auto lattice = in["resolution"].str("lattice");
    const auto L = sph::make_lattice<D>(sph::lattice_kind(lattice), prm.dx);
    const auto ls = sph::lattice_stability<D>(sim.kernel(), L, prm.rho0, prm.c, p_bed);
    if (prm.g > 0 && sim.fluid_count() > 0 && !ls.stable())
      say(fmt::format("note: kernel {} at h/dx = {:.3g}: the {} fluid lattice is linearly unstable under the "
                      "pressure of the water column (growth rate {:.0f} 1/s at {:.0f} Pa; analysis/lattice_stability.hpp), so water "
                      "at rest does not stay at rest after the default damping phase (a still tank keeps moving at several % of "
                      "sqrt(g d)); a jittered lattice (resolution.jitter) with a damping phase run to a tight static "
                      "equilibrium holds it at rest: pipelines/stillwater/still3d_settled.toml",
                      K::name, prm.h / prm.dx, lattice, ls.growth_rate(), p_bed));
  }

  sph::CsvSeries energy((out / "energy.csv").string(),
                        "time_s,kinetic,potential,fluid_mass,max_speed_m_s,fluid_particles", ck.has_value());
  sph::RunHooks<D, K> hooks;
  hooks.on_frame = [&](const sph::Simulation<D, K>& s) {
    energy.row(fmt::format("{:.6f},{:.8e},{:.8e},{:.8e},{:.6e},{}", s.time, s.kinetic_energy(), s.potential_energy(),
                           s.fluid_mass(), s.max_speed(), s.P.count(sph::Kind::Fluid)));
  };
  sph::CsvSeries bodies;
  if (!sim.bodies.empty()) {
    std::string header = "time_s,body";
    const char* ax[] = {"x", "y", "z"};
    for (const char* q : {"pos", "vel", "force"})
      for (int d = 0; d < D; ++d) header += fmt::format(",{}_{}", q, ax[d]);
    bodies = sph::CsvSeries((out / "bodies.csv").string(), header + ",stopped", ck.has_value());
  }
  auto record_bodies = [&](const sph::Simulation<D, K>& s) {
    for (const auto& b : s.bodies) {
      std::string row = fmt::format("{:.6f},{}", s.time, b.name);
      for (const auto* v : {&b.pos, &b.vel, &b.force})
        for (int d = 0; d < D; ++d) row += fmt::format(",{:.8e}", (*v)[d]);
      bodies.row(row + (b.stopped ? ",1" : ",0"));
    }
  };
  if (!in.list("monitor").empty()) fs::create_directories(out / "monitors");
  auto monitors = sph::make_monitors<D, K>(in, sim, (out / "monitors").string(), opt.out_interval, ck.has_value());
  if (ck) {
    if (ck->monitor_names.size() != monitors.size())
      throw sph::InputError(fmt::format("{}: {} monitors, the case has {}", ck_path, ck->monitor_names.size(),
                                        monitors.size()));
    for (std::size_t k = 0; k < monitors.size(); ++k) {
      if (ck->monitor_names[k] != monitors[k]->name())
        throw sph::InputError(fmt::format("{}: monitor {} is '{}', the case's is '{}'", ck_path, k,
                                          ck->monitor_names[k], monitors[k]->name()));
      monitors[k]->set_next_sample(ck->monitor_next[k]);
    }
  }
  for (const auto& m : monitors) say(m->describe());
  for (const auto& o : opt.outflow) {
    std::string lo, hi;
    for (int d = 0; d < D; ++d) {
      lo += fmt::format("{}{:g}", d ? ", " : "", o.first[d]);
      hi += fmt::format("{}{:g}", d ? ", " : "", o.second[d]);
    }
    say(fmt::format("outflow region [{}] - [{}]", lo, hi));
  }
  for (const auto& w : sim.walls)
    if (w.gate) say(fmt::format("gate '{}': removed at t = 0", sim.tag_label(w.tag)));
  hooks.on_step = [&](const sph::Simulation<D, K>& s) {
    if (!s.bodies.empty()) record_bodies(s);
    for (auto& m : monitors) m->sample(s);
  };

  // Checkpoints: the solver, the run state, each monitor's clock and every series' mark.
  const int keep = static_cast<int>(in["checkpoint"].integer("keep"));
  std::string last_checkpoint = ck_path;
  hooks.checkpoint = [&](const sph::Simulation<D, K>& s, const sph::RunState& st) {
    sph::CheckpointMeta m;
    m.run = st;
    m.mass0 = mass0;
    m.case_id = case_id;
    m.parameters = params;
    m.series.push_back(energy.mark(run_dir));
    if (bodies.is_open()) m.series.push_back(bodies.mark(run_dir));
    for (const auto& mon : monitors) {
      m.monitor_names.push_back(mon->name());
      m.monitor_next.push_back(mon->next_sample());
      m.series.push_back(mon->series().mark(run_dir));
    }
    fs::create_directories(sph::checkpoint_dir(run_dir));
    const std::string path = sph::checkpoint_path(run_dir, s.steps);
    sph::write_checkpoint(path, s, m, opt.compression);
    sph::prune_checkpoints(run_dir, keep);
    last_checkpoint = path;
    std::error_code ec;
    log << fmt::format("checkpoint {} at t = {:.6f} s, step {} ({})\n", path, s.time, s.steps,
                       sph::human_bytes(static_cast<double>(fs::file_size(path, ec))));
    log.flush();
  };
  hooks.stop_requested = [] { return sph::stop_requested(); };
  sph::install_stop_handlers();

  sph::StabilityGuard<D, K> guard;  // growing oscillation, energy (stability_guard.hpp)
  hooks.check = [&](const sph::Simulation<D, K>& s) { return guard.check(s); };
  const sph::RunResult r = sph::run_case(sim, opt, hooks, resume);
  if (opt.damping && sim.time >= 0)
    say(fmt::format("damping phase: {:.3f} s in {} steps; at its end RMS speed {:.2e} m/s, largest acceleration "
                    "{:.3g} m/s^2: {}", r.damping_time, r.damping_steps, r.damp_end_rms, r.damp_end_accel,
                    r.damp_equilibrium ? "static equilibrium (damping.v_tol and a_tol met)"
                                       : "stopped at damping.max_time before static equilibrium"));
  say(guard.summary());
  if (!r.ok) {
    say_always("error: numerical blow-up: " + r.error);
    say_always("cause: " + guard.cause(sim));
    say(r.frames > 0 ? fmt::format("the last good frame is frame {} of {}", r.frames - 1, cli.out_dir)
                     : std::string("no frame was written (the run stopped before t = 0)"));
    return kExitBlowUp;
  }
  if (r.interrupted) {  // on stderr even with --quiet
    say_always(fmt::format("interrupted by {} at t = {:.6f} s (step {}): checkpoint {} written; go on with: sphrun {} -o {} "
                    "--restart", sph::stop_signal_name(), sim.time, sim.steps, last_checkpoint, cli.case_file,
                    cli.out_dir));
    return kExitStopped;
  }
  // r.wall covers both phases: the throughput counts the steps of both
  const double ps = static_cast<double>(r.steps + r.damping_steps) * sim.P.size() / std::max(r.wall, 1e-9);
  say(fmt::format("done: {} steps to t = {:.4f} s, {} frames, wall {:.1f} s, {:.3g} particle-steps/s", r.steps,
                  sim.time, r.frames, r.wall, ps));
  say(fmt::format("time per phase: neighbours {:.1f} s, forces {:.1f} s, integration {:.1f} s, output {:.1f} s",
                  sim.t_neigh, sim.t_force, sim.t_integrate, r.output_s));
  const double npp = static_cast<double>(sim.pair_count) / std::max<std::size_t>(sim.fluid_count(), 1);
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  const double peak_mb = ru.ru_maxrss / 1024.0;  // kB on Linux
  const double other = std::max(r.wall - sim.t_neigh - sim.t_force - sim.t_integrate - r.output_s, 0.0);
  // pairs per second of fluid particles (boundary particles take part in no pair of eqs. 1-3)
  const double pairs_s = npp * static_cast<double>(sim.fluid_count()) * (r.steps + r.damping_steps) / std::max(r.wall, 1e-9);
  say(fmt::format("bench: particles {} neighbours_per_particle {:.1f} steps {} wall_s {:.3f} particle_steps_per_s {:.4g} "
                  "pair_interactions_per_s {:.4g} bytes_per_particle {:.0f} peak_rss_MB {:.1f}",
                  sim.P.size(), npp, r.steps, r.wall, ps, pairs_s, double(sim.memory_bytes()) / sim.P.size(), peak_mb));
  {  // the same figures, machine-readable (make bench collects them)
    std::ofstream perf(fs::path(cli.out_dir) / "perf.csv");
    perf << "threads,particles,fluid_particles,neighbours_per_particle,steps,wall_s,particle_steps_per_s,"
            "pair_interactions_per_s,neighbour_s,forces_s,integration_s,output_s,other_s,peak_rss_MB,bytes_per_particle\n";
    perf << fmt::format("{},{},{},{:.2f},{},{:.3f},{:.4g},{:.4g},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.1f},{:.1f}\n",
                        omp_get_max_threads(), sim.P.size(), sim.fluid_count(), npp, r.steps, r.wall, ps, pairs_s, sim.t_neigh,
                        sim.t_force, sim.t_integrate, r.output_s, other, peak_mb, double(sim.memory_bytes()) / sim.P.size());
  }
  say(fmt::format("fluid mass: initial {:.6e} = present {:.6e} + removed by outflow {:.6e} ({} particles); "
                  "unaccounted {:.3e}", mass0, sim.fluid_mass(), r.removed_mass, r.removed,
                  mass0 - sim.fluid_mass() - r.removed_mass));
  return 0;
}

template <int D>
int run_dim(const Cli& cli) {
  sph::CaseData<D> cd = sph::read_case_file<D>(cli.case_file);
  const auto& schema = sph::case_schema();
  sph::CaseInput in = sph::parse_case_text(cd.source, cd.source_file, schema);
  std::istringstream ov(cd.overrides);
  for (std::string line; std::getline(ov, line);)
    if (!line.empty()) sph::apply_override(in, schema, line);
  for (const auto& s : cli.sets) {
    if (!run_time_section(s))
      throw sph::InputError(fmt::format("--set '{}': only time.*, output.*, damping.*, checkpoint.* and physics.alpha, "
                                        "epsilon, c, g, kernel, delta can change at run time; re-run sphgeom for the "
                                        "rest", s));
    sph::apply_override(in, schema, s);
  }
  sph::check_ordered_pairs(in);  // e.g. damping.min_time <= max_time, after the --set values
  if (in["physics"].str("kernel") == "wendland_c2") return run<D, sph::WendlandC2<D>>(cli, in, std::move(cd));
  return run<D, sph::CubicSpline<D>>(cli, in, std::move(cd));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "sphrun: weakly-compressible SPH (Liang et al. 2010, eqs. 1-8) on a case file written by sphgeom.\n"
      "Writes OUT/frames/frame_NNNNNN.h5 (one per output interval; output.fields selects the arrays),\n"
      "OUT/energy.csv, OUT/bodies.csv, OUT/monitors/NAME.csv, OUT/run.log, and checkpoints\n"
      "OUT/checkpoints/checkpoint_STEP.h5 every checkpoint.every_steps steps or every_minutes minutes.\n"
      "States the size of its output first and refuses to start when the disk cannot hold it.\n"
      "SIGINT or SIGTERM: a checkpoint at the end of the current step, then exit 5 (a second signal ends it at once).\n"
      "With one thread (-t 1, OMP_NUM_THREADS=1) a run is deterministic and --restart continues it bit for bit.\n"
      "Exit status: 0 done, 1 bad input, 2 output cannot be written (disk too small or full), 3 internal error,\n"
      "4 numerical blow-up (the last good frame is kept), 5 stopped by SIGINT/SIGTERM (go on with --restart).",
      "sphrun"};
  Cli cli;
  app.add_option("case", cli.case_file, "case file (HDF5) from sphgeom")->required();
  app.add_option("-o,--output", cli.out_dir, "output directory")->required();
  app.add_option("--set", cli.sets, "override a run-time parameter, section.key=value (repeatable), e.g. time.end=0.5");
  app.add_flag("--restart", cli.restart,
               "resume from the newest readable checkpoint in OUT/checkpoints: the CSV series are cut back to it and "
               "appended to, frames written after it are replaced; give the same case file and --set options "
               "(time.end and checkpoint.* may change)");
  app.add_option("-t,--threads", cli.threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores)")
      ->check(CLI::Range(1, 1024));
  app.add_flag("-q,--quiet", cli.quiet, "no progress line or log on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (cli.threads > 0) omp_set_num_threads(cli.threads);
  try {
    const int dim = sph::case_file_dim(cli.case_file);
    return dim == 2 ? run_dim<2>(cli) : run_dim<3>(cli);
  } catch (const sph::InputError& e) {
    std::cerr << "sphrun: error: " << e.what() << "\n";
    return kExitInput;
  } catch (const sph::OutputError& e) {
    std::cerr << "sphrun: error: " << e.what() << "\n";
    if (cli.out_dir.empty() || sph::list_checkpoints(cli.out_dir).empty()) return kExitOutput;
    std::cerr << fmt::format("sphrun: the checkpoints in {} are kept: free space, then go on with --restart\n",
                             sph::checkpoint_dir(cli.out_dir));
    return kExitOutput;
  } catch (const std::filesystem::filesystem_error& e) {  // an output path that cannot be made
    std::cerr << "sphrun: error: " << e.path1().string() << ": " << e.code().message() << "\n";
    return kExitOutput;
  } catch (const std::exception& e) {
    std::cerr << "sphrun: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
