#pragma once
// A [[fluid]] box that starts from the state of a 2D run (`wave = "from_frame"`, `frame = FILE`):
// one-way nesting of a laterally uniform flow, e.g. the wave a falling block has made, computed in
// 2D at a fine h, carried into a 3D scene at a coarser one. A lattice point of the box is water
// where the frame's fluid fraction sum_j (m_j / rho_j) W(|q - x_j|, h_frame) is at least 1/2 (the
// free surface of sphpost surface); it takes the frame's Shepard-interpolated velocity and density.
// In 3D the point (x, y, z) samples the frame at (x, z): the 2D flow is extruded across y. With the
// repulsive walls of eq. (6) the water starts r0 = dx above a bed, so a lattice of another dx
// samples the frame (dx - dx_frame) / 2 lower: the depth of water above the bed is the frame's.
#include <cstddef>
#include <string>
#include <vector>

#include "kernel/cubic_spline.hpp"
#include "neighbour/cell_list.hpp"

namespace sph {

struct FrameSample {
  double phi = 0;          // fluid fraction
  double rho = 0;          // density (Shepard)
  double u = 0, w = 0;     // velocity along x and up (Shepard)
};

class FluidFromFrame {
 public:
  // Reads a frame written by sphrun for a 2D case (fields x, v, rho, mass); throws InputError
  // naming the file when it is not one.
  explicit FluidFromFrame(const std::string& path);
  FrameSample at(double x, double z) const;
  double time() const { return time_; }
  double h() const { return h_; }
  double dx() const { return dx_; }
  double top() const { return top_; }              // highest fluid particle of the frame
  std::size_t count() const { return u_.size(); }  // its fluid particles
  // The frame's fluid area (sum of m / rho) of the particles with lo <= x < hi: what a box of that
  // x-range should hold, per unit width.
  double area(double lo, double hi) const;

 private:
  std::array<std::vector<double>, 2> x_;  // positions (x, z)
  std::vector<double> u_, w_, m_, rho_;
  CellList<2> cells_;                      // cells of the kernel's support 2h
  double h_ = 0, dx_ = 0, time_ = 0, top_ = 0;
  CubicSpline<2> W_{1.0};
};

}  // namespace sph
