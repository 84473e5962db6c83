#pragma once
// The slab decomposition of a distributed run (issue 25): the fluid cut along x into one slab
// per rank on the cells of the fluid grid (every rank's grid on the same cells:
// halo_origin.hpp), each rank owning the particles of its cells and holding copies of the others'
// within kWindow = 6 h of its slab (the halo). Through one step a rank then computes exactly every
// particle within about 4 h of its slab (the XSPH pass reaches 2 h, the momentum pass 2 h more),
// so the exchange runs once per step, after it: each rank keeps the particles now in its slab
// (a particle that crossed a cut is already exact in the halo of its new rank: no separate
// migration), drops its copies and receives fresh ones from their owners. The copies are merged
// by cell and, within a cell, in their owner's order: each rank's fluid is one process's fluid
// order restricted to its particles, so every pair sum is taken in the same order and a run on
// any number of ranks gives the same bits as on one.
// Load balance: slab_cuts.hpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "parallel/comm.hpp"
#include "parallel/gathered_state.hpp"
#include "parallel/group_sums.hpp"
#include "parallel/halo_origin.hpp"
#include "parallel/slab_cuts.hpp"
#include "solver/diagnostics.hpp"
#include "solver/simulation.hpp"
#include "solver/stable_step.hpp"
#include "solver/state_check.hpp"

namespace sph {

template <int D>
class SlabExchange {
 public:
  static constexpr double kWindow = 6.0, kNear = 3.0;  // halo and exact reach, in h

  SlabExchange(const Comm& comm, double h)
      : comm_(comm),
        inv_(cells_per_metre(h)),
        window_(static_cast<std::int64_t>(std::ceil(kWindow * h * inv_[0]))),
        near_(static_cast<std::int64_t>(std::floor(kNear * h * inv_[0]))),
        cuts_(comm, inv_[0]) {}

  // The start (every rank holds the whole case): this rank's particles, its halo copies and every
  // boundary particle, in the case's order; halo: the classes of its fluid, in that order.
  Particles<D> split(const Particles<D>& all, std::vector<std::uint8_t>& halo) {
    std::vector<std::uint32_t> fluid;
    for (std::size_t i = 0; i < all.size(); ++i)
      if (all.kind[i] == static_cast<std::uint8_t>(Kind::Fluid)) fluid.push_back(static_cast<std::uint32_t>(i));
    std::vector<std::uint32_t> keep = first_cut(all, fluid, halo);
    for (std::size_t i = 0; i < all.size(); ++i)
      if (all.kind[i] != static_cast<std::uint8_t>(Kind::Fluid)) keep.push_back(static_cast<std::uint32_t>(i));
    Particles<D> mine = all;
    mine.permute(keep);
    return mine;
  }

  // A restart (every rank has restored the whole run into `whole`, a solver on one process):
  // `local` takes its state, its fluid this rank's slab and halo of whole's, cut as at the start.
  void adopt(Simulation<D>& local, Simulation<D>& whole) {
    std::vector<std::uint32_t> fluid(whole.fluid_count());
    std::iota(fluid.begin(), fluid.end(), 0u);
    std::vector<std::uint8_t> halo;
    const std::vector<std::uint32_t> idx = first_cut(whole.P, fluid, halo);
    Bytes rows;
    whole.pack_fluid(idx, rows);
    const std::size_t row = whole.fluid_row_bytes();
    std::vector<const std::byte*> at(idx.size());
    for (std::size_t q = 0; q < idx.size(); ++q) at[q] = rows.data() + q * row;
    static_cast<SolverState<D>&>(local) = static_cast<const SolverState<D>&>(whole);  // time, bodies, rates, ...
    local.comm = &comm_;
    local.replace_fluid(at, std::move(halo));
  }

