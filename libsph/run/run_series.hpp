#pragma once
// The CSV series a run writes as it goes: RUN/energy.csv (a row per frame), RUN/bodies.csv (a row
// per body and step), RUN/monitors/NAME.csv (monitor/monitors.hpp); their hooks for the runner,
// and their marks and clocks for a checkpoint (and restored from one).
#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "body/body_motion.hpp"
#include "io/checkpoint.hpp"
#include "io/csv_series.hpp"
#include "monitor/monitors.hpp"
#include "params/input_error.hpp"
#include "solver/diagnostics.hpp"
#include "solver/runner.hpp"

namespace sph {

template <int D>
class RunSeries {
 public:
  // append: going on with the files of a restarted run (whose checkpoint `ck` names the monitors
  // and their next sample times; ck_path for messages).
  RunSeries(const CaseInput& in, const SolverState<D>& sim, const std::string& run_dir, double out_interval,
            const CheckpointMeta* ck, const std::string& ck_path)
      : run_dir_(run_dir) {
    namespace fs = std::filesystem;
    const fs::path out(run_dir);
    const bool append = ck != nullptr;
    energy_ = CsvSeries((out / "energy.csv").string(),
                        "time_s,kinetic,potential,fluid_mass,max_speed_m_s,fluid_particles", append);
    if (!sim.bodies.empty()) {
      std::string header = "time_s,body";
      const char* ax[] = {"x", "y", "z"};
      for (const char* q : {"pos", "vel", "force"})
        for (int d = 0; d < D; ++d) header += fmt::format(",{}_{}", q, ax[d]);
      // a hinged body's turn, when a case has one: angle, rate and the fluid moment about its hinge
      turning_ = std::any_of(sim.bodies.begin(), sim.bodies.end(),
                             [](const auto& b) { return b.motion && b.motion->hinge(); });
      bodies_ = CsvSeries((out / "bodies.csv").string(),
                          header + ",stopped" + (turning_ ? ",angle_rad,omega_rad_s,moment" : ""), append);
    }
    if (!in.list("monitor").empty()) fs::create_directories(out / "monitors");
    monitors_ = make_monitors<D>(in, sim, (out / "monitors").string(), out_interval, append);
    if (ck) resume(*ck, ck_path);
  }

  // The runner's hooks: energy.csv at each frame, bodies and monitors after each step.
  void attach(RunHooks<D>& hooks) {
    hooks.on_frame = [this](const SolverState<D>& s) {
      energy_.row(fmt::format("{:.6f},{:.8e},{:.8e},{:.8e},{:.6e},{}", s.time, kinetic_energy(s),
                              potential_energy(s), fluid_mass(s), max_speed(s), s.P.count(Kind::Fluid)));
    };
    hooks.on_step = [this](const SolverState<D>& s) {
      for (const auto& b : s.bodies) {
        std::string row = fmt::format("{:.6f},{}", s.time, b.name);
        for (const auto* v : {&b.pos, &b.vel, &b.force})
          for (int d = 0; d < D; ++d) row += fmt::format(",{:.8e}", (*v)[d]);
        row += b.stopped ? ",1" : ",0";
        if (turning_) row += fmt::format(",{:.10e},{:.8e},{:.8e}", b.angle, b.omega, b.moment);
        bodies_.row(row);
      }
      for (auto& m : monitors_) m->sample(s);
    };
  }
  // True when a monitor that reads particles samples after this step (a distributed run then
  // gathers them).
  bool wants_state(const SolverState<D>& s) const {
    for (const auto& m : monitors_)
      if (m->reads_particles() && s.time + 1e-12 >= m->next_sample()) return true;
    return false;  // (bodies.csv and the force monitors read the bodies and the group forces)
  }
  // Every series' mark, and each monitor's name and next sample time, into a checkpoint's meta.
  void mark(CheckpointMeta& m) const {
    m.series.push_back(energy_.mark(run_dir_));
    if (bodies_.is_open()) m.series.push_back(bodies_.mark(run_dir_));
    for (const auto& mon : monitors_) {
      m.monitor_names.push_back(mon->name());
      m.monitor_next.push_back(mon->next_sample());
      m.series.push_back(mon->series().mark(run_dir_));
    }
  }
  const std::vector<std::unique_ptr<Monitor<D>>>& monitors() const { return monitors_; }
  // The series' files, relative to RUN (run.log's "series:" line).
  std::vector<std::string> files() const {
    std::vector<std::string> f{energy_.mark(run_dir_).file};
    if (bodies_.is_open()) f.push_back(bodies_.mark(run_dir_).file);
    for (const auto& m : monitors_) f.push_back(m->series().mark(run_dir_).file);
    return f;
  }

 private:
  void resume(const CheckpointMeta& ck, const std::string& ck_path) {
    if (ck.monitor_names.size() != monitors_.size())
      throw InputError(fmt::format("{}: {} monitors, the case has {}", ck_path, ck.monitor_names.size(),
                                   monitors_.size()));
    for (std::size_t k = 0; k < monitors_.size(); ++k) {
      if (ck.monitor_names[k] != monitors_[k]->name())
        throw InputError(fmt::format("{}: monitor {} is '{}', the case's is '{}'", ck_path, k, ck.monitor_names[k],
                                     monitors_[k]->name()));
      monitors_[k]->set_next_sample(ck.monitor_next[k]);
    }
  }

  std::string run_dir_;
  CsvSeries energy_, bodies_;
  bool turning_ = false;  // a body turns about a hinge: bodies.csv has its columns
  std::vector<std::unique_ptr<Monitor<D>>> monitors_;
};

}  // namespace sph
