#pragma once
// The spectrum of a force history (a monitor CSV sampled every step, at uneven times): resampled
// on a uniform grid by linear interpolation, its mean removed, a Hann window, a radix-2 FFT
// (zero-padded), the one-sided amplitude |X(f)| scaled so that a sine of amplitude a reads a at
// its frequency. What tells a force's physics (the wave's impact, below some 10 Hz at model
// scale) from the spikes of single particles entering r0 (hundreds of Hz): the fraction of the
// signal's energy above a cut frequency.
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace sph {

struct Spectrum {
  double df = 0;                 // frequency step [Hz]
  std::vector<double> amplitude;  // at k df, k = 0 .. n/2
  double dt = 0;                 // the uniform sampling step used [s]
  std::size_t samples = 0;       // on the uniform grid (before padding)
  // Fraction of the energy (sum of |X|^2) at frequencies above f_cut.
  double energy_above(double f_cut) const {
    double all = 0, above = 0;
    for (std::size_t k = 1; k < amplitude.size(); ++k) {
      const double e = amplitude[k] * amplitude[k];
      all += e;
      if (k * df > f_cut) above += e;
    }
    return all > 0 ? above / all : 0.0;
  }
};

// In-place radix-2 FFT (size a power of two).
inline void fft(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::complex<double> w = std::polar(1.0, -2.0 * std::numbers::pi / static_cast<double>(len));
    for (std::size_t i = 0; i < n; i += len) {
      std::complex<double> wk = 1.0;
      for (std::size_t k = 0; k < len / 2; ++k) {
        const auto u = a[i + k], v = a[i + k + len / 2] * wk;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
        wk *= w;
      }
    }
  }
}

// t increasing, f(t); dt <= 0: the median step of t.
inline Spectrum force_spectrum(const std::vector<double>& t, const std::vector<double>& f, double dt = 0) {
  if (t.size() < 8 || t.size() != f.size()) throw std::invalid_argument("force_spectrum: needs 8 or more samples");
  if (!(dt > 0)) {
    std::vector<double> steps;
    for (std::size_t i = 1; i < t.size(); ++i) steps.push_back(t[i] - t[i - 1]);
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    dt = steps[steps.size() / 2];
  }
  if (!(dt > 0)) throw std::invalid_argument("force_spectrum: the times do not increase");
  const std::size_t m = static_cast<std::size_t>(std::floor((t.back() - t.front()) / dt)) + 1;
  std::vector<double> u(m);
  std::size_t j = 0;
  for (std::size_t i = 0; i < m; ++i) {  // linear interpolation
    const double ti = t.front() + static_cast<double>(i) * dt;
    while (j + 2 < t.size() && t[j + 1] < ti) ++j;
    const double s = t[j + 1] > t[j] ? std::clamp((ti - t[j]) / (t[j + 1] - t[j]), 0.0, 1.0) : 0.0;
    u[i] = f[j] + s * (f[j + 1] - f[j]);
  }
  double mean = 0;
  for (double v : u) mean += v;
  mean /= static_cast<double>(m);
  std::size_t n = 1;
  while (n < m) n <<= 1;
  std::vector<std::complex<double>> a(n, 0.0);
  double wsum = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const double w = m > 1 ? 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / (m - 1)) : 1.0;
    wsum += w;
    a[i] = w * (u[i] - mean);
  }
  fft(a);
  Spectrum s;
  s.dt = dt;
  s.samples = m;
  s.df = 1.0 / (static_cast<double>(n) * dt);
  s.amplitude.resize(n / 2 + 1);
  for (std::size_t k = 0; k <= n / 2; ++k) s.amplitude[k] = (k == 0 ? 1.0 : 2.0) * std::abs(a[k]) / wsum;
  return s;
}

}  // namespace sph
