#pragma once
// Turning a validated case file into particles (sphgeom): analytic walls, boundary particles
// on wall patches and box surfaces, fluid on a lattice chopped by every boundary.
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "params/case_input.hpp"

namespace sph {

struct PartSummary {
  std::string tag;
  std::string kind;  // "fluid", "boundary particles", "analytic wall"
  std::size_t count = 0;
  std::vector<double> lo, hi;  // bounding box
};

struct BuildSummary {
  std::vector<PartSummary> parts;
  std::size_t fluid = 0, boundary = 0, walls = 0;
  double dx = 0, h = 0, r0 = 0, D_rep = 0, boundary_spacing = 0;
  double fluid_mass = 0;  // kg (kg/m in 2D)
  int dim = 3;
  std::string crop;          // the crop report and its notes (crop.hpp); "" = no crop
  std::vector<std::string> warnings;  // e.g. a wider gap at a wall (wall_gap.hpp); sphgeom prints them
  std::string text() const;  // the report sphgeom prints
};

template <int D>
CaseData<D> build_case(const CaseInput& in, BuildSummary* summary = nullptr);

}  // namespace sph
