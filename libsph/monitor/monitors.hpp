#pragma once
// The [[monitor]] list of a run: one interface for the three types (force on a boundary
// group, velocity probe, water-level gauge), each appending rows to RUN/monitors/NAME.csv
// (a CsvSeries: complete rows only). sphrun holds a list of them and calls sample() after every
// step of the main phase; a checkpoint saves each one's next sample time and CSV mark.
#include <cmath>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "io/csv_series.hpp"
#include "monitor/force_monitor.hpp"
#include "monitor/pressure_panel.hpp"
#include "monitor/surface_pressure.hpp"
#include "monitor/velocity_probe.hpp"
#include "monitor/water_gauge.hpp"
#include "params/case_input.hpp"
#include "io/output_error.hpp"
#include "params/input_error.hpp"
#include "kernel/kernel_kind.hpp"
#include "solver/solver_state.hpp"
#include "symmetry/ghost_copies.hpp"

namespace sph {

template <int D>
class Monitor {
 public:
  virtual ~Monitor() = default;
  virtual void sample(const SolverState<D>& s) = 0;  // after a step; samples when the interval has passed
  virtual std::string describe() const = 0;            // one line for run.log
  virtual double next_sample() const = 0;              // time of the next sample (checkpoints)
  virtual void set_next_sample(double t) = 0;          // ... restored on a restart
  virtual const CsvSeries& series() const = 0;
  // False for a monitor that reads the state's scalars only (the group forces).
  virtual bool reads_particles() const { return true; }
  const std::string& name() const { return name_; }

 protected:
  explicit Monitor(std::string name) : name_(std::move(name)) {}
  std::string name_;
};

// A value or "nan" (a dry probe or gauge).
inline std::string csv_number(double v) { return std::isfinite(v) ? fmt::format("{:.6e}", v) : "nan"; }

template <int D>
class ForceMonitorEntry final : public Monitor<D> {
 public:
  ForceMonitorEntry(const std::string& name, const std::vector<std::string>& tags, const std::string& pattern,
                    double interval, const std::string& path, bool append)
      : Monitor<D>(name), m_(name, tags, pattern, interval, path, append), pattern_(pattern) {}
  void sample(const SolverState<D>& s) override { m_.sample(s.time, s.tag_force, s.prm.mirror); }
  bool reads_particles() const override { return false; }
  double next_sample() const override { return m_.next_sample(); }
  void set_next_sample(double t) override { m_.set_next_sample(t); }
  const CsvSeries& series() const override { return m_.series(); }
  std::string describe() const override {
    return fmt::format("monitor '{}': force on {} boundary group(s) matching '{}'", this->name_, m_.groups(), pattern_);
  }

 private:
  ForceMonitor<D> m_;
  std::string pattern_;
};

// Probe and gauge: sampled on the grid t = k * interval (the runner lands on output times, so
// with the output interval the samples fall on the frames).
template <int D>
class PointMonitor : public Monitor<D> {
 public:
  PointMonitor(const std::string& name, const Vec<D>& point, double interval, const std::string& path,
               const std::string& header, bool append)
      : Monitor<D>(name), point_(point), interval_(interval) {
    try {
      out_ = CsvSeries(path, header, append);
    } catch (const OutputError& e) {
      throw InputError(fmt::format("[[monitor]] '{}': {}", name, e.what()));
    }
  }
  void sample(const SolverState<D>& s) override {
    if (s.time + 1e-12 < next_) return;
    next_ = interval_ > 0 ? (std::floor(s.time / interval_ + 1e-9) + 1.0) * interval_ : s.time;
    std::string row = fmt::format("{:.6f}", s.time);
    for (double v : values(s)) row += ',' + csv_number(v);
    out_.row(row);
  }
  double next_sample() const override { return next_; }
  void set_next_sample(double t) override { next_ = t; }
  const CsvSeries& series() const override { return out_; }

