// A table motion through the tools: sphgeom reads the CSV beside the case file and keeps it in
// the case file, sphrun moves the body along it (bodies.csv) without the CSV; a bad table is
// refused by sphgeom naming the case file, line and key, the CSV's line and column, and what is
// allowed, with a non-zero exit and no case file written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/case_file.hpp"
#include "tool_runner.hpp"

namespace fs = std::filesystem;
using sph::test::run_tool;
using sph::test::slurp;

namespace {

fs::path scratch(const std::string& name) {
  fs::path p = fs::path(SPH_BINARY_DIR) / "test_scratch" / "tools" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// a 0.4 m tank at h = 0.02 with a paddle moved by paddle.csv (line 24: table = ...)
const std::string kCase = R"([case]
name = "table"
dim = 2
[resolution]
h = 0.02
[time]
end = 0.1
[output]
interval = 0.05
[damping]
enabled = false
[domain]
min = [-0.2, -0.1]
max = [0.5, 0.5]
[[wall]]
point = [0, 0]
normal = [0, 1]
[[fluid]]
min = [0, 0]
max = [0.4, 0.1]
[[body]]
tag = "paddle"
motion = "table"
table = "paddle.csv"
min = [-0.04, 0]
max = [0, 0.3]
[[wall]]
point = [0.4, 0]
normal = [-1, 0]
)";

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

}  // namespace

TEST(MotionTableTool, KeptInTheCaseFileAndFollowed) {
  const fs::path d = scratch("motion_table");
  write(d / "case.toml", kCase);
  write(d / "paddle.csv", "t_s,s_m\n0,0.5\n0.05,0.51\n0.2,0.51\n");  // offsets from the first row
  auto r = run_tool("sphgeom", {(d / "case.toml").string(), "-o", (d / "case.h5").string()}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  fs::remove(d / "paddle.csv");  // sphrun needs only the case file
  const auto cd = sph::read_case_file<2>((d / "case.h5").string());
  ASSERT_EQ(cd.body_tables.size(), 1u);
  EXPECT_EQ(cd.body_tables[0].t, (std::vector<double>{0, 0.05, 0.2}));
  EXPECT_EQ(cd.body_tables[0].s, (std::vector<double>{0.5, 0.51, 0.51}));
  r = run_tool("sphrun", {(d / "case.h5").string(), "-o", (d / "run").string(), "-q"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(d / "run" / "run.log").find("'paddle' 1 kg/m prescribed (table)"), std::string::npos);
  std::istringstream rows(slurp(d / "run" / "bodies.csv"));
  std::string line;
  std::getline(rows, line);
  int n = 0;
  double worst = 0;
  while (std::getline(rows, line)) {
    double t = 0, x = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,paddle,%lf", &t, &x), 2) << line;
    // bodies.csv has the time to 1e-6 s: x must lie between the table's offsets at t -+ 5e-7 s
    auto want = [](double s) { return -0.04 + (s < 0.05 ? 0.01 * s / 0.05 : 0.01); };
    worst = std::max({worst, want(t - 5e-7) - x, x - want(t + 5e-7)});
    ++n;
  }
  EXPECT_GT(n, 10);
  EXPECT_LT(worst, 1e-9);
}

TEST(MotionTableTool, BadTableRefusedNamingFileLineAndColumn) {
  const fs::path d = scratch("motion_table_bad");
  write(d / "case.toml", kCase);
  write(d / "paddle.csv", "0, 0\n0.1, 0.01\n0.2, 1e\n");
  fs::create_directories(d / "out");
  auto r = run_tool("sphgeom", {(d / "case.toml").string(), "-o", (d / "out" / "case.h5").string()}, d);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("case.toml:24: [body] table: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("paddle.csv:3: column 2 (s [m]): '1e' is not a number; allowed: a finite number"),
            std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(d / "out"));
  fs::remove(d / "paddle.csv");
  r = run_tool("sphgeom", {(d / "case.toml").string(), "-o", (d / "out" / "case.h5").string()}, d);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("paddle.csv: cannot be read"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(d / "out"));
}
