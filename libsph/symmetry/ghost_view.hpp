#pragma once
// What the pair passes read of a ghost j (mirror_plane.hpp): j's own arrays, but for the normal
// component of its velocity and of its XSPH correction, read from negated copies (GhostFields,
// refreshed before each pass). ghost_view(p, f) is pass p reading j as its ghost: it swaps the
// members V0-V2 (velocity) and W0-W2 (XSPH) where the pass has them, in each part of a pass made
// of two (Composite); a pass that reads another vector of j provides its own
// ghost_view(const GhostFields<D>&) member.
#include <array>
#include <type_traits>
#include <vector>

#include "core/particles.hpp"
#include "symmetry/mirror_plane.hpp"

namespace sph {

template <int D>
struct GhostFields {
  MirrorPlane<D> plane;
  std::vector<double> v_neg;  // -v[axis], every particle
  std::vector<float> w_neg;   // -xsph[axis], the fluid

  // From the current state: positions are not copied (the engine reflects them).
  void refresh(const Particles<D>& P, const std::vector<float>* xsph_axis) {
    const std::vector<double>& v = P.v[plane.axis];
    v_neg.resize(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) v_neg[i] = -v[i];
    if (!xsph_axis) return;
    w_neg.resize(xsph_axis->size());
    for (std::size_t i = 0; i < w_neg.size(); ++i) w_neg[i] = -(*xsph_axis)[i];
  }
  template <class T>
  void swap_in(const T*& c0, const T*& c1, const T*& c2, const T* neg) const {
    const T** c[3] = {&c0, &c1, &c2};
    if (D == 2 && plane.axis == 1) c2 = neg;  // (in 2D the third pointer repeats the second)
    *c[plane.axis] = neg;
  }
};

template <int D, class Pass>
Pass ghost_view(const Pass& p, const GhostFields<D>& f) {
  if constexpr (requires { p.ghost_view(f); }) {
    return p.ghost_view(f);
  } else if constexpr (requires { typename Pass::Composite; }) {  // two passes in one (all_rates_pass.hpp)
    const typename Pass::Composite c{ghost_view<D>(p.a, f), ghost_view<D>(p.b, f)};
    if constexpr (std::is_same_v<Pass, typename Pass::Composite>)
      return c;
    else
      return Pass{c};  // (tagged with its SIMD path)
  } else {
    Pass q = p;
    if constexpr (requires { q.V0; }) f.swap_in(q.V0, q.V1, q.V2, f.v_neg.data());
    if constexpr (requires { q.W0; }) f.swap_in(q.W0, q.W1, q.W2, f.w_neg.data());
    return q;
  }
}

}  // namespace sph
