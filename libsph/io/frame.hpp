#pragma once
// One output frame as plain arrays, independent of dimension at the type level: what sphrun
// writes and what sphpost reads. Positions and velocities are row-major N x dim.
#include <cstdint>
#include <string>
#include <vector>

namespace sph {

struct Frame {
  int dim = 0;
  double time = 0.0;            // simulated time [s] (0 = end of the damping phase)
  std::int64_t step = 0;
  std::vector<double> x, v;     // N*dim, row-major
  std::vector<double> rho, p;   // N
  std::vector<double> m;        // N, particle mass [kg, kg/m in 2D]
  double h = 0.0, dx = 0.0;     // smoothing length and lattice spacing of the run [m]
  std::vector<std::int64_t> id;
  std::vector<std::uint8_t> kind;   // 0 fluid, 1 fixed boundary, 2 rigid-body boundary
  std::vector<std::int32_t> tag;    // boundary group index, -1 for fluid
  std::vector<std::string> tag_names;

  std::size_t size() const { return rho.size(); }
};

// Frame file layout (HDF5): /particles/{x,v} (N x dim double), /particles/{rho,p,mass} (N double),
// /particles/id (int64), /particles/kind (uint8), /particles/tag (int32), /tags (strings);
// root attributes time (double), step (int64), dim (int), h, dx (double), complete (int, 1 once
// fully written).
// Files are written to "<name>.tmp" and renamed, so a file that exists is complete.
void write_frame(const std::string& path, const Frame& f);
Frame read_frame(const std::string& path);  // throws InputError on a missing, truncated or inconsistent file

}  // namespace sph