 protected:
  virtual std::vector<double> values(const SolverState<D>& s) const = 0;
  std::string where() const {
    std::string p;
    for (int d = 0; d < D; ++d) p += fmt::format("{}{:g}", d ? ", " : "", point_[d]);
    return fmt::format("({}), every {:g} s", p, interval_);
  }
  // The particles to sample: the run's, with their ghosts where a symmetry plane is within reach
  // (the surface pressure looks 4h around the point).
  const Particles<D>& sampled(const SolverState<D>& s) const {
    const double reach = 4.0 * s.prm.h;
    if (!s.prm.mirror.reaches(point_, 2.0 * reach)) return s.P;
    with_ghosts<D>(s.P, s.prm.mirror, reach, scratch_);
    return scratch_;
  }
  Vec<D> point_;
  double interval_, next_ = -1e300;
  CsvSeries out_;
  mutable Particles<D> scratch_;
};

template <int D>
class ProbeMonitor final : public PointMonitor<D> {
 public:
  ProbeMonitor(const std::string& name, const Vec<D>& point, double interval, const std::string& path, bool append)
      : PointMonitor<D>(name, point, interval, path,
                           D == 2 ? "time_s,vx_m_s,vy_m_s" : "time_s,vx_m_s,vy_m_s,vz_m_s", append) {}
  std::string describe() const override {
    return fmt::format("monitor '{}': velocity probe at {}", this->name_, this->where());
  }

 private:
  std::vector<double> values(const SolverState<D>& s) const override {
    const Vec<D> v = visit_kernel<D>(s.prm.kernel, s.prm.h, [&](const auto& W) {
      return probe_velocity<D>(this->sampled(s), W, s.prm.h, this->point_);
    });
    return std::vector<double>(v.data(), v.data() + D);
  }
};

// A gauge with wet_time also writes first_wet_s, the time of its first sample with water (nan
// before); a restarted run takes it from the last row of its CSV (already cut back to the checkpoint).
template <int D>
class GaugeMonitor final : public PointMonitor<D> {
 public:
  GaugeMonitor(const std::string& name, const Vec<D>& point, double interval, const std::string& path, bool append,
               double threshold = 0.5, bool wet_time = false)
      : PointMonitor<D>(name, point, interval, path, wet_time ? "time_s,eta_m,first_wet_s" : "time_s,eta_m", append),
        threshold_(threshold), wet_time_(wet_time) {
    if (wet_time_ && append) first_wet_ = last_field(path);
  }
  std::string describe() const override {
    // the line of before for a default gauge (scripts/bitcheck.sh compares run.log lines)
    const std::string extra = threshold_ != 0.5 || wet_time_
                                  ? fmt::format(", water where the fluid fraction reaches {:g}{}", threshold_,
                                                wet_time_ ? ", first wetting time" : "")
                                  : "";
    return fmt::format("monitor '{}': water-level gauge at {}{}", this->name_, this->where(), extra);
  }

 private:
  std::vector<double> values(const SolverState<D>& s) const override {
    const double eta = gauge_level<D>(this->sampled(s), s.prm.h, s.prm.dx, this->point_.data(), threshold_);
    if (!wet_time_) return {eta};
    if (std::isfinite(eta) && !std::isfinite(first_wet_)) first_wet_ = s.time;
    return {eta, first_wet_};
  }
  // The last comma-separated field of the file's last row ("nan", or none: NaN).
  static double last_field(const std::string& path) {
    std::ifstream f(path);
    std::string line, last;
    for (std::getline(f, line); std::getline(f, line);)
      if (!line.empty()) last = line;
    const auto c = last.rfind(',');
    if (c == std::string::npos) return std::nan("");
    try {
      return std::stod(last.substr(c + 1));
    } catch (...) {
      return std::nan("");
    }
  }
  double threshold_;
  bool wet_time_;
  mutable double first_wet_ = std::nan("");
};

template <int D>
class PressureMonitor final : public PointMonitor<D> {
 public:
  PressureMonitor(const std::string& name, const Vec<D>& point, double interval, const std::string& path, bool append)
      : PointMonitor<D>(name, point, interval, path, "time_s,p_Pa", append) {}
  std::string describe() const override {
    return fmt::format("monitor '{}': surface pressure at {}", this->name_, this->where());
  }

 private:
  std::vector<double> values(const SolverState<D>& s) const override {
    const bool walls = s.prm.boundary == BoundaryKind::Dummy;
    return {visit_kernel<D>(s.prm.kernel, s.prm.h, [&](const auto& W) {
      return surface_pressure<D>(this->sampled(s), W, s.prm.h, s.prm.g, this->point_, walls);
    })};
  }
};

// The force of the pressure on a panel (pressure_panel.hpp), with the fraction of its points wet.
template <int D>
class PanelMonitor final : public PointMonitor<D> {
 public:
  PanelMonitor(const std::string& name, const Panel<D>& panel, double interval, const std::string& path, bool append)
      : PointMonitor<D>(name, panel.corner, interval, path,
                        D == 2 ? "time_s,Fx_N_per_m,Fy_N_per_m,wet_fraction" : "time_s,Fx_N,Fy_N,Fz_N,wet_fraction",
                        append),
        panel_(panel) {}
  std::string describe() const override {
    return fmt::format("monitor '{}': pressure force on a panel of {:.3g} m{} from {} ({} points)", this->name_,
                       panel_.area(), D == 2 ? "" : "^2", this->where(), D == 2 ? panel_.samples : panel_.samples * panel_.samples);
  }

