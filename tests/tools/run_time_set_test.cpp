// sphrun --set with the real sphrun: a key that shapes the case (scope Geometry in the schema)
// is refused, exit status 1, with the list of keys the schema allows at run time; nothing is
// written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "params/case_schema.hpp"
#include "params/param_scope.hpp"
#include "tool_runner.hpp"

namespace fs = std::filesystem;
using sph::test::run_tool;

namespace {

// A small 2D tank at h = 0.02 m; sphrun is refused before it steps, so its length does not matter.
const char* kTank = R"(
[case]
name = "set_filter"
dim = 2
[resolution]
h = 0.02
[time]
end = 0.02
[domain]
min = [-0.1, -0.1]
max = [0.3, 0.3]
[[wall]]
point = [0, 0]
normal = [0, 1]
[[fluid]]
min = [0, 0]
max = [0.2, 0.1]
)";

}  // namespace

TEST(RunTimeSet, GeometryKeyRefusedWithTheAllowedListOfTheSchema) {
  const fs::path tmp = fs::temp_directory_path() / ("sph_run_time_set_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  std::ofstream(tmp / "case.toml") << kTank;
  const auto g = run_tool("sphgeom", {(tmp / "case.toml").string(), "-o", (tmp / "case.h5").string()}, tmp);
  ASSERT_EQ(g.code, 0) << g.err;
  const std::string allowed = sph::keys_allowed(sph::case_schema(), sph::ParamScope::RunTime);
  for (const std::string set : {"resolution.h=0.01", "physics.r0=0.01", "domain.max=[1, 1]", "wall[0].gate=true"}) {
    SCOPED_TRACE(set);
    const auto r = run_tool("sphrun", {(tmp / "case.h5").string(), "-o", (tmp / "run").string(), "-q", "--set", set},
                            tmp);
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find("--set '" + set + "': only " + allowed + " can change at run time; re-run sphgeom"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(tmp / "run"));
  }
  std::error_code ec;
  fs::remove_all(tmp, ec);
}
