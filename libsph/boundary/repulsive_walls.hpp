#pragma once
// Boundary model: eq. (6) from analytic walls (Section 2.2, "boundary equations"), planes and
// patches, with the distance to the wall instead of boundary particles; a gate is a wall that
// is deactivated at t = 0. The reaction goes to the wall's tagged group (eq. 8).
#include <cmath>
#include <vector>

#include "boundary/analytic_wall.hpp"
#include "boundary/boundary_model.hpp"
#include "boundary/boundary_reaction.hpp"
#include "boundary/repulsive_force.hpp"
#include "boundary/repulsive_stiffness.hpp"

namespace sph {

template <int D>
class RepulsiveWalls {
 public:
  static constexpr const char* kName = "repulsive_walls";
  static BoundaryLayout layout() { return {false, 0.0, 1.0}; }

  // The walls must outlive the model (their `active` flags are read at every call).
  RepulsiveWalls(const std::vector<AnalyticWall<D>>& walls, RepulsiveForce f) : walls_(&walls), rep_(f) {}

  void accelerate(const Vec<D>& ri, double mi, Vec<D>& a, Vec<D>* groups) const {
    for (const auto& w : *walls_) {
      if (!w.active) continue;
      // a patch is at least as far as its plane: most are rejected by one dot product
      if (w.type == AnalyticWall<D>::Type::Patch && std::abs((ri - w.point).dot(w.normal)) >= rep_.r0) continue;
      Vec<D> nrm;
      const double dist = w.distance(ri, nrm);
      if (dist >= rep_.r0) continue;
      const Vec<D> f = rep_.magnitude(dist) * nrm;
      a += f;
      add_reaction<D>(groups, w.tag, mi, f);
    }
  }
  // The potential per unit mass at r of every active wall, added to phi.
  double potential(const Vec<D>& r, double phi = 0.0) const {
    for (const auto& w : *walls_) {
      if (!w.active) continue;
      Vec<D> nrm;
      phi += rep_.potential(w.distance(r, nrm));
    }
    return phi;
  }
  double stable_dt() const { return repulsive_stable_dt(rep_); }

 private:
  const std::vector<AnalyticWall<D>>* walls_;
  RepulsiveForce rep_;
};

static_assert(BoundaryModel<RepulsiveWalls<2>, 2> && BoundaryModel<RepulsiveWalls<3>, 3>);

}  // namespace sph
