#include "mesh_topology.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <unordered_map>

namespace sph::mesh {
namespace {

struct EdgeKey {
  int part, a, b;  // a < b
  bool operator==(const EdgeKey&) const = default;
};
struct EdgeHash {
  std::size_t operator()(const EdgeKey& k) const {
    std::size_t h = static_cast<std::size_t>(k.a) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::size_t>(k.b) + 0x7F4A7C15ull + (h << 6) + (h >> 2);
    return h ^ (static_cast<std::size_t>(k.part) << 40);
  }
};
struct EdgeUse {
  int t;        // triangle
  bool fwd;     // traversed a -> b
};
using EdgeMap = std::unordered_map<EdgeKey, std::vector<EdgeUse>, EdgeHash>;

EdgeMap build_edges(const TriMesh& m) {
  EdgeMap e;
  e.reserve(m.triangles.size() * 2);
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
    const auto& tri = m.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int u = tri[k], v = tri[(k + 1) % 3];
      if (u == v) continue;
      e[{m.tri_part[t], std::min(u, v), std::max(u, v)}].push_back({t, u < v});
    }
  }
  return e;
}

// Ray-parity test of point p against the triangles in tris (Moller-Trumbore); the direction is
// irrational-looking so that it rarely grazes an edge of a CAD mesh.
bool inside_shell(const TriMesh& m, const std::vector<int>& tris, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = Eigen::Vector3d(0.5377, 0.3011, 0.7875).normalized();
  int hits = 0;
  for (int t : tris) {
    const auto& tri = m.triangles[t];
    const Eigen::Vector3d &a = m.vertices[tri[0]], &b = m.vertices[tri[1]], &c = m.vertices[tri[2]];
    const Eigen::Vector3d e1 = b - a, e2 = c - a, q = d.cross(e2);
    const double det = e1.dot(q);
    if (std::abs(det) < 1e-300) continue;
    const Eigen::Vector3d s = p - a;
    const double u = s.dot(q) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d r = s.cross(e1);
    const double v = d.dot(r) / det;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(r) / det > 0) ++hits;
  }
  return hits % 2 == 1;
}

}  // namespace

EdgeReport check_edges(const TriMesh& m) {
  EdgeReport r;
  const EdgeMap e = build_edges(m);
  r.edges = static_cast<int>(e.size());
  // Walk edges in a deterministic order so that the reported example is stable.
  std::vector<const std::pair<const EdgeKey, std::vector<EdgeUse>>*> sorted;
  sorted.reserve(e.size());
  for (const auto& kv : e) sorted.push_back(&kv);
  std::sort(sorted.begin(), sorted.end(), [](auto* x, auto* y) {
    return std::tie(x->first.part, x->first.a, x->first.b) <
           std::tie(y->first.part, y->first.a, y->first.b);
  });
  for (const auto* kv : sorted) {
    const auto& [key, uses] = *kv;
    if (uses.size() == 1) {
      if (r.boundary_edges++ == 0) {
        r.boundary_a = m.vertices[key.a];
        r.boundary_b = m.vertices[key.b];
        r.boundary_part = key.part;
      }
    } else if (uses.size() > 2) {
      if (r.nonmanifold_edges++ == 0) {
        r.nonmanifold_a = m.vertices[key.a];
        r.nonmanifold_b = m.vertices[key.b];
        r.nonmanifold_part = key.part;
      }
    } else if (uses[0].fwd == uses[1].fwd) {
      ++r.misoriented_edges;
    }
  }
  return r;
}

