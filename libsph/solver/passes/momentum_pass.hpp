#pragma once
// The second pair pass of a step, at x(n+1): momentum, eq. (1) with the artificial viscosity of
// eq. (5) and gravity, plus each boundary model's contribution and its reaction on the tagged
// groups (boundary/boundary_model.hpp; the paper's: eq. 6 from particles and from analytic
// walls, reaction eq. 8). A functor of the pair-loop engine (neighbour/pair_loop.hpp).
#include <cstdint>
#include <tuple>

#include "boundary/boundary_model.hpp"
#include "core/particles.hpp"
#include "fluid/artificial_viscosity.hpp"
#include "fluid/momentum_equation.hpp"
#include "neighbour/pair_loop.hpp"
#include "symmetry/mirror_plane.hpp"

namespace sph {

// The pair terms of eq. (1) with eq. (5): i and j of any kind (fluid, or a dummy wall particle
// with its extrapolated pressure, boundary/dummy_particles.hpp).
template <int D, class Kernel, class Mass>
struct MomentumTerms {
  static constexpr int kSums = D;  // the components of the pressure and viscous sum
  const double* V0; const double* V1; const double* V2;  // v
  const double* R;                                       // rho
  const double* Pp;                                      // P
  Kernel K;
  Mass mass;
  ArtificialViscosity visc;

  struct Own {
    double vi0, vi1, vi2, rhoi;
    double pi_term;  // P_i / rho_i^2
  };
  Own own(std::uint32_t i) const {
    const double rhoi = R[i];
    return {V0[i], V1[i], V2[i], rhoi, MomentumEquation::pressure_term(Pp[i], rhoi)};
  }
  FluidNeighbour neighbour(std::size_t j) const { return {V0[j], V1[j], V2[j], R[j]}; }
  void pair(const Own& o, std::size_t j, const PairGeometry& gm, LaneSums<kSums> s) const {
    pair(o, j, neighbour(j), gm, s);
  }
  void pair(const Own& o, std::size_t j, const FluidNeighbour& n, const PairGeometry& gm, LaneSums<kSums> s) const {
    const double F = K.dW_over_r(gm.r);
    double vr = (o.vi0 - n.v0) * gm.d0 + (o.vi1 - n.v1) * gm.d1;
    if constexpr (D == 3) vr += (o.vi2 - n.v2) * gm.d2;
    const double rhoj = n.rho;
    const double Pi = visc.pi(vr, gm.r2, o.rhoi, rhoj);  // eq. (5)
    const double coef = MomentumEquation::pair(mass(j), o.pi_term, Pp[j], rhoj, Pi, F);
    s[0] -= coef * gm.d0;
    s[1] -= coef * gm.d1;
    if constexpr (D == 3) s[2] -= coef * gm.d2;
  }
};

template <int D, class Kernel, class Mass, class... Boundaries>
  requires(BoundaryModel<Boundaries, D> && ...)
struct MomentumPass : MomentumTerms<D, Kernel, Mass> {
  using Own = typename MomentumTerms<D, Kernel, Mass>::Own;
  static constexpr int kSums = D;
  const double* M;                                       // m (the reactions use m_i)
  const Particles<D>* P;
  float* A0; float* A1; float* A2;                       // out: dv/dt
  double g;
  std::tuple<const Boundaries&...> boundaries;
  const MirrorPlane<D>* mirror = nullptr;  // a symmetry plane: the models' ghosts within `reach`
  double reach = 0.0;

  void finish(std::uint32_t i, const Own&, const double (&sum)[kSums], Vec<D>* groups) const {
    Vec<D> a;
    a[0] = sum[0];
    a[1] = sum[1];
    if constexpr (D == 3) a[2] = sum[2];
    a[up_axis<D>()] -= g;
    const Vec<D> ri = P->pos(i);
    std::apply([&](const auto&... b) { (b.accelerate(ri, M[i], a, groups), ...); }, boundaries);
    if (mirror && mirror->reaches(ri, reach))  // (an analytic wall is the whole scene's: no ghost)
      std::apply([&](const auto&... b) { (accelerate_image(b, ri, M[i], a, groups), ...); }, boundaries);
    A0[i] = static_cast<float>(a[0]);
    A1[i] = static_cast<float>(a[1]);
    if constexpr (D == 3) A2[i] = static_cast<float>(a[2]);
  }
  template <class B>
  void accelerate_image(const B& b, const Vec<D>& ri, double mi, Vec<D>& a, Vec<D>* groups) const {
    if constexpr (requires { b.accelerate_image(ri, mi, a, groups, *mirror); })
      b.accelerate_image(ri, mi, a, groups, *mirror);
  }
};

}  // namespace sph
