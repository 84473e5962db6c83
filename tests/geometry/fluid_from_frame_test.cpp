// [[fluid]] wave = "from_frame" (geometry/fluid_from_frame.hpp): a 3D box filled from a 2D run's
// frame holds the frame's water (extruded across y), with its interpolated velocity and density.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include <unistd.h>

#include "case_builder.hpp"
#include "io/frame.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double rho0 = 1000, g = 9.8, c = 20, depth = 0.21, length = 2.0, dx2 = 0.005;
double u_of(double x) { return 0.3 + 0.1 * x; }  // a smooth flow: linear fields
double w_of(double z) { return 0.05 * z; }
double rho_of(double z) { return rho0 * (1 + g * (depth - z) / (c * c)); }

// A 2D frame: water of `depth` over [0, length] on a cell-centred lattice of dx2, the fields above,
// and a row of wall particles that the fill must ignore.
std::string write_frame_file(int dim) {
  sph::Frame f;
  f.dim = dim;
  f.time = 0.55;
  f.h = f.dx = dx2;
  long id = 0;
  auto push = [&](double x, double z, std::uint8_t kind) {
    f.x.insert(f.x.end(), {x, z});
    if (dim == 3) f.x.push_back(0.0);
    f.v.insert(f.v.end(), {kind ? 0.0 : u_of(x), kind ? 0.0 : w_of(z)});
    if (dim == 3) f.v.push_back(0.0);
    f.rho.push_back(kind ? rho0 : rho_of(z));
    f.p.push_back(0.0);
    f.m.push_back(rho0 * dx2 * dx2);
    f.id.push_back(id++);
    f.kind.push_back(kind);
    f.tag.push_back(kind ? 0 : -1);
  };
  for (double x = 0.5 * dx2; x < length; x += dx2)
    for (double z = 0.5 * dx2; z < depth; z += dx2) push(x, z, 0);
  for (double x = 0; x < length; x += 0.5 * dx2) push(x, -0.5 * dx2, 1);
  f.tag_names = {"bed"};
  const auto dir = fs::temp_directory_path() / ("sph_from_frame_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / ("frame" + std::to_string(dim) + ".h5")).string();
  sph::write_frame(path, f);
  return path;
}

std::string scene(const std::string& frame) {
  return "[case]\nname = \"n\"\ndim = 3\n[resolution]\nh = 0.02\n[time]\nend = 1\n[damping]\nenabled = false\n"
         "[domain]\nmin = [-0.1, -0.1, -0.1]\nmax = [2.1, 0.3, 0.6]\n"
         "[[wall]]\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\n[[wall]]\npoint = [0, 0, 0]\nnormal = [1, 0, 0]\n"
         "[[wall]]\npoint = [2, 0, 0]\nnormal = [-1, 0, 0]\n[[wall]]\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\n"
         "[[wall]]\npoint = [0, 0.2, 0]\nnormal = [0, -1, 0]\n"
         "[[fluid]]\nmin = [0, 0, 0]\nmax = [2, 0.2, 0.1]\nwave = \"from_frame\"\nframe = \"" + frame + "\"\n";
}

sph::CaseData<3> build(const std::string& toml, sph::BuildSummary* sum = nullptr) {
  return sph::build_case<3>(sph::parse_case_text(toml, "test.toml", sph::case_schema()), sum);
}

}  // namespace

TEST(FluidFromFrame, ExtrudesTheFramesWaterVelocityAndDensity) {
  const std::string path = write_frame_file(2);
  sph::BuildSummary sum;
  // the box is only 0.1 m high: the fill reaches up to the frame's surface (0.21 m), not the box's top
  const auto cd = build(scene(path), &sum);
  const auto& P = cd.particles;
  const double dx = 0.02, lift = 0.5 * (dx - dx2);  // the frame sampled (dx - dx2) / 2 lower
  std::map<std::pair<long, long>, double> top;  // highest particle of each (x, y) column
  std::size_t n = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != 0) continue;
    ++n;
    const double x = P.x[0][i], y = P.x[1][i], z = P.x[2][i];
    // Shepard interpolation of linear fields: exact inside, a little off within 2h of the surface
    EXPECT_NEAR(P.v[0][i], u_of(x), 2e-3) << x << " " << z;
    EXPECT_EQ(P.v[1][i], 0.0);
    EXPECT_NEAR(P.v[2][i], w_of(z - lift), 2e-3) << x << " " << z;
    EXPECT_NEAR(P.rho[i], rho_of(z - lift), 0.2) << x << " " << z;
    EXPECT_NEAR(P.m[i], rho0 * dx * dx * dx, 1e-12);
    double& t = top[{std::lround(x / dx), std::lround(y / dx)}];
    t = std::max(t, z);
  }
  // every column's top row is the last lattice row below the frame's surface at 0.21 m
  for (const auto& [col, z] : top) EXPECT_NEAR(z, 0.20, 1e-9);
  // the kept water: rows at r0 = dx from the walls up to 0.2 m, against the frame's 2 x 0.21 m^2
  EXPECT_EQ(n, top.size() * 10);
  EXPECT_EQ(top.size(), 99u * 9u);
  EXPECT_NE(sum.crop.find("fluid from a 2D run's frame (t = 0.55 s, h = 0.005 m"), std::string::npos) << sum.crop;
}

TEST(FluidFromFrame, RefusesA3DFrameAndAMissingFile) {
  const std::string path3 = write_frame_file(3);
  for (const auto& [frame, expect] : {std::pair<std::string, std::string>{path3, "takes the frame of a 2D run"},
                                      {"/nonexistent/frame.h5", "[fluid] frame: /nonexistent/frame.h5"},
                                      {"", "needs frame = "}}) {
    try {
      build(scene(frame));
      ADD_FAILURE() << "no error for '" << frame << "'";
    } catch (const sph::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
    }
  }
}
