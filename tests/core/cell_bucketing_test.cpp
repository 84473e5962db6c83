// The counting sort of the neighbour grids (cell_bucketing.hpp): on any number of threads it
// gives the stable order by cell that a plain sort gives, and cell starts that bracket it.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "neighbour/cell_bucketing.hpp"

namespace {

template <int D>
void check(std::size_t n, std::size_t first, int threads, unsigned seed, bool clustered) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::array<std::vector<double>, D> x;
  for (int d = 0; d < D; ++d) {
    x[d].resize(first + n);
    // clustered: the particles already nearly in cell order (as between two steps), in a few
    // dense clumps, so that threads' shares meet inside cells
    for (std::size_t i = 0; i < first + n; ++i)
      x[d][i] = clustered ? (d == D - 1 ? 0.05 * std::floor(8.0 * i / (first + n)) + 0.01 * u(rng) : 0.3 * u(rng))
                          : u(rng) * (d == 0 ? 1.0 : 0.5);
  }
  std::array<double, D> inv;
  inv.fill(1.0 / 0.07);
  inv[0] *= 4;  // thin cells along x, as in the fluid grid
  std::array<double, D> origin;
  std::array<std::int64_t, D> dims;
  std::vector<std::uint32_t> cell_of, start, order;
  sph::CellSortScratch scratch;
  for (int pass = 0; pass < 2; ++pass) {  // twice: the buffers are reused
    sph::sort_by_cell<D>(x, first, first + n, inv, origin, dims, cell_of, start, order, scratch, threads, "test");
    std::size_t cells = 1;
    for (int d = 0; d < D; ++d) cells *= static_cast<std::size_t>(dims[d]);
    ASSERT_EQ(start.size(), cells + 1);
    ASSERT_EQ(cell_of.size(), n);
    ASSERT_EQ(order.size(), n);
    // the cell of each particle, from its coordinates
    for (std::size_t i = 0; i < n; ++i) {
      std::int64_t c = 0;
      for (int d = D - 1; d >= 0; --d) {
        const auto k = std::clamp<std::int64_t>(static_cast<std::int64_t>((x[d][first + i] - origin[d]) * inv[d]), 0,
                                                dims[d] - 1);
        c = c * dims[d] + k;
      }
      ASSERT_EQ(cell_of[i], static_cast<std::uint32_t>(c)) << "particle " << i;
    }
    // the order: a stable sort of the indices by cell
    std::vector<std::uint32_t> expect(n);
    std::iota(expect.begin(), expect.end(), static_cast<std::uint32_t>(first));
    std::stable_sort(expect.begin(), expect.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return cell_of[a - first] < cell_of[b - first]; });
    ASSERT_EQ(order, expect);
    // the starts bracket each cell's particles
    EXPECT_EQ(start.front(), 0u);
    EXPECT_EQ(start.back(), n);
    for (std::size_t c = 0; c < cells; ++c) {
      ASSERT_LE(start[c], start[c + 1]);
      for (std::uint32_t q = start[c]; q < start[c + 1]; ++q) ASSERT_EQ(cell_of[order[q] - first], c);
    }
  }
}

}  // namespace

TEST(CellBucketing, StableOrderOnAnyThreadCount2D) {
  for (int t : {1, 2, 3, 5})
    for (bool clustered : {false, true}) check<2>(2500, 0, t, 10 + t, clustered);
}
TEST(CellBucketing, StableOrderOnAnyThreadCount3D) {
  for (int t : {1, 2, 3})
    for (bool clustered : {false, true}) check<3>(3000, 17, t, 20 + t, clustered);
}
TEST(CellBucketing, FewerParticlesThanThreads) {
  check<2>(0, 0, 3, 1, false);
  check<2>(2, 5, 4, 2, false);
  check<3>(1, 0, 2, 3, false);
}
TEST(CellBucketing, TooSparseCloudIsAnError) {
  std::array<std::vector<double>, 2> x{std::vector<double>{0.0, 1e6}, std::vector<double>{0.0, 1e6}};
  std::array<double, 2> inv{1e3, 1e3}, origin;
  std::array<std::int64_t, 2> dims;
  std::vector<std::uint32_t> cell_of, start, order;
  sph::CellSortScratch scratch;
  for (int t : {1, 2})
    EXPECT_THROW(sph::sort_by_cell<2>(x, 0, 2, inv, origin, dims, cell_of, start, order, scratch, t, "test grid"),
                 std::runtime_error);
}
