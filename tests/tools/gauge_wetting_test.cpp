// Water gauges with a threshold and the first-wetting column (issue 24), through sphgeom and
// sphrun: a gauge in the water is wet from its first sample, one beyond the tank's end wall never; a gauge
// without wet_time keeps the CSV of before; a threshold out of range is refused naming the line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tiny_tank.hpp"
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

std::vector<std::string> lines(const fs::path& p) {
  std::istringstream s(slurp(p));
  std::vector<std::string> r;
  for (std::string l; std::getline(s, l);) r.push_back(l);
  return r;
}

const std::string kGauges = R"([[monitor]]
name = "wet"
type = "gauge"
point = [0.1, 0]
threshold = 0.3
wet_time = true
[[monitor]]
name = "dry"
type = "gauge"
point = [0.28, 0]
wet_time = true
[[monitor]]
name = "plain"
type = "gauge"
point = [0.1, 0]
)";

}  // namespace

TEST(GaugeWetting, FirstWetColumnAndThreshold) {
  const fs::path dir = scratch("gauge_wetting");
  std::ofstream(dir / "case.toml") << sph::test::kTinyTankWater + kGauges;
  ASSERT_EQ(run_tool("sphgeom", {(dir / "case.toml").string(), "-o", (dir / "case.h5").string()}, dir).code, 0);
  const auto r = run_tool("sphrun", {(dir / "case.h5").string(), "-o", (dir / "run").string(), "-q"}, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path mon = dir / "run" / "monitors";
  const auto wet = lines(mon / "wet.csv"), dry = lines(mon / "dry.csv"), plain = lines(mon / "plain.csv");
  ASSERT_GE(wet.size(), 3u);
  EXPECT_EQ(wet[0], "time_s,eta_m,first_wet_s");
  EXPECT_EQ(dry[0], "time_s,eta_m,first_wet_s");
  EXPECT_EQ(plain[0], "time_s,eta_m");
  for (std::size_t k = 1; k < wet.size(); ++k) {
    // wet at its first sample (after the first step), and that time on every row
    EXPECT_DOUBLE_EQ(std::stod(wet[k].substr(wet[k].rfind(',') + 1)), std::stod(wet[1].substr(0, wet[1].find(','))))
        << wet[k];
    EXPECT_EQ(dry[k], dry[k].substr(0, dry[k].find(',')) + ",nan,nan");
    // a lower threshold than plain's 0.5 reads a higher surface
    const double e_wet = std::stod(wet[k].substr(wet[k].find(',') + 1)), e_plain = std::stod(plain[k].substr(plain[k].find(',') + 1));
    EXPECT_GT(e_wet, e_plain) << wet[k] << " / " << plain[k];
  }
  EXPECT_NE(slurp(dir / "run" / "run.log").find("water where the fluid fraction reaches 0.3, first wetting time"),
            std::string::npos);
}

TEST(GaugeWetting, ThresholdOutOfRangeIsRefused) {
  const fs::path dir = scratch("gauge_threshold_bad");
  std::ofstream(dir / "case.toml") << sph::test::kTinyTankWater + "[[monitor]]\nname = \"g\"\ntype = \"gauge\"\n"
                                      "point = [0.1, 0]\nthreshold = 1.5\n";
  const auto r = run_tool("sphgeom", {(dir / "case.toml").string(), "-o", (dir / "case.h5").string()}, dir);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("case.toml:31: [monitor] threshold = 1.5 is out of range; allowed: [0.05, 0.95]"),
            std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "case.h5"));
}
