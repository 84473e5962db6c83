#pragma once
// The values a case derives from its keys, each rule in one place (the keys' help in
// case_schema.cpp states them): the lattice spacing dx and the constants r0 and D of the
// repulsive force, eq. (6). sphgeom resolves them and keeps them in the case file.
#include "params/param_set.hpp"

namespace sph {

// dx = resolution.h / resolution.h_over_dx.
double lattice_spacing(const ParamSet& resolution);

struct RepulsionConstants {
  double r0 = 0;  // range [m]
  double D = 0;   // coefficient [m^2/s^2]
};

// physics.r0, or dx where it is 0; physics.D, or 5 g H where it is 0 (Monaghan 1994), with H the
// initial fluid height (the tallest [[fluid]] box), at least dx.
RepulsionConstants repulsion_constants(const ParamSet& physics, double dx, double fluid_height);

}  // namespace sph
