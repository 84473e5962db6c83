// sph_make_houses <outdir>: writes the three house models of Liang et al. (2010), Table 2, as
// OBJ files with one group per part (house_traditional.obj, house_original.obj,
// house_modified.obj).
#include "house_model.hpp"
#include "mesh_topology.hpp"
#include "obj_writer.hpp"

#include <fmt/format.h>

#include <exception>
#include <filesystem>

int main(int argc, char** argv) {
  using namespace sph::mesh;
  if (argc != 2) {
    fmt::print(stderr, "usage: {} <outdir>\n", argv[0]);
    return 2;
  }
  try {
    std::filesystem::create_directories(argv[1]);
    for (HouseDesign d : {HouseDesign::Traditional, HouseDesign::Original, HouseDesign::Modified}) {
      const TriMesh m = make_house(d);
      const EdgeReport er = check_edges(m);
      if (!er.closed()) {
        fmt::print(stderr, "{}: not closed ({} boundary, {} non-manifold edges)\n", m.source,
                   er.boundary_edges, er.nonmanifold_edges);
        return 1;
      }
      const std::string path = fmt::format("{}/house_{}.obj", argv[1], house_design_name(d));
      write_obj(m, path);
      fmt::print("{}: {} parts, {} triangles\n", path, m.part_names.size(), m.triangles.size());
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
  return 0;
}
