// A blow-up caused by a gap at a wall (issue 20), through the real sphgeom and sphrun: a 2D
// water column 0.3 m deep whose box leaves 0.0199 m (r0 + 0.99 dx) at its right wall, with a low
// sound speed (physics.c = 7 m/s). The water falls into the gap and shoots up the wall; the run
// stops (exit 4) and its cause must name that gap and wall, not the sound speed (it said "raise
// physics.c"). The same case with the wall at r0 (no gap) runs on: the gap is the cause.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const std::string kBin = std::string(SPH_BINARY_DIR) + "/tools/";

std::string column(const std::string& wall_x) {
  return "[case]\nname = \"gap\"\ndim = 2\n[resolution]\nh = 0.01\n[time]\nend = 0.3\n[damping]\nenabled = false\n"
         "[physics]\nc = 7\n[domain]\nmin = [0, 0]\nmax = [1, 1]\n"
         "[[wall]]\npoint = [0, 0]\nnormal = [0, 1]\ntag = \"bed\"\n"
         "[[wall]]\npoint = [0, 0]\nnormal = [1, 0]\ntag = \"left_wall\"\n"
         "[[wall]]\npoint = [" + wall_x + ", 0]\nnormal = [-1, 0]\ntag = \"right_wall\"\n"
         "[[fluid]]\nmin = [0, 0]\nmax = [" + wall_x + ", 0.3]\n";
}

struct ColumnRun {
  int code = -1;
  std::string err;
};

// sphgeom + sphrun of the column with its right wall at wall_x, in a fresh folder
ColumnRun run_column(const std::string& wall_x) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("sph_gap_blowup_" + wall_x);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "case.toml") << column(wall_x);
  const std::string d = dir.string();
  EXPECT_EQ(std::system((kBin + "sphgeom " + d + "/case.toml -o " + d + "/case.h5 > " + d + "/geom.txt 2>&1").c_str()), 0);
  const int st = std::system(("OMP_NUM_THREADS=1 timeout 120 " + kBin + "sphrun " + d + "/case.h5 -o " + d +
                              "/run -q 2> " + d + "/stderr").c_str());
  ColumnRun r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : 128;
  std::ifstream f(dir / "stderr");
  std::stringstream ss;
  ss << f.rdbuf();
  r.err = ss.str();
  return r;
}

}  // namespace

TEST(GapBlowup, CauseIsTheGapAtTheWallNotTheSoundSpeed) {
  const ColumnRun gap = run_column("0.2099");
  ASSERT_EQ(gap.code, 4) << gap.err;
  const auto cause = gap.err.find("sphrun: cause: ");
  ASSERT_NE(cause, std::string::npos) << gap.err;
  const std::string line = gap.err.substr(cause, gap.err.find('\n', cause) - cause);
  for (const char* part : {"the wall 'right_wall'", "started 0.0199 m from the wall", "more than r0 = 0.01 m", "gap"})
    EXPECT_NE(line.find(part), std::string::npos) << part << "\n" << line;
  EXPECT_EQ(line.find("physics.c"), std::string::npos) << line;
  EXPECT_EQ(line.find("sound speed"), std::string::npos) << line;
  std::printf("%s\n", line.c_str());
  // without the gap the same water, walls and sound speed run to the end
  const ColumnRun flush = run_column("0.2");
  EXPECT_EQ(flush.code, 0) << flush.err;
}
