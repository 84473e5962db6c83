// Other processes' load (solver/other_load.hpp): a child process spinning for 0.6 s counts, and an
// interval too short to measure tells nothing. (That this process's own spinning does not count
// is printed, not asserted: the tests that ctest runs beside it load the machine too.)
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>

#include "solver/other_load.hpp"

namespace {

void spin(double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  volatile double x = 0;
  while (std::chrono::steady_clock::now() < end) x = x + 1.0;
}

}  // namespace

TEST(OtherLoad, CountsAnotherProcess) {
  // niced processes' time is left out by design (solver/other_load.hpp), and a child of a niced test is niced
  if (getpriority(PRIO_PROCESS, 0) > 0) GTEST_SKIP() << "run under nice: the child's load would not count";
  sph::OtherLoad load;
  EXPECT_LT(load.others_since_last(), 0.0);  // at once: too short an interval
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    spin(0.6);
    _exit(0);
  }
  int status = 0;
  rusage ru{};
  wait4(child, &status, 0, &ru);
  const double with_child = load.others_since_last();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // the cores the child had (beside other tests it may have had less than one)
  const double child_cores = (ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec)) / wall;
  std::printf("a child spinning 0.6 s, on %.2f cores: others' load %.2f cores\n", child_cores, with_child);
  EXPECT_GT(child_cores, 0.05) << "the child did not run";
  EXPECT_GT(with_child, 0.7 * child_cores);
  spin(0.6);  // this process itself
  const double self_only = load.others_since_last();
  std::printf("this process spinning 0.6 s: others' load %.2f cores (other tests may run beside it)\n", self_only);
  const int cores = 2;
  const int u = load.usable_cores(cores);
  EXPECT_GE(u, 1);
  EXPECT_LE(u, cores);
}