OrientResult orient_outward(TriMesh& m) {
  OrientResult res;
  const int nt = static_cast<int>(m.triangles.size());
  const EdgeMap e = build_edges(m);
  std::vector<std::vector<int>> adj_edges(nt);  // per triangle: manifold neighbours
  std::vector<const std::vector<EdgeUse>*> manifold;
  for (const auto& [key, uses] : e)
    if (uses.size() == 2) manifold.push_back(&uses);
  // Neighbour list with the "same direction" flag baked in: neighbour index * 2 + same.
  for (const auto* uses : manifold) {
    const int same = (*uses)[0].fwd == (*uses)[1].fwd ? 1 : 0;
    adj_edges[(*uses)[0].t].push_back((*uses)[1].t * 2 + same);
    adj_edges[(*uses)[1].t].push_back((*uses)[0].t * 2 + same);
  }
  for (auto& a : adj_edges) std::sort(a.begin(), a.end());

  // Breadth-first walk from the lowest triangle index of each component.
  std::vector<int> comp(nt, -1);
  std::vector<char> flip(nt, 0);
  std::vector<std::vector<int>> comps;
  for (int seed = 0; seed < nt; ++seed) {
    if (comp[seed] >= 0) continue;
    const int c = static_cast<int>(comps.size());
    comps.emplace_back();
    std::queue<int> q;
    q.push(seed);
    comp[seed] = c;
    while (!q.empty()) {
      const int t = q.front();
      q.pop();
      comps[c].push_back(t);
      for (int code : adj_edges[t]) {
        const int n = code / 2;
        // Consistent after flips when the two uses run in opposite directions.
        const bool want_flip = (flip[t] != 0) != ((code & 1) != 0);
        if (comp[n] < 0) {
          comp[n] = c;
          flip[n] = want_flip;
          q.push(n);
        } else if ((flip[n] != 0) != want_flip) {
          res.orientable = false;
        }
      }
    }
  }
  auto do_flip = [&](int t) {
    std::swap(m.triangles[t][1], m.triangles[t][2]);
    ++res.flipped;
  };
  for (int t = 0; t < nt; ++t)
    if (flip[t]) do_flip(t);
  if (!res.orientable) return res;

  // Closed shells: decide outward by the volume sign and the nesting depth within the part.
  std::vector<char> shell_closed(comps.size(), 1);
  for (const auto& [key, uses] : e)
    if (uses.size() != 2) shell_closed[comp[uses[0].t]] = 0;
  const std::size_t nc = comps.size();
  std::vector<double> vol(nc, 0.0);
  std::vector<Eigen::Vector3d> lo(nc), hi(nc);
  std::vector<int> shells_in_part(m.part_names.size() + 1, 0);
  for (std::size_t c = 0; c < nc; ++c) {
    lo[c] = hi[c] = m.vertices[m.triangles[comps[c][0]][0]];
    for (int t : comps[c])
      for (int v : m.triangles[t]) lo[c] = lo[c].cwiseMin(m.vertices[v]), hi[c] = hi[c].cwiseMax(m.vertices[v]);
    const Eigen::Vector3d mid = 0.5 * (lo[c] + hi[c]);
    for (int t : comps[c]) {
      const auto& tri = m.triangles[t];
      vol[c] += (m.vertices[tri[0]] - mid)
                    .dot((m.vertices[tri[1]] - mid).cross(m.vertices[tri[2]] - mid));
    }
    const int part = m.tri_part[comps[c][0]];
    if (shell_closed[c] && part >= 0 && part < static_cast<int>(shells_in_part.size()))
      ++shells_in_part[part];
  }
  for (std::size_t c = 0; c < nc; ++c) {
    if (!shell_closed[c]) continue;
    const int part = m.tri_part[comps[c][0]];
    int depth = 0;
    // Nesting is only looked for among a modest number of shells (cost is quadratic).
    const bool few = part >= 0 && part < static_cast<int>(shells_in_part.size()) &&
                     shells_in_part[part] <= 64;
    const Eigen::Vector3d probe = m.vertices[m.triangles[comps[c][0]][0]];
    for (std::size_t o = 0; few && o < nc; ++o)
      if (o != c && shell_closed[o] && m.tri_part[comps[o][0]] == part &&
          (probe.array() >= lo[o].array()).all() && (probe.array() <= hi[o].array()).all() &&
          inside_shell(m, comps[o], probe))
        ++depth;
    const bool want_positive = depth % 2 == 0;
    if ((vol[c] < 0) == want_positive)
      for (int t : comps[c]) do_flip(t);
  }
  return res;
}

}  // namespace sph::mesh