  // After a step: the cuts balanced, this rank's particles kept, fresh copies from their owners.
  void redistribute(Simulation<D>& sim) {
    const std::size_t n = sim.fluid_count();
    const auto& P = sim.P;
    const std::array<double, D> o = sim.grid_origin();  // (the step's sort: positions unchanged since)
    std::vector<std::int64_t> k(n);
    for (std::size_t i = 0; i < n; ++i) k[i] = cell(P.x[0][i], o[0]);
    const std::vector<std::int64_t> cuts = cuts_.balanced(k, sim.halo, o[0], sim.timing.forces);
    const int me = comm_.rank(), R = comm_.size();
    const auto [lo, hi] = cuts_.slab(me, cuts);
    std::vector<std::uint32_t> own;
    for (std::size_t i = 0; i < n; ++i)
      if (k[i] >= lo && k[i] < hi) {
        if (sim.halo[i] > 1)
          throw std::runtime_error(fmt::format("particle {} moved more than {} h in one step: beyond what rank {} holds "
                                               "exactly", P.id[i], kWindow - kNear, me));
        own.push_back(static_cast<std::uint32_t>(i));
      }
    std::vector<Bytes> to(static_cast<std::size_t>(R));
    for (int q = 0; q < R; ++q) {
      if (q == me) continue;
      const auto [qlo, qhi] = cuts_.slab(q, cuts);
      std::vector<std::uint32_t> idx;
      for (auto i : own)
        if (k[i] >= qlo - window_ && k[i] < qhi + window_) idx.push_back(i);
      to[q] = message(sim, idx, o);
    }
    for (int q = 0; q < R; ++q) traffic_.bytes += q == me ? 0 : static_cast<double>(to[q].size());
    traffic_.copies += static_cast<double>(n - own.size());
    traffic_.own += static_cast<double>(own.size());
    ++traffic_.exchanges;
    // this rank's own particles stay where they are (keys only, no rows): merged with the copies
    to[me] = keys(sim, own, o);
    std::vector<Bytes> from = comm_.exchange(std::move(to));
    const std::size_t row = sim.fluid_row_bytes();
    std::vector<Entry> all = entries(from, row, me);
    std::vector<const std::byte*> rows(all.size());
    std::vector<std::uint32_t> keep(all.size());
    std::vector<std::uint8_t> halo(all.size());
    for (std::size_t q = 0; q < all.size(); ++q) {
      const bool mine = all[q].rank == me;
      rows[q] = mine ? nullptr : all[q].row;
      keep[q] = mine ? all[q].index : 0;
      halo[q] = mine ? 0 : static_cast<std::uint8_t>(halo_class(all[q].kx, lo, hi));
    }
    sim.replace_fluid(keep, rows, std::move(halo), &o);
  }

  // Root: the whole state, its fluid in one process's order (every rank takes part).
  const SolverState<D>& gather(Simulation<D>& sim) {
    const std::size_t n = sim.fluid_count();
    const std::array<double, D>& o = sim.grid_origin();
    std::vector<std::uint32_t> own;
    for (std::size_t i = 0; i < n; ++i)
      if (sim.halo.empty() || sim.halo[i] == 0) own.push_back(static_cast<std::uint32_t>(i));
    std::vector<Bytes> from = comm_.gather(message(sim, own, o));
    if (comm_.root()) {
      gathered_buf_ = std::move(from);
      const std::vector<Entry> all = entries(gathered_buf_, sim.fluid_row_bytes());
      std::vector<const std::byte*> rows(all.size());
      for (std::size_t q = 0; q < all.size(); ++q) rows[q] = all[q].row;
      gathered_.assign(sim, rows);
    }
    return gathered_;
  }

  // The step size of all ranks' fluid (the maxima of their own particles: exact in any order).
  double stable_step(const Simulation<D>& sim) const {
    if (sim.prm.dt_fixed > 0) return sim.prm.dt_fixed;
    StepMaxima m = step_maxima(sim);
    comm_.max(&m.v2, 1);
    comm_.max(&m.a2, 1);
    return stable_step_of(sim.prm, m);
  }

  // The damping phase's figures over all ranks' own particles: the RMS speed (its sum exact: the
  // same bits as one process) and the largest acceleration.
  double rms_speed(const Simulation<D>& sim) const {
    auto [sum, n] = speed_square_sum(sim);
    comm_.sum(&n, 1);
    const double total = sum_of_all_ranks(sum, comm_);
    return n ? std::sqrt(total / static_cast<double>(n)) : 0.0;
  }
  double max_accel(const Simulation<D>& sim) const { return comm_.max(sph::max_accel(sim)); }

  // The solver's check of every rank's own particles (state_check.hpp): the first rank's
  // complaint, on every rank.
  std::optional<std::string> check(const Simulation<D>& sim) const {
    const std::optional<std::string> mine = check_state(sim);
    Bytes b;
    for (char c : mine.value_or("")) b.push_back(static_cast<std::byte>(c));
    std::optional<std::string> first;
    for (const Bytes& m : comm_.gather(std::move(b)))
      if (!first && !m.empty()) first = std::string(reinterpret_cast<const char*>(m.data()), m.size());
    return comm_.agree(first);
  }

