// The modules a run lists in its log (solver/active_modules.hpp) are those its case asks for.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "../validation/case_runner.hpp"
#include "solver/active_modules.hpp"

namespace {

std::map<std::string, sph::ActiveModule> modules(const std::string& file, const std::vector<std::string>& sets) {
  sph::test::CaseRun<2> c(file, sets);
  std::map<std::string, sph::ActiveModule> out;
  for (const auto& m : sph::active_modules(*c.sim, c.in, c.opt)) out[m.name] = m;
  return out;
}

// A 2D scene with one of everything: a particle patch, a gate, an outflow, a monitor, delta-SPH.
const char* kEverything = R"(
[case]
name = "everything"
dim = 2
[resolution]
h = 0.04
[physics]
delta = 0.1
[time]
end = 0.1
dt = 0.0005
[damping]
enabled = false
[domain]
min = [-0.1, -0.1]
max = [1.1, 0.6]
[[wall]]
point = [0, 0]
normal = [0, 1]
tag = "bed"
[[wall]]
type = "patch"
representation = "particles"
point = [0, 0]
edges = [[0, 0.5]]
normal = [1, 0]
tag = "left"
[[wall]]
type = "patch"
point = [0.4, 0]
edges = [[0, 0.5]]
normal = [-1, 0]
tag = "gate"
gate = true
[[outflow]]
min = [0.9, -0.1]
max = [1.1, 0.6]
[[monitor]]
name = "left_force"
tag = "left"
[[monitor]]
name = "level"
type = "gauge"
point = [0.2, 0]
[[fluid]]
min = [0, 0]
max = [0.4, 0.3]
)";

}  // namespace

// The falling-block case: three analytic planes and a rigid body, nothing else.
TEST(ActiveModules, SolitaryCaseNeedsWallsAndABodyOnly) {
  auto m = modules(std::string(SPH_SOURCE_DIR) + "/pipelines/solitary/solitary.toml", {"resolution.h=0.04"});
  for (const char* on : {"dimension", "kernel", "fluid", "analytic walls", "rigid bodies", "damping phase", "XSPH",
                         "artificial viscosity"})
    EXPECT_TRUE(m.at(on).active) << on;
  for (const char* off : {"wall particles", "gates", "outflow", "monitors", "delta-SPH", "fixed time step"})
    EXPECT_FALSE(m.at(off).active) << off;
  EXPECT_EQ(m.at("dimension").detail, "2D (per unit width)");
  EXPECT_EQ(m.at("analytic walls").detail, "3 (3 planes, 0 patches)");
  EXPECT_NE(m.at("rigid bodies").detail.find("'block' 95.5 kg/m vertical"), std::string::npos) << m.at("rigid bodies").detail;
  EXPECT_NE(m.at("kernel").detail.find("cubic_spline"), std::string::npos);
  EXPECT_EQ(m.at("time scheme").detail.rfind("leapfrog", 0), 0u) << m.at("time scheme").detail;
  const auto v = modules(std::string(SPH_SOURCE_DIR) + "/pipelines/solitary/solitary.toml",
                         {"resolution.h=0.04", "time.scheme=\"verlet\""});
  EXPECT_EQ(v.at("time scheme").detail.rfind("verlet", 0), 0u) << v.at("time scheme").detail;
}

TEST(ActiveModules, EveryModuleOfAScene) {
  const std::string file = ::testing::TempDir() + "everything.toml";
  { std::ofstream(file) << kEverything; }
  sph::test::CaseRun<2> c(file, {});
  std::map<std::string, sph::ActiveModule> m;
  for (const auto& e : sph::active_modules(*c.sim, c.in, c.opt)) m[e.name] = e;
  for (const char* on : {"analytic walls", "wall particles", "gates", "outflow", "monitors", "delta-SPH",
                         "fixed time step"})
    EXPECT_TRUE(m.at(on).active) << on;
  for (const char* off : {"rigid bodies", "damping phase", "inflow", "velocity outlet"})
    EXPECT_FALSE(m.at(off).active) << off;
  EXPECT_EQ(m.at("analytic walls").detail, "2 (1 planes, 1 patches)");
  EXPECT_EQ(m.at("gates").detail, "1 (removed at t = 0)");
  EXPECT_EQ(m.at("monitors").detail, "1 force, 0 probe, 1 gauge, 0 pressure");
  EXPECT_EQ(m.at("delta-SPH").detail, "delta = 0.1");
  EXPECT_EQ(m.at("fixed time step").detail, "dt = 0.0005 s");
  // the two log lines
  const std::string log = sph::format_active_modules(sph::active_modules(*c.sim, c.in, c.opt));
  EXPECT_EQ(log.substr(0, 8), "active: ");
  EXPECT_NE(log.find("\ninactive: rigid bodies, symmetry plane, inflow, velocity outlet, damping phase"),
            std::string::npos) << log;
}
