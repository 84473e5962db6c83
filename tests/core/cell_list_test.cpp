// Neighbour search: the cell list finds exactly the pairs a brute-force search finds.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "neighbour/cell_list.hpp"

namespace {

template <int D>
void compare_brute_force(std::size_t n, double radius, unsigned seed, bool expect_pairs = true) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::array<std::vector<double>, D> x;
  for (int d = 0; d < D; ++d) {
    x[d].resize(n);
    for (auto& v : x[d]) v = u(rng) * (d == 0 ? 1.0 : 0.6) - 0.2;
  }
  sph::CellList<D> cl;
  cl.build(x, n, radius);
  std::size_t total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::set<std::size_t> found, expect;
    cl.for_each_candidate(i, [&](std::uint32_t j) {
      double r2 = 0;
      for (int d = 0; d < D; ++d) r2 += (x[d][i] - x[d][j]) * (x[d][i] - x[d][j]);
      if (j != i && r2 < radius * radius) found.insert(j);
    });
    for (std::size_t j = 0; j < n; ++j) {
      double r2 = 0;
      for (int d = 0; d < D; ++d) r2 += (x[d][i] - x[d][j]) * (x[d][i] - x[d][j]);
      if (j != i && r2 < radius * radius) expect.insert(j);
    }
    ASSERT_EQ(found, expect) << "particle " << i;
    total += expect.size();
  }
  if (expect_pairs) {
    EXPECT_GT(total, n);  // the test exercised real neighbourhoods
  }
  // query at arbitrary points (inside and outside the grid)
  for (int t = 0; t < 50; ++t) {
    std::array<double, D> p;
    for (int d = 0; d < D; ++d) p[d] = u(rng) * 1.6 - 0.5;
    std::set<std::size_t> found, expect;
    cl.for_each_near(p, [&](std::uint32_t j) {
      double r2 = 0;
      for (int d = 0; d < D; ++d) r2 += (p[d] - x[d][j]) * (p[d] - x[d][j]);
      if (r2 < radius * radius) found.insert(j);
    });
    for (std::size_t j = 0; j < n; ++j) {
      double r2 = 0;
      for (int d = 0; d < D; ++d) r2 += (p[d] - x[d][j]) * (p[d] - x[d][j]);
      if (r2 < radius * radius) expect.insert(j);
    }
    ASSERT_EQ(found, expect);
  }
  // the order is a permutation grouping particles by cell
  auto ord = cl.order();
  std::sort(ord.begin(), ord.end());
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(ord[i], i);
}

}  // namespace

TEST(CellList, MatchesBruteForce2D) { compare_brute_force<2>(3000, 0.03, 1); }
TEST(CellList, MatchesBruteForce3D) { compare_brute_force<3>(3000, 0.08, 2); }
TEST(CellList, DenseAndSparse) {
  compare_brute_force<2>(200, 0.3, 3);
  compare_brute_force<3>(50, 0.01, 4, false);
}
