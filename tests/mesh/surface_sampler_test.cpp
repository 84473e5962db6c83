#include "surface_sampler.hpp"

#include "mesh_import.hpp"
#include "mesh_test_shapes.hpp"
#include "params/input_error.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace sph::mesh;

namespace {

// Smallest distance between two samples (brute force; the tests keep counts small).
double min_gap(const SurfaceSamples& s) {
  double best = 1e300;
  for (std::size_t i = 0; i < s.points.size(); ++i)
    for (std::size_t j = i + 1; j < s.points.size(); ++j)
      best = std::min(best, (s.points[i] - s.points[j]).norm());
  return best;
}

}  // namespace

TEST(SurfaceSampler, CubeGetsExactlyAreaOverSpacingSquared) {
  const double h = 0.1;
  const SurfaceSamples s = sample_surface(test::cube(), h);
  EXPECT_EQ(s.points.size(), 600u);  // 6 faces of 10 x 10, diagonals not doubled
  ASSERT_EQ(s.normals.size(), s.points.size());
  ASSERT_EQ(s.part.size(), s.points.size());
  const Eigen::Vector3d c(0.5, 0.5, 0.5);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    EXPECT_NEAR(s.normals[i].norm(), 1.0, 1e-12);
    EXPECT_GT(s.normals[i].dot(s.points[i] - c), 0.0);  // outward
    EXPECT_EQ(s.part[i], 0);
  }
  EXPECT_NEAR(min_gap(s), h / std::sqrt(2.0), 1e-9);  // closest pair: across a cube edge
}

TEST(SurfaceSampler, InvertedCubeStillGetsOutwardNormals) {
  TriMesh c = test::cube();
  for (auto& t : c.triangles) std::swap(t[1], t[2]);
  const SurfaceSamples s = sample_surface(c, 0.25);
  for (std::size_t i = 0; i < s.points.size(); ++i)
    EXPECT_GT(s.normals[i].dot(s.points[i] - Eigen::Vector3d(0.5, 0.5, 0.5)), 0.0);
}

TEST(SurfaceSampler, SphereCountWithinFivePercent) {
  const TriMesh sph = test::sphere(1.0, 64, 32);
  for (double h : {0.05, 0.1}) {
    const SurfaceSamples s = sample_surface(sph, h);
    const double expected = surface_area(sph) / (h * h);
    EXPECT_NEAR(static_cast<double>(s.points.size()) / expected, 1.0, 0.05) << "h = " << h;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      EXPECT_NEAR(s.points[i].norm(), 1.0, 0.01);
      EXPECT_GT(s.normals[i].dot(s.points[i]), 0.99);
    }
  }
}

TEST(SurfaceSampler, DeterministicAndPartsKept) {
  TriMesh two = test::cube(1.0, "a");
  TriMesh b = test::cube(0.5, "b");
  transform_mesh(b, 1.0, 30.0, Eigen::Vector3d(3, 0, 0));
  append(two, b);
  const SurfaceSamples s1 = sample_surface(two, 0.05), s2 = sample_surface(two, 0.05);
  ASSERT_EQ(s1.points.size(), s2.points.size());
  for (std::size_t i = 0; i < s1.points.size(); ++i) ASSERT_EQ(s1.points[i], s2.points[i]);
  std::size_t in_b = 0;
  for (int p : s1.part) in_b += p == 1;
  EXPECT_EQ(s1.points.size() - in_b, 2400u);
  EXPECT_NEAR(static_cast<double>(in_b), 1.5 / 0.0025, 0.05 * 600);
  // No two samples of a face coincide.
  std::set<std::tuple<double, double, double>> seen;
  for (const auto& p : s1.points) EXPECT_TRUE(seen.insert({p.x(), p.y(), p.z()}).second);
}

TEST(SurfaceSampler, LoadedFilesSampleLikeTheSource) {
  test::TempDir dir;
  const TriMesh sph = test::sphere(1.0, 48, 24);
  for (auto f : {test::Format::BinaryStl, test::Format::Ply}) {
    const TriMesh m = load_mesh(test::at(test::write_as(sph, f, dir, "s")));
    const SurfaceSamples s = sample_surface(m, 0.1);
    EXPECT_NEAR(s.points.size() / (surface_area(m) / 0.01), 1.0, 0.05);
  }
}

TEST(SurfaceSampler, RefusesBadSpacing) {
  EXPECT_THROW(sample_surface(test::cube(), 0.0), sph::InputError);
  EXPECT_THROW(sample_surface(test::cube(), -1.0), sph::InputError);
}
