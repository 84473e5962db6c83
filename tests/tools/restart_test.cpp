// Checkpoint and restart (issue 9) with the real sphrun, on a small 2D case with every feature
// a restart must carry: a falling rigid block, an outflow region and four monitors (force,
// gauge, probe, a gauge with its first-wetting time). A run killed with SIGKILL, or stopped with SIGINT or SIGTERM, and then
// resumed with --restart ends where an uninterrupted run ends: every frame bit for bit (one
// thread, the deterministic mode), energy.csv, bodies.csv and the monitor CSVs byte for byte
// (no gap, no duplicate), frames and CSV rows written after the checkpoint replaced.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/checkpoint_list.hpp"
#include "io/frame.hpp"
#include "io/frame_list.hpp"
#include "params/case_schema.hpp"
#include "params/param_scope.hpp"
#include "tool_runner.hpp"

namespace fs = std::filesystem;
using sph::test::run_tool;
using sph::test::slurp;

namespace {

// 1 m tank, 0.2 m of water, h = 0.02 m (490 fluid particles); a 0.2 m block falls into it at
// the left end; fluid beyond x = 0.9 m leaves by an outflow. About 1700 steps, under a second.
const char* kCase = R"(
[case]
name = "restart_block"
dim = 2
[resolution]
h = 0.02
[time]
end = 0.3
[output]
interval = 0.02
[damping]
min_time = 0.05
max_time = 0.1
[domain]
min = [-0.1, -0.1]
max = [1.2, 0.8]
[[wall]]
point = [0, 0]
normal = [0, 1]
tag = "bottom"
[[wall]]
point = [0, 0]
normal = [1, 0]
tag = "left"
[[fluid]]
min = [0, 0]
max = [1.0, 0.2]
[[body]]
tag = "block"
min = [0.0, 0.2]
max = [0.2, 0.4]
mass = 20.0
width = 0.4
motion = "vertical"
[[outflow]]
min = [0.9, -0.1]
max = [1.2, 0.8]
[[monitor]]
name = "block_force"
type = "force"
tag = "block"
[[monitor]]
name = "gauge"
type = "gauge"
point = [0.5, 0.0]
[[monitor]]
name = "probe"
type = "probe"
point = [0.5, 0.1]
interval = 0.01
[[monitor]]
name = "wet_gauge"
type = "gauge"
point = [0.5, 0.0]
threshold = 0.3
wet_time = true
)";

// wet_gauge: its first-wetting time, taken back from its CSV on a restart
const std::vector<std::string> kSeries = {"energy.csv", "bodies.csv", "monitors/block_force.csv", "monitors/gauge.csv",
                                          "monitors/probe.csv", "monitors/wet_gauge.csv"};

class Restart : public ::testing::Test {
 protected:
  static fs::path dir_;  // case.h5 and ref/ (the uninterrupted run), shared by the tests of one process

  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("sph_restart_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "case.toml") << kCase;
    const auto g = run_tool("sphgeom", {(dir_ / "case.toml").string(), "-o", (dir_ / "case.h5").string()}, dir_);
    ASSERT_EQ(g.code, 0) << g.err;
    // checkpoints at steps 300 (damping phase), 600, 900, ...; all kept
    const auto r = run_tool("sphrun", {case_h5(), "-o", ref(), "-q", "--set", "checkpoint.every_steps=300",
                                       "--set", "checkpoint.keep=100"}, dir_);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  static std::string case_h5() { return (dir_ / "case.h5").string(); }
  static std::string ref() { return (dir_ / "ref").string(); }

  static std::vector<std::string> args(const std::string& out, bool restart) {
    std::vector<std::string> a{case_h5(), "-o", out, "-q", "--set", "checkpoint.every_steps=300"};
    if (restart) a.push_back("--restart");
    return a;
  }

  // Every frame of `run` equals the reference's, array by array, bit for bit; the CSV series
  // are the same bytes; no temporary file is left.
  static void expect_same_as_reference(const std::string& run) {
    const auto a = sph::list_frames(ref()), b = sph::list_frames(run);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      SCOPED_TRACE(b[k]);
      EXPECT_EQ(fs::path(a[k]).filename(), fs::path(b[k]).filename());
      const sph::Frame f = sph::read_frame(a[k]), g = sph::read_frame(b[k]);
      EXPECT_EQ(f.time, g.time);
      EXPECT_EQ(f.step, g.step);
      EXPECT_EQ(f.id, g.id);  // the same particles in the same order
      EXPECT_EQ(f.x, g.x);
      EXPECT_EQ(f.v, g.v);
      EXPECT_EQ(f.rho, g.rho);
      EXPECT_EQ(f.p, g.p);
      EXPECT_EQ(f.m, g.m);
      EXPECT_EQ(f.kind, g.kind);
      EXPECT_EQ(f.tag, g.tag);
    }
    for (const auto& s : kSeries) EXPECT_EQ(slurp(fs::path(ref()) / s), slurp(fs::path(run) / s)) << s;
    // the XDMF index (rebuilt from the frames before the checkpoint, then appended to)
    EXPECT_EQ(slurp(fs::path(ref()) / "frames/series.xdmf"), slurp(fs::path(run) / "frames/series.xdmf"));
    for (const auto& e : fs::recursive_directory_iterator(run))
      EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  }

