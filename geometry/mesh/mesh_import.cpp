#include "mesh_import.hpp"

#include "mesh_precheck.hpp"
#include "mesh_topology.hpp"
#include "params/input_error.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <unordered_map>

namespace sph::mesh {
namespace {

std::string where(const Eigen::Vector3d& p) {
  return fmt::format("({:.6g}, {:.6g}, {:.6g})", p.x(), p.y(), p.z());
}

struct PosHash {
  std::size_t operator()(const std::array<double, 3>& p) const {
    std::size_t h = 0;
    for (double d : p) h = h * 0x100000001B3ull ^ std::hash<double>{}(d);
    return h;
  }
};

// Collects triangles part by part, welding exactly equal positions within a part.
struct Builder {
  TriMesh mesh;
  std::vector<std::unordered_map<std::array<double, 3>, int, PosHash>> weld;
  int part(const std::string& name) {
    int p = find_part(mesh, name);
    if (p < 0) {
      p = static_cast<int>(mesh.part_names.size());
      mesh.part_names.push_back(name);
      weld.emplace_back();
    }
    return p;
  }
  int vertex(int p, const Eigen::Vector3d& x) {
    auto [it, fresh] = weld[p].try_emplace({x.x(), x.y(), x.z()}, static_cast<int>(mesh.vertices.size()));
    if (fresh) mesh.vertices.push_back(x);
    return it->second;
  }
};

void collect(const aiScene* sc, const aiNode* node, const aiMatrix4x4& parent,
             const MeshPlacement& pl, const std::string& stem, Builder& b, long& tri_no) {
  const aiMatrix4x4 xf = parent * node->mTransformation;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* am = sc->mMeshes[node->mMeshes[i]];
    if (!(am->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    std::string name = pl.tag;
    if (name.empty()) name = am->mName.length ? am->mName.C_Str() : "";
    if (name.empty() && node != sc->mRootNode) name = node->mName.C_Str();
    if (name.empty()) name = stem;
    const int p = b.part(name);
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      std::array<int, 3> t{};
      for (int k = 0; k < 3; ++k) {
        const unsigned vi = face.mIndices[k];
        if (vi >= am->mNumVertices)
          throw InputError(fmt::format("{}: triangle {} refers to vertex {} of {}", pl.file,
                                       tri_no, vi, am->mNumVertices));
        const aiVector3D v = xf * am->mVertices[vi];
        const Eigen::Vector3d x(v.x, v.y, v.z);
        if (!x.allFinite())
          throw InputError(fmt::format("{}: triangle {} (part '{}') has a {} vertex", pl.file,
                                       tri_no, name, x.hasNaN() ? "NaN" : "infinite"));
        t[k] = b.vertex(p, x);
      }
      b.mesh.triangles.push_back(t);
      b.mesh.tri_part.push_back(p);
      ++tri_no;
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    collect(sc, node->mChildren[c], xf, pl, stem, b, tri_no);
}

// The scene as the importer left it, before any post-processing: every face has vertex
// indices within its mesh, every node refers to existing meshes.
void check_node(const aiScene* sc, const aiNode* node, const std::string& file, int depth) {
  if (!node || depth > 1000)
    throw InputError(fmt::format("{}: corrupt scene graph (truncated or corrupt file)", file));
  for (unsigned i = 0; i < node->mNumMeshes; ++i)
    if (!node->mMeshes || node->mMeshes[i] >= sc->mNumMeshes)
      throw InputError(fmt::format("{}: a node refers to a missing mesh (truncated or corrupt file)", file));
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    check_node(sc, node->mChildren ? node->mChildren[c] : nullptr, file, depth + 1);
}

// At least one face of three or more vertices: a comment-only file, one of lines or points only,
// or a file of another format than its extension says has none (assimp's own messages,
// "aiScene::mNumMeshes is 0" or "No meshes remaining", say nothing of that).
void check_has_polygons(const aiScene* sc, const std::string& file) {
  long faces = 0, polygons = 0;
  for (unsigned m = 0; m < sc->mNumMeshes; ++m)
    for (unsigned f = 0; f < sc->mMeshes[m]->mNumFaces; ++f, ++faces) polygons += sc->mMeshes[m]->mFaces[f].mNumIndices >= 3;
  if (polygons > 0) return;
  std::string ext = std::filesystem::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::string format = ext == ".stl" ? "STL" : ext == ".obj" ? "OBJ" : ext == ".ply" ? "PLY" : "OFF";
  if (faces > 0)
    throw InputError(fmt::format("{}: holds only lines or points ({} of them), no triangle or polygon; a solid "
                                 "boundary needs a closed surface of triangles", file, faces));
  throw InputError(fmt::format("{}: holds no face (no triangle or polygon): is this an {} file? (the extension "
                               "says {}; a file of comments only, or of another format, reads as no face)",
                               file, ext, format));
}

void check_raw_scene(const aiScene* sc, const std::string& file) {
  if (sc->mNumMeshes > 0 && !sc->mMeshes) throw InputError(fmt::format("{}: no mesh data (corrupt file)", file));
  long face_no = 0;
  for (unsigned m = 0; m < sc->mNumMeshes; ++m) {
    const aiMesh* am = sc->mMeshes[m];
    if (!am) throw InputError(fmt::format("{}: missing mesh data (corrupt file)", file));
    if ((am->mNumVertices > 0 && !am->mVertices) || (am->mNumFaces > 0 && !am->mFaces))
      throw InputError(fmt::format("{}: mesh {} has no vertex or face data (truncated or corrupt file)", file, m));
    for (unsigned f = 0; f < am->mNumFaces; ++f, ++face_no) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices == 0 || !face.mIndices)
        throw InputError(fmt::format("{}: face {} has no vertex index; a face needs at least 3 (corrupt file)",
                                     file, face_no));
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= am->mNumVertices)
          throw InputError(fmt::format("{}: face {} refers to vertex {}, but there are only {} vertices "
                                       "(indices 0 to {}; corrupt file)",
                                       file, face_no, face.mIndices[k], am->mNumVertices,
                                       static_cast<long>(am->mNumVertices) - 1));
    }
  }
  check_node(sc, sc->mRootNode, file, 0);
  check_has_polygons(sc, file);
}

void warn(TriMesh& m, std::string msg) {
  std::cerr << "warning: " << msg << "\n";
  m.warnings.push_back(std::move(msg));
}

}  // namespace

