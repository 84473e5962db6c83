// The values a case derives from its keys (params/derived_params.hpp), against the rules the
// keys' help states: dx = h / h_over_dx; r0 = 0 means dx; D = 0 means 5 g H, H at least dx.
#include <gtest/gtest.h>

#include "params/case_input.hpp"
#include "params/case_schema.hpp"
#include "params/derived_params.hpp"

namespace {

sph::CaseInput parse(const std::string& physics, const std::string& resolution = "h = 0.02\n") {
  return sph::parse_case_text("[case]\ndim = 2\n[resolution]\n" + resolution + "[time]\nend = 1\n[domain]\n"
                              "min = [0, 0]\nmax = [1, 1]\n[physics]\n" + physics,
                              "derived.toml", sph::case_schema());
}

std::string help(const std::string& section, const std::string& key) {
  return sph::case_schema().find(section)->find(key)->help;
}

}  // namespace

TEST(DerivedParams, RulesAreTheDocumentedOnes) {
  EXPECT_NE(help("physics", "r0").find("0 = dx"), std::string::npos);
  EXPECT_NE(help("physics", "D").find("0 = 5 g H"), std::string::npos);
  EXPECT_NE(help("physics", "D").find("at least dx"), std::string::npos);
  EXPECT_NE(help("resolution", "h_over_dx").find("h divided by the fluid lattice spacing dx"), std::string::npos);
}

TEST(DerivedParams, LatticeSpacingIsHOverHOverDx) {
  EXPECT_EQ(sph::lattice_spacing(parse("")["resolution"]), 0.02);  // h_over_dx = 1 by default
  EXPECT_EQ(sph::lattice_spacing(parse("", "h = 0.02\nh_over_dx = 1.25\n")["resolution"]), 0.02 / 1.25);
}

TEST(DerivedParams, RepulsionDefaultsToDxAndFiveGH) {
  const double dx = 0.02;
  auto c = sph::repulsion_constants(parse("")["physics"], dx, 0.3);
  EXPECT_EQ(c.r0, dx);
  EXPECT_EQ(c.D, 5.0 * 9.8 * 0.3);
  c = sph::repulsion_constants(parse("g = 9.81\n")["physics"], dx, 0.5);
  EXPECT_EQ(c.D, 5.0 * 9.81 * 0.5);
  c = sph::repulsion_constants(parse("")["physics"], dx, 0.005);  // H below dx (and no fluid): dx
  EXPECT_EQ(c.D, 5.0 * 9.8 * dx);
  c = sph::repulsion_constants(parse("")["physics"], dx, 0.0);
  EXPECT_EQ(c.D, 5.0 * 9.8 * dx);
  c = sph::repulsion_constants(parse("g = 0\n")["physics"], dx, 0.3);  // no gravity: no repulsion
  EXPECT_EQ(c.D, 0.0);
}

TEST(DerivedParams, RepulsionGivenValuesAreKept) {
  const auto c = sph::repulsion_constants(parse("r0 = 0.015\nD = 7.5\n")["physics"], 0.02, 0.3);
  EXPECT_EQ(c.r0, 0.015);
  EXPECT_EQ(c.D, 7.5);
}