  // Damage what a killed run may leave after its checkpoint: a cut-off CSV row and a frame
  // file that is not HDF5; a restart must cut back the one and replace the other.
  static void damage_after_checkpoint(const std::string& run) {
    for (const auto& s : kSeries) std::ofstream(fs::path(run) / s, std::ios::app) << "9.999,1.2";
    const auto frames = sph::list_frames(run);
    std::ofstream(frames.back(), std::ios::trunc) << "not a frame";
  }

  static int copy_run_from_checkpoint(const std::string& run, std::int64_t step) {
    fs::copy(ref(), run, fs::copy_options::recursive);
    sph::remove_checkpoints_after(run, step);
    const auto cks = sph::list_checkpoints(run);
    return cks.empty() ? -1 : static_cast<int>(sph::read_meta(sph::h5::File::open(cks.back())).run.phase);
  }
};
fs::path Restart::dir_;

// Deterministic: restarts from a checkpoint of the damping phase and from one of the main
// phase, with the later output of the run still there (it must be cut back and redone).
TEST_F(Restart, FromDampingAndMainPhaseCheckpointsIsBitForBit) {
  for (const std::int64_t step : {300, 900}) {
    SCOPED_TRACE(step);
    const std::string run = (dir_ / ("from_" + std::to_string(step))).string();
    const int phase = copy_run_from_checkpoint(run, step);
    EXPECT_EQ(phase, step == 300 ? 0 : 1) << "expected a damping-phase (0) or main-phase (1) checkpoint";
    damage_after_checkpoint(run);
    const auto r = run_tool("sphrun", args(run, true), dir_);
    ASSERT_EQ(r.code, 0) << r.err;
    expect_same_as_reference(run);
    EXPECT_NE(slurp(fs::path(run) / "run.log").find("restart from"), std::string::npos);
  }
}

