#pragma once
// The 2 D faces of the box [lo, hi] as analytic patches (boundary/analytic_wall.hpp), normals
// outward, for a body whose walls move with it (representation = "analytic").
#include <vector>

#include "boundary/analytic_wall.hpp"

namespace sph {

template <int D>
std::vector<AnalyticWall<D>> box_faces(const Vec<D>& lo, const Vec<D>& hi, std::int32_t tag) {
  std::vector<AnalyticWall<D>> out;  // 2 D faces
  for (int a = 0; a < D; ++a)
    for (int side = 0; side < 2; ++side) {
      AnalyticWall<D> w;
      w.type = AnalyticWall<D>::Type::Patch;
      w.point = lo;
      w.point[a] = side ? hi[a] : lo[a];
      w.normal = Vec<D>::Zero();
      w.normal[a] = side ? 1.0 : -1.0;
      int k = 0;
      for (int d = 0; d < D; ++d)
        if (d != a) {
          w.edges[k] = Vec<D>::Zero();
          w.edges[k++][d] = hi[d] - lo[d];
        }
      w.tag = tag;
      out.push_back(w);
    }
  return out;
}

}  // namespace sph
