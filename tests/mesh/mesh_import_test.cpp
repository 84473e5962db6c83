#include "mesh_import.hpp"

#include "mesh_test_shapes.hpp"
#include "mesh_topology.hpp"
#include "params/input_error.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace sph::mesh;
using test::Format;

namespace {

const Format kFormats[] = {Format::AsciiStl, Format::BinaryStl, Format::Obj, Format::Ply, Format::Off};

// Expects load_mesh to throw sph::InputError whose message names the file and contains what.
void expect_refused(const MeshPlacement& pl, const std::string& what) {
  try {
    load_mesh(pl);
    ADD_FAILURE() << pl.file << " was accepted";
  } catch (const sph::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(pl.file), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

MeshPlacement placed(const std::string& f) {
  MeshPlacement p = test::at(f);
  p.scale = 0.5;
  p.translate = {4, 0, 1};
  p.rotate_z_deg = 90;
  return p;
}

MeshPlacement zero_scale(const std::string& f) {
  MeshPlacement p = test::at(f);
  p.scale = 0;
  return p;
}

}  // namespace

TEST(MeshImport, CubeAndSphereInEveryFormat) {
  test::TempDir dir;
  const TriMesh sph = test::sphere(1.0, 48, 24);
  for (Format f : kFormats) {
    SCOPED_TRACE(test::format_ext(f));
    const TriMesh c = load_mesh(test::at(test::write_as(test::cube(), f, dir, "cube")));
    EXPECT_EQ(c.triangles.size(), 12u);
    EXPECT_EQ(c.vertices.size(), 8u);
    EXPECT_TRUE(c.closed);
    EXPECT_NEAR(signed_volume(c), 1.0, 1e-6);
    EXPECT_NEAR(surface_area(c), 6.0, 1e-6);
    const TriMesh s = load_mesh(test::at(test::write_as(sph, f, dir, "sphere")));
    EXPECT_EQ(s.triangles.size(), sph.triangles.size());
    EXPECT_EQ(s.vertices.size(), sph.vertices.size());
    EXPECT_NEAR(signed_volume(s), signed_volume(sph), 1e-5);
    EXPECT_GT(signed_volume(s), 4.0);
  }
}

TEST(MeshImport, InvertedFileIsOrientedOutward) {
  test::TempDir dir;
  TriMesh c = test::cube();
  for (auto& t : c.triangles) std::swap(t[1], t[2]);
  const TriMesh m = load_mesh(test::at(test::write_as(c, Format::Obj, dir, "inv")));
  EXPECT_NEAR(signed_volume(m), 1.0, 1e-9);
}

TEST(MeshImport, PlacementScaleRotateTranslate) {
  test::TempDir dir;
  const std::string f = test::write_as(test::cube(), Format::BinaryStl, dir, "c");
  const TriMesh m = load_mesh(placed(f));
  Eigen::Vector3d lo, hi;
  bounding_box(m, lo, hi);
  // Cube [0,1]^3 scaled to [0,0.5]^3, rotated by 90 deg: x in [-0.5,0], y in [0,0.5].
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(3.5, 0, 1), 1e-6)) << lo.transpose();
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(4.0, 0.5, 1.5), 1e-6)) << hi.transpose();
  EXPECT_NEAR(signed_volume(m), 0.125, 1e-6);
}

TEST(MeshImport, ObjGroupsBecomePartsAndTagMergesThem) {
  test::TempDir dir;
  TriMesh two = test::cube(1.0, "left");
  TriMesh b = test::cube(1.0, "right");
  transform_mesh(b, 1.0, 0.0, Eigen::Vector3d(2, 0, 0));
  append(two, b);
  const std::string f = test::write_as(two, Format::Obj, dir, "two");
  const TriMesh m = load_mesh(test::at(f));
  ASSERT_EQ(m.part_names.size(), 2u);
  EXPECT_EQ(m.part_names[0], "left");
  EXPECT_EQ(m.part_names[1], "right");
  EXPECT_NEAR(signed_volume(m, find_part(m, "right")), 1.0, 1e-9);
  Eigen::Vector3d lo, hi;
  bounding_box(m, lo, hi, find_part(m, "right"));
  EXPECT_NEAR(lo.x(), 2.0, 1e-9);
  const TriMesh one = load_mesh(test::at(f, "block"));
  ASSERT_EQ(one.part_names.size(), 1u);
  EXPECT_EQ(one.part_names[0], "block");
  EXPECT_NEAR(signed_volume(one), 2.0, 1e-9);
}

