#pragma once
// The weakly-compressible SPH solver of Section 2: it owns the state of a run (solver_state.hpp)
// and advances it, one leapfrog step at a time (leapfrog.cpp). The physics is elsewhere, one
// file per equation (fluid/, boundary/, body/), run by the pair passes (rate_passes.hpp) on the
// pair-loop engine (neighbour/pair_loop.hpp). One class for 2D and 3D and any kernel (chosen at
// run time, prm.kernel); its members are compiled once per dimension (simulation.cpp,
// leapfrog.cpp, fluid_order.cpp, memory_use.cpp).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "boundary/dummy_particles.hpp"
#include "boundary/repulsive_particles.hpp"
#include "boundary/repulsive_walls.hpp"
#include "fluid/linear_eos.hpp"
#include "neighbour/cell_reorder.hpp"
#include "neighbour/pair_loop.hpp"
#include "parallel/fluid_rows.hpp"
#include "solver/density_oscillation.hpp"
#include "solver/diagnostics.hpp"
#include "solver/rate_passes.hpp"
#include "solver/solver_state.hpp"
#include "solver/state_check.hpp"

namespace sph {

template <int D>
class Simulation : public SolverState<D> {
 public:
  // comm, halo: a distributed run's ranks and the halo classes of this rank's fluid, in the order
  // of its fluid in `particles` (parallel/slab_exchange.hpp).
  Simulation(Particles<D> particles, std::vector<AnalyticWall<D>> walls, SolverParams<D> p,
             std::vector<std::string> tags, std::vector<RigidBody<D>> bodies = {}, const Comm* comm = nullptr,
             std::vector<std::uint8_t> halo = {});
  Simulation(const Simulation&) = delete;  // the boundary models point into the state
  Simulation& operator=(const Simulation&) = delete;

  // Largest stable step: CFL and force conditions (Monaghan 1994), or the fixed step.
  double stable_dt() const;
  // One step of size dt: leapfrog (leapfrog.cpp) or Verlet (verlet.cpp), by scheme().
  void step(double dt);
  // The scheme of the steps from now on: prm.scheme starts it; the runner takes the leapfrog for
  // the damping phase, whose large viscosity the three-level Verlet scheme amplifies (a diffusive
  // term grows its odd-even mode). A switch to Verlet takes the current state as the step before.
  void use_scheme(TimeScheme s);
  // Evaluate the rates at the current state (start of a run, or after a change of viscosity).
  void compute_rates();
  // Re-bucket the fluid by cell and reorder its arrays (stable: a particle that stays in its
  // cell keeps its place), so that the particles of a grid row are contiguous in memory. The
  // rates acc and drho only with_rates: between the steps' sorts and the passes that follow them
  // they are not read; after fluid is inserted between two steps they are.
  // origin: a distributed run's grid origin when it is known (else the ranks compute it).
  void sort_particles(bool with_rates = false, const std::array<double, D>* origin = nullptr);
  // The fluid grid's origin (a distributed run's: every rank's, that of all ranks' fluid as it was
  // at the last sort, which positions have not left since: no step moves them after it).
  const std::array<double, D>& grid_origin() const { return loop_.grid().origin(); }

  // Let the rigid bodies move and open the gates (at the end of the damping phase).
  void release_bodies();
  void open_gates();
  // The viscosity coefficient of eq. (5) from now on (the damping phase raises it).
  void set_viscosity(double alpha) { this->alpha = alpha; }
  // The simulated time (the damping phase runs in negative time).
  void set_time(double t) { this->time = t; }
  // Multiply every fluid velocity by f (the relaxation of the damping phase).
  void scale_fluid_velocity(double f);

  // Remove the fluid particles for which pred(i) is true (outflow); returns how many. `always`:
  // compact and re-sort even if none goes (a distributed run's ranks sort together).
  template <class Pred>
  std::size_t remove_fluid_if(Pred&& pred, bool always = false) {
    // called every step with an outflow: allocate nothing unless a particle goes
    const std::size_t nf = this->nf;
    std::size_t first = 0;
    while (first < nf && !pred(first)) ++first;
    if (first == nf && !always) return 0;
    std::vector<std::uint32_t> keep(first);
    for (std::size_t i = 0; i < first; ++i) keep[i] = static_cast<std::uint32_t>(i);
    for (std::size_t i = first + (first < nf ? 1 : 0); i < this->P.size(); ++i)
      if (i >= nf || !pred(i)) keep.push_back(static_cast<std::uint32_t>(i));
    return compact(keep);
  }
  // The open boundaries (open/, prm.open): their buffers are held at rest before t = 0 (the
  // damping phase), at their velocity from then on; start_open_boundaries() sets them moving (at
  // t = 0); feed_inflow() creates the layers that are due (after a step of the main phase) and
  // returns how many particles and what mass entered.
  void start_open_boundaries();
  struct Fed {
    std::size_t count = 0;
    double mass = 0;
  };
  Fed feed_inflow();
  // Replace the particles (a restart from a checkpoint): the fluid first, the rates resized
  // (their values are the caller's), the boundary grid rebuilt.
  void adopt_particles(Particles<D> Q);
  // A restart: the rates, time and counters a checkpoint saved (after adopt_particles() and
  // one compute_rates(), which rebuilds what is derived from the particles).
  SolverState<D>& restore_state() { return *this; }

