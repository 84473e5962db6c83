#include "house_model.hpp"

#include "mesh_import.hpp"
#include "mesh_test_shapes.hpp"
#include "mesh_topology.hpp"
#include "params/input_error.hpp"
#include "solid_query.hpp"
#include "surface_sampler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace sph::mesh;

namespace {

const HouseDesign kDesigns[] = {HouseDesign::Traditional, HouseDesign::Original, HouseDesign::Modified};

struct Bounds {
  Eigen::Vector3d lo, hi;
};
Bounds part_bounds(const TriMesh& m, const std::string& name) {
  const int p = find_part(m, name);
  EXPECT_GE(p, 0) << name;
  Bounds b;
  bounding_box(m, b.lo, b.hi, p);
  return b;
}
// Area of the part's faces whose outward normal is n (unit axis direction).
double facing_area(const TriMesh& m, int part, const Eigen::Vector3d& n) {
  double a = 0;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t)
    if (m.tri_part[t] == part) {
      const Eigen::Vector3d c = triangle_cross(m, t);
      if (c.normalized().dot(n) > 1 - 1e-9) a += 0.5 * c.norm();
    }
  return a;
}
// Horizontal projection of the upward-facing area of a part.
double projected_up_area(const TriMesh& m, int part) {
  double a = 0;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t)
    if (m.tri_part[t] == part) a += std::max(0.0, 0.5 * triangle_cross(m, t).z());
  return a;
}

}  // namespace

TEST(HouseModel, EveryPartIsAClosedOutwardSolid) {
  for (HouseDesign d : kDesigns) {
    const TriMesh m = make_house(d);
    SCOPED_TRACE(m.source);
    for (int p = 0; p < static_cast<int>(m.part_names.size()); ++p) {
      TriMesh one;
      one.vertices = m.vertices;
      one.part_names = {m.part_names[p]};
      for (std::size_t t = 0; t < m.triangles.size(); ++t)
        if (m.tri_part[t] == p) one.triangles.push_back(m.triangles[t]), one.tri_part.push_back(0);
      const EdgeReport r = check_edges(one);
      EXPECT_TRUE(r.closed()) << m.part_names[p];
      EXPECT_EQ(r.misoriented_edges, 0) << m.part_names[p];
      EXPECT_GT(signed_volume(one), 0) << m.part_names[p];
    }
  }
}

TEST(HouseModel, PartNames) {
  const TriMesh t = make_house(HouseDesign::Traditional);
  EXPECT_EQ(t.part_names, (std::vector<std::string>{"floor", "front_wall", "rear_wall",
                                                     "side_wall_left", "side_wall_right", "roof"}));
  const TriMesh m = make_house(HouseDesign::Modified);
  EXPECT_EQ(m.part_names,
            (std::vector<std::string>{"floor", "front_column_left", "front_column_right",
                                      "rear_column_left", "rear_column_right",
                                      "side_wall_left_front", "side_wall_left_rear",
                                      "side_wall_right_front", "side_wall_right_rear", "roof"}));
  const TriMesh o = make_house(HouseDesign::Original);
  EXPECT_EQ(o.part_names.size(), m.part_names.size() + 4);
  EXPECT_GE(find_part(o, "pier_front_left"), 0);
}

TEST(HouseModel, Table2Dimensions) {
  const HouseDims h;
  for (HouseDesign d : kDesigns) {
    const TriMesh m = make_house(d);
    SCOPED_TRACE(m.source);
    const double base = d == HouseDesign::Original ? 0.02 : 0.0;
    Eigen::Vector3d lo, hi;
    bounding_box(m, lo, hi);
    EXPECT_NEAR(lo.x(), 0.0, 1e-12);
    EXPECT_NEAR(hi.x(), 0.36, 1e-12);
    EXPECT_NEAR(lo.y(), -0.10, 1e-12);
    EXPECT_NEAR(hi.y(), 0.10, 1e-12);
    EXPECT_NEAR(lo.z(), 0.0, 1e-12);
    EXPECT_NEAR(hi.z(), base + 0.15, 1e-12);  // base floor to roof top 0.15 m

    const int roof = find_part(m, "roof"), floor = find_part(m, "floor");
    EXPECT_NEAR(projected_up_area(m, roof), 0.36 * 0.20, 1e-12);  // projected roof area
    EXPECT_NEAR(facing_area(m, floor, {0, 0, 1}), 0.36 * 0.20, 1e-12);  // base floor area
    EXPECT_NEAR(part_bounds(m, "floor").lo.z(), base, 1e-12);
    // Roof slope 24 degrees: upward faces make that angle with the horizontal.
    for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t)
      if (m.tri_part[t] == roof && triangle_cross(m, t).z() > 0) {
        EXPECT_NEAR(std::acos(triangle_cross(m, t).normalized().z()) * 180 / M_PI, 24.0, 1e-9);
      }
    EXPECT_NEAR(house_eave_height(d, h), base + 0.15 - 0.10 * std::tan(24 * M_PI / 180), 1e-12);

    // Walls: outer plan 0.30 m x 0.20 m ("cross section" of Table 2), centred on the floor.
    Eigen::Vector3d wlo = Eigen::Vector3d::Constant(1e9), whi = -wlo;
    for (int p = 0; p < static_cast<int>(m.part_names.size()); ++p) {
      const std::string& n = m.part_names[p];
      if (n == "roof" || n == "floor" || n.rfind("pier", 0) == 0) continue;
      Eigen::Vector3d a, b;
      bounding_box(m, a, b, p);
      wlo = wlo.cwiseMin(a), whi = whi.cwiseMax(b);
    }
    EXPECT_NEAR(wlo.x(), 0.03, 1e-12);
    EXPECT_NEAR(whi.x() - wlo.x(), 0.30, 1e-12);
    EXPECT_NEAR(whi.y() - wlo.y(), 0.20, 1e-12);
    EXPECT_NEAR(wlo.z(), base + h.floor_thickness, 1e-12);
    EXPECT_NEAR(whi.z(), house_eave_height(d, h), 1e-12);
  }
}

