#pragma once
// The progress line of long runs (stderr): phase, simulated time, step, particles, wall time, ETA.
#include <chrono>
#include <cstdio>
#include <string>

#include <fmt/format.h>
#include <unistd.h>

namespace sph {

class Progress {
 public:
  explicit Progress(bool enabled, double every_s = 2.0) : enabled_(enabled), every_(every_s), tty_(isatty(2)) {}

  void update(const std::string& phase, double t, double t_end, long long step, std::size_t n,
              bool force = false) {
    if (!enabled_) return;
    const double wall = elapsed();
    if (phase != phase_) {  // the ETA of a phase counts from its own start
      phase_ = phase;
      phase_start_ = wall;
      t_start_ = t;
    }
    if (!force && wall - last_ < every_) return;
    last_ = wall;
    const double done = t - t_start_, todo = t_end - t;
    const double eta = done > 1e-9 ? (wall - phase_start_) * todo / done : 0;
    std::string line = fmt::format("{:<8} t = {:8.4f} / {:.3f} s  step {:>8}  N = {}  wall {:7.1f} s  ETA {:6.0f} s",
                                   phase, t, t_end, step, n, wall, eta);
    std::fputs(tty_ ? ("\r" + line).c_str() : (line + "\n").c_str(), stderr);
    std::fflush(stderr);
  }
  void done() {
    if (enabled_ && tty_) std::fputs("\n", stderr);
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  bool enabled_;
  double every_;
  bool tty_;
  double last_ = -1e9;
  std::string phase_;
  double phase_start_ = 0, t_start_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace sph
