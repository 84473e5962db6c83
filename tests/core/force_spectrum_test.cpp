// analysis/force_spectrum.hpp: a sine's amplitude and frequency read back from unevenly sampled
// times; the energy above a cut frequency of a slow wave plus fast spikes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "analysis/force_spectrum.hpp"

namespace {
constexpr double kPi = std::numbers::pi;
}

TEST(ForceSpectrum, ReadsASineFromUnevenSamples) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jit(0.7, 1.3);
  std::vector<double> t, f;
  for (double x = 0; x < 2.0; x += 2e-4 * jit(rng)) {
    t.push_back(x);
    f.push_back(5.0 + 3.0 * std::sin(2 * kPi * 12.0 * x) + 0.5 * std::sin(2 * kPi * 300.0 * x));
  }
  const sph::Spectrum s = sph::force_spectrum(t, f);
  auto peak_near = [&](double f0) {
    std::size_t best = 0;
    for (std::size_t k = 0; k < s.amplitude.size(); ++k)
      if (std::abs(k * s.df - f0) < 3 && s.amplitude[k] > s.amplitude[best]) best = k;
    return std::make_pair(best * s.df, s.amplitude[best]);
  };
  const auto [f12, a12] = peak_near(12.0);
  const auto [f300, a300] = peak_near(300.0);
  EXPECT_NEAR(f12, 12.0, 0.5);
  EXPECT_NEAR(f300, 300.0, 0.5);
  EXPECT_NEAR(a12, 3.0, 0.3);  // the Hann window's scalloping at most about 15 % between bins
  EXPECT_NEAR(a300, 0.5, 0.08);
  EXPECT_LT(s.amplitude[0], 1e-3);  // the mean (5) removed
  // the energy above 100 Hz: 0.5^2 / (3^2 + 0.5^2) of the total
  EXPECT_NEAR(s.energy_above(100.0), 0.25 / 9.25, 0.01);
}

TEST(ForceSpectrum, RefusesTooFewSamples) {
  EXPECT_THROW(sph::force_spectrum({0, 1, 2}, {0, 1, 2}), std::invalid_argument);
}
