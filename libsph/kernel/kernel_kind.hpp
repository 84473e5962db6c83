#pragma once
// The kernel family (physics.kernel): its members by name, and the one place where a kernel
// chosen at run time becomes a type (visit_kernel), so that no observer is a template of it.
#include <stdexcept>
#include <string>

#include "kernel/cubic_spline.hpp"
#include "kernel/wendland_c2.hpp"

namespace sph {

enum class KernelKind { CubicSpline, WendlandC2 };

inline const char* kernel_name(KernelKind k) {
  return k == KernelKind::WendlandC2 ? WendlandC2<2>::name : CubicSpline<2>::name;
}
// The kind of a physics.kernel value (the schema has already checked it is one of these).
inline KernelKind kernel_kind(const std::string& name) {
  if (name == CubicSpline<2>::name) return KernelKind::CubicSpline;
  if (name == WendlandC2<2>::name) return KernelKind::WendlandC2;
  throw std::invalid_argument("unknown kernel '" + name + "'");
}

// f(kernel) with the kernel of kind k and smoothing length h, as its own type.
template <int D, class F>
decltype(auto) visit_kernel(KernelKind k, double h, F&& f) {
  if (k == KernelKind::WendlandC2) return f(WendlandC2<D>(h));
  return f(CubicSpline<D>(h));
}

}  // namespace sph