  // A distributed run (parallel/slab_exchange.hpp, fluid_exchange.cpp): the bytes of a fluid
  // particle's row (every array that follows it), the rows of the fluid particles idx appended to
  // out, and the fluid replaced by rows (in cell order) with their halo classes, the boundary
  // particles kept; the grids are rebuilt.
  std::size_t fluid_row_bytes();
  void pack_fluid(const std::vector<std::uint32_t>& idx, Bytes& out);
  void replace_fluid(const std::vector<const std::byte*>& rows, std::vector<std::uint8_t> halo);
  // The same where most rows are particles this solver holds: source k is the fluid particle
  // keep[k] where rows[k] is null; the grid on `origin` (the fluid's as a whole is unchanged).
  void replace_fluid(const std::vector<std::uint32_t>& keep, const std::vector<const std::byte*>& rows,
                     std::vector<std::uint8_t> halo, const std::array<double, D>* origin = nullptr);

  // The density-oscillation record of the fluid, in particle order (a distributed run reduces it).
  const DensityOscillation& oscillation_record() const { return osc_; }

  // Bytes held by the particle arrays, the rates and the neighbour grids (memory_use.cpp).
  std::size_t memory_bytes() const;

 private:
  LinearEOS eos_;
  RatePasses<D> passes_;
  PairLoop<D> loop_;                     // the fluid grid and the pair loops
  CellReorder<D> reorder_;               // the reorder after each cell sort
  RepulsiveParticles<D> boundary_;       // eq. (6) from boundary and body particles
  RepulsiveWalls<D> walls_model_;        // eq. (6) from analytic walls
  DummyParticles<D> dummy_;              // or the walls as dummy particles (prm.boundary)
  RangePairLoop<D> wall_loop_;           // the pair loops over the dummy particles
  std::vector<Vec<D>> tag_accel_;        // acceleration of each group (a moving body's)
  struct BodyWall {                      // an analytic face of a body (representation = "analytic")
    std::size_t wall, body;
    Vec<D> offset;                       // its point from the body's reference point
  };
  std::vector<BodyWall> body_walls_;
  std::array<std::vector<float>, D> xsph_new_;
  GhostFields<D> ghosts_;                // a symmetry plane's ghosts (prm.mirror)
  DensityOscillation osc_;               // density-change record of the fluid, in particle order
  double m_fluid_ = 0.0;                 // the mass of every fluid particle, if uniform_mass_
  bool uniform_mass_ = false;

  RateInputs<D> rate_inputs();
  void xsph_continuity_pass();
  void momentum_pass();
  void all_rates_pass();  // both from the current state (the Verlet scheme)
  void bodies_from_forces();
  void set_wall_accelerations();
  void start_history();
  std::size_t compact(const std::vector<std::uint32_t>& keep);
  // f(a) for each per-fluid-particle array beside P that follows the particles (the rates, the
  // Verlet scheme's step before when it runs, the oscillation record): what a compaction gathers
  // and an insertion extends.
  template <class F>
  void for_each_fluid_array(F&& f) {
    for_each_state_fluid_array(static_cast<SolverState<D>&>(*this), f);
    f(osc_.prev());
    f(osc_.streaks());
    if (!this->halo.empty()) f(this->halo);  // (a distributed run's)
  }
  // f(a, shared) for every array a row of the fluid exchange carries (parallel/fluid_rows.hpp).
  template <class F>
  void for_each_row_array(F&& f) {
    sph::for_each_row_array(static_cast<SolverState<D>&>(*this), osc_.prev(), osc_.streaks(), f);
  }
  void fluid_first();
  void resize();
  void build_boundary_grid();
  void build_body_grid();
  void remove_boundary_group(std::int32_t tag);
  void find_body_walls();
  void sync_body_walls();  // the analytic faces where their bodies are
  // Open boundaries (open_boundaries.cpp): the holds after the passes, the insertion of fluid.
  void hydrostatic_inflows();
  void hold_open_xsph();
  void hold_open_motion(double dt);
  void insert_fluid(const Particles<D>& q);
  // Leapfrog parts (leapfrog.cpp).
  double kick(double half_dt);
  void drift(double dt);
  bool move_bodies(double dt);
  void set_body_particle_velocities();
  void body_moments();  // RigidBody::moment of the hinged bodies, after the momentum pass
  void reflect_crossing();  // fluid that crossed the symmetry plane, back as its mirror image
  void record_oscillation(int longest, int loudest, float loud);
  void begin_body_step(double dt);
  void end_body_step(double dt);
  void end_drift(double dt, double t0);
  // Verlet parts (verlet.cpp).
  void verlet_step(double dt);
  double verlet_update(double dt, bool from_current);
};

}  // namespace sph
