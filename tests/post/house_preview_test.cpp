// sphgeom's VTU preview of a house in the flume, read back with VTK: no fluid particle lies
// inside the house's walls (or within r0 of them), and the house's boundary particles are there.
// The house of pipelines/houses/houses.toml is moved onto the flat bed at x = 2.45 m, under
// 0.21 m of water (it is 0.15 m high), so that water surrounds it and fills its rooms.
#include <gtest/gtest.h>

#ifdef SPH_HAVE_MESH
#include <cstdlib>
#include <filesystem>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "mesh_import.hpp"
#include "solid_query.hpp"

TEST(HousePreview, NoFluidInsideTheWalls) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(SPH_BINARY_DIR) / "test_scratch" / "house_preview";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string vtu = (dir / "preview.vtu").string();
  const std::string cmd = std::string(SPH_BINARY_DIR) + "/tools/sphgeom " + SPH_SOURCE_DIR +
                          "/pipelines/houses/houses.toml --dry-run --set resolution.h=0.02 "
                          "--set 'mesh.translate=[2.45, 0.2, 0.0]' --preview " + vtu + " > " +
                          (dir / "out.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(vtu.c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_GT(g->GetNumberOfPoints(), 1000);
  vtkDataArray* kind = g->GetPointData()->GetArray("kind");
  ASSERT_NE(kind, nullptr);

  sph::mesh::MeshPlacement pl;
  pl.file = std::string(SPH_SOURCE_DIR) + "/meshes/house_traditional.obj";
  pl.translate = Eigen::Vector3d(2.45, 0.2, 0.0);  // as set above
  const sph::mesh::SolidQuery house(sph::mesh::load_mesh(pl));
  const double r0 = 0.02;  // = dx at h = 0.02
  std::size_t fluid = 0, near_house = 0, house_particles = 0;
  for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i) {
    double p[3];
    g->GetPoint(i, p);
    const Eigen::Vector3d x(p[0], p[1], p[2]);
    if (kind->GetTuple1(i) == 0) {
      ++fluid;
      EXPECT_FALSE(house.inside(x)) << "fluid particle inside the house at " << x.transpose();
      EXPECT_GE(house.distance(x), r0 * (1 - 1e-6)) << "fluid particle within r0 of the house at " << x.transpose();
      if (house.distance(x) < 0.1) ++near_house;
    } else if (house.distance(x) < 1e-6) {
      ++house_particles;
    }
  }
  EXPECT_GT(fluid, 5000u);
  EXPECT_GT(near_house, 500u);  // the water does surround the house
  EXPECT_GT(house_particles, 4000u);  // sampled on the house's surface at dx/2
  std::printf("preview: %zu fluid particles (%zu within 0.1 m of the house), %zu on the house surface\n", fluid,
              near_house, house_particles);
}
#endif
