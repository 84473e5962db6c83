#pragma once
// The solver's own check after every step: a description of what went wrong, or nothing:
// NaN/Inf, a density more than 30 % from rho0, a fluid particle outside the domain or behind an
// active wall plane (by more than dx/2).
#include <optional>
#include <string>

#include "solver/solver_state.hpp"

namespace sph {

template <int D>
std::optional<std::string> check_state(const SolverState<D>& s);

extern template std::optional<std::string> check_state<2>(const SolverState<2>&);
extern template std::optional<std::string> check_state<3>(const SolverState<3>&);

}  // namespace sph
