#pragma once
// The cuts of a distributed run's slabs along x (slab_exchange.hpp), on the cells of the fluid
// grid along x: at the start at the quantiles of the particle count, then after each step moved by
// at most one cell (a quarter of 2 h, so that the cells a rank takes over were exact) towards the
// quantiles of the measured cost. The cuts are kept as positions: the cells move with the grid's
// origin. They decide who computes a particle, never what it becomes.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include "parallel/comm.hpp"

namespace sph {

class SlabCuts {
 public:
  // inv: cells per metre along x
  SlabCuts(const Comm& comm, double inv)
      : comm_(comm), inv_(inv), cut_x_(static_cast<std::size_t>(std::max(comm.size() - 1, 0))) {}

  // The start: the quantiles of the particle count of k (the cells along x of the whole fluid,
  // which every rank holds; origin o0).
  std::vector<std::int64_t> first(const std::vector<std::int64_t>& k, double o0) {
    const std::vector<std::int64_t> cuts = ideal_cuts(histogram(k, nullptr));
    for (std::size_t r = 0; r < cuts.size(); ++r) cut_x_[r] = o0 + static_cast<double>(cuts[r]) / inv_;
    return cuts;
  }

  // [lo, hi) of rank r's cells along x.
  std::array<std::int64_t, 2> slab(int r, const std::vector<std::int64_t>& cuts) const {
    const std::int64_t lo = r == 0 ? std::numeric_limits<std::int64_t>::min() / 2 : cuts[r - 1];
    const std::int64_t hi = r == comm_.size() - 1 ? std::numeric_limits<std::int64_t>::max() / 2 : cuts[r];
    return {lo, hi};
  }
 private:
  // The cost per cell along x over all ranks: the particles this rank owns (halo: else all of k),
  // each of weight `w`.
  std::vector<std::int64_t> histogram(const std::vector<std::int64_t>& k, const std::vector<std::uint8_t>* halo,
                                      std::int64_t w = 1) const {
    double top = 0;
    for (std::size_t i = 0; i < k.size(); ++i)
      if (!halo || (*halo)[i] == 0) top = std::max(top, static_cast<double>(k[i]));
    if (halo) top = comm_.max(top);
    std::vector<std::int64_t> h(static_cast<std::size_t>(top) + 1, 0);
    for (std::size_t i = 0; i < k.size(); ++i)
      if (!halo || (*halo)[i] == 0) h[static_cast<std::size_t>(k[i])] += w;
    if (halo) comm_.sum(h.data(), h.size());
    return h;
  }
  // The cells at which the cumulative count reaches r / R of the particles.
  std::vector<std::int64_t> ideal_cuts(const std::vector<std::int64_t>& h) const {
    const int R = comm_.size();
    std::vector<std::int64_t> cuts(static_cast<std::size_t>(std::max(R - 1, 0)));
    const std::int64_t total = std::accumulate(h.begin(), h.end(), std::int64_t{0});
    std::int64_t cum = 0;
    std::size_t c = 0;
    for (int r = 1; r < R; ++r) {
      const std::int64_t target = total * r / R;
      while (c < h.size() && cum + h[c] <= target) cum += h[c++];
      cuts[r - 1] = static_cast<std::int64_t>(c);
    }
    return cuts;
  }
 public:
  // The cuts of the last step on the current cells, each moved one cell at most towards the
  // quantiles of the measured cost, kept increasing. The cost of a particle is its rank's pair-pass
  // time per own particle over the last steps (copies included: a rank with more of them is
  // slower), so the work the wave carries to the shore moves the cuts after it. (The cuts decide
  // who computes a particle, never what it becomes: any cuts give the same bits.)
  // (k: the cells of this rank's fluid, halo its classes; forces_s: its pair passes' time so far)
  std::vector<std::int64_t> balanced(const std::vector<std::int64_t>& k, const std::vector<std::uint8_t>& halo,
                                     double o0, double forces_s) {
    std::int64_t own = 0;
    for (auto c : halo) own += c == 0;
    if (last_forces_s_ >= 0 && own > 0) {
      const double per = (forces_s - last_forces_s_) / static_cast<double>(own);
      cost_ = cost_ > 0 ? 0.8 * cost_ + 0.2 * per : per;
    }
    last_forces_s_ = forces_s;
    const std::int64_t w = cost_ > 0 ? std::max<std::int64_t>(1, std::llround(cost_ * 1e10)) : 1;  // (0.1 ns units)
    std::vector<std::int64_t> ideal = ideal_cuts(histogram(k, &halo, w));
    if (wander_) {  // a test's cuts: each a step of -1, 0 or +1 cells, the same on every rank
      ++moves_;
      for (std::size_t r = 0; r < ideal.size(); ++r) {
        const auto old = static_cast<std::int64_t>(std::llround((cut_x_[r] - o0) * inv_));
        ideal[r] = old + static_cast<std::int64_t>((moves_ * 2654435761u + r * 40503u) % 3) - 1;
      }
    }
    std::vector<std::int64_t> cuts(ideal.size());
    for (std::size_t r = 0; r < cuts.size(); ++r) {
      const auto old = static_cast<std::int64_t>(std::llround((cut_x_[r] - o0) * inv_));
      cuts[r] = old + std::clamp<std::int64_t>(ideal[r] - old, -1, 1);
      if (r > 0) cuts[r] = std::max(cuts[r], cuts[r - 1] + 1);
      cut_x_[r] = o0 + static_cast<double>(cuts[r]) / inv_;
    }
    return cuts;
  }

  const std::vector<double>& positions() const { return cut_x_; }
  // Tests: the cuts wander (a step of -1, 0 or +1 cells each, every step) instead of balancing:
  // the state must not change by a bit.
  void wander(bool on) { wander_ = on; }
  double cost() const { return cost_; }  // this rank's pair-pass time per own particle [s]

 private:
  const Comm& comm_;
  double inv_;
  std::vector<double> cut_x_;
  double last_forces_s_ = -1, cost_ = 0;  // the pair passes' time at the last balance; its cost per particle
  bool wander_ = false;
  std::uint64_t moves_ = 0;
};

}  // namespace sph
