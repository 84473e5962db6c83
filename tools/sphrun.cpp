// sphrun: run the SPH solver on a case file written by sphgeom; checkpoints, --restart, stop on
// SIGINT/SIGTERM, and the output's size against the free disk space (issue 9).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <omp.h>
#include <sys/resource.h>

#include "body/motion_from_case.hpp"
#include "io/case_file.hpp"
#include "io/checkpoint_list.hpp"
#include "io/output_error.hpp"
#include "io/output_target.hpp"
#include "io/run_dir.hpp"
#include "io/run_lock.hpp"
#include "neighbour/simd_path.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"
#include "params/ordered_pairs.hpp"
#include "params/param_scope.hpp"
#include "run/checkpoint_hook.hpp"
#include "run/disk_budget.hpp"
#include "run/output_folder.hpp"
#include "run/restart_point.hpp"
#include "run/run_header.hpp"
#include "run/run_log.hpp"
#include "run/run_report.hpp"
#include "run/run_series.hpp"
#include "solver/other_load.hpp"
#include "solver/runner.hpp"
#include "solver/setup.hpp"
#include "solver/stability_guard.hpp"
#include "solver/stop_request.hpp"
#include "solver/thread_chooser.hpp"
#include "parallel/distributable.hpp"
#include "parallel/slab_exchange.hpp"
#ifdef SPH_HAVE_MPI
#include "parallel/mpi_comm.hpp"
#endif

