#pragma once
// Random displacement of the fluid lattice points (resolution.jitter): each point moves by a
// uniform offset in [-a, a] along every axis, from a fixed seed, the same on every machine
// (splitmix64, not a standard distribution whose output the library may change).
//
// Why: with the paper's cubic spline the lattice of Section 2.4 is an unstable equilibrium under
// the pressure of the column (analysis/lattice_stability.hpp). A damping phase started on the
// exact lattice keeps it (the symmetry is broken only by rounding) and the water starts moving
// once it ends; started off it, the damping phase relaxes the particles into a disordered
// arrangement that is a stable equilibrium (tests/validation/still_water_test.cpp).
#include <cstdint>

#include "core/vec.hpp"

namespace sph {

template <int D>
class LatticeJitter {
 public:
  LatticeJitter(double amplitude, std::uint64_t seed) : a_(amplitude), state_(seed) {}

  // The offset of the next point (D draws).
  Vec<D> next() {
    Vec<D> o;
    for (int d = 0; d < D; ++d) o[d] = a_ * (2.0 * uniform() - 1.0);
    return o;
  }

 private:
  double a_;
  std::uint64_t state_;

  // a uniform double in [0, 1) from the 53 high bits of splitmix64
  double uniform() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }
};

}  // namespace sph
