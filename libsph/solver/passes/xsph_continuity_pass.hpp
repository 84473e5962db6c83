#pragma once
// The first pair pass of a step, at x(n) with v(n+1/2): the XSPH correction of eq. (2) and the
// continuity equation (3) with the XSPH velocities of the last evaluation, plus a density
// diffusion (density_diffusion.hpp: off, or delta-SPH). A functor of the pair-loop engine
// (neighbour/pair_loop.hpp).
#include <cstdint>

#include "core/vec.hpp"
#include "fluid/continuity_equation.hpp"
#include "fluid/xsph_correction.hpp"
#include "neighbour/pair_loop.hpp"

namespace sph {

template <int D, class Kernel, class Mass, class Diffusion>
struct XsphContinuityPass {
  static constexpr int kSums = D + 1;  // the D components of the XSPH sum, then drho/dt
  const double* V0; const double* V1; const double* V2;  // v
  const float* W0; const float* W1; const float* W2;     // XSPH corrections of the last evaluation
  const double* R;                                       // rho
  float* O0; float* O1; float* O2;                       // out: the new XSPH corrections
  float* DR;                                             // out: drho/dt
  Kernel K;
  Mass mass;
  Diffusion diffusion;
  XsphCorrection xsph;

  struct Own {
    double vi0, vi1, vi2;  // v_i
    double bi0, bi1, bi2;  // vbar_i = v_i + its XSPH correction
    double rhoi;
  };
  Own own(std::uint32_t i) const {
    const double vi0 = V0[i], vi1 = V1[i], vi2 = V2[i];
    return {vi0, vi1, vi2, vi0 + W0[i], vi1 + W1[i], vi2 + W2[i], R[i]};
  }
  FluidNeighbour neighbour(std::size_t j) const { return {V0[j], V1[j], V2[j], R[j]}; }
  void pair(const Own& o, std::size_t j, const PairGeometry& g, LaneSums<kSums> s) const {
    pair(o, j, neighbour(j), g, s);
  }
  void pair(const Own& o, std::size_t j, const FluidNeighbour& n, const PairGeometry& g, LaneSums<kSums> s) const {
    const double mj = mass(j);
    const double mw = XsphCorrection::weight(mj, K.W(g.r));
    const double mF = mj * K.dW_over_r(g.r);
    s[0] += mw * (o.vi0 - n.v0);
    s[1] += mw * (o.vi1 - n.v1);
    if constexpr (D == 3) s[2] += mw * (o.vi2 - n.v2);
    double vr = (o.bi0 - n.v0 - W0[j]) * g.d0 + (o.bi1 - n.v1 - W1[j]) * g.d1;
    if constexpr (D == 3) vr += (o.bi2 - n.v2 - W2[j]) * g.d2;
    double sum = ContinuityEquation::pair(mF, vr);
    if constexpr (Diffusion::on) sum -= diffusion.pair(mF, o.rhoi, n.rho, up_axis<D>() == 2 ? g.d2 : g.d1, g.r2);
    s[D] += sum;
  }
  void finish(std::uint32_t i, const Own& o, const double (&sum)[kSums], Vec<D>*) const {
    const double f = xsph.factor(o.rhoi);
    O0[i] = static_cast<float>(f * sum[0]);
    O1[i] = static_cast<float>(f * sum[1]);
    if constexpr (D == 3) O2[i] = static_cast<float>(f * sum[2]);
    DR[i] = static_cast<float>(sum[D]);
  }
};

}  // namespace sph
