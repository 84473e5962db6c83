#include "obj_writer.hpp"

#include "params/input_error.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace sph::mesh {

void write_obj(const TriMesh& m, const std::string& path) {
  namespace fs = std::filesystem;
  const std::string tmp = fmt::format("{}.tmp{}", path, static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(fmt::format("{}: cannot open for writing", path));
    out << "# " << (m.source.empty() ? std::string("sphmesh") : m.source) << "\n";
    out << fmt::format("# {} parts, {} triangles\n", m.part_names.size(), m.triangles.size());
    // Vertices are renumbered per part in first-use order so each group is self-contained.
    int next = 1;
    for (int p = 0; p < static_cast<int>(m.part_names.size()); ++p) {
      std::vector<int> idx(m.vertices.size(), 0);
      std::string verts, faces;
      for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        if (m.tri_part[t] != p) continue;
        int f[3];
        for (int k = 0; k < 3; ++k) {
          const int v = m.triangles[t][k];
          if (idx[v] == 0) {
            idx[v] = next++;
            const auto& x = m.vertices[v];
            verts += fmt::format("v {} {} {}\n", x.x(), x.y(), x.z());
          }
          f[k] = idx[v];
        }
        faces += fmt::format("f {} {} {}\n", f[0], f[1], f[2]);
      }
      if (!faces.empty()) out << "g " << m.part_names[p] << "\n" << verts << faces;
    }
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError(fmt::format("{}: write failed", path));
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(fmt::format("{}: cannot rename the temporary file into place", path));
  }
}

}  // namespace sph::mesh
