#pragma once
// Which time integrator advances the fluid ([time] scheme): the kick-drift-kick leapfrog
// (leapfrog.cpp: two pair passes per step) or the Verlet scheme of DualSPHysics (verlet.cpp:
// all rates from one state, one pair pass per step).
#include <cstdint>
#include <stdexcept>
#include <string>

namespace sph {

enum class TimeScheme : std::uint8_t { Leapfrog = 0, Verlet = 1 };

inline const char* time_scheme_name(TimeScheme s) { return s == TimeScheme::Verlet ? "verlet" : "leapfrog"; }
inline TimeScheme time_scheme(const std::string& s) {
  if (s == "leapfrog") return TimeScheme::Leapfrog;
  if (s == "verlet") return TimeScheme::Verlet;
  throw std::invalid_argument("unknown time scheme '" + s + "' (allowed: leapfrog, verlet)");
}

}  // namespace sph
