#include "box_solid.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace sph::mesh {
namespace {

std::vector<double> planes(const std::vector<Box>& a, const std::vector<Box>& b, int axis) {
  std::vector<double> c;
  for (const auto* set : {&a, &b})
    for (const Box& x : *set) c.push_back(x.lo[axis]), c.push_back(x.hi[axis]);
  std::sort(c.begin(), c.end());
  std::vector<double> u;
  for (double v : c)
    if (u.empty() || v - u.back() > 1e-12 * std::max(1.0, std::abs(v))) u.push_back(v);
  return u;
}

bool in(const Box& b, const Eigen::Vector3d& p) {
  return (p.array() > b.lo.array()).all() && (p.array() < b.hi.array()).all();
}

}  // namespace

TriMesh box_solid(const std::vector<Box>& add, const std::vector<Box>& cut,
                  const std::string& part_name) {
  TriMesh m;
  m.source = "box_solid(" + part_name + ")";
  m.part_names = {part_name};
  const std::vector<double> g[3] = {planes(add, cut, 0), planes(add, cut, 1), planes(add, cut, 2)};
  const int n[3] = {static_cast<int>(g[0].size()) - 1, static_cast<int>(g[1].size()) - 1,
                    static_cast<int>(g[2].size()) - 1};
  if (n[0] < 1 || n[1] < 1 || n[2] < 1) return m;
  std::vector<char> occ(static_cast<std::size_t>(n[0]) * n[1] * n[2], 0);
  auto cell = [&](int i, int j, int k) -> char {
    if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2]) return 0;
    return occ[(static_cast<std::size_t>(k) * n[1] + j) * n[0] + i];
  };
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const Eigen::Vector3d c(0.5 * (g[0][i] + g[0][i + 1]), 0.5 * (g[1][j] + g[1][j + 1]),
                                0.5 * (g[2][k] + g[2][k + 1]));
        bool o = std::any_of(add.begin(), add.end(), [&](const Box& b) { return in(b, c); });
        o = o && std::none_of(cut.begin(), cut.end(), [&](const Box& b) { return in(b, c); });
        occ[(static_cast<std::size_t>(k) * n[1] + j) * n[0] + i] = o;
      }
  std::map<std::array<int, 3>, int> vid;
  auto vertex = [&](std::array<int, 3> ijk) {
    auto [it, fresh] = vid.try_emplace(ijk, static_cast<int>(m.vertices.size()));
    if (fresh) m.vertices.emplace_back(g[0][ijk[0]], g[1][ijk[1]], g[2][ijk[2]]);
    return it->second;
  };
  // Plane index c along axis a separates cells c-1 and c. Axes (b, d) follow a cyclically,
  // so that b x d = a and a quad counter-clockwise in (b, d) faces +a.
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, d = (a + 2) % 3;
    for (int c = 0; c <= n[a]; ++c)
      for (int jd = 0; jd < n[d]; ++jd)
        for (int jb = 0; jb < n[b]; ++jb) {
          std::array<int, 3> lo{}, hi{};
          lo[a] = c - 1, lo[b] = jb, lo[d] = jd;
          hi = lo, hi[a] = c;
          const char below = cell(lo[0], lo[1], lo[2]), above = cell(hi[0], hi[1], hi[2]);
          if (below == above) continue;
          std::array<int, 3> q[4];
          for (auto& x : q) x[a] = c;
          q[0][b] = jb, q[0][d] = jd;
          q[1][b] = jb + 1, q[1][d] = jd;
          q[2][b] = jb + 1, q[2][d] = jd + 1;
          q[3][b] = jb, q[3][d] = jd + 1;
          int v[4];
          for (int k = 0; k < 4; ++k) v[k] = vertex(q[k]);
          if (below) {  // solid below the plane: normal +a
            m.triangles.push_back({v[0], v[1], v[2]});
            m.triangles.push_back({v[0], v[2], v[3]});
          } else {
            m.triangles.push_back({v[0], v[2], v[1]});
            m.triangles.push_back({v[0], v[3], v[2]});
          }
          m.tri_part.push_back(0);
          m.tri_part.push_back(0);
        }
  }
  return m;
}

}  // namespace sph::mesh
