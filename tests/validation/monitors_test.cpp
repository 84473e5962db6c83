// Monitors (force, velocity probe, water-level gauge) and outflow regions: the hydrostatic
// force on a wall, exact interpolation of a linear velocity field, the outflow mass ledger, the
// still-water level.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "case_runner.hpp"
#include "monitor/monitors.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<std::vector<double>> read_csv(const std::string& path, std::string* header = nullptr) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  if (header) *header = line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) r.push_back(c == "nan" ? std::nan("") : std::stod(c));
    rows.push_back(r);
  }
  return rows;
}

// 2D still-water tank 0.4 m x 0.21 m; the right end wall has its own tag.
const char* kTank = R"(
[case]
name = "tank"
dim = 2
[resolution]
h = 0.01
[time]
end = 0.5
[output]
interval = 0.05
[damping]
max_time = 2.0
[domain]
min = [-0.1, -0.1]
max = [0.5, 0.5]
[[wall]]
point = [0, 0]
normal = [0, 1]
tag = "bottom"
[[wall]]
point = [0, 0]
normal = [1, 0]
tag = "left"
[[wall]]
point = [0.4, 0]
normal = [-1, 0]
tag = "right"
[[fluid]]
min = [0, 0]
max = [0.4, 0.21]
[[monitor]]
name = "right_force"
type = "force"
tag = "right"
[[monitor]]
name = "mid_gauge"
type = "gauge"
point = [0.2, 0.0]
interval = 0.05
[[monitor]]
name = "mid_probe"
type = "probe"
point = [0.2, 0.1]
)";

// One run of the still-water tank with its monitors, shared by the tests that read them.
class StillTank : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = (fs::temp_directory_path() / ("sph_monitors_" + std::to_string(::getpid()))).string();
    fs::create_directories(dir_);
    sph::test::CaseRun<2> c(kTank);
    auto& s = *c.sim;
    c.opt.out_dir.clear();
    mass_ = sph::fluid_mass(s);
    auto mons = sph::make_monitors<2>(c.in, s, dir_, c.opt.out_interval);
    sph::RunHooks<2> hooks;
    hooks.on_step = [&](const auto& sim) {
      for (auto& m : mons) m->sample(sim);
    };
    ok_ = sph::run_case(s, c.opt, hooks).ok;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string dir_;
  static double mass_;
  static bool ok_;
};
std::string StillTank::dir_;
double StillTank::mass_ = 0;
bool StillTank::ok_ = false;

// (a) The force of still water on its end wall is rho g d^2 / 2 per unit width (2D).
TEST_F(StillTank, WallForceIsHydrostatic) {
  ASSERT_TRUE(ok_);
  std::string header;
  const auto rows = read_csv(dir_ + "/right_force.csv", &header);
  EXPECT_EQ(header, "time_s,Fx_N_per_m,Fy_N_per_m");
  ASSERT_GT(rows.size(), 100u);
  double fx = 0;
  for (const auto& r : rows) fx += r[1];
  fx /= rows.size();
  EXPECT_GT(rows.back()[0], 0.49);
  const double rho0 = 1000, g = 9.8, d = 0.21;
  const double d_mass = mass_ / (rho0 * 0.4);  // depth of the fluid's volume over the tank length
  const double f = rho0 * g * d * d / 2;
  std::printf("wall force %.2f N/m over %zu samples; rho g d^2/2 = %.2f N/m (d = 0.21), %.2f N/m (d from the mass, "
              "%.4f m)\n", fx, rows.size(), f, rho0 * g * d_mass * d_mass / 2, d_mass);
  // the wall pushes the fluid back: the fluid's force on the wall points out of the fluid (+x)
  EXPECT_NEAR(fx / f, 1.0, 0.05);
}

// (d) A gauge in still water reads the depth within dx / 2.
TEST_F(StillTank, GaugeReadsDepth) {
  ASSERT_TRUE(ok_);
  std::string header;
  const auto rows = read_csv(dir_ + "/mid_gauge.csv", &header);
  EXPECT_EQ(header, "time_s,eta_m");
  ASSERT_GE(rows.size(), 9u);
  // The lattice puts the bottom layer r0 = dx above the bed, so the water the particles stand for
  // (a cell of dx around each) starts r0 - dx/2 = dx/2 above y = 0: the repulsive wall holds the
  // whole layer that much higher. The gauge reads the surface height above y = 0; the depth of
  // the water is that less the gap.
  const double dx = 0.01, gap = dx - 0.5 * dx;
  for (const auto& r : rows) {
    EXPECT_NEAR(r[1] - gap, 0.21, 0.5 * dx) << "t = " << r[0];
    EXPECT_NEAR(r[1], 0.21, 1.5 * dx) << "t = " << r[0];
  }
  std::printf("gauge in still water: eta = %.4f m at t = %.2f s (depth of the layer %.4f m, d = 0.21 m)\n",
              rows.back()[1], rows.back()[0], rows.back()[1] - gap);
  // probe in still water: at the output interval (the default), close to rest
  const auto pr = read_csv(dir_ + "/mid_probe.csv", &header);
  EXPECT_EQ(header, "time_s,vx_m_s,vy_m_s");
  ASSERT_GE(pr.size(), 9u);
  EXPECT_LT(pr[0][0], 0.01);          // the first step
  EXPECT_NEAR(pr[1][0], 0.05, 1e-9);  // then the output times
  EXPECT_NEAR(pr[2][0], 0.10, 1e-9);
  for (const auto& r : pr) EXPECT_LT(std::hypot(r[1], r[2]), 0.05);
}