  // Root: the state's scalars after a step whose observers read no particles, with the fluid's
  // reductions over all ranks (the largest speed; the oscillation record, its loud particle the
  // first in one process's order); the particles stay those of the last gather().
  const SolverState<D>& refresh(const Simulation<D>& sim) {
    const std::size_t n = sim.fluid_count();
    const auto& P = sim.P;
    const DensityOscillation& rec = sim.oscillation_record();
    const float loud = static_cast<float>(DensityOscillation::kLoudFraction * sim.prm.rho0);
    double red[3] = {0.0, 0.0, -1.0};  // largest |v|^2, longest streak, longest loud streak
    for (std::size_t i = 0; i < n; ++i) {
      if (sim.halo[i]) continue;
      double v2 = 0;
      for (int d = 0; d < D; ++d) v2 += P.v[d][i] * P.v[d][i];
      red[0] = std::max(red[0], v2);
      const int k = rec.streak(i);
      red[1] = std::max(red[1], static_cast<double>(k));
      if (std::abs(rec.last_change(i)) > loud) red[2] = std::max(red[2], static_cast<double>(k));
    }
    comm_.max(red, 3);
    OscillationStep osc{static_cast<int>(red[1]), static_cast<int>(red[2]), -1, 0.0};
    if (osc.loud_streak >= 0) {  // each rank's first such particle; the first of them by cell and owner's order
      const std::array<double, D>& o = sim.grid_origin();
      Bytes b;
      for (std::size_t i = 0; i < n; ++i)
        if (!sim.halo[i] && rec.streak(i) == osc.loud_streak && std::abs(rec.last_change(i)) > loud) {
          const std::uint64_t key = cell_key(P, i, o);
          const auto idx = static_cast<std::uint32_t>(i);
          const double change = rec.last_change(i);
          b.resize(28);
          std::memcpy(b.data(), &key, 8);
          std::memcpy(b.data() + 8, &idx, 4);
          std::memcpy(b.data() + 12, &P.id[i], 8);
          std::memcpy(b.data() + 20, &change, 8);
          break;
        }
      std::uint64_t best_key = ~std::uint64_t{0};
      std::uint32_t best_idx = ~std::uint32_t{0};
      for (const Bytes& m : comm_.gather(std::move(b))) {
        if (m.empty()) continue;
        std::uint64_t key;
        std::uint32_t idx;
        std::memcpy(&key, m.data(), 8);
        std::memcpy(&idx, m.data() + 8, 4);
        if (key < best_key || (key == best_key && idx < best_idx)) {
          best_key = key;
          best_idx = idx;
          std::memcpy(&osc.loud_id, m.data() + 12, 8);
          std::memcpy(&osc.loud_change, m.data() + 20, 8);
        }
      }
    }
    if (comm_.root()) gathered_.assign_scalars(sim, osc, red[0]);
    return gathered_;
  }

  // The cuts, for the run's log.
  std::string describe() const {
    std::string s = fmt::format("{} ranks, slabs along x, halo {} h", comm_.size(), kWindow);
    if (!cuts_.positions().empty()) s += fmt::format(", cuts at x = {:.4f}", fmt::join(cuts_.positions(), ", "));
    return s;
  }
  const std::vector<double>& cuts() const { return cuts_.positions(); }
  void wander(bool on) { cuts_.wander(on); }  // (slab_cuts.hpp: tests)
  // What this rank's exchanges moved, per exchange: its own particles, the copies it held, the
  // bytes it sent (for run.log and the scaling model of pipelines/bench/README.md).
  std::string traffic() const {
    const double k = std::max(traffic_.exchanges, 1.0);
    return fmt::format("rank {} per step: {:.0f} own particles, {:.0f} halo copies ({:.1f} %), {:.0f} kB sent, "
                       "pair passes {:.3g} us per own particle; cuts now at x = {:.4f}", comm_.rank(), traffic_.own / k,
                       traffic_.copies / k, 100.0 * traffic_.copies / std::max(traffic_.own, 1.0),
                       traffic_.bytes / k / 1e3, cuts_.cost() * 1e6, fmt::join(cuts_.positions(), ", "));
  }

 private:
  struct Entry {
    std::uint64_t cell;
    std::uint32_t index;  // in its owner's fluid
    int rank;
    std::int64_t kx;
    const std::byte* row;
  };

  // The cuts at the start (or a restart) from the whole fluid `fluid` of P: the particle count's
  // quantiles; returns the particles of this rank's slab and halo (in the order of `fluid`), and
  // their classes in halo.
  std::vector<std::uint32_t> first_cut(const Particles<D>& P, const std::vector<std::uint32_t>& fluid,
                                       std::vector<std::uint8_t>& halo) {
    std::array<double, D> o;
    o.fill(std::numeric_limits<double>::max());
    for (auto i : fluid)
      for (int d = 0; d < D; ++d) o[d] = std::min(o[d], P.x[d][i]);
    std::vector<std::int64_t> k(fluid.size());
    for (std::size_t q = 0; q < fluid.size(); ++q) k[q] = cell(P.x[0][fluid[q]], o[0]);
    const std::vector<std::int64_t> cuts = cuts_.first(k, o[0]);
    const auto [lo, hi] = cuts_.slab(comm_.rank(), cuts);
    std::vector<std::uint32_t> keep;
    halo.clear();
    for (std::size_t q = 0; q < fluid.size(); ++q)
      if (const int c = halo_class(k[q], lo, hi); c < 3) {
        keep.push_back(fluid[q]);
        halo.push_back(static_cast<std::uint8_t>(c));
      }
    return keep;
  }

