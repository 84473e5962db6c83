#pragma once
// Every rate of a fluid particle from one state in one neighbour walk (the Verlet scheme,
// solver/verlet.cpp): the XSPH correction and continuity of xsph_continuity_pass.hpp and the
// momentum of momentum_pass.hpp, their lane sums side by side. A functor of the pair-loop engine
// (neighbour/pair_loop.hpp).
#include <cstdint>

#include "core/vec.hpp"
#include "neighbour/pair_loop.hpp"

namespace sph {

template <int D, class First, class Second>
struct AllRatesPass {
  using Composite = AllRatesPass;  // its parts read ghosts each as their own (symmetry/ghost_view.hpp)
  static constexpr int kSums = First::kSums + Second::kSums;
  First a;   // XSPH and continuity
  Second b;  // momentum and the boundary models

  struct Own {
    typename First::Own a;
    typename Second::Own b;
  };
  Own own(std::uint32_t i) const { return {a.own(i), b.own(i)}; }
  // j's velocity and density loaded once, for both (read through a's arrays: a ghost view swaps
  // them in both parts alike)
  void pair(const Own& o, std::size_t j, const PairGeometry& g, LaneSums<kSums> s) const {
    const FluidNeighbour n = a.neighbour(j);
    a.pair(o.a, j, n, g, LaneSums<First::kSums>{s.a, s.l});
    b.pair(o.b, j, n, g, LaneSums<Second::kSums>{s.a + First::kSums, s.l});
  }
  void finish(std::uint32_t i, const Own& o, const double (&sum)[kSums], Vec<D>* groups) const {
    double sa[First::kSums], sb[Second::kSums];
    for (int k = 0; k < First::kSums; ++k) sa[k] = sum[k];
    for (int k = 0; k < Second::kSums; ++k) sb[k] = sum[First::kSums + k];
    a.finish(i, o.a, sa, groups);
    b.finish(i, o.b, sb, groups);
  }
};

}  // namespace sph
