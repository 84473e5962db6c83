// sphrun: run the SPH solver on a case file written by sphgeom.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>

#include "analysis/lattice_stability.hpp"
#include "io/case_file.hpp"
#include "kernel/cubic_spline.hpp"
#include "monitor/monitors.hpp"
#include "kernel/wendland_c2.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"
#include "solver/runner.hpp"
#include "solver/setup.hpp"

namespace {

struct Cli {
  std::string case_file, out_dir;
  std::vector<std::string> sets;
  int threads = 0;
  bool quiet = false;
};

// Sections whose parameters may be changed at run time (the rest shape the particles).
bool run_time_section(const std::string& s) {
  return s.rfind("time.", 0) == 0 || s.rfind("output.", 0) == 0 || s.rfind("damping.", 0) == 0 ||
         s.rfind("physics.alpha", 0) == 0 || s.rfind("physics.epsilon", 0) == 0 || s.rfind("physics.c=", 0) == 0 ||
         s.rfind("physics.kernel", 0) == 0 || s.rfind("physics.g=", 0) == 0 || s.rfind("physics.delta", 0) == 0;
}

template <int D, class K>
int run(const Cli& cli, const sph::CaseInput& in, sph::CaseData<D> cd) {
  namespace fs = std::filesystem;
  auto prm = sph::solver_params<D>(in, cd);
  sph::RunOptions opt = sph::run_options(in);
  opt.out_dir = cli.out_dir;
  opt.progress = !cli.quiet;
  fs::create_directories(cli.out_dir);
  // stale frames of an earlier run would mix with this one's
  fs::remove_all(fs::path(cli.out_dir) / "frames");

  sph::Simulation<D, K> sim(std::move(cd.particles), cd.walls, prm, cd.tags, cd.bodies);
  const std::size_t nf = sim.P.count(sph::Kind::Fluid), nb = sim.P.size() - nf;
  std::string active = fmt::format("kernel {}; {} fluid + {} boundary particles; {} analytic walls", K::name, nf, nb,
                                   sim.walls.size());
  for (const auto& b : sim.bodies)
    active += fmt::format("; rigid body '{}' ({:g} {}, motion {})", b.name, b.mass, D == 2 ? "kg/m" : "kg",
                          b.free[D - 1] && !b.free[0] ? "vertical" : (b.free[0] ? "translation" : "fixed"));
  active += opt.damping ? fmt::format("; damping phase (alpha {:g}, {:g}-{:g} s)", opt.damp_alpha, opt.damp_min,
                                      opt.damp_max)
                        : "; no damping phase";
  std::ofstream log(fs::path(cli.out_dir) / "run.log");
  auto say = [&](const std::string& s) {
    log << s << "\n";
    log.flush();
    if (!cli.quiet) std::cerr << s << "\n";
  };
  say(fmt::format("sphrun {} ({}D): {}", in["case"].str("name"), D, cli.case_file));
  say(fmt::format("threads: {}", omp_get_max_threads()));
  say("active: " + active);
  say(fmt::format("h = {:g} m, dx = {:g} m, c = {:g} m/s, alpha = {:g}, epsilon = {:g}, D = {:g} m^2/s^2, r0 = {:g} m",
                  prm.h, prm.dx, prm.c, prm.alpha, prm.epsilon, prm.D_rep, prm.r0));

  {  // can the fluid lattice of this kernel and h/dx stay at rest under the pressure of the column?
    double zlo = 1e300, zhi = -1e300;
    for (std::size_t i = 0; i < sim.fluid_count(); ++i) {
      zlo = std::min(zlo, sim.P.x[D - 1][i]);
      zhi = std::max(zhi, sim.P.x[D - 1][i]);
    }
    const double p_bed = prm.rho0 * prm.g * std::max(zhi - zlo + prm.dx, prm.dx);
    const auto ls = sph::lattice_stability<D>(sim.kernel(), prm.dx, prm.rho0, prm.c, p_bed);
    if (prm.g > 0 && sim.fluid_count() > 0 && !ls.stable())
      say(fmt::format("note: kernel {} at h/dx = {:.3g}: the fluid lattice is linearly unstable under the pressure of "
                      "the water column (growth rate {:.0f} 1/s at {:.0f} Pa; analysis/lattice_stability.hpp), so water "
                      "at rest does not stay at rest (a still tank keeps moving at several % of sqrt(g d))",
                      K::name, prm.h / prm.dx, ls.growth_rate(), p_bed));
  }

  std::ofstream energy(fs::path(cli.out_dir) / "energy.csv");
  energy << "time_s,kinetic,potential,fluid_mass,max_speed_m_s,fluid_particles\n";
  const double mass0 = sim.fluid_mass();
  sph::RunHooks<D, K> hooks;
  hooks.on_frame = [&](const sph::Simulation<D, K>& s) {
    energy << fmt::format("{:.6f},{:.8e},{:.8e},{:.8e},{:.6e},{}\n", s.time, s.kinetic_energy(),
                          s.potential_energy(), s.fluid_mass(), s.max_speed(), s.P.count(sph::Kind::Fluid));
    energy.flush();
  };
  std::ofstream bodies;
  if (!sim.bodies.empty()) {
    bodies.open(fs::path(cli.out_dir) / "bodies.csv");
    bodies << "time_s,body";
    const char* ax[] = {"x", "y", "z"};
    for (const char* q : {"pos", "vel", "force"})
      for (int d = 0; d < D; ++d) bodies << "," << q << "_" << ax[d];
    bodies << ",stopped\n";
  }
  auto record_bodies = [&](const sph::Simulation<D, K>& s) {
    for (const auto& b : s.bodies) {
      bodies << fmt::format("{:.6f},{}", s.time, b.name);
      for (const auto* v : {&b.pos, &b.vel, &b.force})
        for (int d = 0; d < D; ++d) bodies << fmt::format(",{:.8e}", (*v)[d]);
      bodies << ',' << (b.stopped ? 1 : 0) << '\n';
    }
  };
  if (!in.list("monitor").empty()) fs::create_directories(fs::path(cli.out_dir) / "monitors");
  auto monitors = sph::make_monitors<D, K>(in, sim, (fs::path(cli.out_dir) / "monitors").string(), opt.out_interval);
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
  const sph::RunResult r = sph::run_case(sim, opt, hooks);
  if (bodies.is_open()) bodies.flush();
  if (opt.damping)
    say(fmt::format("damping phase: {:.3f} s in {} steps; at its end RMS speed {:.2e} m/s, largest acceleration "
                    "{:.3g} m/s^2: {}", r.damping_time, r.damping_steps, r.damp_end_rms, r.damp_end_accel,
                    r.damp_equilibrium ? "static equilibrium (damping.v_tol and a_tol met)"
                                       : "stopped at damping.max_time before static equilibrium"));
  if (!r.ok) {
    say("error: numerical blow-up: " + r.error);
    say(fmt::format("the last good frame is frame {} of {}", r.frames - 1, cli.out_dir));
    return 4;
  }
  const double ps = static_cast<double>(r.steps) * sim.P.size() / std::max(r.wall, 1e-9);
  say(fmt::format("done: {} steps to t = {:.4f} s, {} frames, wall {:.1f} s, {:.3g} particle-steps/s", r.steps,
                  sim.time, r.frames, r.wall, ps));
  say(fmt::format("time per phase: neighbours {:.1f} s, forces {:.1f} s, integration {:.1f} s", sim.t_neigh,
                  sim.t_force, sim.t_integrate));
  const double npp = static_cast<double>(sim.pair_count) / std::max<std::size_t>(sim.fluid_count(), 1);
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  const double peak_mb = ru.ru_maxrss / 1024.0;  // kB on Linux
  const double other = std::max(r.wall - sim.t_neigh - sim.t_force - sim.t_integrate, 0.0);
  // pairs per second of fluid particles (boundary particles take part in no pair of eqs. 1-3)
  const double pairs_s = npp * static_cast<double>(sim.fluid_count()) * r.steps / std::max(r.wall, 1e-9);
  say(fmt::format("bench: particles {} neighbours_per_particle {:.1f} steps {} wall_s {:.3f} particle_steps_per_s {:.4g} "
                  "pair_interactions_per_s {:.4g} bytes_per_particle {:.0f} peak_rss_MB {:.1f}",
                  sim.P.size(), npp, r.steps, r.wall, ps, pairs_s, double(sim.memory_bytes()) / sim.P.size(), peak_mb));
  {  // the same figures, machine-readable (make bench collects them)
    std::ofstream perf(fs::path(cli.out_dir) / "perf.csv");
    perf << "threads,particles,fluid_particles,neighbours_per_particle,steps,wall_s,particle_steps_per_s,"
            "pair_interactions_per_s,neighbour_s,forces_s,integration_s,other_s,peak_rss_MB,bytes_per_particle\n";
    perf << fmt::format("{},{},{},{:.2f},{},{:.3f},{:.4g},{:.4g},{:.3f},{:.3f},{:.3f},{:.3f},{:.1f},{:.1f}\n",
                        omp_get_max_threads(), sim.P.size(), sim.fluid_count(), npp, r.steps, r.wall, ps, pairs_s, sim.t_neigh,
                        sim.t_force, sim.t_integrate, other, peak_mb, double(sim.memory_bytes()) / sim.P.size());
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
      throw sph::InputError(fmt::format("--set '{}': only time.*, output.*, damping.* and physics.alpha, epsilon, "
                                        "c, g, kernel can change at run time; re-run sphgeom for the rest", s));
    sph::apply_override(in, schema, s);
  }
  if (in["physics"].str("kernel") == "wendland_c2") return run<D, sph::WendlandC2<D>>(cli, in, std::move(cd));
  return run<D, sph::CubicSpline<D>>(cli, in, std::move(cd));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "sphrun: weakly-compressible SPH (Liang et al. 2010, eqs. 1-8) on a case file written by sphgeom.\n"
      "Writes OUT/frames/frame_NNNNNN.h5 (one per output interval), OUT/energy.csv and OUT/run.log.\n"
      "Exit status: 0 done, 1 bad input, 4 numerical blow-up (the last good frame is kept).",
      "sphrun"};
  Cli cli;
  app.add_option("case", cli.case_file, "case file (HDF5) from sphgeom")->required();
  app.add_option("-o,--output", cli.out_dir, "output directory")->required();
  app.add_option("--set", cli.sets, "override a run-time parameter, section.key=value (repeatable), e.g. time.end=0.5");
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
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "sphrun: internal error: " << e.what() << "\n";
    return 3;
  }
}
