// The kernel family's run-time choice (kernel/kernel_kind.hpp): names round-trip, and
// visit_kernel hands the functor the kernel of that kind.
#include <gtest/gtest.h>

#include <type_traits>

#include "kernel/kernel_kind.hpp"

TEST(KernelKind, NamesAndVisit) {
  for (auto k : {sph::KernelKind::CubicSpline, sph::KernelKind::WendlandC2}) {
    EXPECT_EQ(sph::kernel_kind(sph::kernel_name(k)), k);
    const double w = sph::visit_kernel<3>(k, 0.01, [](const auto& K) { return K.W(0.005); });
    const double ref = k == sph::KernelKind::WendlandC2 ? sph::WendlandC2<3>(0.01).W(0.005) : sph::CubicSpline<3>(0.01).W(0.005);
    EXPECT_EQ(w, ref);
  }
  const bool wendland = sph::visit_kernel<2>(sph::KernelKind::WendlandC2, 0.01, [](const auto& K) {
    return std::is_same_v<std::decay_t<decltype(K)>, sph::WendlandC2<2>>;
  });
  EXPECT_TRUE(wendland);
  EXPECT_THROW(sph::kernel_kind("gaussian"), std::invalid_argument);
}
