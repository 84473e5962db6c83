#include "mesh_precheck.hpp"

#include "mesh_test_shapes.hpp"
#include "params/input_error.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace sph::mesh;

TEST(MeshPrecheck, HeaderCountsMustFitTheFile) {
  test::TempDir dir;
  const std::string off = dir.file("huge.off");
  std::ofstream(off) << "OFF\n3535352358 6 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_THROW(precheck_mesh_file(off, ".off", std::filesystem::file_size(off)), sph::InputError);
  const std::string ply = dir.file("huge.ply");
  std::ofstream(ply) << "ply\nformat binary_little_endian 1.0\nelement vertex 1000000\n"
                        "property float x\nproperty float y\nproperty float z\nend_header\n";
  EXPECT_THROW(precheck_mesh_file(ply, ".ply", std::filesystem::file_size(ply)), sph::InputError);
  // Honest headers pass.
  const TriMesh c = test::cube();
  test::write_off(c, dir.file("c.off"));
  test::write_ply(c, dir.file("c.ply"));
  EXPECT_NO_THROW(precheck_mesh_file(dir.file("c.off"), ".off", std::filesystem::file_size(dir.file("c.off"))));
  EXPECT_NO_THROW(precheck_mesh_file(dir.file("c.ply"), ".ply", std::filesystem::file_size(dir.file("c.ply"))));
}

TEST(MeshPrecheck, LoadMeshRefusesTheLyingHeaderByName) {
  test::TempDir dir;
  const std::string off = dir.file("liar.off");
  std::ofstream(off) << "OFF\n900000000 6 0\n0 0 0\n";
  try {
    load_mesh(test::at(off));
    FAIL() << "accepted";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(off), std::string::npos) << e.what();
  }
}