namespace {

// Exit statuses (also in --help).
constexpr int kExitInput = 1, kExitOutput = 2, kExitInternal = 3, kExitBlowUp = 4, kExitStopped = 5;

struct Cli {
  std::string case_file, out_dir;
  std::vector<std::string> sets;
  int threads = 0;
  std::string simd = "auto";
  bool quiet = false, restart = false;
};

// True once the ranks of a distributed run go separate ways (root writes the output): an error
// after it is root's alone, and ends every rank (until then every rank meets the same errors).
bool& ranks_parted() {
  static bool parted = false;
  return parted;
}

// The run of a case, step by step (libsph/run/): the solver, a restart's checkpoint, the disk
// budget, the output folder, the log, the series and checkpoints, the run, its report.
// `writing` is set once the output folder is accepted and this run writes it: only then are the
// checkpoints in it this run's (or its restart's), which the stop message may point to.
// Other processes' load, measured from the start of main (sphrun's setup is the first interval).
sph::OtherLoad& other_load() {
  static sph::OtherLoad load;
  return load;
}

template <int D>
int run(const Cli& cli, const sph::CaseInput& in, sph::CaseData<D> cd, bool& writing, const sph::Comm& comm) {
  const std::string& run_dir = cli.out_dir;
  sph::RunOptions opt = sph::run_options(in);
  opt.out_dir = run_dir;
  opt.progress = !cli.quiet;
  sph::CheckpointIdentity id{0.0, sph::case_fingerprint(cd.source, cd.overrides),
                             sph::run_parameters(in, sph::case_schema())};
  const sph::SolverParams<D> prm = sph::solver_params<D>(in, cd);
  // several ranks (mpiexec): this rank's slab of the fluid and its halo (parallel/slab_exchange.hpp)
  std::optional<sph::SlabExchange<D>> dist;
  std::vector<std::uint8_t> halo;
  std::optional<sph::RestartPoint> ck;
  std::unique_ptr<sph::Simulation<D>> restored;  // a distributed restart: the whole run, on each rank
  if (comm.size() > 1) {
    sph::check_distributable<D>(in, cd, opt, comm.size());
    dist.emplace(comm, prm.h);
    if (cli.restart) {  // (any number of ranks: the checkpoint holds the whole state, as on one process)
      restored = std::make_unique<sph::Simulation<D>>(cd.particles, cd.walls, prm, cd.tags, cd.bodies);
      ck = sph::restart_from(run_dir, cli.case_file, *restored, id.case_id, id.parameters);
    }
    cd.particles = dist->split(cd.particles, halo);
  }
  sph::Simulation<D> sim(std::move(cd.particles), cd.walls, prm, cd.tags, cd.bodies, dist ? &comm : nullptr,
                         std::move(halo));
  if (restored) {
    dist->adopt(sim, *restored);
    restored.reset();
  }
  const sph::SolverState<D>& whole = dist ? dist->gather(sim) : sim;  // what the observers read
  ranks_parted() = true;
  if (!comm.root()) {  // its part of the run; root writes everything
    const sph::RunResult r = sph::run_case(sim, opt, {}, ck ? &ck->meta.run : nullptr, &*dist);
    return r.ok ? 0 : r.interrupted ? kExitStopped : kExitBlowUp;
  }
  id.mass0 = sph::fluid_mass(whole);

  // The output folder: checked, and locked while this run writes it (io/output_target.hpp,
  // io/run_lock.hpp); one that does not exist yet is made only after the disk-space check below.
  std::optional<sph::RunLock> lock;
  if (std::filesystem::exists(run_dir)) {
    sph::prepare_run_dir(run_dir);
    lock.emplace(run_dir);
  }

  // A restart: the checkpoint is restored before anything is written (on several ranks: above).
  if (cli.restart && !ck) ck = sph::restart_from(run_dir, cli.case_file, sim, id.case_id, id.parameters);
  if (ck) id.mass0 = ck->meta.mass0;
  const sph::RunState* resume = ck ? &ck->meta.run : nullptr;
  const sph::DiskBudget disk = sph::check_disk_budget(in, opt, whole, resume, run_dir);
  if (!lock) {
    sph::prepare_run_dir(run_dir);
    lock.emplace(run_dir);
  }
  sph::prepare_output_folder(run_dir, ck ? &ck->meta : nullptr, sim.steps);
  writing = true;

  sph::RunLog log((std::filesystem::path(run_dir) / "run.log").string(), ck.has_value(), cli.quiet);
  log.say(fmt::format("sphrun {} ({}D): {}", in["case"].str("name"), D, cli.case_file));
  if (ck) {
    for (const auto& n : ck->notes) log.say(n);
    log.say(fmt::format("restart from {}: t = {:.6f} s, step {}, {} particles, next frame {}", ck->path, sim.time,
                        sim.steps, whole.P.size(), ck->meta.run.frame_no));
  }
  sph::log_run_header(log, in, whole, opt, disk);
  if (dist) log.say("distributed: " + dist->describe());

  sph::RunHooks<D> hooks;
  sph::RunSeries<D> series(in, whole, run_dir, opt.out_interval, ck ? &ck->meta : nullptr, ck ? ck->path : "");
  series.attach(hooks);
  for (const auto& m : series.monitors()) log.say(m->describe());
  log.note(sph::series_line(series.files()));  // the series of this run, for sphpost check
  sph::log_open_boundaries(log, whole, opt);
  std::string last_checkpoint = ck ? ck->path : "";
  sph::attach_checkpoints(hooks, run_dir, id, static_cast<int>(in["checkpoint"].integer("keep")), opt.compression,
                          series, log, last_checkpoint);
  hooks.stop_requested = [] { return sph::stop_requested(); };
  sph::install_stop_handlers();
  sph::StabilityGuard<D> guard;  // growing oscillation, energy (stability_guard.hpp)
  hooks.check = [&](const sph::SolverState<D>& s) { return guard.check(s); };
  hooks.wants_state = [&](const sph::SolverState<D>& s) { return guard.wants_state(s) || series.wants_state(s); };
  // the thread count: fixed by -t or OMP_NUM_THREADS, else chosen by timing (thread_chooser.hpp)
  sph::ThreadChooser chooser(omp_get_max_threads(), cli.threads > 0 || std::getenv("OMP_NUM_THREADS"));
  if (chooser.adaptive()) {
    chooser.limit_by([cores = omp_get_max_threads()] { return other_load().usable_cores(cores); });
    log.say(fmt::format("threads: chosen by timing among {} ({} timed steps each, again after {} to {} steps; -t N "
                        "fixes N)",
                        fmt::join(chooser.candidates(), ", "), sph::ThreadChooser::kTimed, sph::ThreadChooser::kHold,
                        sph::ThreadChooser::kHoldMax));
    log.say(fmt::format("threads: {} to start: {} of {} cores free of other processes during the set-up (no count "
                        "above the free cores is timed)", chooser.threads(), std::min(chooser.limit(),
                        omp_get_max_threads()), omp_get_max_threads()));
    omp_set_num_threads(chooser.threads());
    hooks.step_timed = [&](double s) {
      const int n = chooser.step_done(s);
      if (n != omp_get_max_threads()) omp_set_num_threads(n);
    };
  }

  const sph::RunResult r = sph::run_case(sim, opt, hooks, resume, dist ? &*dist : nullptr);
  if (chooser.adaptive()) log.say("threads: " + chooser.summary());
  if (dist) log.say("distributed: " + dist->traffic());
  switch (sph::report_run(r, opt, sim, whole, guard, id.mass0, last_checkpoint, {cli.case_file, cli.out_dir}, log)) {
    case sph::RunOutcome::BlowUp: return kExitBlowUp;
    case sph::RunOutcome::Stopped: return kExitStopped;
    case sph::RunOutcome::Done: break;
  }
  return 0;
}

template <int D>
int run_dim(const Cli& cli, bool& writing, const sph::Comm& comm) {
  sph::CaseData<D> cd = sph::read_case_file<D>(cli.case_file);
  const auto& schema = sph::case_schema();
  sph::CaseInput in = sph::parse_case_text(cd.source, cd.source_file, schema);
  std::istringstream ov(cd.overrides);
  for (std::string line; std::getline(ov, line);)
    if (!line.empty()) sph::apply_override(in, schema, line);
  for (const auto& s : cli.sets) {
    sph::check_run_time_set(schema, s);  // only keys of scope RunTime or Restart (case_schema.cpp)
    sph::apply_override(in, schema, s);
  }
  sph::check_ordered_pairs(in);  // e.g. damping.min_time <= max_time, after the --set values
  sph::attach_body_motions<D>(in, cd.body_tables, cd.bodies);  // prescribed motions (body/motion_from_case.hpp)
  return run<D>(cli, in, std::move(cd), writing, comm);
}

}  // namespace

