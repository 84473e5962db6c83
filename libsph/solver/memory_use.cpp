// The solver's memory, counted: the particle arrays, the rates and every grid and buffer it keeps
// (what bench's bytes_per_particle reports).
#include "solver/simulation.hpp"

namespace sph {

template <int D>
std::size_t Simulation<D>::memory_bytes() const {
  std::size_t b = 0;
  auto add = [&](const auto& v) { b += v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type); };
  const auto& P = this->P;
  for (int d = 0; d < D; ++d) {
    add(P.x[d]); add(P.v[d]); add(this->acc[d]); add(this->xsph[d]); add(xsph_new_[d]); add(this->dv_prev[d]);
  }
  add(P.rho); add(P.p); add(P.m); add(P.kind); add(P.tag); add(P.id); add(this->drho); add(this->drho_prev);
  return b + osc_.memory_bytes() + reorder_.memory_bytes() + loop_.memory_bytes() + boundary_.memory_bytes() +
         dummy_.memory_bytes();
}

template std::size_t Simulation<2>::memory_bytes() const;
template std::size_t Simulation<3>::memory_bytes() const;

}  // namespace sph
