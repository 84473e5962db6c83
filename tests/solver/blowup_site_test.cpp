// The blow-up site (solver/blowup_site.hpp): the particle that went wrong is told by what is
// around it: a wall the fluid started too far from (a gap), a wall, a body, a part, or nothing
// (a free jet). One case holds them all; a particle is moved to each place and its density
// spoiled, as the solver's own check would find it.
#include <gtest/gtest.h>

#include "../validation/case_runner.hpp"
#include "solver/blowup_site.hpp"

namespace {

// A 2D tank whose right wall stands 0.0199 m from the fluid (r0 = dx = 0.01 m: a gap of 0.0099 m
// more than r0), with a block (body) and a column (part) in the air above the water.
const std::string kTank =
    "[case]\nname = \"gap\"\ndim = 2\n[resolution]\nh = 0.01\n[time]\nend = 0.1\n[damping]\nenabled = false\n"
    "[domain]\nmin = [0, 0]\nmax = [0.5, 0.6]\n" + sph::test::tank_walls_2d(0.2099) +
    "[[fluid]]\nmin = [0, 0]\nmax = [0.2099, 0.1]\n"
    "[[body]]\ntag = \"block\"\nmin = [0.02, 0.3]\nmax = [0.08, 0.36]\nmass = 2.0\n"
    "[[box]]\ntag = \"column\"\nmin = [0.13, 0.3]\nmax = [0.17, 0.4]\n";

struct Site : ::testing::Test {
  sph::test::CaseRun<2> c{kTank};
  std::vector<double> gaps0 = sph::fluid_wall_gaps(*c.sim);
  // fluid particle 0 moved to (x, y) with a density 40 % above rho0; the site found
  sph::BlowupSite at(double x, double y) {
    auto& P = c.sim->P;
    P.x[0][0] = x;
    P.x[1][0] = y;
    P.rho[0] = 1.4 * c.sim->prm.rho0;
    return sph::classify_blowup_site(*c.sim, gaps0);
  }
};

}  // namespace

// The gaps at the start: r0 at the bed and the left wall, 0.0199 m at the right wall.
TEST_F(Site, GapsAtTheStart) {
  ASSERT_EQ(gaps0.size(), 3u);
  EXPECT_NEAR(gaps0[0], 0.01, 1e-6);
  EXPECT_NEAR(gaps0[1], 0.01, 1e-6);
  EXPECT_NEAR(gaps0[2], 0.0199, 1e-6);
}

TEST_F(Site, AtTheWallWithAGapIsTheGap) {
  const auto s = at(0.2049, 0.05);
  EXPECT_EQ(s.kind, sph::BlowupSite::Kind::Gap) << s.text;
  EXPECT_EQ(s.id, c.sim->P.id[0]);
  for (const char* part : {"the wall 'right'", "started 0.0199 m from the wall", "0.0099 m more than r0", "gap"})
    EXPECT_NE(s.text.find(part), std::string::npos) << part << "\n" << s.text;
}

TEST_F(Site, AtAWallWithoutAGapIsThatWall) {
  const auto s = at(0.004, 0.05);
  EXPECT_EQ(s.kind, sph::BlowupSite::Kind::Wall) << s.text;
  EXPECT_NE(s.text.find("the wall 'left'"), std::string::npos) << s.text;
  EXPECT_EQ(s.text.find("gap"), std::string::npos) << s.text;
}

TEST_F(Site, NextToABodyIsTheBody) {
  const auto s = at(0.05, 0.295);
  EXPECT_EQ(s.kind, sph::BlowupSite::Kind::Body) << s.text;
  EXPECT_NE(s.text.find("the body 'block'"), std::string::npos) << s.text;
}

TEST_F(Site, NextToAPartIsThePart) {
  const auto s = at(0.15, 0.295);
  EXPECT_EQ(s.kind, sph::BlowupSite::Kind::Part) << s.text;
  EXPECT_NE(s.text.find("'column'"), std::string::npos) << s.text;
}

TEST_F(Site, AloneInTheAirIsAFreeJet) {
  const auto s = at(0.1, 0.5);
  EXPECT_EQ(s.kind, sph::BlowupSite::Kind::FreeJet) << s.text;
  EXPECT_NE(s.text.find("0 fluid neighbours"), std::string::npos) << s.text;
}

TEST_F(Site, InTheMiddleOfTheWaterIsTheBulk) {
  const auto s = at(0.1, 0.05);
  EXPECT_EQ(s.kind, sph::BlowupSite::Kind::Bulk) << s.text;
}

// Without a spoiled particle the one with the largest density deviation is taken; a given id wins.
TEST_F(Site, TheParticleNamedOrTheWorst) {
  auto& P = c.sim->P;
  P.rho[5] = 1.1 * c.sim->prm.rho0;
  EXPECT_EQ(sph::classify_blowup_site(*c.sim, gaps0).id, P.id[5]);
  EXPECT_EQ(sph::classify_blowup_site(*c.sim, gaps0, P.id[7]).id, P.id[7]);
}
