#pragma once
// Test shapes (cube, UV sphere) and writers for the formats load_mesh reads, so the tests do
// not depend on files outside the repository.
#include "mesh_import.hpp"
#include "tri_mesh.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <string>
#include <unistd.h>

namespace sph::mesh::test {

inline TriMesh cube(double a = 1.0, const std::string& part = "cube") {
  TriMesh m;
  m.source = "cube";
  m.part_names = {part};
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(a * (i & 1), a * ((i >> 1) & 1), a * ((i >> 2) & 1));
  // Outward, counter-clockwise seen from outside.
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  m.tri_part.assign(12, 0);
  return m;
}

inline TriMesh sphere(double r = 1.0, int nlon = 64, int nlat = 32) {
  TriMesh m;
  m.source = "sphere";
  m.part_names = {"sphere"};
  m.vertices.emplace_back(0, 0, -r);
  for (int j = 1; j < nlat; ++j) {
    const double th = M_PI * j / nlat - M_PI / 2;
    for (int i = 0; i < nlon; ++i) {
      const double ph = 2 * M_PI * i / nlon;
      m.vertices.emplace_back(r * std::cos(th) * std::cos(ph), r * std::cos(th) * std::sin(ph),
                              r * std::sin(th));
    }
  }
  m.vertices.emplace_back(0, 0, r);
  const int top = static_cast<int>(m.vertices.size()) - 1;
  auto id = [&](int j, int i) { return 1 + (j - 1) * nlon + (i % nlon); };
  for (int i = 0; i < nlon; ++i) m.triangles.push_back({0, id(1, i + 1), id(1, i)});
  for (int j = 1; j + 1 < nlat; ++j)
    for (int i = 0; i < nlon; ++i) {
      m.triangles.push_back({id(j, i), id(j, i + 1), id(j + 1, i + 1)});
      m.triangles.push_back({id(j, i), id(j + 1, i + 1), id(j + 1, i)});
    }
  for (int i = 0; i < nlon; ++i) m.triangles.push_back({top, id(nlat - 1, i), id(nlat - 1, i + 1)});
  m.tri_part.assign(m.triangles.size(), 0);
  return m;
}

// A placement of file with the given tag and open-mesh policy, defaults otherwise.
inline MeshPlacement at(const std::string& file, const std::string& tag = "", bool allow_open = false) {
  MeshPlacement p;
  p.file = file;
  p.tag = tag;
  p.allow_open = allow_open;
  return p;
}

// A fresh directory under the system temp dir, removed by the destructor.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    static int counter = 0;
    path = std::filesystem::temp_directory_path() /
           ("sphmesh_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

inline void write_ascii_stl(const TriMesh& m, const std::string& path) {
  std::ofstream o(path);
  o << std::setprecision(17) << "solid " << m.part_names[0] << "\n";
  for (const auto& t : m.triangles) {
    o << " facet normal 0 0 0\n  outer loop\n";
    for (int v : t) o << "   vertex " << m.vertices[v].x() << " " << m.vertices[v].y() << " " << m.vertices[v].z() << "\n";
    o << "  endloop\n endfacet\n";
  }
  o << "endsolid " << m.part_names[0] << "\n";
}

inline void write_binary_stl(const TriMesh& m, const std::string& path, std::size_t truncate_to = 0) {
  std::string buf(80, ' ');
  std::memcpy(buf.data(), "binary test mesh", 16);
  const auto n = static_cast<std::uint32_t>(m.triangles.size());
  buf.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : m.triangles) {
    float f[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) f[3 + 3 * k + a] = static_cast<float>(m.vertices[t[k]][a]);
    buf.append(reinterpret_cast<const char*>(f), sizeof f);
    buf.append(2, '\0');
  }
  if (truncate_to) buf.resize(truncate_to);
  std::ofstream(path, std::ios::binary) << buf;
}

inline void write_obj_plain(const TriMesh& m, const std::string& path, bool groups = true) {
  std::ofstream o(path);
  o << std::setprecision(17);
  for (const auto& v : m.vertices) o << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  int last = -1;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (groups && m.tri_part[t] != last) o << "g " << m.part_names[last = m.tri_part[t]] << "\n";
    const auto& f = m.triangles[t];
    o << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
  }
}

inline void write_ply(const TriMesh& m, const std::string& path) {
  std::ofstream o(path);
  o << std::setprecision(17) << "ply\nformat ascii 1.0\nelement vertex " << m.vertices.size()
    << "\nproperty double x\nproperty double y\nproperty double z\nelement face "
    << m.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : m.vertices) o << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& f : m.triangles) o << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
}

inline void write_off(const TriMesh& m, const std::string& path) {
  std::ofstream o(path);
  o << std::setprecision(17) << "OFF\n" << m.vertices.size() << " " << m.triangles.size() << " 0\n";
  for (const auto& v : m.vertices) o << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& f : m.triangles) o << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
}

enum class Format { AsciiStl, BinaryStl, Obj, Ply, Off };
inline const char* format_ext(Format f) {
  switch (f) {
    case Format::AsciiStl: return "_ascii.stl";
    case Format::BinaryStl: return "_binary.stl";
    case Format::Obj: return ".obj";
    case Format::Ply: return ".ply";
    case Format::Off: return ".off";
  }
  return "";
}
inline std::string write_as(const TriMesh& m, Format f, const TempDir& dir, const std::string& stem) {
  const std::string p = dir.file(stem + format_ext(f));
  switch (f) {
    case Format::AsciiStl: write_ascii_stl(m, p); break;
    case Format::BinaryStl: write_binary_stl(m, p); break;
    case Format::Obj: write_obj_plain(m, p); break;
    case Format::Ply: write_ply(m, p); break;
    case Format::Off: write_off(m, p); break;
  }
  return p;
}

}  // namespace sph::mesh::test