  // The fluid grid's cells per metre along each axis (as SortedCells computes them: the same bits).
  static std::array<double, D> cells_per_metre(double h) {
    std::array<double, D> inv;
    for (int d = 0; d < D; ++d) inv[d] = static_cast<double>(d == 0 ? PairLoop<D>::kCellSub : 1) / (2.0 * h);
    return inv;
  }
  // A coordinate's cell along axis d (as the grid's, clamped at its lower edge).
  std::int64_t cell(double x, double o, int d = 0) const {
    return std::max<std::int64_t>(0, static_cast<std::int64_t>((x - o) * inv_[d]));
  }
  std::uint64_t cell_key(const Particles<D>& P, std::size_t i, const std::array<double, D>& o) const {
    std::uint64_t key = 0;
    for (int d = D - 1; d >= 0; --d)
      key = (key << 21) | std::min<std::uint64_t>(static_cast<std::uint64_t>(cell(P.x[d][i], o[d], d)), (1u << 21) - 1);
    return key;
  }

  // 0 in the slab, 1 within kNear h of it, 2 within the halo, 3 beyond.
  int halo_class(std::int64_t k, std::int64_t lo, std::int64_t hi) const {
    const std::int64_t d = k < lo ? lo - k : (k >= hi ? k - hi + 1 : 0);
    return d == 0 ? 0 : d <= near_ ? 1 : d <= window_ ? 2 : 3;
  }

  // A message: the count, then per particle its cell key (its cell along x in the low bits) and
  // its index in the sender's fluid, then the rows.
  static constexpr std::size_t kHead = 12;
  Bytes message(Simulation<D>& sim, const std::vector<std::uint32_t>& idx, const std::array<double, D>& o) {
    Bytes b = keys(sim, idx, o);
    sim.pack_fluid(idx, b);
    return b;
  }
  // The head of a message alone (a rank's own particles, which need no rows).
  Bytes keys(const Simulation<D>& sim, const std::vector<std::uint32_t>& idx, const std::array<double, D>& o) const {
    const std::size_t m = idx.size();
    Bytes b(8 + m * kHead);
    const std::uint64_t count = m;
    std::memcpy(b.data(), &count, 8);
    for (std::size_t q = 0; q < m; ++q) {
      const std::uint64_t key = cell_key(sim.P, idx[q], o);
      std::memcpy(b.data() + 8 + kHead * q, &key, 8);
      std::memcpy(b.data() + 16 + kHead * q, &idx[q], 4);
    }
    return b;
  }
  // Every message's particles, merged by cell and within a cell by their owner's order.
  // (keys_only: the rank whose message carries no rows)
  std::vector<Entry> entries(const std::vector<Bytes>& from, std::size_t row, int keys_only = -1) const {
    std::vector<Entry> all;
    std::vector<std::size_t> starts;
    for (int r = 0; r < static_cast<int>(from.size()); ++r) {
      const Bytes& b = from[r];
      if (b.empty()) continue;
      starts.push_back(all.size());
      std::uint64_t m;
      std::memcpy(&m, b.data(), 8);
      const std::byte* rows = b.data() + 8 + kHead * m;
      for (std::uint64_t q = 0; q < m; ++q) {
        Entry e;
        std::memcpy(&e.cell, b.data() + 8 + kHead * q, 8);
        std::memcpy(&e.index, b.data() + 16 + kHead * q, 4);
        e.kx = static_cast<std::int64_t>(e.cell & ((1u << 21) - 1));
        e.rank = r;
        e.row = r == keys_only ? nullptr : rows + row * q;
        all.push_back(e);
      }
    }
    // each message is in its sender's order (by cell, then index): a merge of sorted runs
    auto before = [](const Entry& a, const Entry& b) { return a.cell != b.cell ? a.cell < b.cell : a.index < b.index; };
    for (std::size_t k = 1; k < starts.size(); ++k)
      std::inplace_merge(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(starts[k]),
                         all.begin() + static_cast<std::ptrdiff_t>(k + 1 < starts.size() ? starts[k + 1] : all.size()),
                         before);
    return all;
  }

  const Comm& comm_;
  std::array<double, D> inv_;     // the fluid grid's cells per metre
  std::int64_t window_, near_;    // the halo and the exact reach, in cells along x
  SlabCuts cuts_;
  struct {
    double own = 0, copies = 0, bytes = 0, exchanges = 0;
  } traffic_;
  std::vector<Bytes> gathered_buf_;
  GatheredState<D> gathered_;
};

}  // namespace sph