// SIGKILL mid-run, once a checkpoint exists and a frame has been written after it.
TEST_F(Restart, AfterSigkillMidRunIsBitForBit) {
  const std::string run = (dir_ / "killed").string();
  const pid_t pid = sph::test::spawn_tool("sphrun", args(run, false), (dir_ / "k.out").string(),
                                          (dir_ / "k.err").string());
  ASSERT_GT(pid, 0);
  auto count = [&](const char* sub) {
    std::error_code ec;
    std::size_t n = 0;
    for (fs::directory_iterator it(fs::path(run) / sub, ec), end; !ec && it != end; it.increment(ec))
      n += it->path().extension() == ".h5";
    return n;
  };
  int st = 0;
  bool exited = false;
  std::size_t frames_at_checkpoint = SIZE_MAX;  // frames when the first checkpoint was seen
  for (int k = 0; k < 20000 && !exited; ++k) {  // poll every 0.5 ms, 10 s at most
    if (count("checkpoints") > 0) {
      if (frames_at_checkpoint == SIZE_MAX) frames_at_checkpoint = count("frames");
      if (count("frames") > frames_at_checkpoint) break;  // a frame written after the checkpoint
    }
    exited = waitpid(pid, &st, WNOHANG) == pid;
    usleep(500);
  }
  if (!exited) {
    kill(pid, SIGKILL);
    waitpid(pid, &st, 0);
  }
  ASSERT_TRUE(WIFSIGNALED(st) && WTERMSIG(st) == SIGKILL)
      << "sphrun ended (status " << sph::test::exit_code(st) << ") before it was killed: " << slurp(dir_ / "k.err");
  ASSERT_FALSE(sph::list_checkpoints(run).empty());
  const auto r = run_tool("sphrun", args(run, true), dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_as_reference(run);
}

// SIGINT and SIGTERM: a checkpoint at the end of the step, exit status 5 with a message; the
// restart from it ends bit for bit where the uninterrupted run ends.
void stop_and_restart(const fs::path& dir, int sig, const std::string& name, const std::vector<std::string>& first,
                      const std::vector<std::string>& again) {
  const std::string run = first[2];
  const pid_t pid = sph::test::spawn_tool("sphrun", first, (dir / "s.out").string(), (dir / "s.err").string());
  ASSERT_GT(pid, 0);
  int st = 0;
  bool exited = false;
  for (int k = 0; k < 20000 && !exited && !fs::exists(fs::path(run) / "frames" / "frame_000002.h5"); ++k) {
    exited = waitpid(pid, &st, WNOHANG) == pid;
    usleep(500);
  }
  ASSERT_FALSE(exited) << "sphrun ended before the signal: " << slurp(dir / "s.err");
  kill(pid, sig);
  waitpid(pid, &st, 0);
  const std::string err = slurp(dir / "s.err");
  ASSERT_TRUE(WIFEXITED(st)) << "killed by the signal instead of stopping cleanly: " << err;
  EXPECT_EQ(WEXITSTATUS(st), 5) << err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(err, m, std::regex("interrupted by " + name + " at t = [0-9.]+ s \\(step ([0-9]+)\\): "
                                                   "checkpoint (.*) written; go on with: sphrun .* --restart")))
      << err;
  EXPECT_EQ(m[2].str(), sph::checkpoint_path(run, std::stoll(m[1].str())));
  EXPECT_TRUE(fs::exists(m[2].str()));
  const auto r = run_tool("sphrun", again, dir);
  ASSERT_EQ(r.code, 0) << r.err;
}

TEST_F(Restart, SigtermWritesCheckpointExits5AndResumesBitForBit) {
  const std::string run = (dir_ / "term").string();
  stop_and_restart(dir_, SIGTERM, "SIGTERM", args(run, false), args(run, true));
  expect_same_as_reference(run);
}

TEST_F(Restart, SigintWritesCheckpointExits5AndResumesBitForBit) {
  const std::string run = (dir_ / "int").string();
  // checkpoints only on the signal: none by step count or wall time
  std::vector<std::string> first{case_h5(), "-o", run, "-q", "--set", "checkpoint.every_minutes=0"};
  std::vector<std::string> again = first;
  again.push_back("--restart");
  stop_and_restart(dir_, SIGINT, "SIGINT", first, again);
  expect_same_as_reference(run);
}

// A restart needs a checkpoint, the same case file and the same parameters (time.end and
// [checkpoint] may change); refused with exit status 1 and a message otherwise.
TEST_F(Restart, RefusesWithoutCheckpointOrWithOtherParameters) {
  const std::string none = (dir_ / "none").string();
  fs::create_directories(none);
  auto r = run_tool("sphrun", args(none, true), dir_);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no checkpoint to restart from"), std::string::npos) << r.err;

  const std::string run = (dir_ / "params").string();
  copy_run_from_checkpoint(run, 900);
  auto a = args(run, true);
  a.insert(a.end(), {"--set", "physics.alpha=0.01"});
  r = run_tool("sphrun", a, dir_);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("physics.alpha: 0.001 then, 0.01 now"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("may change only time.end, checkpoint.*"), std::string::npos) << r.err;
  // the refusal leaves the output as it was
  for (const auto& s : kSeries) EXPECT_EQ(slurp(fs::path(ref()) / s), slurp(fs::path(run) / s)) << s;

  // a longer time.end is allowed: the run goes on past the old end
  a = args(run, true);
  a.insert(a.end(), {"--set", "time.end=0.32"});
  r = run_tool("sphrun", a, dir_);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(sph::list_frames(run).size(), sph::list_frames(ref()).size() + 1);
}

