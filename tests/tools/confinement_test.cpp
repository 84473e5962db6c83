// Outputs confined to their folder and no silent data loss (issue 20), with the real tools:
// names from a case file that would reach outside RUN (or repeat) are refused by sphgeom; no
// -o may name the tool's input, a special file or a file or folder of another kind; sphrun does
// not write through a symlink planted in its folder; a second sphrun into a folder in use is
// refused naming the first one's pid; output-path errors exit 2 with the reason.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "tiny_tank.hpp"
#include "tool_runner.hpp"

namespace fs = std::filesystem;
using sph::test::run_tool;
using sph::test::slurp;
using sph::test::ToolResult;

namespace {

// The tiny 2D tank of output_check_test.cpp (5 frames); "@MONITORS@" takes [[monitor]] entries.
const std::string& kTank = sph::test::kTinyTankWater;

std::string gauge(const std::string& name) {
  return "[[monitor]]\nname = \"" + name + "\"\ntype = \"gauge\"\npoint = [0.1, 0]\n";
}

class Confinement : public ::testing::Test {
 protected:
  fs::path tmp;
  void SetUp() override {
    tmp = fs::temp_directory_path() / ("sph_confine_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(tmp);
    fs::create_directories(tmp);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(tmp, ec);
  }
  // tmp/NAME.toml with `extra` after the tank, built to tmp/NAME.h5
  ToolResult geom(const std::string& name, const std::string& extra) {
    std::ofstream(tmp / (name + ".toml")) << kTank << extra;
    return run_tool("sphgeom", {(tmp / (name + ".toml")).string(), "-o", (tmp / (name + ".h5")).string()}, tmp);
  }
  std::string case_h5() {
    if (!fs::exists(tmp / "tank.h5")) {
      EXPECT_EQ(geom("tank", gauge("gauge")).code, 0);
    }
    return (tmp / "tank.h5").string();
  }
  ToolResult run(const fs::path& out, const std::vector<std::string>& more = {}) {
    std::vector<std::string> a{case_h5(), "-o", out.string(), "-q"};
    a.insert(a.end(), more.begin(), more.end());
    return run_tool("sphrun", a, tmp);
  }
  static void expect_in(const ToolResult& r, const std::vector<std::string>& parts) {
    for (const auto& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << "expected '" << p << "' in:\n" << r.err;
    EXPECT_EQ(r.err.find("Success"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  }
};

TEST_F(Confinement, MonitorNameCannotReachOutsideTheRun) {
  for (const char* bad : {"../energy", "../../../../../tmp/sph_confine_escape", "/tmp/abs", "a,b", "x\\ny"}) {
    const auto r = geom("bad", gauge(bad));
    EXPECT_EQ(r.code, 1) << bad << "\n" << r.err;
    expect_in(r, {"bad.toml:28", "[monitor] name", "A-Z a-z 0-9"});
    EXPECT_FALSE(fs::exists(tmp / "bad.h5")) << bad;
  }
  EXPECT_FALSE(fs::exists("/tmp/sph_confine_escape.csv"));
}

TEST_F(Confinement, TwoMonitorsOrBodiesWithOneNameAreRefused) {
  auto r = geom("twice", gauge("g") + gauge("g"));
  EXPECT_EQ(r.code, 1) << r.err;
  expect_in(r, {"twice.toml:32", "twice.toml:28", "[monitor] name = \"g\"", "unique"});
  EXPECT_FALSE(fs::exists(tmp / "twice.h5"));
  const std::string body = "[[body]]\nmin = [0.05, 0.15]\nmax = [0.1, 0.2]\nmass = 1\n";
  r = geom("bodies", body + body);
  EXPECT_EQ(r.code, 1) << r.err;
  expect_in(r, {"bodies.toml", "[body] tag = \"body\"", "unique"});
}

TEST_F(Confinement, SphgeomOutputIsNeverItsInputASpecialFileOrAForeignFile) {
  std::ofstream(tmp / "tank.toml") << kTank;
  const std::string toml = (tmp / "tank.toml").string(), text = slurp(toml);
  auto r = run_tool("sphgeom", {toml, "-o", toml}, tmp);
  EXPECT_EQ(r.code, 2) << r.err;
  expect_in(r, {"tank.toml", "input"});
  EXPECT_EQ(slurp(toml), text);
  std::ofstream(tmp / "notes.txt") << "my notes\n";
  r = run_tool("sphgeom", {toml, "-o", (tmp / "notes.txt").string()}, tmp);
  EXPECT_EQ(r.code, 2) << r.err;
  expect_in(r, {"notes.txt", "not an HDF5 file"});
  EXPECT_EQ(slurp(tmp / "notes.txt"), "my notes\n");
  ASSERT_EQ(::mkfifo((tmp / "pipe").c_str(), 0644), 0);
  r = run_tool("sphgeom", {toml, "-o", (tmp / "pipe").string()}, tmp);
  EXPECT_EQ(r.code, 2) << r.err;
  expect_in(r, {"pipe", "named pipe"});
  EXPECT_EQ(fs::status(tmp / "pipe").type(), fs::file_type::fifo);
  r = run_tool("sphgeom", {toml, "-o", tmp.string()}, tmp);
  EXPECT_EQ(r.code, 2) << r.err;
  expect_in(r, {"a folder"});
  // an earlier case file is ours: replaced
  EXPECT_EQ(run_tool("sphgeom", {toml, "-o", (tmp / "a.h5").string()}, tmp).code, 0);
  EXPECT_EQ(run_tool("sphgeom", {toml, "-o", (tmp / "a.h5").string()}, tmp).code, 0);
}

TEST_F(Confinement, SphrunOutputIsNeverItsCaseFileASpecialFileOrAForeignFolder) {
  const std::string h5 = case_h5();
  const auto size = fs::file_size(h5);
  auto r = run_tool("sphrun", {h5, "-o", h5, "-q"}, tmp);
  EXPECT_EQ(r.code, 2) << r.err;
  expect_in(r, {"tank.h5", "not a folder"});
  EXPECT_EQ(fs::file_size(h5), size);
  r = run_tool("sphrun", {h5, "-o", "/dev/null", "-q"}, tmp);
  EXPECT_EQ(r.code, 2) << r.err;
  expect_in(r, {"/dev/null", "character device"});
  fs::create_directories(tmp / "thesis" / "monitors");
  std::ofstream(tmp / "thesis" / "thesis.tex") << "\\documentclass{article}\n";
  std::ofstream(tmp / "thesis" / "monitors" / "data.csv") << "a,b\n1,2\n";
  r = run(tmp / "thesis");
  EXPECT_EQ(r.code, 2) << r.err;
  expect_in(r, {"thesis", "no sphrun output"});
  EXPECT_TRUE(fs::exists(tmp / "thesis" / "monitors" / "data.csv"));
  EXPECT_FALSE(fs::exists(tmp / "thesis" / "run.log"));
  // nor the folder of its case file, which holds other files
  r = run(tmp);
  EXPECT_EQ(r.code, 2) << r.err;
  expect_in(r, {"no sphrun output"});
  EXPECT_FALSE(fs::exists(tmp / "run.log"));
  // a folder of an earlier run is ours: run again into it
  EXPECT_EQ(run(tmp / "run").code, 0);
  EXPECT_EQ(run(tmp / "run").code, 0);
}

TEST_F(Confinement, SphpostOutputIsNeverItsInputOrAForeignFile) {
  ASSERT_EQ(run(tmp / "run").code, 0);
  const fs::path frame = tmp / "run" / "frames" / "frame_000001.h5";
  const auto size = fs::file_size(frame);
  auto r = run_tool("sphpost", {"csv", frame.string(), "-o", frame.string()}, tmp);
  EXPECT_EQ(r.code, 2) << r.err;
  expect_in(r, {"frame_000001.h5", "input"});
  EXPECT_EQ(fs::file_size(frame), size);
  const std::string energy = slurp(tmp / "run" / "energy.csv");
  r = run_tool("sphpost", {"front", (tmp / "run").string(), "-o", (tmp / "run" / "energy.csv").string()}, tmp);
  EXPECT_EQ(r.code, 2) << r.err;
  expect_in(r, {"energy.csv", "input"});
  EXPECT_EQ(slurp(tmp / "run" / "energy.csv"), energy);
  fs::copy_file(frame, tmp / "other.h5");  // binary: not a CSV of ours
  r = run_tool("sphpost", {"csv", frame.string(), "-o", (tmp / "other.h5").string()}, tmp);
  EXPECT_EQ(r.code, 2) << r.err;
  expect_in(r, {"other.h5", "not a text (CSV) file"});
  EXPECT_EQ(fs::file_size(tmp / "other.h5"), size);
  ASSERT_EQ(::mkfifo((tmp / "pipe").c_str(), 0644), 0);
  r = run_tool("sphpost", {"csv", frame.string(), "-o", (tmp / "pipe").string()}, tmp);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(fs::status(tmp / "pipe").type(), fs::file_type::fifo);
  // a CSV of an earlier call is replaced
  EXPECT_EQ(run_tool("sphpost", {"csv", frame.string(), "-o", (tmp / "f.csv").string()}, tmp).code, 0);
  EXPECT_EQ(run_tool("sphpost", {"csv", frame.string(), "-o", (tmp / "f.csv").string()}, tmp).code, 0);
}

TEST_F(Confinement, SphrunDoesNotWriteThroughASymlinkInItsFolder) {
  ASSERT_EQ(run(tmp / "run").code, 0);
  std::ofstream(tmp / "victim.txt") << "precious\n";
  for (const char* f : {"run.log", "energy.csv", "perf.csv"}) {
    fs::remove(tmp / "run" / f);
    fs::create_symlink(tmp / "victim.txt", tmp / "run" / f);
    const auto r = run(tmp / "run");
    EXPECT_EQ(r.code, 2) << f << "\n" << r.err;
    expect_in(r, {f, "symbolic link"});
    EXPECT_EQ(slurp(tmp / "victim.txt"), "precious\n") << f;
    fs::remove(tmp / "run" / f);
  }
}

// A refused output folder (here an earlier run's, with checkpoints, and a symlink planted as
// run.log): nothing was written, so the stop message must not say "the checkpoints ... are
// kept: free space, then go on with --restart" (it did: those were the earlier run's)
TEST_F(Confinement, RefusedFolderDoesNotClaimCheckpointsKept) {
  ASSERT_EQ(run(tmp / "run", {"--set", "checkpoint.every_steps=5"}).code, 0);
  ASSERT_FALSE(fs::is_empty(tmp / "run" / "checkpoints"));
  std::ofstream(tmp / "victim.txt") << "precious\n";
  fs::remove(tmp / "run" / "run.log");
  fs::create_symlink(tmp / "victim.txt", tmp / "run" / "run.log");
  const auto r = run(tmp / "run", {"--set", "checkpoint.every_steps=5"});
  EXPECT_EQ(r.code, 2) << r.err;
  expect_in(r, {"run.log", "symbolic link"});
  EXPECT_EQ(r.err.find("are kept"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("free space"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(tmp / "victim.txt"), "precious\n");
}

#ifdef SPH_HAVE_VTK
// sphpost vtk: VTK opened its file (NAME.vtu.tmp) itself and followed a symlink planted there,
// as did series.pvd.tmp; now a link at a .tmp name is refused and one at the final name replaced
TEST_F(Confinement, SphpostVtkDoesNotWriteThroughASymlinkInItsFolder) {
  ASSERT_EQ(run(tmp / "run").code, 0);
  const std::vector<std::string> vtk{"vtk", (tmp / "run").string(), "-o", (tmp / "vtk").string()};
  ASSERT_EQ(run_tool("sphpost", vtk, tmp).code, 0);
  std::ofstream(tmp / "victim.txt") << "precious\n";
  for (const char* f : {"frame_000000.vtu.tmp", "series.pvd.tmp"}) {
    fs::create_symlink(tmp / "victim.txt", tmp / "vtk" / f);
    const auto r = run_tool("sphpost", vtk, tmp);
    EXPECT_EQ(r.code, 2) << f << "\n" << r.err;
    expect_in(r, {f, "symbolic link"});
    EXPECT_EQ(slurp(tmp / "victim.txt"), "precious\n") << f;
    fs::remove(tmp / "vtk" / f);
  }
  for (const char* f : {"frame_000000.vtu", "series.pvd"}) {
    fs::remove(tmp / "vtk" / f);
    fs::create_symlink(tmp / "victim.txt", tmp / "vtk" / f);
    const auto r = run_tool("sphpost", vtk, tmp);
    EXPECT_EQ(r.code, 0) << f << "\n" << r.err;
    EXPECT_EQ(slurp(tmp / "victim.txt"), "precious\n") << f;
    EXPECT_EQ(fs::symlink_status(tmp / "vtk" / f).type(), fs::file_type::regular) << f;
  }
}
#endif

#ifdef SPH_HAVE_VTK
// sphpost isosurface: the same for its VTP files (VTK had opened NAME.vtp.tmp itself)
TEST_F(Confinement, SphpostIsosurfaceDoesNotWriteThroughASymlinkInItsFolder) {
  ASSERT_EQ(run(tmp / "run").code, 0);
  const std::vector<std::string> iso{"isosurface", (tmp / "run").string(), "-o", (tmp / "iso").string()};
  const auto first = run_tool("sphpost", iso, tmp);
  ASSERT_EQ(first.code, 0) << first.err;
  std::ofstream(tmp / "victim.txt") << "precious\n";
  fs::create_symlink(tmp / "victim.txt", tmp / "iso" / "frame_000000.vtp.tmp");
  const auto r = run_tool("sphpost", iso, tmp);
  EXPECT_EQ(r.code, 2) << r.err;
  expect_in(r, {"frame_000000.vtp.tmp", "symbolic link"});
  EXPECT_EQ(slurp(tmp / "victim.txt"), "precious\n");
  fs::remove(tmp / "iso" / "frame_000000.vtp.tmp");
  fs::remove(tmp / "iso" / "frame_000000.vtp");
  fs::create_symlink(tmp / "victim.txt", tmp / "iso" / "frame_000000.vtp");
  EXPECT_EQ(run_tool("sphpost", iso, tmp).code, 0);
  EXPECT_EQ(slurp(tmp / "victim.txt"), "precious\n");
  EXPECT_EQ(fs::symlink_status(tmp / "iso" / "frame_000000.vtp").type(), fs::file_type::regular);
}
#endif

TEST_F(Confinement, SecondRunIntoAFolderInUseIsRefusedWithThePid) {
  const std::string h5 = case_h5();
  const fs::path out = tmp / "run";
  // a long run (killed below): an output every simulated second
  const pid_t first = sph::test::spawn_tool(
      "sphrun", {h5, "-o", out.string(), "-q", "--set", "time.end=1000", "--set", "output.interval=1"},
      (tmp / "first.out").string(), (tmp / "first.err").string());
  ASSERT_GT(first, 0);
  for (int k = 0; k < 1000 && !(fs::exists(out / "run.log") && fs::file_size(out / "run.log") > 0); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(out / "run.log")) << slurp(tmp / "first.err");
  const auto log = slurp(out / "run.log");
  const auto second = run(out);
  EXPECT_TRUE(second.code == 1 || second.code == 2) << second.code << "\n" << second.err;
  expect_in(second, {"in use", "pid " + std::to_string(first)});
  EXPECT_EQ(slurp(out / "run.log").substr(0, log.size()), log);  // the first run's log not replaced
  int st = 0;
  EXPECT_EQ(waitpid(first, &st, WNOHANG), 0) << "the first run ended early:\n" << slurp(tmp / "first.err");
  ::kill(first, SIGKILL);
  ::waitpid(first, &st, 0);
  // the lock went with the killed process
  EXPECT_EQ(run(out).code, 0);
}

// run `tool args`, expecting exit 2 and the reason, for an output under a regular file
TEST_F(Confinement, OutputPathErrorsExitTwoWithTheReason) {
  std::ofstream(tmp / "file") << "x\n";
  const fs::path under = tmp / "file" / "sub";
  auto r = run(under);
  EXPECT_EQ(r.code, 2) << r.err;
  expect_in(r, {"file/sub", "Not a directory"});
  std::ofstream(tmp / "tank.toml") << kTank;
  r = run_tool("sphgeom", {(tmp / "tank.toml").string(), "-o", (under / "case.h5").string()}, tmp);
  EXPECT_EQ(r.code, 2) << r.err;
  expect_in(r, {"file/sub", "Not a directory"});
  ASSERT_EQ(run(tmp / "run").code, 0);
  r = run_tool("sphpost", {"front", (tmp / "run").string(), "-o", (under / "front.csv").string()}, tmp);
  EXPECT_EQ(r.code, 2) << r.err;
  expect_in(r, {"file/sub/front.csv", "Not a directory"});
}

}  // namespace
