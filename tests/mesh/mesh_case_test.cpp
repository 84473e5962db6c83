// [[mesh]] entries in a case file: the case builder (sphgeometry) with the mesh loader of
// sphmesh registered, as sphgeom does.
#include "case_builder.hpp"
#include "mesh_import.hpp"
#include "mesh_solid_provider.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"
#include "solid_query.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

namespace {

const std::string kHouse = std::string(SPH_SOURCE_DIR) + "/meshes/house_traditional.obj";

// A flume of analytic walls, water 0.25 m deep, the house in the middle of it (x = 0.02 ... 0.38).
std::string flume_case(const std::string& mesh_file, const std::string& extra = "") {
  return R"([case]
name = "house_in_flume"
dim = 3
[resolution]
h = 0.02
[time]
end = 0.1
[domain]
min = [-0.4, -0.3, -0.1]
max = [0.8, 0.3, 0.5]
[[wall]]
point = [0, 0, 0]
normal = [0, 0, 1]
tag = "bottom"
[[wall]]
point = [-0.3, 0, 0]
normal = [1, 0, 0]
tag = "inlet"
[[wall]]
point = [0.7, 0, 0]
normal = [-1, 0, 0]
tag = "outlet"
[[wall]]
point = [0, -0.25, 0]
normal = [0, 1, 0]
tag = "right"
[[wall]]
point = [0, 0.25, 0]
normal = [0, -1, 0]
tag = "left"
[[fluid]]
min = [-0.3, -0.25, 0]
max = [0.7, 0.25, 0.25]
[[mesh]]
file = ")" + mesh_file + R"("
translate = [0.02, 0, 0]
)" + extra;
}

sph::CaseInput parse(const std::string& text, const std::string& file = "/tmp/mesh_case.toml") {
  return sph::parse_case_text(text, file, sph::case_schema());
}

struct RegisterLoader {
  RegisterLoader() { sph::mesh::register_mesh_loader(); }
};
const RegisterLoader register_once;

}  // namespace

TEST(MeshCase, HouseInFlume) {
  sph::BuildSummary sum;
  const auto cd = sph::build_case<3>(parse(flume_case(kHouse)), &sum);
  const auto& P = cd.particles;

  std::set<std::string> btags;
  std::size_t nfluid = 0, nbound = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] == static_cast<int>(sph::Kind::Fluid)) {
      ++nfluid;
    } else {
      ++nbound;
      btags.insert(cd.tags.at(P.tag[i]));
    }
  }
  EXPECT_GT(nfluid, 1000u);
  EXPECT_GT(nbound, 100u);
  EXPECT_TRUE(btags.count("front_wall"));
  EXPECT_TRUE(btags.count("roof"));
  EXPECT_TRUE(btags.count("floor"));

  // The summary lists each part with its count.
  const std::string text = sum.text();
  EXPECT_NE(text.find("front_wall"), std::string::npos);
  EXPECT_NE(text.find("roof"), std::string::npos);

  sph::mesh::MeshPlacement pl;
  pl.file = kHouse;
  pl.translate = Eigen::Vector3d(0.02, 0, 0);
  const sph::mesh::SolidQuery q(sph::mesh::load_mesh(pl));
  std::size_t inside = 0, near = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != static_cast<int>(sph::Kind::Fluid)) continue;
    const Eigen::Vector3d p(P.x[0][i], P.x[1][i], P.x[2][i]);
    if (q.inside(p)) ++inside;
    if (q.distance(p) < cd.r0 * (1 - 1e-6)) ++near;
  }
  EXPECT_EQ(inside, 0u);
  EXPECT_EQ(near, 0u);

  // Deterministic: the same case gives the same particles.
  const auto again = sph::build_case<3>(parse(flume_case(kHouse)));
  ASSERT_EQ(again.particles.size(), P.size());
  for (std::size_t i = 0; i < P.size(); ++i)
    for (int d = 0; d < 3; ++d) ASSERT_EQ(again.particles.x[d][i], P.x[d][i]);
}