// What a restart may change is the Restart scope of the schema: new values of [checkpoint]
// keys are accepted and the run still ends bit for bit; a changed RunTime key of any section is
// refused, naming the key, and the output is left as it was.
TEST_F(Restart, AcceptsChangedRestartKeysRefusesChangedRunTimeKeys) {
  const sph::Schema& schema = sph::case_schema();
  for (const char* key : {"checkpoint.keep", "checkpoint.every_minutes"})
    ASSERT_EQ(sph::find_param(schema, key)->scope, sph::ParamScope::Restart) << key;
  const std::string ok = (dir_ / "restart_keys").string();
  copy_run_from_checkpoint(ok, 900);
  auto a = args(ok, true);
  a.insert(a.end(), {"--set", "checkpoint.keep=3", "--set", "checkpoint.every_minutes=10"});
  auto r = run_tool("sphrun", a, dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_as_reference(ok);

  const std::string run = (dir_ / "run_time_keys").string();
  copy_run_from_checkpoint(run, 900);
  for (const std::string set : {"time.cfl=0.2", "damping.relaxation=10", "output.compression=5", "physics.c=25"}) {
    SCOPED_TRACE(set);
    ASSERT_EQ(sph::find_param(schema, set)->scope, sph::ParamScope::RunTime);
    a = args(run, true);
    a.insert(a.end(), {"--set", set});
    r = run_tool("sphrun", a, dir_);
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find("the run parameters differ from the checkpoint's: " + set.substr(0, set.find('=')) + ": "),
              std::string::npos)
        << r.err;
  }
  for (const auto& s : kSeries) EXPECT_EQ(slurp(fs::path(ref()) / s), slurp(fs::path(run) / s)) << s;
}

}  // namespace

namespace {

// A variant of the case (one sphgeom --set), run uninterrupted and restarted from its main-phase
// checkpoint at step 900: the same frames and series, bit for bit.
void expect_variant_restarts_bit_for_bit(const fs::path& dir, const fs::path& toml, const std::string& set) {
  fs::create_directories(dir);
  const std::string h5 = (dir / "case.h5").string(), refd = (dir / "ref").string(), run = (dir / "from_900").string();
  const auto g = run_tool("sphgeom", {toml.string(), "-o", h5, "--set", set}, dir);
  ASSERT_EQ(g.code, 0) << g.err;
  auto sphrun = [&](const std::string& out, bool restart) {
    std::vector<std::string> a{h5, "-o", out, "-q", "--set", "checkpoint.every_steps=300", "--set", "checkpoint.keep=100"};
    if (restart) a.push_back("--restart");
    return run_tool("sphrun", a, dir);
  };
  const auto r0 = sphrun(refd, false);
  ASSERT_EQ(r0.code, 0) << r0.err;
  fs::copy(refd, run, fs::copy_options::recursive);
  sph::remove_checkpoints_after(run, 900);
  const auto r1 = sphrun(run, true);
  ASSERT_EQ(r1.code, 0) << r1.err;
  const auto a = sph::list_frames(refd), b = sph::list_frames(run);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 5u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    const sph::Frame f = sph::read_frame(a[k]), e = sph::read_frame(b[k]);
    EXPECT_EQ(f.id, e.id) << b[k];
    EXPECT_EQ(f.x, e.x) << b[k];
    EXPECT_EQ(f.v, e.v) << b[k];
    EXPECT_EQ(f.p, e.p) << b[k];  // with dummy walls, their extrapolated pressure too
  }
  for (const auto& s : kSeries) EXPECT_EQ(slurp(fs::path(refd) / s), slurp(fs::path(run) / s)) << s;
}

}  // namespace

// With dummy wall particles (physics.boundary = "dummy"): their rows are put in cell order when
// gridded and their pressure is rebuilt from the fluid.
TEST_F(Restart, DummyWallsFromMainPhaseCheckpointIsBitForBit) {
  expect_variant_restarts_bit_for_bit(dir_ / "dummy", dir_ / "case.toml", "physics.boundary=\"dummy\"");
}

