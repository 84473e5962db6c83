#pragma once
// The thread count of a default run (sphrun without -t or OMP_NUM_THREADS). With another busy
// process on one of two cores, the step barriers wait for the descheduled thread: 2 threads ran
// at 0.56x the speed of one (pipelines/bench/README.md). So the count is chosen by measurement:
// a few steps are timed at each candidate count (all cores, then halved down to 1), the fastest
// is kept for kHold steps, then the others are timed again; while the choice stays the same the
// hold doubles, up to kHoldMax, so that timing the slower counts costs little. Allowed because a step gives the
// same bits on any thread count (tests/solver/thread_count_test.cpp). Pure logic: it is fed the
// wall time of each step and says the count of the next one. Given the cores other processes
// leave free (limit_by: other_load.hpp), it starts at the largest count within them and times no
// count above them: beside a busy core the 2-thread probes alone slowed a short run
// (pipelines/bench/README.md).
#include <algorithm>
#include <climits>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace sph {

class ThreadChooser {
 public:
  static constexpr int kWarmup = 1;  // steps after a switch left untimed (threads waking up)
  static constexpr int kTimed = 4;   // timed steps per candidate; their median counts
  static constexpr int kHold = 100;      // steps at the chosen count before the others are timed again
  static constexpr int kHoldMax = 1600;  // the longest hold, after the same choice 5 times over

  // fixed: this count always (an explicit -t N); else candidates max_threads, /2, ..., 1.
  ThreadChooser(int max_threads, bool fixed) {
    max_threads = std::max(max_threads, 1);
    for (int n = max_threads; n >= 1; n /= 2) {
      cands_.push_back(n);
      if (fixed) break;
    }
    if (cands_.back() != 1 && !fixed) cands_.push_back(1);
    times_.assign(cands_.size(), 0.0);
    hold_left_ = kWarmup + kTimed;  // a first choice soon
  }

  bool adaptive() const { return cands_.size() > 1; }
  // The cores usable now (asked here and at the start of each round of timings); counts above
  // them are neither held nor timed until they are usable again.
  void limit_by(std::function<int()> usable) {
    usable_ = std::move(usable);
    limit_ = usable_();
    std::size_t c = 0;
    while (c + 1 < cands_.size() && cands_[c] > limit_) ++c;
    cur_ = best_ = c;  // (before any step: not a switch)
  }
  int threads() const { return cands_[cur_]; }
  int limit() const { return limit_; }  // the usable cores of the last limit_by() question
  const std::vector<int>& candidates() const { return cands_; }

  // The wall time of the step just taken at threads(); returns the count of the next step.
  int step_done(double seconds) {
    ++steps_at_[threads()];
    wall_at_[threads()] += seconds;
    if (!adaptive()) return threads();
    window_.push_back(seconds);
    if (probing_) {
      if (static_cast<int>(window_.size()) < kWarmup + kTimed) return threads();
      times_[cur_] = median_of_last(kTimed);
      next_probe();
    } else if (--hold_left_ <= 0) {
      times_[cur_] = median_of_last(kTimed);  // the chosen count's time: the end of its hold
      if (usable_) limit_ = usable_();
      best_ = cur_;
      probe_ = 0;
      probing_ = true;
      next_probe();
    }
    return threads();
  }

  int switches() const { return switches_; }
  // "2 threads 20 % of the steps (mean 0.051 s), 1 thread 80 % of the steps (mean 0.032 s), 7 switches"
  std::string summary() const {
    long long total = 0;
    for (const auto& [n, s] : steps_at_) total += s;
    std::string out;
    for (auto it = steps_at_.rbegin(); it != steps_at_.rend(); ++it) {
      char mean[32];
      std::snprintf(mean, sizeof mean, "%.3g", wall_at_.at(it->first) / static_cast<double>(it->second));
      out += (out.empty() ? "" : ", ") + std::to_string(it->first) + (it->first == 1 ? " thread " : " threads ") +
             std::to_string(total ? (100 * it->second + total / 2) / total : 0) + " % of the steps (mean " + mean +
             " s)";
    }
    return out + ", " + std::to_string(switches_) + " switches";
  }

 private:
  // The next candidate to time (other than the held one), or, all timed, the fastest to hold.
  void next_probe() {
    while (probe_ < cands_.size() && (probe_ == best_ || cands_[probe_] > limit_)) ++probe_;
    if (probe_ < cands_.size()) {
      set(probe_++);
      return;
    }
    std::size_t fastest = cands_.size() - 1;  // 1 thread: always within the limit
    if (cands_[best_] <= limit_) fastest = best_;
    for (std::size_t c = 0; c < cands_.size(); ++c)
      if (cands_[c] <= limit_ && times_[c] > 0 && times_[c] < times_[fastest]) fastest = c;
    probing_ = false;
    hold_ = fastest == best_ && chosen_once_ ? std::min(2 * hold_, kHoldMax) : kHold;
    chosen_once_ = true;
    hold_left_ = hold_;
    set(fastest);
  }
  void set(std::size_t c) {
    if (c != cur_) ++switches_;
    cur_ = c;
    window_.clear();
  }
  double median_of_last(int k) {
    std::vector<double> w(window_.end() - std::min<std::size_t>(window_.size(), k), window_.end());
    std::sort(w.begin(), w.end());
    return w.empty() ? 0.0 : w[w.size() / 2];
  }

  std::vector<int> cands_;
  std::vector<double> times_;      // the last median step time of each candidate
  std::vector<double> window_;     // step times since the last switch
  std::size_t cur_ = 0, best_ = 0, probe_ = 0;
  bool probing_ = false, chosen_once_ = false;
  int hold_ = kHold, hold_left_ = 0, switches_ = 0;
  std::function<int()> usable_;
  int limit_ = INT_MAX;
  std::map<int, long long> steps_at_;
  std::map<int, double> wall_at_;  // seconds of the steps at each count
};

}  // namespace sph
