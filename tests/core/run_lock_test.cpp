// The lock on an output folder (io/run_lock.hpp, issue 20): a second holder is refused with
// the first one's pid, the lock goes with its holder (also on SIGKILL), and a symlink planted
// as the lock file is not followed.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "io/output_error.hpp"
#include "io/run_lock.hpp"
#include "params/input_error.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("sph_run_lock_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string refusal(const fs::path& dir) {
  try {
    sph::RunLock second(dir.string());
  } catch (const sph::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RunLock, SecondHolderIsRefusedWithThePidAndGetsItAfterRelease) {
  const fs::path dir = scratch("release");
  {
    auto first = std::make_unique<sph::RunLock>(dir.string());
    const std::string e = refusal(dir);
    EXPECT_NE(e.find("pid " + std::to_string(::getpid())), std::string::npos) << e;
    EXPECT_NE(e.find(dir.string()), std::string::npos) << e;
    first.reset();
    EXPECT_EQ(refusal(dir), "");  // released with its holder
  }
  fs::remove_all(dir);
}

TEST(RunLock, GoesWithAProcessKilledBySigkill) {
  const fs::path dir = scratch("kill");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    sph::RunLock lock(dir.string());
    const char c = 'x';
    (void)!::write(ready[1], &c, 1);
    for (;;) ::pause();
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  const std::string e = refusal(dir);
  EXPECT_NE(e.find("pid " + std::to_string(child)), std::string::npos) << e;
  ::kill(child, SIGKILL);
  int st = 0;
  ::waitpid(child, &st, 0);
  EXPECT_EQ(refusal(dir), "");  // no stale lock
  ::close(ready[0]);
  ::close(ready[1]);
  fs::remove_all(dir);
}

TEST(RunLock, DoesNotFollowAPlantedSymlink) {
  const fs::path dir = scratch("symlink");
  const fs::path target = dir / "elsewhere.txt";
  std::ofstream(target) << "precious\n";
  fs::create_directories(dir / "run");
  fs::create_symlink(target, dir / "run" / sph::RunLock::file_name());
  EXPECT_THROW(sph::RunLock((dir / "run").string()), sph::OutputError);
  std::ifstream in(target);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "precious");
  fs::remove_all(dir);
}
