// [[fluid]] wave = "solitary" (geometry/initial_solitary_wave.hpp): the lattice is filled up to the
// surface of eq. (9), each column to the nearest row, each particle with the first-order velocity
// u = c eta / (d + eta) (largest at the crest, c H / (d + H)) and w = -z du/dx.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "case_builder.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"

namespace {

std::string flume(const std::string& wave) {
  return "[case]\nname = \"w\"\ndim = 2\n[resolution]\nh = 0.01\n[time]\nend = 1\n[damping]\nenabled = false\n"
         "[domain]\nmin = [-0.1, -0.1]\nmax = [4.1, 0.6]\n[[wall]]\npoint = [0, 0]\nnormal = [0, 1]\n"
         "[[wall]]\npoint = [0, 0]\nnormal = [1, 0]\n[[wall]]\npoint = [4, 0]\nnormal = [-1, 0]\n"
         "[[fluid]]\nmin = [0, 0]\nmax = [4, 0.2]\n" + wave;
}

sph::CaseData<2> build(const std::string& toml) {
  return sph::build_case<2>(sph::parse_case_text(toml, "test.toml", sph::case_schema()));
}

}  // namespace

TEST(InitialSolitaryWave, SurfaceVolumeAndVelocityOfTheTheory) {
  const double H = 0.06, d = 0.2, g = 9.8, xc = 2.0, dx = 0.01;
  const auto still = build(flume(""));
  const auto wave = build(flume("wave = \"solitary\"\nwave_height = 0.06\ncrest = 2.0\n"));
  const double k = std::sqrt(3 * H / (4 * d * d * d)), c = std::sqrt(g * (d + H));
  // each column holds round(eta / dx) rows above the still water's (eq. 9's surface, nearest row);
  // the volume that leaves out, the tail where eta < dx/2, is measured in pipelines/wavemaker/README.md
  std::map<long, int> rows_still, rows_wave;
  for (std::size_t i = 0; i < still.particles.size(); ++i)
    if (still.particles.kind[i] == 0) rows_still[std::lround(still.particles.x[0][i] / dx)]++;
  for (std::size_t i = 0; i < wave.particles.size(); ++i)
    if (wave.particles.kind[i] == 0) rows_wave[std::lround(wave.particles.x[0][i] / dx)]++;
  ASSERT_EQ(rows_still.size(), rows_wave.size());
  for (const auto& [col, n] : rows_wave) {
    const double s = 1.0 / std::cosh(k * (col * dx - xc));
    EXPECT_EQ(n - rows_still[col], std::lround(H * s * s / dx)) << "x = " << col * dx;
  }
  // each column's top particle lies within half a spacing of eq. (9)'s surface (its nearest row)
  std::map<long, double> top;
  const auto& P = wave.particles;
  double umax = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != 0) continue;
    const double x = P.x[0][i], y = P.x[1][i], s = 1.0 / std::cosh(k * (x - xc)), eta = H * s * s;
    double& t = top[std::lround(x / dx)];
    t = std::max(t, y);
    EXPECT_NEAR(P.v[0][i], c * eta / (d + eta), 1e-12);
    const double dudx = c * d * (-2 * k * eta * std::tanh(k * (x - xc))) / ((d + eta) * (d + eta));
    EXPECT_NEAR(P.v[1][i], -y * dudx, 1e-12);
    umax = std::max(umax, P.v[0][i]);
  }
  EXPECT_NEAR(umax, c * H / (d + H), 1e-12);  // a column stands at the crest (x = 2.0)
  for (const auto& [col, y] : top) {
    const double x = col * dx, s = 1.0 / std::cosh(k * (x - xc)), surf = d + H * s * s;
    EXPECT_NEAR(y, surf, 0.5 * dx + 1e-9) << "x = " << x;
  }
}

TEST(InitialSolitaryWave, HeightRefusedOutOfRange) {
  try {
    build(flume("wave = \"solitary\"\n"));
    ADD_FAILURE() << "no error";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("[fluid] wave_height: wave = \"solitary\" needs 0 < wave_height <= 0.6 d"),
              std::string::npos) << e.what();
  }
}
