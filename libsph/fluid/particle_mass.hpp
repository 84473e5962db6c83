#pragma once
// The mass m_j of the pair sums: one value for every fluid particle (a lattice fill, so that the
// pair loops need not load m_j), or each particle's own.
#include <cstddef>

namespace sph {

struct UniformMass {
  double m;
  double operator()(std::size_t) const { return m; }
};

struct ParticleMass {
  const double* m;
  double operator()(std::size_t j) const { return m[j]; }
};

}  // namespace sph
