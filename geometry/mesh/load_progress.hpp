#pragma once
// A progress line for a mesh load that takes more than a few seconds (a 2 M-triangle mesh took
// 85 s without a word): a watcher thread names the stage in progress every few seconds, and each
// stage that starts after the delay is named too. SPH_PROGRESS_AFTER_S sets the delay (default 3 s).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>

#include <fmt/format.h>

namespace sph::mesh {

class LoadProgress {
 public:
  explicit LoadProgress(std::string what) : what_(std::move(what)), t0_(clock::now()) {
    if (const char* e = std::getenv("SPH_PROGRESS_AFTER_S")) after_ = std::atof(e);
    watcher_ = std::thread([this] { watch(); });
  }
  ~LoadProgress() {
    {
      std::lock_guard<std::mutex> l(m_);
      done_ = true;
    }
    cv_.notify_all();
    watcher_.join();
    if (said_) say(fmt::format("done in {:.1f} s", elapsed()));
  }
  void stage(const std::string& s) {
    std::lock_guard<std::mutex> l(m_);
    stage_ = s;
    if (elapsed() >= after_) say_locked(s + "...");
  }

 private:
  using clock = std::chrono::steady_clock;
  double elapsed() const { return std::chrono::duration<double>(clock::now() - t0_).count(); }
  void say_locked(const std::string& s) {
    std::cerr << fmt::format("sphgeom: mesh {}: {} ({:.0f} s)\n", what_, s, elapsed()) << std::flush;
    said_ = true;
  }
  void say(const std::string& s) {
    std::lock_guard<std::mutex> l(m_);
    say_locked(s);
  }
  void watch() {
    std::unique_lock<std::mutex> l(m_);
    auto next = t0_ + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(after_));
    while (!cv_.wait_until(l, next, [this] { return done_; })) {
      say_locked(stage_ + ", still working");
      next = clock::now() + std::chrono::seconds(10);
    }
  }
  std::string what_, stage_ = "reading";
  clock::time_point t0_;
  double after_ = 3.0;
  bool done_ = false, said_ = false;
  std::mutex m_;
  std::condition_variable cv_;
  std::thread watcher_;
};

}  // namespace sph::mesh
