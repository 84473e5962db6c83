// The distance filter of every SIMD path this CPU runs keeps exactly the indices the scalar
// filter keeps, in the same order (distance_filter.hpp), on random clouds in 2D and 3D, with
// rows of every length around the vector widths (4, 8), empty rows, and rows at both ends of
// the arrays; and the path selection refuses what it cannot run.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "neighbour/neighbour_filter.hpp"
#include "neighbour/simd_path.hpp"

namespace {

struct Range {
  std::uint32_t begin, end;
};

template <int D>
void check_path(sph::SimdPath path, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::uint32_t n = 3001;
  std::vector<double> x[3];
  for (int d = 0; d < 3; ++d) {
    x[d].resize(n);
    for (auto& v : x[d]) v = u(rng);
  }
  const double* X[3] = {x[0].data(), x[1].data(), x[D - 1].data()};
  const std::uint32_t lengths[] = {0, 1, 2, 3, 4, 5, 7, 8, 9, 11, 15, 16, 17, 23, 31, 33, 64, 97};
  std::uniform_int_distribution<std::uint32_t> pick(0, std::size(lengths) - 1), start(0, n - 97);
  sph::NeighbourFilter<D> scalar, simd;
  std::size_t kept = 0, candidates = 0;
  for (int t = 0; t < 2000; ++t) {
    std::vector<Range> rows;
    const int nrows = 1 + t % 9;
    for (int r = 0; r < nrows; ++r) {
      const std::uint32_t len = lengths[pick(rng)];
      std::uint32_t b = start(rng);
      if (t % 7 == 0 && r == 0) b = 0;        // a row at the arrays' start (no window before it)
      if (t % 7 == 1 && r == 0) b = n - len;  // and one ending at their end
      rows.push_back({b, b + len});
      candidates += len;
    }
    const std::uint32_t i = start(rng);
    const double xi[3] = {x[0][i], x[1][i], x[D - 1][i]};
    const double r2 = std::pow(0.05 + 0.5 * u(rng), 2);
    std::size_t ks = 0, kv = 0;
    const std::uint32_t* a = scalar.template indices<sph::SimdPath::Scalar>(rows, X, xi, r2, ks);
    const std::vector<std::uint32_t> want(a, a + ks);
    const std::uint32_t* b = nullptr;
    switch (path) {
      case sph::SimdPath::Avx2: b = simd.template indices<sph::SimdPath::Avx2>(rows, X, xi, r2, kv); break;
      case sph::SimdPath::Avx512: b = simd.template indices<sph::SimdPath::Avx512>(rows, X, xi, r2, kv); break;
      case sph::SimdPath::Scalar: b = simd.template indices<sph::SimdPath::Scalar>(rows, X, xi, r2, kv); break;
    }
    ASSERT_EQ(std::vector<std::uint32_t>(b, b + kv), want) << "trial " << t;
    kept += ks;
  }
  EXPECT_GT(kept, candidates / 50);  // some kept
  EXPECT_LT(kept, candidates);       // some dropped
}

template <int D>
void check_all(unsigned seed) {
  int ran = 0;
  for (sph::SimdPath path : {sph::SimdPath::Avx2, sph::SimdPath::Avx512}) {
    if (!sph::simd_path_supported(path)) continue;
    SCOPED_TRACE(sph::simd_path_name(path));
    check_path<D>(path, seed);
    ++ran;
  }
  if (ran == 0) GTEST_SKIP() << "this CPU runs the scalar path only";
}

}  // namespace

TEST(SimdFilter, SameIndicesAsScalar2D) { check_all<2>(11); }
TEST(SimdFilter, SameIndicesAsScalar3D) { check_all<3>(12); }

TEST(SimdPath, NamesAndSelection) {
  for (sph::SimdPath p : {sph::SimdPath::Scalar, sph::SimdPath::Avx2, sph::SimdPath::Avx512})
    EXPECT_EQ(sph::parse_simd_path(sph::simd_path_name(p)), p);
  EXPECT_FALSE(sph::parse_simd_path("sse"));
  EXPECT_TRUE(sph::simd_path_supported(sph::SimdPath::Scalar));
  EXPECT_TRUE(sph::simd_path_supported(sph::best_simd_path()));
  // avx512 implies avx2 here, as on every CPU that has it
  if (sph::simd_path_supported(sph::SimdPath::Avx512)) EXPECT_TRUE(sph::simd_path_supported(sph::SimdPath::Avx2));
  const sph::SimdPath before = sph::selected_simd_path();
  for (sph::SimdPath p : {sph::SimdPath::Avx2, sph::SimdPath::Avx512}) {
    if (sph::simd_path_supported(p)) {
      sph::select_simd_path(p);
      EXPECT_EQ(sph::selected_simd_path(), p);
    } else {
      EXPECT_THROW(sph::select_simd_path(p), std::invalid_argument);
    }
  }
  sph::select_simd_path(before);
  EXPECT_NE(sph::cpu_description().find("flags:"), std::string::npos);
}
