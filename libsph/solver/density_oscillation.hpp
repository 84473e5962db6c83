#pragma once
// The per-particle record behind the stability guard's first check (stability_guard.hpp): beyond
// the leapfrog's stability limit the fastest acoustic mode of eqs. (1), (3), (4) flips the sign
// of a particle's step-to-step density change every step and grows. For each fluid particle it
// keeps the last change and how many steps in a row the change flipped sign and grew.
// It lives in the solver's particle order (the solver reorders it with the particles) and is
// updated where the change is made, in the parallel region of the drift: no pass of its own,
// no lookup by particle id. 6 bytes per fluid particle.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sph {

// What one step's updates found, reduced over the fluid.
struct OscillationStep {
  int longest = 0;  // longest streak of any fluid particle
  // the particle with the longest streak among those whose change exceeds the loud threshold
  // (the smallest index among equals); none if no change exceeds it
  int loud_streak = -1;
  std::int64_t loud_id = -1;
  double loud_change = 0;  // its density change this step [kg/m^3]
};

class DensityOscillation {
 public:
  // A change counts as loud above this fraction of rho0 (smaller streaks are noise).
  static constexpr double kLoudFraction = 1e-3;

  // n particles with no history (the first change of each starts no streak).
  void reset(std::size_t n) {
    prev_.assign(n, 0.0f);
    streak_.assign(n, 0);
  }

  // Particle i changed its density by `change`: its new streak (saturating at 255).
  int update(std::size_t i, float change) { return update(prev_[i], streak_[i], change); }
  // The same on a particle's two entries (the solver's loop passes them from raw pointers).
  // Single precision and branch-free, so that the loop is vectorised; the streak is 16 bits wide,
  // not 8, since a store through a uint8_t may alias anything and kept the loop scalar.
  [[gnu::always_inline]] static int update(float& prev, std::uint16_t& streak, float change) {
    const int grows = (change * prev < 0.0f) & (std::abs(change) > std::abs(prev));
    const int k = grows * std::min(static_cast<int>(streak) + 1, 255);
    streak = static_cast<std::uint16_t>(k);
    prev = change;
    return k;
  }
  int streak(std::size_t i) const { return streak_[i]; }
  float last_change(std::size_t i) const { return prev_[i]; }

  // After the updates of a step whose longest streak among loud changes (|change| > loud) was
  // k >= 0: the first particle with that streak and a loud change.
  std::size_t first_loud(int k, float loud) const {
    for (std::size_t i = 0; i < prev_.size(); ++i)
      if (streak_[i] == k && std::abs(prev_[i]) > loud) return i;
    return prev_.size();
  }

  // The arrays, for the solver's reordering of the particles.
  std::vector<float>& prev() { return prev_; }
  std::vector<std::uint16_t>& streaks() { return streak_; }
  std::size_t memory_bytes() const { return prev_.capacity() * sizeof(float) + streak_.capacity() * sizeof(std::uint16_t); }

 private:
  std::vector<float> prev_;           // last step's density change [kg/m^3]
  std::vector<std::uint16_t> streak_;  // growing sign flips in a row
};

}  // namespace sph
