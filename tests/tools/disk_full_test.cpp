// A disk that fills during a run (issue 20): sphrun writes to a small tmpfs that the test fills
// up once the first frames are out. The run must end with exit 2 and a message naming the file,
// never a signal (a handle of the failed HDF5 file left open made it SIGSEGV at exit), and leave
// a checkpoint-or-nothing: no .tmp file, every frame and checkpoint left complete. Needs root
// (mount); skipped with a message elsewhere.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <chrono>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "io/frame.hpp"
#include "io/hdf5_file.hpp"
#include "tool_runner.hpp"

namespace fs = std::filesystem;
using sph::test::run_tool;

namespace {

// 0.4 m x 0.2 m of water at h = 0.01 m (800 particles), a frame every 5 ms for 2 s and a
// checkpoint every 200 steps: sphrun counts 29 MB at most (uncompressed), which a 40 MiB disk
// holds until the test fills it.
const char* kTank = R"(
[case]
name = "fill"
dim = 2
[resolution]
h = 0.01
[time]
end = 2.0
[output]
interval = 0.005
[damping]
enabled = false
[checkpoint]
every_steps = 200
keep = 2
[domain]
min = [-0.1, -0.1]
max = [0.5, 0.4]
[[wall]]
point = [0, 0]
normal = [0, 1]
[[wall]]
point = [0, 0]
normal = [1, 0]
[[wall]]
point = [0.4, 0]
normal = [-1, 0]
[[fluid]]
min = [0, 0]
max = [0.4, 0.2]
)";

class DiskFull : public ::testing::Test {
 protected:
  fs::path tmp, disk;
  bool mounted = false;
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "sph_disk_full_XXXXXX").string();
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
    tmp = tmpl;
    disk = tmp / "disk";
    fs::create_directories(disk);
    if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a small tmpfs (a disk that fills up)";
    if (::mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=40m") != 0)
      GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << "); the disk-full test needs one";
    mounted = true;
  }
  void TearDown() override {
    if (mounted) ::umount2(disk.c_str(), MNT_DETACH);
    std::error_code ec;
    fs::remove_all(tmp, ec);
  }
};

// Writes zeros to `path` until the disk refuses (ENOSPC), then frees `leave` bytes: the next
// HDF5 file is created and fails while it is written or closed (the path that crashed).
void fill_up(const fs::path& path, std::uintmax_t leave) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::vector<char> block(1 << 16, 0);
  while (std::fwrite(block.data(), 1, block.size(), f) == block.size()) {
  }
  std::fclose(f);
  fs::resize_file(path, fs::file_size(path) - leave);
}

TEST_F(DiskFull, FillingDiskEndsWithExit2AndCompleteFiles) {
  std::ofstream(tmp / "fill.toml") << kTank;
  const auto g = run_tool("sphgeom", {(tmp / "fill.toml").string(), "-o", (tmp / "fill.h5").string()}, tmp);
  ASSERT_EQ(g.code, 0) << g.err;
  const fs::path run = disk / "run";
  const std::string o = (tmp / "run.stdout").string(), e = (tmp / "run.stderr").string();
  const pid_t pid = sph::test::spawn_tool("sphrun", {(tmp / "fill.h5").string(), "-o", run.string(), "-q"}, o, e);
  ASSERT_GT(pid, 0);
  // once the third frame is out, the disk fills up under the run
  int st = 0;
  for (int k = 0; k < 3000 && !fs::exists(run / "frames" / "frame_000002.h5"); ++k) {
    ASSERT_NE(::waitpid(pid, &st, WNOHANG), pid) << "sphrun ended before its third frame:\n" << sph::test::slurp(e);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(fs::exists(run / "frames" / "frame_000002.h5")) << sph::test::slurp(e);
  fill_up(disk / "filler", 160 << 10);
  for (int k = 0; k < 6000 && ::waitpid(pid, &st, WNOHANG) != pid; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (::kill(pid, 0) == 0) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &st, 0);
    FAIL() << "sphrun did not stop on a full disk";
  }
  const int code = sph::test::exit_code(st);
  const std::string err = sph::test::slurp(e);
  EXPECT_EQ(code, 2) << "a full disk must end with exit 2 (128 + n: killed by signal n):\n" << err;
  EXPECT_NE(err.find("sphrun: error: "), std::string::npos) << err;
  EXPECT_NE(err.find(run.string()), std::string::npos) << "the message names the file:\n" << err;
  EXPECT_EQ(err.find("internal error"), std::string::npos) << err;
  // checkpoint-or-nothing: no temporary file left, every frame and checkpoint reads back
  for (const auto& p : fs::recursive_directory_iterator(run)) {
    if (!p.is_regular_file()) continue;
    const std::string name = p.path().filename().string();
    EXPECT_NE(p.path().extension(), ".tmp") << "temporary file left behind: " << p.path();
    if (name.rfind("frame_", 0) == 0) EXPECT_NO_THROW(sph::read_frame(p.path().string())) << p.path();
    if (name.rfind("checkpoint_", 0) == 0) EXPECT_NO_THROW(sph::h5::File::open(p.path().string())) << p.path();
  }
}

}  // namespace
