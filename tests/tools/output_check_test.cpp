// No half-written output, and output size against the disk (issue 9), with the real tools:
// sphpost refuses a truncated or inconsistent output (a frame that is not HDF5 or has arrays of
// different lengths, frames out of time order, a CSV series with a cut-off last line or with
// time going back) naming the file, exit status 1, no output file; frames with a subset of
// fields (output.fields) are read where they can be and refused with the missing field named
// where not; sphrun states its output size and refuses to start, writing nothing, when the
// disk cannot hold it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/frame.hpp"
#include "tiny_tank.hpp"
#include "tool_runner.hpp"

namespace fs = std::filesystem;
using sph::test::run_tool;
using sph::test::slurp;

namespace {

const std::string& kTank = sph::test::kTinyTank;

class OutputCheck : public ::testing::Test {
 protected:
  fs::path tmp;
  void SetUp() override {
    tmp = fs::temp_directory_path() /
          ("sph_output_check_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(tmp);
    fs::create_directories(tmp);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(tmp, ec);
  }
  // A run of the tiny tank in tmp/NAME with extra --set options.
  std::string tank_run(const std::string& name, const std::vector<std::string>& sets = {}) {
    if (!fs::exists(tmp / "tiny.h5")) {
      std::ofstream(tmp / "tiny.toml") << kTank;
      const auto g = run_tool("sphgeom", {(tmp / "tiny.toml").string(), "-o", (tmp / "tiny.h5").string()}, tmp);
      EXPECT_EQ(g.code, 0) << g.err;
    }
    std::vector<std::string> a{(tmp / "tiny.h5").string(), "-o", (tmp / name).string(), "-q"};
    for (const auto& s : sets) a.insert(a.end(), {"--set", s});
    const auto r = run_tool("sphrun", a, tmp);
    EXPECT_EQ(r.code, 0) << r.err;
    return (tmp / name).string();
  }
  // Refused: exit status 1, every `expect` in the message, `out` not written.
  void expect_refused(const sph::test::ToolResult& r, const std::vector<std::string>& expect,
                      const fs::path& out = {}) {
    EXPECT_EQ(r.code, 1) << r.err;
    for (const auto& e : expect) EXPECT_NE(r.err.find(e), std::string::npos) << "expected '" << e << "' in:\n" << r.err;
    if (!out.empty()) {
      EXPECT_FALSE(fs::exists(out)) << out;
      EXPECT_FALSE(fs::exists(out.string() + ".tmp")) << out;
    }
  }
};

TEST_F(OutputCheck, GoodRunPassesCheck) {
  const std::string run = tank_run("run");
  const auto r = run_tool("sphpost", {"check", run}, tmp);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("frames: 5 from t = 0.000000 to 0.020000 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("monitors/gauge.csv: 5 rows"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("is complete and consistent"), std::string::npos) << r.out;
}

TEST_F(OutputCheck, CutOffCsvRowIsRefused) {
  const std::string run = tank_run("run");
  std::ofstream(fs::path(run) / "monitors" / "gauge.csv", std::ios::app) << "0.025,0.1";
  expect_refused(run_tool("sphpost", {"monitors", run}, tmp),
                 {"monitors/gauge.csv:7: the last line is incomplete", "--restart"});
  expect_refused(run_tool("sphpost", {"check", run}, tmp), {"gauge.csv:7: the last line is incomplete"});
}

TEST_F(OutputCheck, TimeGoingBackInCsvIsRefused) {
  const std::string run = tank_run("run");
  std::ofstream(fs::path(run) / "energy.csv", std::ios::app) << "0.010000,1,2,3,4,5\n";  // a duplicate of t = 0.01
  expect_refused(run_tool("sphpost", {"check", run}, tmp), {"energy.csv:7: time goes back from 0.02 to 0.01 s"});
}

TEST_F(OutputCheck, CutOffBodiesCsvIsRefusedByBlock) {
  const fs::path run = tmp / "run";
  fs::create_directories(run);
  std::ofstream(run / "bodies.csv") << "time_s,body,pos_x,pos_y,vel_x,vel_y,force_x,force_y,stopped\n"
                                       "0.000000,block,0,0.21,0,0,0,0,0\n0.001000,block,0,0.2";
  const fs::path out = tmp / "block.csv";
  expect_refused(run_tool("sphpost", {"block", run.string(), "-o", out.string()}, tmp),
                 {"bodies.csv:3: the last line is incomplete"}, out);
}

TEST_F(OutputCheck, TruncatedFrameIsRefused) {
  const std::string run = tank_run("run");
  const fs::path bad = fs::path(run) / "frames" / "frame_000002.h5";
  fs::resize_file(bad, fs::file_size(bad) / 2);
  const fs::path out = tmp / "front.csv";
  expect_refused(run_tool("sphpost", {"front", run, "-o", out.string()}, tmp), {"frame_000002.h5"}, out);
  expect_refused(run_tool("sphpost", {"check", run}, tmp), {"frame_000002.h5"});
}

TEST_F(OutputCheck, NotHdf5FrameIsRefused) {
  const std::string run = tank_run("run");
  std::ofstream(fs::path(run) / "frames" / "frame_000003.h5", std::ios::trunc) << "cut";
  expect_refused(run_tool("sphpost", {"check", run}, tmp), {"frame_000003.h5: not a readable HDF5 file"});
}

TEST_F(OutputCheck, MismatchedArraysAreRefused) {
  sph::Frame f;
  f.dim = 2;
  f.x = {0, 0, 1, 1};
  f.v = {0, 0, 1, 1};
  f.rho = {1000, 1000};
  f.p = {0};  // one pressure short
  f.m = {1, 1};
  f.id = {0, 1};
  f.kind = {0, 0};
  f.tag = {-1, -1};
  const fs::path frames = tmp / "run" / "frames";
  fs::create_directories(frames);
  sph::write_frame((frames / "frame_000000.h5").string(), f);
  const fs::path out = tmp / "frame.csv";
  expect_refused(run_tool("sphpost", {"csv", (frames / "frame_000000.h5").string(), "-o", out.string()}, tmp),
                 {"frame_000000.h5: inconsistent frame (array lengths differ)"}, out);
  expect_refused(run_tool("sphpost", {"front", (tmp / "run").string(), "-o", out.string()}, tmp),
                 {"frame_000000.h5: inconsistent frame"}, out);
}

TEST_F(OutputCheck, FramesOutOfTimeOrderAreRefused) {
  const std::string run = tank_run("run");
  const fs::path frames = fs::path(run) / "frames";
  fs::copy_file(frames / "frame_000001.h5", frames / "frame_000004.h5", fs::copy_options::overwrite_existing);
  const fs::path out = tmp / "front.csv";
  expect_refused(run_tool("sphpost", {"front", run, "-o", out.string()}, tmp),
                 {"frame_000004.h5: time 0.005 s is not after the 0.015 s of frame_000003.h5"}, out);
}

// output.fields = ["x"]: frames hold x, id, kind only; front, csv and vtk read them, surface
// and wave say which fields are missing.
TEST_F(OutputCheck, SubsetOfFieldsReadWhereItCanBe) {
  const std::string run = tank_run("run", {"output.fields=[\"x\"]"});
  const std::string f0 = (fs::path(run) / "frames" / "frame_000000.h5").string();
  const sph::Frame f = sph::read_frame(f0);
  EXPECT_EQ(f.fields, (std::vector<std::string>{"x", "id", "kind"}));
  auto r = run_tool("sphpost", {"front", run, "-o", (tmp / "front.csv").string(), "--width", "0.2"}, tmp);
  EXPECT_EQ(r.code, 0) << r.err;
  r = run_tool("sphpost", {"csv", f0, "-o", (tmp / "f.csv").string()}, tmp);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(tmp / "f.csv").substr(0, 13), "id,kind,x,y\n0");
  r = run_tool("sphpost", {"check", run}, tmp);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("(fields x,id,kind)"), std::string::npos) << r.out;
#ifdef SPH_HAVE_VTK
  r = run_tool("sphpost", {"vtk", run, "-o", (tmp / "vtk").string()}, tmp);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(tmp / "vtk" / "series.pvd"));
#endif
  const fs::path out = tmp / "surface.csv";
  expect_refused(run_tool("sphpost", {"surface", f0, "-o", out.string()}, tmp),
                 {"frame_000000.h5: the frame has no rho, mass (it holds x, id, kind)", "output.fields"}, out);
  expect_refused(run_tool("sphpost", {"wave", run, "-o", out.string()}, tmp), {"the frame has no rho, mass"}, out);
}

// The size of the output is stated in run.log; a run whose output cannot fit is refused
// before anything is written: 1e10 frames do not fit on any disk.
TEST_F(OutputCheck, OutputSizeStatedAndTooLargeRunRefused) {
  const std::string run = tank_run("run");
  const std::string log = slurp(fs::path(run) / "run.log");
  EXPECT_NE(log.find("output: about "), std::string::npos) << log;
  EXPECT_NE(log.find("5 frames x"), std::string::npos) << log;
  EXPECT_NE(log.find(" free in "), std::string::npos) << log;
  const fs::path big = tmp / "big";
  const auto r = run_tool("sphrun", {(tmp / "tiny.h5").string(), "-o", big.string(), "--set", "time.end=1e5", "--set",
                                     "output.interval=1e-5"}, tmp);
  EXPECT_EQ(r.code, 2) << r.err;
  for (const char* e : {"big: not enough disk space: the run would write about", "10000000001 frames x",
                        "is free in", "output.interval, output.fields"})
    EXPECT_NE(r.err.find(e), std::string::npos) << "expected '" << e << "' in:\n" << r.err;
  EXPECT_FALSE(fs::exists(big));
}

}  // namespace
