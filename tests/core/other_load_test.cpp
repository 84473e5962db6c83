// Other processes' load (solver/other_load.hpp): a child process spinning for 0.6 s counts, and an
// interval too short to measure tells nothing. (That this process's own spinning does not count
// is printed, not asserted: the tests that ctest runs beside it load the machine too.)
#include <gtest/gtest.h>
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
  sph::OtherLoad load;
  EXPECT_LT(load.others_since_last(), 0.0);  // at once: too short an interval
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    spin(0.6);
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  const double with_child = load.others_since_last();
  std::printf("a child spinning 0.6 s: others' load %.2f cores\n", with_child);
  EXPECT_GT(with_child, 0.3);
  spin(0.6);  // this process itself
  const double self_only = load.others_since_last();
  std::printf("this process spinning 0.6 s: others' load %.2f cores (other tests may run beside it)\n", self_only);
  const int cores = 2;
  const int u = load.usable_cores(cores);
  EXPECT_GE(u, 1);
  EXPECT_LE(u, cores);
}
