// The thread count of a default run (solver/thread_chooser.hpp), fed with synthetic step times:
// it settles on the faster count, follows a change of the machine's load, ignores the slow
// first step after a switch, and never switches when the count is fixed (-t N).
#include <gtest/gtest.h>

#include <functional>
#include <map>

#include "solver/thread_chooser.hpp"

namespace {

// Runs `steps` steps with step_time(threads, step, steps since the last switch); returns the
// steps taken at each count.
std::map<int, int> drive(sph::ThreadChooser& c, int steps, const std::function<double(int, int, int)>& step_time) {
  std::map<int, int> at;
  int last = c.threads(), since = 0;
  for (int k = 0; k < steps; ++k) {
    const int n = c.threads();
    since = n != last ? 0 : since + 1;
    last = n;
    ++at[n];
    c.step_done(step_time(n, k, since));
  }
  return at;
}

}  // namespace

TEST(ThreadChooser, KeepsOneThreadWhenTwoAreSlower) {
  sph::ThreadChooser c(2, false);
  ASSERT_TRUE(c.adaptive());
  EXPECT_EQ(c.threads(), 2);  // starts on all cores
  // a busy second core: 2 threads at 0.56x the speed of one
  const auto at = drive(c, 2000, [](int n, int, int) { return n == 2 ? 1.0 / 0.56 : 1.0; });
  EXPECT_GT(at.at(1), 0.9 * 2000);
}

TEST(ThreadChooser, KeepsTwoThreadsWhenFaster) {
  sph::ThreadChooser c(2, false);
  const auto at = drive(c, 2000, [](int n, int, int) { return n == 2 ? 0.55 : 1.0; });
  EXPECT_GT(at.at(2), 0.9 * 2000);
}

TEST(ThreadChooser, FollowsALoadThatComesAndGoes) {
  sph::ThreadChooser c(2, false);
  // steps 0-9999 idle machine (2 threads faster), 10000-19999 busy (1 faster), then idle again
  auto busy = [](int k) { return k >= 10000 && k < 20000; };
  std::map<int, int> in_busy, in_idle;
  int first_one = -1;
  for (int k = 0; k < 30000; ++k) {
    const int n = c.threads();
    (busy(k) ? in_busy : in_idle)[n]++;
    if (busy(k) && n == 1 && first_one < 0) first_one = k;
    c.step_done(busy(k) ? (n == 2 ? 1.8 : 1.0) : (n == 2 ? 0.55 : 1.0));
  }
  EXPECT_LE(first_one - 10000, sph::ThreadChooser::kHoldMax + 10);  // it noticed within the longest hold
  EXPECT_GT(in_busy[1], 0.8 * 10000);
  EXPECT_GT(in_idle[2], 0.9 * 20000);
}

TEST(ThreadChooser, TimesTheSlowerCountLessAndLessOften) {
  sph::ThreadChooser c(2, false);
  const auto at = drive(c, 20000, [](int n, int, int) { return n == 2 ? 2.0 : 1.0; });
  // the hold doubles to kHoldMax: the 2-thread probes take well under 1 % of the steps
  EXPECT_LT(at.at(2), 0.01 * 20000);
  EXPECT_GT(c.switches(), 4);  // but it keeps timing them
}

TEST(ThreadChooser, IgnoresTheSlowFirstStepAfterASwitch) {
  sph::ThreadChooser c(2, false);
  // 2 threads faster, but the first two steps after switching to them are 20x slow: the
  // untimed first one and the median of the timed ones leave them out
  const auto at = drive(c, 1000, [](int n, int, int since) { return n == 2 ? (since < 2 ? 11.0 : 0.55) : 1.0; });
  EXPECT_GT(at.at(2), 0.85 * 1000);
}

TEST(ThreadChooser, PicksTheFastestOfSeveral) {
  sph::ThreadChooser c(8, false);
  EXPECT_EQ(c.candidates(), (std::vector<int>{8, 4, 2, 1}));
  const auto at = drive(c, 3000, [](int n, int, int) { return n == 4 ? 0.3 : n == 8 ? 0.5 : 1.0 / n; });
  EXPECT_GT(at.at(4), 0.85 * 3000);
}

TEST(ThreadChooser, NeverSwitchesWhenFixed) {
  for (int n : {1, 2, 3}) {
    sph::ThreadChooser c(n, true);
    EXPECT_FALSE(c.adaptive());
    const auto at = drive(c, 1000, [n](int t, int, int) { return t == n ? 5.0 : 0.1; });  // others "faster"
    EXPECT_EQ(c.threads(), n);
    EXPECT_EQ(at.size(), 1u);
    EXPECT_EQ(c.switches(), 0);
  }
  sph::ThreadChooser one(1, false);  // one core: nothing to choose
  EXPECT_FALSE(one.adaptive());
}

// Beside a busy process (limit_by: other_load.hpp says one core is free) it starts on one thread
// and never times two, though two would be faster here; once the core is free again, the next
// round of timings finds two faster and keeps them.
TEST(ThreadChooser, TimesNoCountAboveTheFreeCores) {
  sph::ThreadChooser c(2, false);
  int free = 1, asked = 0;
  c.limit_by([&] { ++asked; return free; });
  EXPECT_EQ(c.threads(), 1);
  const auto busy = drive(c, 1000, [](int n, int, int) { return n == 2 ? 0.6 : 1.0; });
  EXPECT_EQ(busy.count(2), 0u);
  EXPECT_GT(asked, 2);  // asked again at each round
  free = 2;
  // (the held single thread's hold has grown meanwhile: up to kHoldMax steps before that round)
  const auto idle = drive(c, 4000, [](int n, int, int) { return n == 2 ? 0.6 : 1.0; });
  EXPECT_GT(idle.at(2), 0.8 * 4000);
  const auto later = drive(c, 1000, [](int n, int, int) { return n == 2 ? 0.6 : 1.0; });
  EXPECT_GE(later.at(2), 990);
}
