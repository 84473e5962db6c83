// A mesh load names its stages on stderr once it has taken more than a few seconds (issue 20: a
// 2 M-triangle mesh loaded for 85 s without a word). SPH_PROGRESS_AFTER_S=0 makes every load
// "long", so that a small cube shows the lines in well under a second.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tool_runner.hpp"

namespace fs = std::filesystem;

TEST(MeshProgress, StagesNamedOnALongLoad) {
  std::string tmpl = (fs::temp_directory_path() / "sph_mesh_progress_XXXXXX").string();
  ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
  const fs::path tmp = tmpl;
  std::ofstream(tmp / "cube.toml") << "[case]\nname = \"cube\"\ndim = 3\n[resolution]\nh = 0.05\n[time]\nend = 0.1\n"
                                      "[domain]\nmin = [0, 0, 0]\nmax = [2, 2, 2]\n[[wall]]\npoint = [0, 0, 0]\n"
                                      "normal = [0, 0, 1]\n[[mesh]]\nfile = \""
                                   << SPH_SOURCE_DIR << "/tests/bad_input/cube.obj\"\nscale = 0.4\n"
                                      "translate = [1, 1, 1]\n[[fluid]]\nmin = [0.1, 0.1, 0.1]\nmax = [0.5, 0.5, 0.5]\n";
  ::setenv("SPH_PROGRESS_AFTER_S", "0", 1);
  const auto r = sph::test::run_tool("sphgeom", {(tmp / "cube.toml").string(), "--dry-run"}, tmp);
  ::unsetenv("SPH_PROGRESS_AFTER_S");
  EXPECT_EQ(r.code, 0) << r.err;
  for (const std::string e : {"sphgeom: mesh '", "cube.obj' (0.0 MB): reading and checking the triangles...",
                              "sampling the surface of 12 triangles...", "done in"})
    EXPECT_NE(r.err.find(e), std::string::npos) << "expected '" << e << "' in:\n" << r.err;
  std::error_code ec;
  fs::remove_all(tmp, ec);
}
