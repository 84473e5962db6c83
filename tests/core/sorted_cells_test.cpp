// The fluid grid (sorted_cells.hpp) and the distance filter (neighbour_filter.hpp) find
// exactly the pairs a brute-force search finds, for cells as wide as the radius and thinner.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "neighbour/neighbour_filter.hpp"
#include "neighbour/sorted_cells.hpp"

namespace {

template <int D>
void check(std::size_t n, double radius, int sub, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::array<std::vector<double>, D> x;
  for (int d = 0; d < D; ++d) {
    x[d].resize(n);
    for (auto& v : x[d]) v = u(rng) * (d == 0 ? 1.0 : 0.5);
  }
  sph::SortedCells<D> g;
  g.build(x, n, radius, sub);
  auto order = g.order();
  {
    auto s = order;
    std::sort(s.begin(), s.end());
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(s[i], i);
  }
  for (int d = 0; d < D; ++d) {  // reorder as the solver does
    std::vector<double> t(n);
    for (std::size_t q = 0; q < n; ++q) t[q] = x[d][order[q]];
    x[d] = t;
  }
  g.build(x, n, radius, sub);
  EXPECT_TRUE(g.identity());  // sorted particles stay in place
  const double* X[3] = {x[0].data(), x[1].data(), x[D - 1].data()};
  sph::NeighbourFilter<D> filter;
  std::size_t total = 0, covered = 0;
  for (std::size_t c = 0; c < g.cells(); ++c)
    for (std::uint32_t i = g.begin(c); i < g.end(c); ++i) {
      ++covered;
      std::set<std::size_t> rows_found, filtered, expect;
      const auto rows = g.neighbour_rows(c);
      for (const auto& r : rows)
        for (std::uint32_t j = r.begin; j < r.end; ++j) {
          double r2 = 0;
          for (int d = 0; d < D; ++d) r2 += (x[d][i] - x[d][j]) * (x[d][i] - x[d][j]);
          if (j != i && r2 < radius * radius) rows_found.insert(j);
        }
      for (std::size_t j = 0; j < n; ++j) {
        double r2 = 0;
        for (int d = 0; d < D; ++d) r2 += (x[d][i] - x[d][j]) * (x[d][i] - x[d][j]);
        if (j != i && r2 < radius * radius) expect.insert(j);
      }
      ASSERT_EQ(rows_found, expect) << "particle " << i;
      const double xi[3] = {x[0][i], x[1][i], x[D - 1][i]};
      int pads = 0;
      const std::size_t k = filter.run(rows, X, xi, radius * radius, i, [&](std::size_t j, int) {
        if (j == i)
          ++pads;
        else
          EXPECT_TRUE(filtered.insert(j).second) << "neighbour " << j << " passed twice";
      });
      ASSERT_EQ(filtered, expect) << "particle " << i;
      EXPECT_EQ(k, expect.size() + 1);  // itself included
      EXPECT_GE(pads, 1);
      total += expect.size();
    }
  EXPECT_EQ(covered, n);
  EXPECT_GT(total, 4 * n);  // real neighbourhoods
}

}  // namespace

TEST(SortedCells, RowsAndFilterMatchBruteForce2D) {
  check<2>(3000, 0.03, 1, 1);
  check<2>(3000, 0.03, 4, 2);
}
TEST(SortedCells, RowsAndFilterMatchBruteForce3D) {
  check<3>(6000, 0.06, 1, 3);
  check<3>(6000, 0.06, 4, 4);
}
TEST(SortedCells, CrowdedCellsOverflowTheFilterBuffer) {
  // 400 particles within one radius: the filter's buffer (256) is flushed mid-row
  check<3>(400, 0.9, 1, 5);
}

// After a small displacement of sorted particles, the moved runs cover every position with
// order[q] != q, hold no position twice, and have consistent packed offsets; reordering only
// them gives the full permutation.
// On `threads` threads (the runs then end at the threads' shares of the positions).
static void moved_runs(int threads) {
  constexpr int D = 3;
  const std::size_t n = 20000;
  const double radius = 0.05;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0), jitter(-1e-5, 1e-5);
  std::array<std::vector<double>, D> x;
  for (int d = 0; d < D; ++d) {
    x[d].resize(n);
    for (auto& v : x[d]) v = u(rng) * (d == 0 ? 1.0 : 0.5);
  }
  sph::SortedCells<D> g;
  g.build(x, n, radius, 4, threads);
  for (int d = 0; d < D; ++d) {  // sorted, then moved a little
    std::vector<double> t(n);
    for (std::size_t q = 0; q < n; ++q) t[q] = x[d][g.order()[q]] + jitter(rng);
    x[d] = t;
  }
  g.build(x, n, radius, 4, threads);
  ASSERT_FALSE(g.identity());
  sph::SortedCells<D> serial;  // the same order on one thread
  serial.build(x, n, radius, 4, 1);
  ASSERT_EQ(g.order(), serial.order());
  const auto& runs = g.moved();
  const auto& off = g.moved_offset();
  ASSERT_EQ(off.size(), runs.size() + 1);
  std::vector<int> in_run(n, 0);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    ASSERT_LT(runs[k].begin, runs[k].end);
    if (k > 0) {
      EXPECT_GE(runs[k].begin, runs[k - 1].end);
    }
    EXPECT_EQ(off[k + 1] - off[k], runs[k].end - runs[k].begin);
    for (auto q = runs[k].begin; q < runs[k].end; ++q) ++in_run[q];
  }
  std::size_t non_fixed = 0;
  for (std::size_t q = 0; q < n; ++q) {
    EXPECT_LE(in_run[q], 1);
    if (g.order()[q] != q) {
      ++non_fixed;
      EXPECT_EQ(in_run[q], 1) << "position " << q;
    }
  }
  EXPECT_LT(off.back(), n / 2);  // a partial reorder
  std::printf("%d threads: %zu of %zu positions moved, %zu in %zu runs\n", threads, non_fixed, n, off.back(),
              runs.size());
  std::vector<double> full(n), part = x[0];
  for (std::size_t q = 0; q < n; ++q) full[q] = x[0][g.order()[q]];
  std::vector<double> tmp(off.back());
  for (std::size_t k = 0; k < runs.size(); ++k)
    for (auto q = runs[k].begin; q < runs[k].end; ++q) tmp[off[k] + q - runs[k].begin] = part[g.order()[q]];
  for (std::size_t k = 0; k < runs.size(); ++k)
    for (auto q = runs[k].begin; q < runs[k].end; ++q) part[q] = tmp[off[k] + q - runs[k].begin];
  EXPECT_EQ(part, full);
}
TEST(SortedCells, MovedRunsCoverTheNonFixedPositions) {
  for (int t : {1, 2, 3}) moved_runs(t);
}