// (b) Shepard interpolation reproduces a linear field exactly at symmetric points of a lattice,
// closely elsewhere, and is NaN away from the fluid.
template <int D>
void linear_field() {
  const double dx = 0.01, h = 0.01, rho0 = 1000;
  sph::Particles<D> P;
  const int n = 40;
  sph::Vec<D> a, c;
  Eigen::Matrix<double, D, D> B;
  for (int d = 0; d < D; ++d) {
    a[d] = 0.3 - 0.2 * d;
    for (int e = 0; e < D; ++e) B(d, e) = 1.0 + 0.7 * d - 1.3 * e + 0.4 * d * e;
  }
  long total = 1;
  for (int d = 0; d < D; ++d) total *= n;
  for (long k = 0; k < total; ++k) {
    sph::Vec<D> r;
    long q = k;
    for (int d = 0; d < D; ++d) {
      r[d] = (q % n) * dx;
      q /= n;
    }
    P.push(r, a + B * r, rho0 * std::pow(dx, D), rho0, sph::Kind::Fluid, -1);
  }
  P.push(sph::Vec<D>::Constant(0.2), sph::Vec<D>::Constant(50.0), 1.0, rho0, sph::Kind::Boundary, 0);  // ignored
  const sph::CubicSpline<D> W(h);
  for (int d = 0; d < D; ++d) c[d] = 0.2;
  // a lattice site, a cell centre, a face centre: the lattice is symmetric about each
  for (const sph::Vec<D>& r : {sph::Vec<D>(c), sph::Vec<D>(c + sph::Vec<D>::Constant(0.5 * dx)),
                               sph::Vec<D>(c + 0.5 * dx * sph::Vec<D>::Unit(0))}) {
    const sph::Vec<D> v = sph::probe_velocity<D>(P, W, h, r);
    EXPECT_LT((v - (a + B * r)).norm(), 1e-11) << r.transpose();
  }
  // off-lattice points: the first moment sum V W (r_j - r) of a lattice is not zero there;
  // the error stays below 1 % of |B| dx
  double worst = 0;
  for (double s : {0.13, 0.31, 0.77}) {
    sph::Vec<D> r = c;
    for (int d = 0; d < D; ++d) r[d] += s * dx * (d + 1) / D;
    const sph::Vec<D> v = sph::probe_velocity<D>(P, W, h, r);
    worst = std::max(worst, (v - (a + B * r)).norm() / (B.norm() * dx));
  }
  std::printf("%dD probe, linear field off the lattice: largest error %.2e |B| dx\n", D, worst);
  EXPECT_LT(worst, 0.01);
  const sph::Vec<D> dry = sph::probe_velocity<D>(P, W, h, sph::Vec<D>::Constant(-0.05));
  EXPECT_TRUE(std::isnan(dry[0]));
}

TEST(VelocityProbe, LinearField2D) { linear_field<2>(); }
TEST(VelocityProbe, LinearField3D) { linear_field<3>(); }

// (c) An outflow box removes exactly the fluid particles inside it, with their mass in the ledger.
TEST(Outflow, RemovesExactlyTheParticlesPastThePlane) {
  std::string toml = R"(
[case]
name = "outflow"
dim = 2
[resolution]
h = 0.01
[time]
end = 1e-5
dt = 1e-5
[damping]
enabled = false
[domain]
min = [-0.1, -0.1]
max = [0.5, 0.5]
[[wall]]
point = [0, 0]
normal = [0, 1]
[[wall]]
point = [0, 0]
normal = [1, 0]
[[wall]]
point = [0.4, 0]
normal = [-1, 0]
[[fluid]]
min = [0, 0]
max = [0.4, 0.1]
[[outflow]]
min = [0.305, -0.1]
max = [0.5, 0.5]
)";
  sph::test::CaseRun<2> c(toml);
  auto& s = *c.sim;
  c.opt.out_dir.clear();
  std::size_t inside = 0;
  double m_in = 0;
  for (std::size_t i = 0; i < s.P.size(); ++i)
    if (s.is_fluid(i) && s.P.x[0][i] >= 0.305) {
      ++inside;
      m_in += s.P.m[i];
    }
  ASSERT_GT(inside, 0u);
  const std::size_t nf0 = s.P.count(sph::Kind::Fluid), n0 = s.P.size();
  const double m0 = sph::fluid_mass(s);
  const auto r = sph::run_case(s, c.opt);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.steps, 1);
  EXPECT_EQ(r.removed, inside);
  EXPECT_EQ(s.P.count(sph::Kind::Fluid), nf0 - inside);
  EXPECT_EQ(s.P.size(), n0 - inside);
  EXPECT_NEAR(r.removed_mass, m_in, 1e-12 * m0);
  EXPECT_NEAR(sph::fluid_mass(s) + r.removed_mass, m0, 1e-12 * m0);
  for (std::size_t i = 0; i < s.P.size(); ++i)
    if (s.is_fluid(i)) {
      EXPECT_LT(s.P.x[0][i], 0.305);
    }
}

// A probe or gauge without 'point' is refused, naming the monitor.
TEST(Monitors, ProbeNeedsPoint) {
  std::string toml = std::string(kTank) + "[[monitor]]\nname = \"lost\"\ntype = \"probe\"\n";
  try {  // refused by sphgeom's placement checks (build_case), and by make_monitors after them
    sph::test::CaseRun<2> c(toml);
    (void)sph::make_monitors<2>(c.in, *c.sim, fs::temp_directory_path().string(), 0.05);
    FAIL() << "no error";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'lost'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("point"), std::string::npos) << e.what();
  }
}

}  // namespace
