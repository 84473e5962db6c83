// A fixed time step 1.5 times the stability limit (stability_limit.hpp), through the real
// sphgeom and sphrun on the falling-block case at h = 0.02 m: sphrun must stop with exit 4 and
// say on stderr and in run.log that the time step is the cause, and keep no frame of garbage:
// every frame it wrote holds what a stable run has at that time.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/frame.hpp"
#include "io/frame_list.hpp"
#include "solver/stability_limit.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kBin = std::string(SPH_BINARY_DIR) + "/tools/";
const std::string kCase = std::string(SPH_SOURCE_DIR) + "/pipelines/solitary/solitary.toml";

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Runs a shell command; its exit status (128 + signal when killed).
int sh(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
}

struct Blowup {
  int code = -1;
  std::string err, log;
  std::vector<std::string> frames;
};

// sphgeom + sphrun with a fixed dt of `factor` times the limit (0: adaptive) to time.end = end;
// extra sphgeom --set arguments.
Blowup run_at(double factor, const std::string& dir, const std::string& geom_sets, double end = 1.0) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const double dt = factor * sph::kCourantLimit * 0.02 / 20.0;
  EXPECT_EQ(sh(kBin + "sphgeom " + kCase + " -o " + dir + "/case.h5 --set resolution.h=0.02 " + geom_sets + " > " +
               dir + "/geom.txt"), 0);
  Blowup b;
  b.code = sh("OMP_NUM_THREADS=1 timeout 120 " + kBin + "sphrun " + dir + "/case.h5 -o " + dir + "/run -q --set " +
              "time.end=" + std::to_string(end) + " --set time.dt=" + std::to_string(dt) + " 2> " + dir + "/stderr");
  b.err = slurp(dir + "/stderr");
  b.log = slurp(dir + "/run/run.log");
  if (fs::is_directory(dir + "/run/frames")) b.frames = sph::list_frames(dir + "/run");
  return b;
}

void expect_time_step_named(const Blowup& b) {
  ASSERT_EQ(b.code, 4) << b.err;
  EXPECT_EQ(b.code, 4) << b.err;
  EXPECT_NE(b.err.find("sphrun: error: numerical blow-up"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("cause: the fixed time step time.dt"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("times the stability limit"), std::string::npos) << b.err;
  EXPECT_NE(b.log.find("warning: time.dt"), std::string::npos) << b.log;  // said before the run, too
  EXPECT_NE(b.log.find("cause: the fixed time step time.dt"), std::string::npos) << b.log;
}

}  // namespace

// With the damping phase: the blow-up comes in it, before any frame.
TEST(FixedStep, AboveLimitStopsInTheDampingPhase) {
  const auto b = run_at(1.5, ::testing::TempDir() + "sph_dt15_damped", "");
  expect_time_step_named(b);
  EXPECT_NE(b.err.find("during the damping phase"), std::string::npos) << b.err;
  EXPECT_TRUE(b.frames.empty());
  std::printf("%s", b.err.c_str());
}

// Without it (hydrostatic start): the blow-up comes in the main phase; every frame written before
// the stop holds the state a stable run (adaptive step) has at that time: its largest density
// deviation within 20 % (or 0.005) of the stable run's.
void expect_stop_before_garbage_frames(const std::string& scheme) {
  const std::string hydro = "--set damping.enabled=false --set physics.initial_density=\\\"hydrostatic\\\" "
                            "--set time.scheme=\\\"" + scheme + "\\\"";
  const auto b = run_at(1.5, ::testing::TempDir() + "sph_dt15_hydro_" + scheme, hydro);
  expect_time_step_named(b);
  const auto ref = run_at(0.0, ::testing::TempDir() + "sph_dt0_hydro_" + scheme, hydro, 0.3);  // time.dt = 0: adaptive
  ASSERT_EQ(ref.code, 0) << ref.err;
  ASSERT_FALSE(b.frames.empty());
  ASSERT_LT(b.frames.size(), ref.frames.size());
  auto deviation = [](const std::string& f) {
    const sph::Frame fr = sph::read_frame(f);
    double dev = 0;
    for (std::size_t i = 0; i < fr.size(); ++i)
      if (fr.kind[i] == 0) dev = std::max(dev, std::abs(fr.rho[i] / 1000.0 - 1.0));
    return dev;
  };
  for (std::size_t k = 0; k < b.frames.size(); ++k) {
    const double dev = deviation(b.frames[k]), dev_ref = deviation(ref.frames[k]);
    std::printf("frame %zu: largest |rho/rho0 - 1| %.4f, stable run %.4f\n", k, dev, dev_ref);
    EXPECT_LT(dev, std::max(1.2 * dev_ref, dev_ref + 0.005)) << b.frames[k];
  }
  std::printf("%zu frames before the stop\n%s", b.frames.size(), b.err.c_str());
}
TEST(FixedStep, AboveLimitStopsBeforeGarbageFrames) { expect_stop_before_garbage_frames("leapfrog"); }
// The Verlet scheme (its guard allows verlet_steps more steps of growth: stability_guard.hpp).
TEST(FixedStep, AboveLimitStopsBeforeGarbageFramesVerlet) { expect_stop_before_garbage_frames("verlet"); }