TEST(HouseModel, OpeningsAndDoorsOfTheResistantDesigns) {
  for (HouseDesign d : {HouseDesign::Original, HouseDesign::Modified}) {
    const TriMesh m = make_house(d);
    SCOPED_TRACE(m.source);
    // 0.11 m opening in the middle of both end walls.
    for (const char* end : {"front", "rear"}) {
      const Bounds l = part_bounds(m, std::string(end) + "_column_left");
      const Bounds r = part_bounds(m, std::string(end) + "_column_right");
      EXPECT_NEAR(l.lo.y() - r.hi.y(), 0.11, 1e-12) << end;
      EXPECT_NEAR(l.lo.y() + r.hi.y(), 0.0, 1e-12) << end;  // centred
    }
    // 0.05 m door in the middle of both side walls, floor to eaves.
    for (const char* side : {"left", "right"}) {
      const Bounds f = part_bounds(m, std::string("side_wall_") + side + "_front");
      const Bounds r = part_bounds(m, std::string("side_wall_") + side + "_rear");
      EXPECT_NEAR(r.lo.x() - f.hi.x(), 0.05, 1e-12) << side;
      EXPECT_NEAR(r.lo.x() + f.hi.x(), 0.36, 1e-12) << side;
    }
    // Front face area seen by the wave: half the width of the traditional end wall is gone.
    const TriMesh t = make_house(HouseDesign::Traditional);
    double front = 0;
    for (int p = 0; p < static_cast<int>(m.part_names.size()); ++p)
      if (m.part_names[p].rfind("front_", 0) == 0) front += facing_area(m, p, {-1, 0, 0});
    const double trad_front = facing_area(t, find_part(t, "front_wall"), {-1, 0, 0});
    const double wall_h = house_eave_height(d, HouseDims{}) - house_floor_bottom(d, HouseDims{}) - 0.01;
    EXPECT_NEAR(front, 0.09 * wall_h, 1e-12);
    EXPECT_NEAR(trad_front, 0.20 * wall_h - 0.04 * 0.03, 1e-12);  // minus the window
  }
  const Bounds pier = part_bounds(make_house(HouseDesign::Original), "pier_front_left");
  EXPECT_NEAR(pier.lo.z(), 0.0, 1e-12);
  EXPECT_NEAR(pier.hi.z(), 0.02, 1e-12);
}

TEST(HouseModel, PartsDoNotOverlap) {
  for (HouseDesign d : kDesigns) {
    const TriMesh m = make_house(d);
    SCOPED_TRACE(m.source);
    const SolidQuery q(m);
    // Interior points of each part's faces, pushed slightly inward, lie in no other part.
    const SurfaceSamples s = sample_surface(m, 0.005);
    for (std::size_t i = 0; i < s.points.size(); i += 7) {
      const Eigen::Vector3d p = s.points[i] - 1e-4 * s.normals[i];
      for (int o = 0; o < q.num_parts(); ++o)
        if (o != s.part[i]) {
          ASSERT_FALSE(q.inside_part(p, o)) << m.part_names[s.part[i]] << " in " << m.part_names[o];
        }
      ASSERT_TRUE(q.inside_part(p, s.part[i]));
    }
  }
}

TEST(HouseModel, CommittedMeshesMatchTheGenerator) {
  for (HouseDesign d : kDesigns) {
    const std::string file =
        std::string(SPH_SOURCE_DIR) + "/meshes/house_" + house_design_name(d) + ".obj";
    ASSERT_TRUE(std::filesystem::exists(file)) << file << " (run the houses_meshes target)";
    const TriMesh f = load_mesh(test::at(file));
    const TriMesh g = make_house(d);
    ASSERT_EQ(f.part_names, g.part_names) << file;
    for (int p = 0; p < static_cast<int>(g.part_names.size()); ++p) {
      EXPECT_NEAR(surface_area(f, p), surface_area(g, p), 1e-6) << file << " " << g.part_names[p];
      EXPECT_NEAR(signed_volume(f, p), signed_volume(g, p), 1e-7) << file << " " << g.part_names[p];
    }
  }
}

TEST(HouseModel, RefusesImpossibleDimensions) {
  HouseDims h;
  h.end_opening_width = 0.19;
  EXPECT_THROW(make_house(HouseDesign::Modified, h), sph::InputError);
  h = {};
  h.roof_slope_deg = 80;
  EXPECT_THROW(make_house(HouseDesign::Traditional, h), sph::InputError);
  h = {};
  h.ridge_along_x = false;  // the other ridge choice also builds
  EXPECT_TRUE(check_edges(make_house(HouseDesign::Original, h)).closed());
}
