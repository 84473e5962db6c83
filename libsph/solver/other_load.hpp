#pragma once
// The load other processes put on this machine, in cores, between two calls: the busy time of
// all CPUs (/proc/stat: user, system, irq, softirq, steal; not nice, whose niced processes yield
// to a run) less this process's own (/proc/self/stat), over the wall time. The
// default thread count (thread_chooser.hpp) times no count above the cores left free: beside a
// busy process, timing two threads on two cores cost a run its 2-thread steps at half speed.
// Linux only; elsewhere, or over less than kMinInterval, it knows nothing (all cores usable).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace sph {

class OtherLoad {
 public:
  static constexpr double kMinInterval = 0.2;  // [s] shorter intervals: a few 10 ms ticks, no information

  OtherLoad() { read(busy0_, self0_, t0_); }

  // The cores this process may use from now on: the machine's less the others' load since the
  // last call (rounded), at least 1; all of them when nothing could be measured.
  int usable_cores(int cores) {
    const double others = others_since_last();
    if (others < 0) return cores;
    return std::clamp(static_cast<int>(std::floor(cores - others + 0.5)), 1, cores);
  }

  // Other processes' load in cores since the last call; negative when not measurable.
  double others_since_last() {
    const bool had_start = ok_;
    double busy = 0, self = 0, t = 0;
    const bool ok = read(busy, self, t);
    const double wall = t - t0_, dbusy = busy - busy0_, dself = self - self0_;
    if (ok && had_start && wall < kMinInterval) return -1;  // keep the start of the interval
    busy0_ = busy, self0_ = self, t0_ = t;
    if (!ok || !had_start) return -1;
    return std::max(0.0, (dbusy - dself) / wall);
  }

 private:
  // busy and self in seconds of CPU, t the wall clock.
  bool read(double& busy, double& self, double& t) {
    t = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    const double tick = static_cast<double>(::sysconf(_SC_CLK_TCK));
    std::ifstream st("/proc/stat");
    std::string cpu;
    double user = 0, nice = 0, sys = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
    if (!(st >> cpu >> user >> nice >> sys >> idle >> iowait >> irq >> softirq >> steal) || cpu != "cpu" || tick <= 0)
      return ok_ = false;
    busy = (user + sys + irq + softirq + steal) / tick;
    std::ifstream me("/proc/self/stat");
    std::string line;
    std::getline(me, line);
    const auto close = line.rfind(')');  // the command name may hold spaces
    if (close == std::string::npos) return ok_ = false;
    std::istringstream rest(line.substr(close + 2));
    std::string field;
    double utime = 0, stime = 0;
    for (int k = 3; k <= 15 && rest >> field; ++k) {  // fields 14 and 15: utime, stime
      if (k == 14) utime = std::stod(field);
      if (k == 15) stime = std::stod(field);
    }
    self = (utime + stime) / tick;
    return ok_ = true;
  }

  double busy0_ = 0, self0_ = 0, t0_ = 0;
  bool ok_ = true;
};

}  // namespace sph