// With the Verlet scheme (time.scheme = "verlet"): its state of the step before comes back from
// the checkpoint (step 900, between two of its steps from the current state, every 40th), through
// the block's fall and the outflow's removals.
TEST_F(Restart, VerletSchemeFromMainPhaseCheckpointIsBitForBit) {
  expect_variant_restarts_bit_for_bit(dir_ / "verlet", dir_ / "case.toml", "time.scheme=\"verlet\"");
}

// With the block's faces analytic (representation = "analytic"): the faces follow the body
// restored from the checkpoint.
TEST_F(Restart, AnalyticBodyFromMainPhaseCheckpointIsBitForBit) {
  expect_variant_restarts_bit_for_bit(dir_ / "analytic", dir_ / "case.toml", "body[0].representation=\"analytic\"");
}

// With the block replaced by a flap (motion = "flap_regular") turning about its hinge: its angle,
// rate and the fluid moment about the hinge come back from the checkpoint (bodies.csv has them).
TEST_F(Restart, FlapFromMainPhaseCheckpointIsBitForBit) {
  std::string flap = kCase;
  auto swap = [&](const std::string& from, const std::string& to) {
    const auto at = flap.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    flap.replace(at, from.size(), to);
  };
  swap("min = [0.0, 0.2]\nmax = [0.2, 0.4]\nmass = 20.0\nwidth = 0.4\nmotion = \"vertical\"\n",
       "min = [0.0, 0.0]\nmax = [0.04, 0.4]\nmotion = \"flap_regular\"\nhinge = [0.04, 0]\nwave_height = 0.02\n"
       "period = 0.5\ndepth = 0.2\nramp_periods = 0.5\n");
  swap("[[fluid]]\nmin = [0, 0]", "[[fluid]]\nmin = [0.06, 0]");
  swap("point = [0, 0]\nnormal = [1, 0]", "point = [-0.05, 0]\nnormal = [1, 0]");  // clear of the flap's back
  fs::create_directories(dir_ / "flap");
  std::ofstream(dir_ / "flap" / "flap.toml") << flap;
  expect_variant_restarts_bit_for_bit(dir_ / "flap", dir_ / "flap" / "flap.toml", "time.end=0.3");
  EXPECT_NE(slurp(dir_ / "flap" / "ref" / "bodies.csv").find(",angle_rad,omega_rad_s,moment"), std::string::npos);
}

// With an inflow and a velocity outlet: the particles the inflow created before the checkpoint
// (more than the case file holds), the ledger and the buffers' work come back from it, and the
// layers due after it are created at the same steps.
TEST_F(Restart, InflowFromMainPhaseCheckpointIsBitForBit) {
  const std::string channel =
      "[case]\nname = \"channel\"\ndim = 2\n[resolution]\nh = 0.02\n[time]\nend = 0.5\n[output]\ninterval = 0.05\n"
      "[damping]\nenabled = false\n[domain]\nmin = [-0.1, -0.1]\nmax = [1.2, 0.4]\n"
      "[[wall]]\npoint = [0, 0]\nnormal = [0, 1]\n"
      "[[fluid]]\nmin = [0, 0]\nmax = [1.0, 0.1]\nvelocity = [0.2, 0]\n"
      "[[inflow]]\nmin = [0, 0]\nmax = [0.06, 0.15]\nvelocity = [0.2, 0]\n"
      "[[outflow]]\nmin = [0.9, 0]\nmax = [1.0, 0.15]\nvelocity = [0.2, 0]\n";
  fs::create_directories(dir_ / "inflow");
  std::ofstream(dir_ / "inflow" / "channel.toml") << channel;
  expect_variant_restarts_bit_for_bit(dir_ / "inflow", dir_ / "inflow" / "channel.toml", "time.end=0.5");
  const std::string log = slurp(dir_ / "inflow" / "from_900" / "run.log");
  EXPECT_NE(log.find("created by inflow"), std::string::npos);
  EXPECT_EQ(log.find("created by inflow 0.000000e+00"), std::string::npos) << log;
}