TriMesh load_mesh(const MeshPlacement& pl) {
  namespace fs = std::filesystem;
  const std::string& file = pl.file;
  if (!(pl.scale > 0) || !std::isfinite(pl.scale))
    throw InputError(fmt::format("{}: scale must be a positive number, got {}", file, pl.scale));
  if (!pl.translate.allFinite() || !std::isfinite(pl.rotate_z_deg) || !pl.rotate_deg.allFinite() ||
      (pl.centre && !pl.centre->allFinite()))
    throw InputError(fmt::format("{}: translate, rotate_z, rotate and centre must be finite", file));
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(fmt::format("{}: no such file", file));
  if (!fs::is_regular_file(file, ec)) throw InputError(fmt::format("{}: not a regular file", file));
  if (fs::file_size(file, ec) == 0) throw InputError(fmt::format("{}: file is empty", file));
  std::string ext = fs::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  // Only formats that are plain triangle soups are let through to assimp: they are what CAD
  // tools export for solids, and assimp's other importers are not needed for a boundary.
  if (ext != ".stl" && ext != ".obj" && ext != ".ply" && ext != ".off")
    throw InputError(fmt::format("{}: unsupported mesh format '{}' (use .stl, .obj, .ply or .off)",
                                 file, ext));

  precheck_mesh_file(file, ext, fs::file_size(file, ec));

  Assimp::Importer imp;
  // Drop normals, colours, texture coordinates, ... so that JoinIdenticalVertices joins by
  // position only (STL repeats each vertex with its facet normal).
  imp.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                         aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                             aiComponent_COLORS | aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS |
                             aiComponent_ANIMATIONS | aiComponent_TEXTURES | aiComponent_LIGHTS |
                             aiComponent_CAMERAS);
  imp.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* sc = nullptr;
  auto cannot_read = [&] {
    std::string why = imp.GetErrorString();
    if (why.empty()) why = "no mesh in the file";
    return InputError(fmt::format("{}: cannot be read as a triangle mesh: {}", file, why));
  };
  try {
    // Read first, check what the importer made of the file, and only then post-process:
    // assimp's post-processing steps crash on some scenes its importers produce from corrupt
    // files (e.g. a PLY face with no vertex index; found by fuzz/mesh_loader_fuzz.cpp).
    sc = imp.ReadFile(file, 0);
    if (!sc || !sc->mRootNode || (sc->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) throw cannot_read();
    check_raw_scene(sc, file);
    sc = imp.ApplyPostProcessing(aiProcess_RemoveComponent | aiProcess_Triangulate |
                                 aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                                 aiProcess_ValidateDataStructure);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: cannot be read: {}", file, e.what()));
  }
  if (!sc || !sc->mRootNode || (sc->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) throw cannot_read();

  Builder b;
  b.mesh.source = file;
  long tri_no = 0;
  collect(sc, sc->mRootNode, aiMatrix4x4(), pl, fs::path(file).stem().string(), b, tri_no);
  TriMesh& m = b.mesh;
  if (m.triangles.empty()) throw InputError(fmt::format("{}: has no triangles", file));

  if (pl.rotate_deg.isZero(0.0)) {
    transform_mesh(m, pl.scale, pl.rotate_z_deg, pl.translate);  // the placement of before, bit for bit
  } else {
    transform_mesh(m, pl.scale, pl.rotate_z_deg, Eigen::Vector3d::Zero());
    Eigen::Vector3d lo, hi;
    bounding_box(m, lo, hi);
    rotate_mesh(m, pl.rotate_deg, pl.centre ? *pl.centre : Eigen::Vector3d(0.5 * (lo + hi)));
    for (auto& v : m.vertices) v += pl.translate;
  }

  // Degenerate triangles: repeated vertex or area below round-off of the model size.
  Eigen::Vector3d lo, hi;
  bounding_box(m, lo, hi);
  const double diag = (hi - lo).norm();
  const double tiny = 1e-12 * diag * diag;
  std::vector<std::array<int, 3>> keep;
  std::vector<int> keep_part;
  long degenerate = 0, first_degenerate = -1;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    const bool deg = tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] ||
                     triangle_cross(m, static_cast<int>(t)).norm() <= tiny;
    if (deg) {
      if (degenerate++ == 0) first_degenerate = static_cast<long>(t);
      continue;
    }
    keep.push_back(tri);
    keep_part.push_back(m.tri_part[t]);
  }
  const long total = static_cast<long>(m.triangles.size());
  if (degenerate == total)
    throw InputError(fmt::format("{}: all {} triangles are degenerate (zero area)", file, total));
  if (degenerate > 0) {
    const std::string what = fmt::format(
        "{}: {} of {} triangles are degenerate (zero area), the first is triangle {} at {}", file,
        degenerate, total, first_degenerate,
        where(m.vertices[m.triangles[first_degenerate][0]]));
    if (degenerate > 0.05 * total)
      throw InputError(what + "; more than 5 % is refused, repair the mesh");
    warn(m, what + "; they were dropped");
    m.triangles = std::move(keep);
    m.tri_part = std::move(keep_part);
  }

  const EdgeReport er = check_edges(m);
  m.closed = er.closed();
  if (!m.closed) {
    std::string what;
    if (er.boundary_edges > 0)
      what = fmt::format("mesh is open: {} boundary edges (used by one triangle only), e.g. the "
                         "edge {} - {} of part '{}'",
                         er.boundary_edges, where(er.boundary_a), where(er.boundary_b),
                         m.part_names[er.boundary_part]);
    if (er.nonmanifold_edges > 0)
      what += fmt::format("{}mesh is non-manifold: {} edges used by more than two triangles, "
                          "e.g. the edge {} - {} of part '{}'",
                          what.empty() ? "" : "; ", er.nonmanifold_edges,
                          where(er.nonmanifold_a), where(er.nonmanifold_b),
                          m.part_names[er.nonmanifold_part]);
    if (degenerate > 0) what += " (after dropping degenerate triangles)";
    if (!pl.allow_open)
      throw InputError(fmt::format("{}: {}; a solid boundary must be closed (every edge used by "
                                   "exactly two triangles), or set allow_open for surface "
                                   "sampling only",
                                   file, what));
    warn(m, fmt::format("{}: {}; loaded for surface sampling only (allow_open)", file, what));
  }
  const OrientResult orient = orient_outward(m);
  if (!orient.orientable && m.closed)
    throw InputError(fmt::format("{}: the surface cannot be oriented consistently (one-sided, "
                                 "like a Moebius strip)",
                                 file));
  if (m.closed) {
    for (int p = 0; p < static_cast<int>(m.part_names.size()); ++p)
      if (signed_volume(m, p) <= 0 && surface_area(m, p) > 0)
        throw InputError(fmt::format("{}: part '{}' encloses no volume", file, m.part_names[p]));
  }
  return m;
}

}  // namespace sph::mesh
