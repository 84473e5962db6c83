#pragma once
// A fluid particle's row for the exchange between ranks (slab_exchange.hpp): its element of
// every array that follows it, P's (shared: the boundary particles follow the fluid in them), the
// state's rates and the density-oscillation record, in this fixed order, as raw bytes (the ranks
// run the same binary). One list, for the solver's exchange and the gathered state of root.
#include <cstdint>
#include <vector>

#include "solver/solver_state.hpp"

namespace sph {

template <int D, class F>
void for_each_row_array(SolverState<D>& s, std::vector<float>& osc_prev, std::vector<std::uint16_t>& osc_streaks,
                        F&& f) {
  s.P.for_each_array([&](auto& a) { f(a, true); });
  for_each_state_fluid_array(s, [&](auto& a) { f(a, false); });
  f(osc_prev, false);
  f(osc_streaks, false);
}

}  // namespace sph
