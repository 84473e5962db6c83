#pragma once
// The run of a case: the damping phase (Section 2.4), then the time loop to time.end with
// frames at the output interval, the progress line, and a stop on blow-up that keeps the
// last good frame; checkpoints between steps (every N steps or wall-clock seconds, and on a
// stop request), and the resumption of a run from one (issue 9).
#include <algorithm>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "io/frame.hpp"
#include "io/xdmf_index.hpp"
#include "parallel/group_sums.hpp"
#include "parallel/slab_exchange.hpp"
#include "solver/progress.hpp"
#include "solver/run_options.hpp"
#include "solver/run_state.hpp"
#include "solver/simulation.hpp"
#include "solver/stable_step.hpp"

namespace sph {

struct RunResult {
  bool ok = true;
  bool interrupted = false;  // stopped on request (SIGINT, SIGTERM) after writing a checkpoint
  std::string error;
  double damping_time = 0, damp_end_rms = 0, damp_end_accel = 0;
  bool damp_equilibrium = false;  // the damping phase ended at static equilibrium (not at its longest time)
  long long damping_steps = 0, steps = 0;
  int frames = 0;             // frame files of the run (with those before a restart)
  double wall = 0;
  double output_s = 0;        // wall time spent writing frames and checkpoints (part of wall)
  std::size_t removed = 0;    // fluid particles removed by outflow
  double removed_mass = 0.0;
  std::size_t added = 0;      // fluid particles created by inflows
  double added_mass = 0.0;
};

// A frame of the solver's state with the given fields (x, id and kind always), as a view of
// its arrays (what the run writes: no copy of them).
template <int D>
FrameView frame_view(const SolverState<D>& s, const std::vector<std::string>& fields = frame_fields()) {
  FrameView f;
  f.dim = D;
  f.time = s.time;
  f.step = s.steps;
  f.fields = fields;
  for (const auto& a : frame_fields_always())
    if (std::find(f.fields.begin(), f.fields.end(), a) == f.fields.end()) f.fields.push_back(a);
  const auto& P = s.P;
  f.n = P.size();
  for (int d = 0; d < D; ++d) {
    f.x[d] = {P.x[d].data(), 1};
    f.v[d] = {P.v[d].data(), 1};
  }
  f.bind(P, s.tag_names);
  f.h = s.prm.h;
  f.dx = s.prm.dx;
  return f;
}

// A frame of the solver's state with the given fields (x, id and kind always), as a copy.
template <int D>
Frame to_frame(const SolverState<D>& s, const std::vector<std::string>& fields = frame_fields()) {
  return frame_of(frame_view(s, fields));
}

template <int D>
struct RunHooks {
  std::function<void(const SolverState<D>&)> on_step;   // after every step of the main phase (monitors)
  std::function<void(const SolverState<D>&)> on_frame;  // after every frame (main phase)
  // Write a checkpoint of the solver and the run state (called between steps when one is due).
  std::function<void(const SolverState<D>&, const RunState&)> checkpoint;
  // Polled after every step: true stops the run there, after a checkpoint (SIGINT, SIGTERM).
  std::function<bool()> stop_requested;
  // after every step (damping phase too): a reason to stop the run, or nothing (stability_guard.hpp)
  std::function<std::optional<std::string>(const SolverState<D>&)> check;
  // after every step of the main phase: true when on_step or check read the particles (not only
  // the state's scalars); a distributed run gathers them to root only then
  std::function<bool(const SolverState<D>&)> wants_state;
  // after every step (damping phase too): the step's wall time (the thread count's choice)
  std::function<void(double)> step_timed;
};

// The run from the start, or from `resume` (a state saved by the checkpoint hook, with the
// solver restored to the same step): the loop then goes on exactly as it would have.
// `dist`: a distributed run (parallel/slab_exchange.hpp). sim is then this rank's part; after
// each step the ranks exchange their halos, and root gathers the whole state, which the hooks,
// frames and every decision read (root's decisions reach the other ranks, whose hooks are empty).
template <int D>
RunResult run_case(Simulation<D>& sim, const RunOptions& o, const RunHooks<D>& hooks = {},
                   const RunState* resume = nullptr, SlabExchange<D>* dist = nullptr) {
  RunResult res;
  const Comm& comm = sim.comm ? *sim.comm : serial_comm();
  // the whole state: sim itself on one process, root's gathered copy in a distributed run
  // (refreshed by gather() after each change of the state)
  const SolverState<D>* whole = &sim;
  bool fresh = true;  // its particles are the current ones (not only its scalars: refresh())
  auto gather = [&] {
    if (dist) whole = &dist->gather(sim);
    fresh = true;
  };
  auto gather_stale = [&] {
    if (!fresh) gather();
  };
  // after a change of the state that no observer reads particles of: root's scalars refreshed
  auto refresh = [&] {
    if (!dist) return;
    dist->refresh(sim);
    fresh = false;
  };
  // A distributed run's copies take their owners' rates after every evaluation of them here (and
  // the solver's first, in its constructor): a rank computes its copies' rates only as far as the
  // copies' own neighbours reach, and the next step's kick would carry the farther ones inwards.
  auto copies_from_owners = [&] {
    if (dist) dist->redistribute(sim);
  };
  copies_from_owners();
  gather();
  const SolverState<D>& g = *whole;  // (gather() keeps the address: dist's copy, or sim)
  // the damping phase's figures (over all ranks)
  auto rms = [&] { return dist ? dist->rms_speed(sim) : rms_speed(g); };
  auto amax = [&] { return dist ? dist->max_accel(sim) : max_accel(g); };
  Progress prog(o.progress && comm.root());
  RunState st;
  if (resume) {
    st = *resume;
  } else {
    st.alpha_normal = sim.alpha;
    st.phase = RunState::Phase::Damping;
    if (o.damping) {
      sim.set_viscosity(o.damp_alpha);
      sim.set_time(-o.damp_max);  // damping runs in negative time; reset to 0 when it ends
      st.damp_t0 = sim.time;
      st.next_out = st.damp_t0;
    }
  }
  if (st.phase == RunState::Phase::Damping) sim.use_scheme(TimeScheme::Leapfrog);  // (simulation.hpp)
  gather();  // (the damping phase's time and viscosity)
  // frames/series.xdmf, the index of the frames (io/xdmf_index.hpp), made at the first frame
  std::optional<XdmfIndex> index;
  auto write = [&]() {
    if (o.out_dir.empty()) return;
    gather_stale();
    if (!comm.root()) {
      ++st.frame_no;
      return;
    }
    const double t0 = prog.elapsed();
    const auto dir = std::filesystem::path(o.out_dir) / "frames";
    std::filesystem::create_directories(dir);
    if (!index) index.emplace(dir.string(), st.frame_no, sim.tag_names);
    const std::string name = fmt::format("frame_{:06d}.h5", st.frame_no++);
    const FrameView view = frame_view(g, o.fields);
    write_frame((dir / name).string(), view, o.compression);
    index->add(name, view);
    res.output_s += prog.elapsed() - t0;
    if (hooks.on_frame && sim.time >= 0) hooks.on_frame(g);
  };
  auto finish = [&]() {
    gather_stale();  // (the end state's particles, for the report: every rank takes part)
    res.damping_time = st.damping_time;
    res.damp_end_rms = st.damp_end_rms;
    res.damp_end_accel = st.damp_end_accel;
    res.damp_equilibrium = st.damp_equilibrium;
    res.damping_steps = st.damping_steps;
    res.frames = static_cast<int>(st.frame_no);
    res.removed = static_cast<std::size_t>(st.removed);
    res.removed_mass = st.removed_mass;
    res.added = static_cast<std::size_t>(st.added);
    res.added_mass = st.added_mass;
    res.steps = st.phase == RunState::Phase::Main ? sim.steps - st.main_start_steps : 0;
    prog.done();
    res.wall = prog.elapsed();
    return res;
  };
  auto fail = [&](const std::string& why) {
    res.ok = false;
    res.error = why;
    return finish();
  };
  // After a step: a checkpoint when one is due or a stop was asked for; true = stop now.
  double last_checkpoint = prog.elapsed();
  auto between_steps = [&]() {
    // root's stop request and checkpoint clock, in one agreement (bit 0 stop, bit 1 due)
    const int asked = comm.agree(int(hooks.stop_requested && hooks.stop_requested()) |
                                 int((o.checkpoint_steps > 0 && sim.steps % o.checkpoint_steps == 0) ||
                                     (o.checkpoint_wall_s > 0 && prog.elapsed() - last_checkpoint >= o.checkpoint_wall_s))
                                     << 1);
    const bool stop = asked & 1, due = asked & 2;
    if (stop || due) gather_stale();
    if ((stop || due) && hooks.checkpoint) {
      const double t0 = prog.elapsed();
      hooks.checkpoint(g, st);
      res.output_s += prog.elapsed() - t0;
      last_checkpoint = prog.elapsed();
    }
    res.interrupted = stop;
    return stop;
  };

  if (st.phase == RunState::Phase::Damping && o.damping) {
    const double t0 = st.damp_t0;
    // Static equilibrium (Section 2.4): slow fluid AND balanced forces. A small RMS speed alone
    // is also met at the turning point of a slow oscillation (the bounce of the water on the
    // repulsive bed, a sloshing mode), when the potential energy is largest. The forces are
    // those the fluid will feel once released, with the normal viscosity: with the large one,
    // viscous drag can balance a pressure imbalance that a creeping particle still carries.
    // Checked every kCheckInterval of simulated time (two extra rate evaluations each; the time
    // of the next check is part of the run state, so that a restart checks at the same steps).
    // (Why the acceleration test matters, measured: pipelines/bench/README.md.)
    constexpr double kCheckInterval = 0.01;  // [s]
    auto settled = [&] {
      if (rms() >= o.damp_vtol) return false;
      if (o.damp_atol <= 0) return true;
      if (sim.time < st.damp_next_check) return false;
      st.damp_next_check = sim.time + kCheckInterval;
      sim.set_viscosity(st.alpha_normal);
      sim.compute_rates();
      const double a = amax();
      sim.set_viscosity(o.damp_alpha);
      sim.compute_rates();
      copies_from_owners();
      refresh();
      return a < o.damp_atol;
    };
    while (true) {
      const double elapsed = sim.time - t0;
      if (elapsed >= o.damp_min && settled()) {
        st.damp_equilibrium = true;
        break;
      }
      if (elapsed >= o.damp_max) break;
      if (o.damping_frames && sim.time >= st.next_out - 1e-12) {
        write();
        st.next_out += o.out_interval;
      }
      const double dt = std::min(dist ? dist->stable_step(sim) : stable_step(g), o.damp_max - elapsed + 1e-12);
      const double w0 = prog.elapsed();
      sim.step(dt);
      if (hooks.step_timed) hooks.step_timed(prog.elapsed() - w0);
      if (o.damp_relax > 0) sim.scale_fluid_velocity(std::exp(-o.damp_relax * dt));
      if (dist) dist->redistribute(sim);
      refresh();
      ++st.damping_steps;
      if (auto bad = dist ? dist->check(sim) : check_state(g)) return fail("during the damping phase: " + *bad);
      if (auto bad = comm.agree(hooks.check ? hooks.check(g) : std::nullopt))
        return fail("during the damping phase: " + *bad);
      prog.update("damping", elapsed, o.damp_max, sim.steps, g.P.size());
      if (between_steps()) return finish();
    }
    st.damping_time = sim.time - t0;
    sim.set_viscosity(st.alpha_normal);
    sim.compute_rates();  // rates with the normal viscosity
    copies_from_owners();
    refresh();
    st.damp_end_rms = rms();
    st.damp_end_accel = amax();
  }
  if (st.phase == RunState::Phase::Damping) {  // start of the main phase: t = 0
    sim.release_bodies();
    sim.open_gates();
    sim.use_scheme(sim.prm.scheme);
    sim.set_time(0.0);
    sim.start_open_boundaries();
    refresh();  // (the time and the gates of the main phase)
    st.phase = RunState::Phase::Main;
    st.main_start_steps = sim.steps;
    st.next_out = 0.0;
    write();
    st.next_out += o.out_interval;
  }
  while (sim.time < o.t_end - 1e-12) {
    double dt = dist ? dist->stable_step(sim) : stable_step(g);
    if (sim.time + dt > st.next_out) dt = std::max(st.next_out - sim.time, 1e-12);  // land on output times
    const double w0 = prog.elapsed();
    sim.step(dt);
    if (dist) dist->redistribute(sim);
    if (!o.absorbers.empty()) absorb<D>(sim, o.absorbers, dt);
    if (hooks.step_timed) hooks.step_timed(prog.elapsed() - w0);
    const auto fed = sim.feed_inflow();
    st.added += static_cast<std::int64_t>(fed.count);
    st.added_mass += fed.mass;
    const bool outlets = std::any_of(sim.prm.open.begin(), sim.prm.open.end(), [](const auto& r) { return !r.inflow(); });
    if (!o.outflow.empty() || outlets) {
      // the ledger counts a distributed run's own particles (each rank removes its copies too),
      // its mass summed exactly: the same on any number of ranks
      ExactSum mass;
      std::int64_t count = 0;
      auto leaves = [&](std::size_t i) {
        bool out = false;
        for (const auto& [lo, hi] : o.outflow) {
          bool in = true;
          for (int d = 0; d < D; ++d) in = in && sim.P.x[d][i] >= lo[d] && sim.P.x[d][i] <= hi[d];
          out = out || in;
        }
        for (const auto& r : sim.prm.open) out = out || (!r.inflow() && r.past_downstream(sim.P.x, i));
        return out;
      };
      // (on several ranks all compact, and so sort, together when any particle of any rank goes)
      std::int64_t any = 0;
      if (dist)
        for (std::size_t i = 0; i < sim.fluid_count() && !any; ++i) any = leaves(i);
      comm.sum(&any, 1);
      sim.remove_fluid_if([&](std::size_t i) {
        const bool out = leaves(i);
        if (out && (sim.halo.empty() || !sim.halo[i])) {
          mass.add(sim.P.m[i]);
          ++count;
        }
        return out;
      }, any > 0);
      comm.sum(&count, 1);
      st.removed += count;
      st.removed_mass += sum_of_all_ranks(mass, comm);
    }
    // a distributed run gathers the particles to root only for the observers that read them
    // (frames, monitors, the guard's energy, checkpoints: gather_stale()), else their reductions
    if (dist) {
      const bool frame = sim.time >= st.next_out - 1e-12;
      if (frame || comm.agree(hooks.wants_state && hooks.wants_state(sim))) {
        gather();
      } else {
        dist->refresh(sim);
        fresh = false;
      }
    }
    if (auto bad = dist ? dist->check(sim) : check_state(g)) return fail(*bad);
    auto guard = [&] { return comm.agree(hooks.check ? hooks.check(g) : std::nullopt); };
    auto bad = guard();
    if (bad && !fresh) {  // the guard's stop message names a particle's position: with the particles
      gather();
      bad = guard();
    }
    if (bad) return fail(*bad);
    if (hooks.on_step) hooks.on_step(g);
    if (sim.time >= st.next_out - 1e-12) {
      write();
      st.next_out += o.out_interval;
    }
    prog.update("run", sim.time, o.t_end, sim.steps, g.P.size());
    if (between_steps()) return finish();
  }
  prog.update("run", sim.time, o.t_end, sim.steps, g.P.size(), true);
  return finish();
}

}  // namespace sph