// True when mpiexec started this process (Open MPI's or a PMI launcher's environment).
bool launched_by_mpiexec() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

int main(int argc, char** argv) {
  other_load();  // the start of the first interval
#ifdef SPH_HAVE_MPI
  std::optional<sph::MpiSession> mpi;
  std::optional<sph::MpiComm> mpi_comm;
  if (launched_by_mpiexec()) {
    mpi.emplace(&argc, &argv);
    mpi_comm.emplace();
  }
  const sph::Comm& comm = mpi_comm ? static_cast<const sph::Comm&>(*mpi_comm) : sph::serial_comm();
  // an error on one rank ends them all (the others would wait in the next exchange)
  auto ended = [&](int code) {
    if (code != 0 && comm.size() > 1) sph::MpiComm::abort(code);
    return code;
  };
#else
  if (launched_by_mpiexec() && std::getenv("OMPI_COMM_WORLD_SIZE") && std::string(std::getenv("OMPI_COMM_WORLD_SIZE")) != "1") {
    std::cerr << "sphrun: error: started by mpiexec on several ranks, but this build has no MPI (install libopenmpi-dev "
                 "and rebuild: CMake finds it and sets SPH_MPI)\n";
    return kExitInput;
  }
  const sph::Comm& comm = sph::serial_comm();
  auto ended = [](int code) { return code; };
#endif
  CLI::App app{
      "sphrun: weakly-compressible SPH (Liang et al. 2010, eqs. 1-8) on a case file written by sphgeom.\n"
      "Writes OUT/frames/frame_NNNNNN.h5 (one per output interval; output.fields selects the arrays),\n"
      "OUT/frames/series.xdmf (their index: open it in ParaView or VisIt) with OUT/frames/vertices.h5,\n"
      "OUT/energy.csv, OUT/bodies.csv, OUT/monitors/NAME.csv, OUT/run.log, and checkpoints\n"
      "OUT/checkpoints/checkpoint_STEP.h5 every checkpoint.every_steps steps or every_minutes minutes.\n"
      "States the size of its output first and refuses to start when the disk cannot hold it.\n"
      "SIGINT or SIGTERM: a checkpoint at the end of the current step, then exit 5 (a second signal ends it at once).\n"
      "With one thread (-t 1, OMP_NUM_THREADS=1) a run is deterministic and --restart continues it bit for bit.\n"
      "A run locks OUT (OUT/sphrun.lock): a second sphrun into it is refused naming the first one's pid.\n"
      "Exit status: 0 done, 1 bad input or OUT in use, 2 output cannot be written (disk too small or full, OUT a\n"
      "file or a folder of another kind, a symlink in OUT), 3 internal error,\n"
      "4 numerical blow-up (the last good frame is kept), 5 stopped by SIGINT/SIGTERM (go on with --restart).",
      "sphrun"};
  Cli cli;
  app.add_option("case", cli.case_file, "case file (HDF5) from sphgeom")->required();
  app.add_option("-o,--output", cli.out_dir, "output directory")->required();
  app.add_option("--set", cli.sets, "override a run-time parameter, section.key=value (repeatable), e.g. time.end=0.5");
  app.add_flag("--restart", cli.restart,
               "resume from the newest readable checkpoint in OUT/checkpoints: the CSV series are cut back to it and "
               "appended to, frames written after it are replaced; give the same case file and --set options "
               "(" + sph::keys_allowed(sph::case_schema(), sph::ParamScope::Restart) + " may change)");
  app.add_option("-t,--threads", cli.threads,
                 "OpenMP threads, fixed (default: OMP_NUM_THREADS, fixed, or else chosen during the run by timing "
                 "steps at all cores and fewer, re-timed after " + std::to_string(sph::ThreadChooser::kHold) + " to " +
                     std::to_string(sph::ThreadChooser::kHoldMax) +
                     " steps: a busy core slows a run on all cores; run.log says the choice)")
      ->check(CLI::Range(1, 1024));
  app.add_option("--simd", cli.simd,
                 "SIMD path of the pair passes: auto (the fastest this CPU runs), scalar, avx2 (AVX2 + FMA) or avx512 "
                 "(AVX-512 F/VL/BW/DQ/CD); a path this CPU lacks is refused (exit 1). run.log names the path")
      ->check(CLI::IsMember({"auto", "scalar", "avx2", "avx512"}));
  app.add_flag_callback(
      "--cpu-info",
      [] {
        std::cout << "CPU " << sph::cpu_description() << "\nSIMD paths it runs:";
        for (sph::SimdPath p : {sph::SimdPath::Scalar, sph::SimdPath::Avx2, sph::SimdPath::Avx512})
          if (sph::simd_path_supported(p)) std::cout << " " << sph::simd_path_name(p);
        std::cout << "\nSIMD path " << sph::simd_path_note() << "\n";
        throw CLI::Success();
      },
      "print the CPU, its SIMD flags, the SIMD paths it runs and the one a run takes by default, then exit");
  app.add_flag("-q,--quiet", cli.quiet, "no progress line or log on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (cli.threads > 0) omp_set_num_threads(cli.threads);
  if (cli.simd != "auto") try {
      sph::select_simd_path(*sph::parse_simd_path(cli.simd));
    } catch (const std::invalid_argument& e) {
      std::cerr << "sphrun: error: --simd " << cli.simd << ": " << e.what() << "\n";
      return kExitInput;
    }
  bool writing = false;  // the output folder accepted and written by this run
  try {
    const int dim = sph::case_file_dim(cli.case_file);
    return ended(dim == 2 ? run_dim<2>(cli, writing, comm) : run_dim<3>(cli, writing, comm));
  } catch (const sph::InputError& e) {  // (every rank reads the same input: each stops here)
    if (comm.root() || ranks_parted()) std::cerr << "sphrun: error: " << e.what() << "\n";
    return ranks_parted() ? ended(kExitInput) : kExitInput;
  } catch (const sph::OutputError& e) {
    std::cerr << "sphrun: error: " << e.what() << "\n";
    // a refused folder (a symlink in it, another kind) or a refusal before the start: its
    // checkpoints, if any, are an earlier run's, and freeing space is not the remedy
    if (!writing || cli.out_dir.empty() || sph::list_checkpoints(cli.out_dir).empty()) return ended(kExitOutput);
    std::cerr << fmt::format("sphrun: the checkpoints in {} are kept: free space, then go on with --restart\n",
                             sph::checkpoint_dir(cli.out_dir));
    return ended(kExitOutput);
  } catch (const std::filesystem::filesystem_error& e) {  // an output path that cannot be made or written
    std::cerr << fmt::format("sphrun: error: {}: {}\n", e.path1().string(), e.code().message());
    return ended(kExitOutput);
  } catch (const std::exception& e) {
    std::cerr << "sphrun: internal error: " << e.what() << "\n";
    return ended(kExitInternal);
  }
}