// [mesh] inset = 0.5: the boundary particles sit inside the solid, in the middle of a wall thinner
// than twice the inset, and the fluid comes r0 - inset = dx/2 from the surface instead of r0 (the
// opening of a door keeps its width); the dummy model refuses it.
TEST(MeshCase, InsetSetsTheParticlesIntoTheSolid) {
  const auto plain = sph::build_case<3>(parse(flume_case(kHouse)));
  const auto cd = sph::build_case<3>(parse(flume_case(kHouse, "inset = 0.5\n")));
  sph::mesh::MeshPlacement pl;
  pl.file = kHouse;
  pl.translate = Eigen::Vector3d(0.02, 0, 0);
  const sph::mesh::SolidQuery q(sph::mesh::load_mesh(pl));
  const double dx = 0.02, inset = 0.5 * dx;
  auto closest_fluid = [&](const sph::CaseData<3>& c) {
    double m = 1e9;
    for (std::size_t i = 0; i < c.particles.size(); ++i)
      if (c.particles.kind[i] == static_cast<int>(sph::Kind::Fluid))
        m = std::min(m, q.distance({c.particles.x[0][i], c.particles.x[1][i], c.particles.x[2][i]}));
    return m;
  };
  std::size_t house = 0, on_surface = 0, outside = 0, mid_front = 0;
  const auto& P = cd.particles;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] == static_cast<int>(sph::Kind::Fluid) || cd.tags.at(P.tag[i]) == "bottom") continue;
    const Eigen::Vector3d p(P.x[0][i], P.x[1][i], P.x[2][i]);
    if (p.x() < 0.0 || p.x() > 0.4) continue;  // the house: x = 0.02 ... 0.38
    ++house;
    if (!q.inside(p)) ++outside;
    if (q.distance(p) < 1e-9) ++on_surface;
    // the front wall (x = 0.05 ... 0.06): its faces' particles meet in its middle
    if (cd.tags.at(P.tag[i]) == "front_wall" && std::abs(p.x() - 0.055) < 1e-9) ++mid_front;
  }
  EXPECT_GT(house, 100u);
  EXPECT_EQ(outside, 0u);
  EXPECT_EQ(on_surface, 0u);
  EXPECT_GT(mid_front, 20u);
  EXPECT_GE(closest_fluid(cd), (cd.r0 - inset) * (1 - 1e-6));
  EXPECT_LT(closest_fluid(cd), cd.r0 * (1 - 1e-3));
  EXPECT_GE(closest_fluid(plain), cd.r0 * (1 - 1e-6));
  EXPECT_GT(cd.particles.count(sph::Kind::Fluid), plain.particles.count(sph::Kind::Fluid));
  try {
    sph::build_case<3>(parse(flume_case(kHouse, "inset = 0.5\n") + "[physics]\nboundary = \"dummy\"\n"));
    FAIL() << "inset with the dummy model was accepted";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("[mesh] inset"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("allowed: inset = 0"), std::string::npos) << e.what();
  }
}

// boundary = "dummy": the loader fills each part of the house with particles on the lattice, inside
// it and within the requested depth of its surface (at dx = 0.005 m every 0.01 m wall holds rows).
TEST(MeshCase, DummyFillReachesEveryPart) {
  sph::MeshRequest req;
  req.file = kHouse;
  req.where = "test";
  req.spacing = 0.005;
  req.dummy_depth = 0.01;
  const auto solid = sph::mesh_loader()(req);
  sph::mesh::MeshPlacement pl;
  pl.file = kHouse;
  const sph::mesh::SolidQuery q(sph::mesh::load_mesh(pl));
  std::vector<std::size_t> per_part(solid->part_names.size(), 0);
  std::size_t outside = 0, deep = 0;
  for (std::size_t k = 0; k < solid->points.size(); ++k) {
    ++per_part.at(static_cast<std::size_t>(solid->point_part[k]));
    if (!q.inside(solid->points[k])) ++outside;
    if (q.distance(solid->points[k]) > req.dummy_depth + 1e-9) ++deep;
  }
  for (std::size_t k = 0; k < per_part.size(); ++k) EXPECT_GT(per_part[k], 0u) << solid->part_names[k];
  EXPECT_EQ(outside, 0u);
  EXPECT_EQ(deep, 0u);
  EXPECT_EQ(solid->inset, 0.0);
}

TEST(MeshCase, OneTagAndSolidFill) {
  const auto surf = sph::build_case<3>(parse(flume_case(kHouse, "tag = \"house\"\n")));
  const auto solid = sph::build_case<3>(parse(flume_case(kHouse, "tag = \"house\"\nfill = \"solid\"\n")));
  auto count = [](const sph::CaseData<3>& cd, const std::string& tag) {
    const auto it = std::find(cd.tags.begin(), cd.tags.end(), tag);
    if (it == cd.tags.end()) return std::size_t{0};
    const int t = static_cast<int>(it - cd.tags.begin());
    return static_cast<std::size_t>(std::count(cd.particles.tag.begin(), cd.particles.tag.end(), t));
  };
  EXPECT_EQ(std::find(surf.tags.begin(), surf.tags.end(), "roof"), surf.tags.end());
  EXPECT_GT(count(surf, "house"), 100u);
  EXPECT_GT(count(solid, "house"), count(surf, "house"));
}

