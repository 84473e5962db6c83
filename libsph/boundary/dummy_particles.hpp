#pragma once
// Boundary model: dummy wall particles (Adami, Hu & Adams 2012). Layers of particles at the
// fluid's spacing dx fill the solid to the depth of the kernel support; each takes a pressure
// extrapolated from the fluid around it (wall_pressure.hpp) and the wall's velocity, and the fluid
// sees them as neighbours in the continuity and momentum sums (solver/passes/wall_*_pass.hpp):
// the wall carries pressure, and the fluid rests at dx/2 from it instead of r0. The force on
// each tagged group is the sum of the momentum terms over its particles (the reaction of the
// fluid's). The fixed particles and those of the bodies each have their own grid.
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "boundary/boundary_model.hpp"
#include "core/particles.hpp"
#include "neighbour/range_grid.hpp"

namespace sph {

template <int D>
class DummyParticles {
 public:
  static constexpr const char* kName = "dummy_particles";
  static BoundaryLayout layout() { return {true, 1.0, 0.5}; }
  using Range = typename RangeGrid<D>::Range;
  static constexpr int kRows = RangeGrid<D>::kRows;

  // On: the case's walls are dummy particles. The grids are of cell edge `support` (2h).
  void enable(double support) {
    on_ = true;
    support_ = support;
  }
  bool on() const { return on_; }
  // Grid (and reorder to cell order) the fixed particles [first, last) of P, or the bodies'.
  void grid_fixed(Particles<D>& P, std::size_t first, std::size_t last) {
    if (!on_) return;
    fixed_.build(P, first, last, support_);
    wet_.assign(P.size(), 1);
  }
  void grid_bodies(Particles<D>& P, std::size_t first, std::size_t last) {
    if (!on_) return;
    bodies_.build(P, first, last, support_);
    wet_.resize(P.size(), 1);
  }
  // Per particle (index into P): 1 where the last pressure pass found fluid within 2h; the force
  // pass then leaves the dry ones out. Written by that pass.
  std::uint8_t* wet() const { return wet_.data(); }
  const RangeGrid<D>& fixed() const { return fixed_; }
  const RangeGrid<D>& bodies() const { return bodies_; }

  // The index ranges of the wall particles near x (fixed, then bodies').
  std::array<Range, 2 * kRows> rows_near(const double* x) const {
    std::array<Range, 2 * kRows> r;
    const auto a = fixed_.rows_near(x), b = bodies_.rows_near(x);
    for (int k = 0; k < kRows; ++k) {
      r[k] = a[k];
      r[kRows + k] = b[k];
    }
    return r;
  }

  // The family's interface: its contribution comes through the pair passes, not as a force
  // field; the wall stores no potential energy; no stiffness limits the step.
  void accelerate(const Vec<D>&, double, Vec<D>&, Vec<D>*) const {}
  double potential(const Vec<D>&, double phi = 0.0) const { return phi; }
  double stable_dt() const { return std::numeric_limits<double>::infinity(); }
  std::size_t memory_bytes() const { return fixed_.memory_bytes() + bodies_.memory_bytes(); }

 private:
  bool on_ = false;
  double support_ = 0.0;
  RangeGrid<D> fixed_, bodies_;
  mutable std::vector<std::uint8_t> wet_;
};

static_assert(BoundaryModel<DummyParticles<2>, 2> && BoundaryModel<DummyParticles<3>, 3>);

}  // namespace sph
