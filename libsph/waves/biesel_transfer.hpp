#pragma once
// Biesel & Suquet (1951) first-order wave-maker theory (Dean & Dalrymple 1991, Sec. 6.3): the
// ratio of wave height H to paddle stroke S (full excursion at the still-water surface) for a
// wave number k in depth d. Piston: 2 (cosh 2kd - 1) / (sinh 2kd + 2kd), -> kd (shallow), 2 (deep).
// Flap hinged at the bed: 4 sinh kd (1 - cosh kd + kd sinh kd) / (kd (sinh 2kd + 2kd)), -> kd/2, 2.
#include <cmath>

namespace sph::waves {

inline double piston_height_over_stroke(double kd) {
  return 2.0 * (std::cosh(2.0 * kd) - 1.0) / (std::sinh(2.0 * kd) + 2.0 * kd);
}

inline double flap_height_over_stroke(double kd) {
  return 4.0 * std::sinh(kd) * (1.0 - std::cosh(kd) + kd * std::sinh(kd)) / (kd * (std::sinh(2.0 * kd) + 2.0 * kd));
}

}  // namespace sph::waves
