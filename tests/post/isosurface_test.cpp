// sphpost isosurface (issue 24) on a small still-water box: the closed surface's volume against
// the fluid mass / rho0, its top against the filled level and against sphpost surface's eta at
// the same point; a frame without the fields it needs is refused naming them, writing nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <vtkMassProperties.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include "../tools/tool_runner.hpp"
#include "analysis/free_surface.hpp"
#include "io/frame.hpp"
#include "io/frame_list.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  fs::path p = fs::path(SPH_BINARY_DIR) / "test_scratch" / "post" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// 0.2 x 0.2 m of water 0.1 m deep at h = dx = 0.01 m (4000 particles), walls on five sides, 2 frames.
const std::string kStillBox = R"([case]
name = "still_box"
dim = 3
[resolution]
h = 0.01
[time]
end = 0.001
[output]
interval = 0.001
[damping]
enabled = false
[domain]
min = [-0.05, -0.05, -0.05]
max = [0.25, 0.25, 0.3]
[[wall]]
point = [0, 0, 0]
normal = [0, 0, 1]
[[wall]]
point = [0, 0, 0]
normal = [1, 0, 0]
[[wall]]
point = [0.2, 0, 0]
normal = [-1, 0, 0]
[[wall]]
point = [0, 0, 0]
normal = [0, 1, 0]
[[wall]]
point = [0, 0.2, 0]
normal = [0, -1, 0]
[[fluid]]
min = [0, 0, 0]
max = [0.2, 0.2, 0.1]
)";

}  // namespace

TEST(Isosurface, StillWaterBoxVolumeAndLevel) {
  const fs::path dir = scratch("iso");
  std::ofstream(dir / "case.toml") << kStillBox;
  ASSERT_EQ(sph::test::run_tool("sphgeom", {(dir / "case.toml").string(), "-o", (dir / "case.h5").string()}, dir).code, 0);
  auto r = sph::test::run_tool("sphrun", {(dir / "case.h5").string(), "-o", (dir / "run").string(), "-q"}, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  r = sph::test::run_tool("sphpost", {"isosurface", (dir / "run").string()}, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path out = dir / "run" / "isosurface";
  ASSERT_TRUE(fs::exists(out / "series.pvd"));
  const auto frames = sph::list_frames((dir / "run").string());
  ASSERT_EQ(frames.size(), 2u);
  for (const auto& path : frames) {
    SCOPED_TRACE(path);
    const sph::Frame f = sph::read_frame(path);
    double mass = 0, ztop = -1;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.kind[i] == 0) {
        mass += f.m[i];
        ztop = std::max(ztop, f.x[i * 3 + 2]);
      }
    // The lattice fills [0.005, 0.105] m (layers at 0.01 .. 0.1, each dx thick): the level is
    // the top layer + dx/2, where volume / footprint puts it.
    const double level = ztop + 0.5 * f.dx;
    EXPECT_NEAR(level, 0.105, 0.01 * f.dx);
    const double expected = mass / 1000.0;  // rho0 = 1000 kg/m^3

    vtkNew<vtkXMLPolyDataReader> reader;
    const fs::path vtp = out / (fs::path(path).stem().string() + ".vtp");
    reader->SetFileName(vtp.c_str());
    reader->Update();
    vtkPolyData* s = reader->GetOutput();
    ASSERT_GT(s->GetNumberOfPolys(), 100) << vtp;
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputData(s);
    vtkNew<vtkMassProperties> mp;
    mp->SetInputConnection(tri->GetOutputPort());
    mp->Update();
    const double vol = mp->GetVolume();
    // Measured: -1.31 % (the edges and corners of the box are rounded over about h).
    EXPECT_NEAR(vol / expected - 1.0, 0.0, 0.02) << "volume " << vol << " m^3, mass / rho0 " << expected << " m^3";
    // vtkMassProperties' projections agree only for a closed surface
    EXPECT_NEAR(mp->GetVolumeX() / vol, 1.0, 1e-3);
    EXPECT_NEAR(mp->GetVolumeZ() / vol, 1.0, 1e-3);

    // top of the surface near the middle of the box: the filled level, and eta of sphpost surface
    double top = -1, n = 0;
    for (vtkIdType p = 0; p < s->GetNumberOfPoints(); ++p) {
      double x[3];
      s->GetPoint(p, x);
      if (std::abs(x[0] - 0.1) < 0.02 && std::abs(x[1] - 0.1) < 0.02 && x[2] > 0.05) {
        top = (top * n + x[2]) / (n + 1);
        ++n;
      }
    }
    ASSERT_GT(n, 0);
    EXPECT_NEAR(top, level, 0.1 * f.dx) << "mean height of the top surface";
    std::printf("isosurface: volume %.6e m^3, mass / rho0 %.6e m^3 (%+.2f %%), top %.5f m, level %.5f m, eta %.5f m\n",
                vol, expected, 100 * (vol / expected - 1), top, level, sph::FreeSurface(f).eta_x(0.1, 0.1));
    const double eta = sph::FreeSurface(f).eta_x(0.1, 0.1);
    EXPECT_NEAR(top, eta, 0.1 * f.dx) << "sphpost surface's eta " << eta;
  }
}

TEST(Isosurface, FrameWithoutMassIsRefused) {
  const fs::path dir = scratch("iso_bad");
  fs::create_directories(dir / "run" / "frames");
  sph::Frame f;
  f.dim = 2;
  f.h = f.dx = 0.01;
  f.x = {0.0, 0.0, 0.01, 0.0};
  f.rho = {1000, 1000};
  f.id = {0, 1};
  f.kind = {0, 0};
  f.fields = {"x", "rho", "id", "kind"};
  sph::write_frame((dir / "run" / "frames" / "frame_000000.h5").string(), f);
  const auto r = sph::test::run_tool("sphpost", {"isosurface", (dir / "run").string(), "-o", (dir / "iso").string()}, dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("frame_000000.h5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("mass"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "iso")) << "nothing is written for a refused frame";
}