 private:
  std::vector<double> values(const SolverState<D>& s) const override {
    if (s.prm.mirror.on()) with_ghosts<D>(s.P, s.prm.mirror, 4.0 * s.prm.h, this->scratch_);
    const Particles<D>& P = s.prm.mirror.on() ? this->scratch_ : s.P;
    const bool walls = s.prm.boundary == BoundaryKind::Dummy;
    const PanelForce<D> f = visit_kernel<D>(s.prm.kernel, s.prm.h, [&](const auto& W) {
      return panel_force<D>(P, W, s.prm.h, s.prm.g, panel_, walls, s.prm.mirror);
    });
    std::vector<double> v(f.force.data(), f.force.data() + D);
    v.push_back(f.wet);
    return v;
  }
  Panel<D> panel_;
};

// The panel of a [[monitor]] type = "panel": point, edges, normal, samples.
template <int D>
Panel<D> monitor_panel(const ParamSet& m) {
  Panel<D> p;
  p.corner = m.vec<D>("point");
  const auto e = m.has("edges") ? m.vec_list<D>("edges") : std::vector<Vec<D>>{};
  if (static_cast<int>(e.size()) != D - 1)
    throw InputError(fmt::format("{}: a panel in {}D needs {} edge vector(s) in 'edges', got {}", m.where("type"), D,
                                 D - 1, e.size()));
  for (int k = 0; k < D - 1; ++k) p.edges[k] = e[k];
  if (!(p.area() > 0)) throw InputError(m.where("edges") + ": the panel's edges span no area");
  const Vec<D> n = m.has("normal") ? m.vec<D>("normal") : Vec<D>::Zero();
  if (n.norm() < 1e-12) throw InputError(m.where("type") + ": a panel needs 'normal', pointing into the fluid (not zero)");
  p.normal = n.normalized();
  for (const auto& ed : e)
    if (std::abs(ed.normalized().dot(p.normal)) > 1e-6)
      throw InputError(m.where("normal") + ": the normal must be perpendicular to the panel's edges");
  p.samples = static_cast<int>(m.integer("samples"));
  return p;
}

// The monitors of a case, writing to dir/NAME.csv (append: going on with the files of a
// restarted run). A probe or gauge with interval 0 samples at out_interval. Throws InputError
// naming the monitor for a probe or gauge without a 'point'.
template <int D>
std::vector<std::unique_ptr<Monitor<D>>> make_monitors(const CaseInput& in, const SolverState<D>& sim,
                                                         const std::string& dir, double out_interval,
                                                         bool append = false) {
  std::vector<std::unique_ptr<Monitor<D>>> out;
  for (const ParamSet& m : in.list("monitor")) {
    const std::string name = m.str("name"), type = m.str("type");
    const std::string path = dir + "/" + name + ".csv";
    if (type == "force") {
      out.push_back(std::make_unique<ForceMonitorEntry<D>>(name, sim.tag_names, m.str("tag"), m.real("interval"),
                                                              path, append));
      continue;
    }
    if (!m.has("point"))
      throw InputError(fmt::format("{}: [[monitor]] '{}' of type \"{}\" needs 'point' (the sampling position, {} "
                                   "coordinates)", m.where("type"), name, type, D));
    const double interval = m.real("interval") > 0 ? m.real("interval") : out_interval;
    const Vec<D> p = m.vec<D>("point");
    if (type == "panel")
      out.push_back(std::make_unique<PanelMonitor<D>>(name, monitor_panel<D>(m), interval, path, append));
    else if (type == "probe")
      out.push_back(std::make_unique<ProbeMonitor<D>>(name, p, interval, path, append));
    else if (type == "pressure")
      out.push_back(std::make_unique<PressureMonitor<D>>(name, p, interval, path, append));
    else
      out.push_back(std::make_unique<GaugeMonitor<D>>(name, p, interval, path, append, m.real("threshold"),
                                                      m.flag("wet_time")));
  }
  return out;
}

}  // namespace sph