TEST(MeshImport, RefusesBadFiles) {
  test::TempDir dir;
  expect_refused(test::at(dir.file("missing.stl")), "no such file");
  std::ofstream(dir.file("empty.stl")).close();
  expect_refused(test::at(dir.file("empty.stl")), "empty");
  std::ofstream(dir.file("cube.3ds")) << "x";
  expect_refused(test::at(dir.file("cube.3ds")), "unsupported");
  std::ofstream(dir.file("junk.obj")) << "this is not a mesh\n";
  expect_refused(test::at(dir.file("junk.obj")), "");

  const TriMesh c = test::cube();
  test::write_binary_stl(c, dir.file("trunc.stl"), 84 + 50 * 5 + 17);
  expect_refused(test::at(dir.file("trunc.stl")), "");

  TriMesh nan = c;
  nan.vertices[5].y() = std::nan("");
  for (Format f : {Format::AsciiStl, Format::Obj, Format::BinaryStl}) {
    SCOPED_TRACE(test::format_ext(f));
    expect_refused(test::at(test::write_as(nan, f, dir, "nan")), "NaN vertex");
  }

  TriMesh open = c;
  open.triangles.resize(11);
  open.tri_part.resize(11);
  expect_refused(test::at(test::write_as(open, Format::Obj, dir, "open")), "3 boundary edges");

  TriMesh fin = c;
  fin.vertices.emplace_back(0.5, -1.0, -1.0);
  fin.triangles.push_back({0, 1, 8});
  fin.tri_part.push_back(0);
  expect_refused(test::at(test::write_as(fin, Format::Obj, dir, "fin")), "non-manifold");

  TriMesh flat = c;  // every triangle collapsed onto a line
  for (auto& v : flat.vertices) v = Eigen::Vector3d(v.x(), 0, 0);
  expect_refused(test::at(test::write_as(flat, Format::Obj, dir, "flat")), "degenerate");

  expect_refused(zero_scale(test::write_as(c, Format::Obj, dir, "ok")), "scale");
}

TEST(MeshImport, AllowOpenLoadsForSamplingOnly) {
  test::TempDir dir;
  TriMesh open = test::cube();
  open.triangles.resize(10);  // no top
  open.tri_part.resize(10);
  const std::string f = test::write_as(open, Format::Ply, dir, "open");
  const TriMesh m = load_mesh(test::at(f, "", true));
  EXPECT_FALSE(m.closed);
  ASSERT_FALSE(m.warnings.empty());
  EXPECT_NE(m.warnings[0].find("boundary edges"), std::string::npos);
}

TEST(MeshImport, FewDegenerateTrianglesAreDroppedWithWarning) {
  test::TempDir dir;
  TriMesh s = test::sphere(1.0, 32, 16);
  // A zero-area sliver: its three vertices are existing vertices on one straight line is hard
  // to make; a triangle repeating a vertex of its own is the common CAD artefact.
  s.triangles.push_back({5, 5, 6});
  s.tri_part.push_back(0);
  const TriMesh m = load_mesh(test::at(test::write_as(s, Format::Obj, dir, "deg")));
  EXPECT_EQ(m.triangles.size(), s.triangles.size() - 1);
  EXPECT_TRUE(m.closed);
  bool said = false;
  for (const auto& w : m.warnings) said = said || w.find("1 of") != std::string::npos;
  EXPECT_TRUE(said);
}

// rotate (issue 24): about x, then y, then z, about the part's own centre by default, so that
// it stays where it was put; about a given centre; rotate = [0, 0, a] about the file's origin
// is rotate_z = a; translate comes last.
TEST(MeshImport, PlacementRotateAboutCentre) {
  test::TempDir dir;
  TriMesh b = test::cube();
  for (auto& v : b.vertices) v = v.cwiseProduct(Eigen::Vector3d(2.0, 1.0, 0.5));  // box [0,2]x[0,1]x[0,0.5]
  const std::string f = test::write_as(b, Format::BinaryStl, dir, "box");
  auto box_of = [&](const MeshPlacement& p) {
    const TriMesh m = load_mesh(p);
    Eigen::Vector3d lo, hi;
    bounding_box(m, lo, hi);
    EXPECT_NEAR(signed_volume(m), p.scale * p.scale * p.scale, 1e-9);
    return std::pair{lo, hi};
  };
  MeshPlacement p = test::at(f);
  p.rotate_deg = {0, 0, 90};  // in plan, about its centre (1, 0.5, 0.25)
  auto [lo, hi] = box_of(p);
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(0.5, -0.5, 0), 1e-9)) << lo.transpose();
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(1.5, 1.5, 0.5), 1e-9)) << hi.transpose();
  p.rotate_deg = {90, 0, 0};  // about x: y and z extents swap about the centre
  std::tie(lo, hi) = box_of(p);
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(0, 0.25, -0.25), 1e-9)) << lo.transpose();
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(2, 0.75, 0.75), 1e-9)) << hi.transpose();
  p.rotate_deg = {0, 90, 0};  // about y: x and z
  std::tie(lo, hi) = box_of(p);
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(0.75, 0, -0.75), 1e-9)) << lo.transpose();
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(1.25, 1, 1.25), 1e-9)) << hi.transpose();
  p.rotate_deg = {90, 0, 90};  // x first, then z: [0,2]x[0.25,0.75]x[-0.25,0.75] turned in plan
  std::tie(lo, hi) = box_of(p);
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(0.75, -0.5, -0.25), 1e-9)) << lo.transpose();
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(1.25, 1.5, 0.75), 1e-9)) << hi.transpose();

  p.rotate_deg = {0, 0, 90};  // about a given centre, then translated; scale before
  p.centre = Eigen::Vector3d(0, 0, 0);
  p.scale = 0.5;
  p.translate = {4, 0, 1};
  std::tie(lo, hi) = box_of(p);  // the unit-cube case of PlacementScaleRotateTranslate, stretched
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(3.5, 0, 1), 1e-9)) << lo.transpose();
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(4.0, 1.0, 1.25), 1e-9)) << hi.transpose();
  MeshPlacement z = test::at(f);
  z.scale = 0.5;
  z.translate = {4, 0, 1};
  z.rotate_z_deg = 90;
  const TriMesh a = load_mesh(p), c = load_mesh(z);
  ASSERT_EQ(a.vertices.size(), c.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) EXPECT_LT((a.vertices[i] - c.vertices[i]).norm(), 1e-12);
}
