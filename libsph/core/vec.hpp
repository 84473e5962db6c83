#pragma once
// Fixed-size vectors for D = 2 or 3 (Eigen), the one vector type of the solver.
#include <Eigen/Core>

namespace sph {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

// Index of the vertical axis: y in 2D, z in 3D. Gravity acts along -up.
template <int D>
constexpr int up_axis() { return D - 1; }

}  // namespace sph
