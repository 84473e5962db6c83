// The pair-loop engine (neighbour/pair_loop.hpp) runs any pass: a density-summation functor
// (sum_j m_j W_ij, and the neighbour count) against a brute-force loop on shuffled random
// particles in 2D and 3D; its per-group chunk sums are the same bits on 1 and 2 threads.
#include <gtest/gtest.h>

#include <omp.h>

#include <random>

#include "kernel/cubic_spline.hpp"
#include "neighbour/pair_loop.hpp"

namespace {

template <int D>
struct DensitySum {  // sum_{j != i} m W_ij, the neighbours, and a per-group sum (zero at r = 0: the pads)
  static constexpr int kSums = 2;
  sph::CubicSpline<D> K;
  double m;
  double* rho;
  double* count;
  struct Own {};
  Own own(std::uint32_t) const { return {}; }
  void pair(const Own&, std::size_t, const sph::PairGeometry& g, sph::LaneSums<kSums> s) const {
    s[0] += g.r2 > 0 ? m * K.W(g.r) : 0.0;
    s[1] += g.r2 > 0 ? 1.0 : 0.0;
  }
  void finish(std::uint32_t i, const Own&, const double (&sum)[kSums], sph::Vec<D>* groups) const {
    rho[i] = sum[0];
    count[i] = sum[1];
    groups[i % 3][0] += sum[0];
  }
};

template <int D>
void check(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::size_t n = D == 2 ? 6000 : 9000;  // above kParallelMin: the threaded path
  const double h = D == 2 ? 0.02 : 0.06;
  std::array<std::vector<double>, D> x;
  for (int d = 0; d < D; ++d)
    for (std::size_t i = 0; i < n; ++i) x[d].push_back(u(rng));
  sph::PairLoop<D> loop;
  loop.build(x, n, 2 * h);
  // the engine runs on particles in cell order: apply the sort's permutation
  const auto& order = loop.grid().order();
  for (int d = 0; d < D; ++d) {
    std::vector<double> y(n);
    for (std::size_t q = 0; q < n; ++q) y[q] = x[d][order[q]];
    x[d] = y;
  }
  loop.build(x, n, 2 * h);
  ASSERT_TRUE(loop.grid().identity());
  const std::array<const double*, 3> X{x[0].data(), x[1].data(), x[D - 1].data()};
  std::vector<double> rho(n), count(n);
  const DensitySum<D> p{sph::CubicSpline<D>(h), 0.5, rho.data(), count.data()};
  std::vector<sph::Vec<D>> g1, g2;
  omp_set_num_threads(1);
  const std::int64_t pairs = loop.run(p, X, 4 * h * h, 3, &g1);
  omp_set_num_threads(2);
  const std::int64_t pairs2 = loop.run(p, X, 4 * h * h, 3, &g2);
  omp_set_num_threads(1);
  EXPECT_EQ(pairs, pairs2);
  for (int t = 0; t < 3; ++t) EXPECT_EQ(g1[t][0], g2[t][0]) << "group " << t;  // bits, any thread count
  std::int64_t brute_pairs = 0;
  double worst = 0;
  for (std::size_t i = 0; i < n; i += 7) {
    double r = 0, c = 0;
    for (std::size_t j = 0; j < n; ++j) {
      double r2 = 0;
      for (int d = 0; d < D; ++d) r2 += (x[d][i] - x[d][j]) * (x[d][i] - x[d][j]);
      if (j == i || r2 >= 4 * h * h) continue;
      r += 0.5 * p.K.W(std::sqrt(r2));
      c += 1;
    }
    EXPECT_EQ(count[i], c) << "particle " << i;
    worst = std::max(worst, std::abs(rho[i] - r) / std::max(r, 1e-300));
  }
  EXPECT_LT(worst, 1e-12);
  for (std::size_t i = 0; i < n; ++i) brute_pairs += static_cast<std::int64_t>(count[i]);
  EXPECT_EQ(pairs, brute_pairs);
}

}  // namespace

TEST(PairLoop, DensitySumMatchesBruteForce2D) { check<2>(11); }
TEST(PairLoop, DensitySumMatchesBruteForce3D) { check<3>(12); }
