// Cropping a case ([domain] crop_min, crop_max; geometry/crop.hpp): what stays is exactly what
// the full case has inside the box, the summary counts what went, a cut through fluid with no wall
// along it is pointed out, and a body across the crop box is refused with the key named.
#include <gtest/gtest.h>

#include <set>

#include <fmt/format.h>

#include "case_builder.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"

namespace {

const std::string kSolitary = std::string(SPH_SOURCE_DIR) + "/pipelines/solitary/solitary.toml";

sph::CaseInput solitary(const std::vector<std::string>& sets) {
  sph::CaseInput in = sph::parse_case_file(kSolitary, sph::case_schema());
  for (const auto& s : sets) sph::apply_override(in, sph::case_schema(), s);
  return in;
}

std::set<std::pair<long, long>> sites(const sph::Particles<2>& P, sph::Kind k) {
  std::set<std::pair<long, long>> out;  // positions in units of 1e-6 m
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == static_cast<std::uint8_t>(k))
      out.insert({std::lround(P.x[0][i] * 1e6), std::lround(P.x[1][i] * 1e6)});
  return out;
}

}  // namespace

TEST(Crop, KeepsExactlyTheFullCaseInsideTheBox) {
  sph::BuildSummary full_sum, crop_sum;
  const auto full = sph::build_case<2>(solitary({"resolution.h=0.04"}), &full_sum);
  const auto crop = sph::build_case<2>(
      solitary({"resolution.h=0.04", "domain.crop_min=[-0.1, -0.1]", "domain.crop_max=[1.5, 1.5]"}), &crop_sum);
  auto inside = [](const std::pair<long, long>& p) { return p.first <= 1500000; };
  std::set<std::pair<long, long>> expect;
  for (const auto& p : sites(full.particles, sph::Kind::Fluid))
    if (inside(p)) expect.insert(p);
  const auto kept = sites(crop.particles, sph::Kind::Fluid);
  EXPECT_EQ(kept, expect);
  EXPECT_LT(kept.size(), full.particles.count(sph::Kind::Fluid));
  EXPECT_EQ(crop.particles.count(sph::Kind::Body), full.particles.count(sph::Kind::Body));  // the block stays whole
  EXPECT_EQ(crop.walls.size(), full.walls.size());                                         // analytic walls stay
  for (std::size_t i = 0; i < crop.particles.size(); ++i) EXPECT_EQ(crop.particles.id[i], static_cast<long>(i));
  const std::size_t dropped = full.particles.count(sph::Kind::Fluid) - kept.size();
  EXPECT_NE(crop_sum.crop.find(fmt::format("dropped {} of {} fluid particles", dropped,
                                           full.particles.count(sph::Kind::Fluid))), std::string::npos)
      << crop_sum.crop;
  // the cut at x = 1.5 runs through the water and no wall lies along it
  EXPECT_NE(crop_sum.crop.find("note: the crop cuts through fluid at x = 1.5"), std::string::npos) << crop_sum.crop;
  EXPECT_NE(crop_sum.text().find("crop [-0.1, -0.1] - [1.5, 1.5]"), std::string::npos);
  EXPECT_TRUE(full_sum.crop.empty());
}

// Cropping at the right end wall cuts no fluid: no note.
TEST(Crop, NoNoteWhereAWallClosesTheCut) {
  sph::BuildSummary sum;
  const auto c = sph::build_case<2>(
      solitary({"resolution.h=0.04", "domain.crop_min=[-0.1, -0.1]", "domain.crop_max=[3.0, 0.7]"}), &sum);
  EXPECT_EQ(sum.crop.find("note:"), std::string::npos) << sum.crop;
  EXPECT_NE(sum.crop.find("dropped 0 of"), std::string::npos) << sum.crop;
  EXPECT_GT(c.particles.count(sph::Kind::Fluid), 0u);
}

TEST(Crop, RefusesACutBodyAndAHalfBox) {
  try {
    sph::build_case<2>(solitary({"resolution.h=0.04", "domain.crop_min=[0.1, -0.1]", "domain.crop_max=[3.1, 1.5]"}));
    FAIL() << "a body across the crop box was accepted";
  } catch (const sph::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("solitary.toml:"), std::string::npos) << m;
    EXPECT_NE(m.find("[body] min"), std::string::npos) << m;
    EXPECT_NE(m.find("the body 'block'"), std::string::npos) << m;
    EXPECT_NE(m.find("a body cannot be cut"), std::string::npos) << m;
  }
  try {
    sph::build_case<2>(solitary({"resolution.h=0.04", "domain.crop_min=[0.1, -0.1]"}));
    FAIL() << "crop_min without crop_max was accepted";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("give both crop_min and crop_max"), std::string::npos) << e.what();
  }
}

// A fixed body of particles wholly outside the box is dropped with its particles (it cannot act on
// what is kept); a moving one there is refused, naming the allowed cases.
TEST(Crop, DropsAFixedBodyOutsideTheBox) {
  sph::BuildSummary sum;
  const auto c = sph::build_case<2>(solitary({"resolution.h=0.04", "body[0].motion=\"fixed\"",
                                              "domain.crop_min=[0.35, -0.1]", "domain.crop_max=[3.1, 1.5]"}),
                                    &sum);
  EXPECT_TRUE(c.bodies.empty());
  EXPECT_EQ(c.particles.count(sph::Kind::Body), 0u);
  EXPECT_GT(c.particles.count(sph::Kind::Fluid), 0u);
  for (std::size_t i = 0; i < c.particles.size(); ++i) EXPECT_EQ(c.particles.id[i], static_cast<long>(i));
  EXPECT_NE(sum.crop.find("dropped the fixed bodies outside the box: block"), std::string::npos) << sum.crop;
  try {
    sph::build_case<2>(solitary({"resolution.h=0.04", "domain.crop_min=[0.35, -0.1]", "domain.crop_max=[3.1, 1.5]"}));
    FAIL() << "a moving body outside the crop box was accepted";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("or a fixed one wholly outside it"), std::string::npos) << e.what();
  }
}
