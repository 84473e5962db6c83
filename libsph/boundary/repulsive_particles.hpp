#pragma once
// Boundary model: eq. (6) from boundary particles (Section 2.2), the fixed ones of the walls and
// parts and those of the rigid bodies, each gridded in its own cell list of edge r0 (the fixed
// grid built once, the bodies' whenever a body moves). The reaction of each tagged particle
// goes to its group (eq. 8).
#include <cmath>

#include "boundary/boundary_model.hpp"
#include "boundary/boundary_reaction.hpp"
#include "boundary/repulsive_force.hpp"
#include "boundary/repulsive_stiffness.hpp"
#include "core/particles.hpp"
#include "neighbour/cell_list.hpp"
#include "symmetry/mirror_plane.hpp"

namespace sph {

template <int D>
class RepulsiveParticles {
 public:
  static constexpr const char* kName = "repulsive_particles";
  static BoundaryLayout layout() { return {true, 0.5, 1.0}; }

  explicit RepulsiveParticles(RepulsiveForce f = {0.0, 1.0}) : rep_(f) {}
  void set_force(RepulsiveForce f) { rep_ = f; }

  // The particles [first, last) of P: the fixed ones, or the bodies'. P must outlive the model.
  void grid_fixed(const Particles<D>& P, std::size_t first, std::size_t last) {
    P_ = &P;
    fixed_on_ = last > first;
    fixed_.build(P.x, first, last, std::max(rep_.r0, 1e-6));
  }
  void grid_bodies(const Particles<D>& P, std::size_t first, std::size_t last) {
    P_ = &P;
    body_on_ = last > first;
    bodies_.build(P.x, first, last, std::max(rep_.r0, 1e-6));
  }

  // dv_i/dt += f of every boundary particle within r0 of ri; the reactions, m_i f, to `groups`.
  void accelerate(const Vec<D>& ri, double mi, Vec<D>& a, Vec<D>* groups) const {
    each_force(ri, [](std::uint32_t) { return false; }, [&](std::uint32_t j, const Vec<D>& f) {
      a += f;
      add_reaction<D>(groups, P_->tag[j], mi, f);
    });
  }
  // The same from the ghosts of the boundary particles (symmetry/mirror_plane.hpp): the force on
  // i's ghost from the particles, mirrored onto i; the reactions on the particles as they are.
  // Those on the plane are their own ghosts and count once, in accelerate().
  void accelerate_image(const Vec<D>& ri, double mi, Vec<D>& a, Vec<D>* groups, const MirrorPlane<D>& m) const {
    const double tol = 1e-6 * rep_.r0;
    const Particles<D>& P = *P_;
    Vec<D> fi = Vec<D>::Zero();
    each_force(m.reflect(ri), [&](std::uint32_t j) { return std::abs(P.x[m.axis][j] - m.at) <= tol; },
               [&](std::uint32_t j, const Vec<D>& f) {
                 fi += f;
                 add_reaction<D>(groups, P.tag[j], mi, f);
               });
    a += m.flip(fi);
  }
  // The potential per unit mass at r of every gridded particle within r0, added to phi.
  double potential(const Vec<D>& r, double phi = 0.0) const {
    const Particles<D>& P = *P_;
    auto add = [&](std::uint32_t k) {
      double r2 = 0;
      for (int d = 0; d < D; ++d) r2 += (r[d] - P.x[d][k]) * (r[d] - P.x[d][k]);
      if (r2 < rep_.r0 * rep_.r0) phi += rep_.potential(std::sqrt(r2));
    };
    if (fixed_on_) fixed_.for_each_near(r, add);
    if (body_on_) bodies_.for_each_near(r, add);
    return phi;
  }
  double stable_dt() const { return repulsive_stable_dt(rep_); }
  std::size_t memory_bytes() const { return fixed_.memory_bytes() + bodies_.memory_bytes(); }

 private:
  // add(j, f) for the force f of every gridded particle j within r0 of ri that skip(j) leaves.
  template <class Skip, class Add>
  void each_force(const Vec<D>& ri, Skip&& skip, Add&& add) const {
    const double r02 = rep_.r0 * rep_.r0;
    const Particles<D>& P = *P_;
    auto repel = [&](std::uint32_t j) {
      Vec<D> rij;
      for (int d = 0; d < D; ++d) rij[d] = ri[d] - P.x[d][j];
      const double r2 = rij.squaredNorm();
      if (r2 >= r02 || skip(j)) return;
      const double r = std::sqrt(r2);
      add(j, Vec<D>((rep_.magnitude(r) / r) * rij));  // n = r_ij / r
    };
    if (fixed_on_) fixed_.for_each_near(ri, repel);
    if (body_on_) bodies_.for_each_near(ri, repel);
  }

  RepulsiveForce rep_;
  const Particles<D>* P_ = nullptr;
  CellList<D> fixed_, bodies_;
  bool fixed_on_ = false, body_on_ = false;
};

static_assert(BoundaryModel<RepulsiveParticles<2>, 2> && BoundaryModel<RepulsiveParticles<3>, 3>);

}  // namespace sph