TEST(MeshCase, RelativePathFromCaseFileDirectory) {
  const std::string dir = std::string(SPH_SOURCE_DIR) + "/meshes";
  const auto cd = sph::build_case<3>(parse(flume_case("house_traditional.obj"), dir + "/case.toml"));
  EXPECT_NE(std::find(cd.tags.begin(), cd.tags.end(), "roof"), cd.tags.end());
}

TEST(MeshCase, RefusedIn2D) {
  const std::string text = R"([case]
dim = 2
[resolution]
h = 0.02
[time]
end = 0.1
[domain]
min = [0, 0]
max = [1, 1]
[[fluid]]
min = [0, 0]
max = [0.5, 0.5]

[[mesh]]
file = ")" + kHouse + "\"\n";
  try {
    sph::build_case<2>(parse(text, "flat.toml"));
    FAIL() << "expected an InputError";
  } catch (const sph::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("flat.toml:14"), std::string::npos) << msg;
    EXPECT_NE(msg.find("3D"), std::string::npos) << msg;
  }
}

TEST(MeshCase, MissingFileNamed) {
  try {
    sph::build_case<3>(parse(flume_case("no_such_house.obj"), "/tmp/flume.toml"));
    FAIL() << "expected an InputError";
  } catch (const sph::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("no_such_house.obj"), std::string::npos) << msg;
    EXPECT_NE(msg.find("/tmp/flume.toml:"), std::string::npos) << msg;
  }
}

// [[mesh]] rotate (issue 24): the house turned in plan about its own centre keeps that centre
// (the centre of its boundary particles within a spacing); rotate_z with rotate is refused,
// naming the line and what is allowed; an angle beyond 360 is refused.
TEST(MeshCase, RotateInPlanAboutTheHouseCentre) {
  auto centre = [](const sph::CaseData<3>& cd) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (std::size_t i = 0; i < cd.particles.size(); ++i) {
      if (cd.particles.kind[i] == static_cast<int>(sph::Kind::Fluid)) continue;
      const auto& name = cd.tags.at(cd.particles.tag[i]);
      if (name != "house") continue;
      const Eigen::Vector3d p(cd.particles.x[0][i], cd.particles.x[1][i], cd.particles.x[2][i]);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    return std::pair{Eigen::Vector3d(0.5 * (lo + hi)), Eigen::Vector3d(hi - lo)};
  };
  const auto plain = sph::build_case<3>(parse(flume_case(kHouse, "tag = \"house\"\n")));
  const auto turned = sph::build_case<3>(parse(flume_case(kHouse, "tag = \"house\"\nrotate = [0, 0, 90]\n")));
  const auto [c0, e0] = centre(plain);
  const auto [c1, e1] = centre(turned);
  const double ds = 0.5 * 0.02;  // boundary spacing dx/2
  EXPECT_LT((c1 - c0).norm(), ds) << c0.transpose() << " / " << c1.transpose();
  EXPECT_NEAR(e1.x(), e0.y(), ds);  // turned in plan: the extents in x and y swap
  EXPECT_NEAR(e1.y(), e0.x(), ds);
  EXPECT_NEAR(e1.z(), e0.z(), ds);  // (the surface is sampled anew after the turn)

  try {
    sph::build_case<3>(parse(flume_case(kHouse, "rotate_z = 10\nrotate = [0, 0, 10]\n")));
    ADD_FAILURE() << "rotate_z with rotate was accepted";
  } catch (const sph::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("/tmp/mesh_case.toml:38: [mesh] rotate: rotate_z and rotate are both given; allowed: one of them"),
              std::string::npos) << m;
  }
  try {
    sph::build_case<3>(parse(flume_case(kHouse, "rotate = [0, 400, 0]\n")));
    ADD_FAILURE() << "rotate = 400 deg was accepted";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/mesh_case.toml:37: [mesh] rotate = [0, 400, 0] is out of range; "
                                         "allowed: each angle in [-360, 360] deg"), std::string::npos) << e.what();
  }
}
