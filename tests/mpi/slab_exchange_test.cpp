// A distributed run (parallel/slab_exchange.hpp) gives the same state, bit for bit, as one
// process: run under mpiexec on 2, 3 and 4 ranks (CTest), each case is run once on root alone and
// once on all ranks, and root compares its gathered state with its own run's.
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>

#include "../validation/case_runner.hpp"
#include "body/motion_from_case.hpp"
#include "parallel/distributable.hpp"
#include "parallel/mpi_comm.hpp"
#include "parallel/slab_exchange.hpp"
#include "solver/stable_step.hpp"

namespace {

const sph::MpiComm& world() {
  static const sph::MpiComm c;
  return c;
}

// A case file of the repository, with TOML text appended and --set style overrides.
sph::CaseInput case_input(const std::string& file, const std::vector<std::string>& overrides,
                          const std::string& more = "") {
  std::ifstream f(std::string(SPH_SOURCE_DIR) + "/" + file);
  std::stringstream text;
  text << f.rdbuf() << "\n" << more;
  sph::CaseInput in = sph::parse_case_text(text.str(), file, sph::case_schema());
  for (const auto& o : overrides) sph::apply_override(in, sph::case_schema(), o);
  return in;
}

// The case on all ranks: its slabs, the solver of this rank's, and the exchange.
template <int D>
struct Distributed {
  sph::CaseData<D> data;
  std::unique_ptr<sph::SlabExchange<D>> ex;
  std::unique_ptr<sph::Simulation<D>> sim;
  // wander: the cuts move at random (slab_cuts.hpp) instead of balancing
  explicit Distributed(const sph::CaseInput& in, bool wander = false) : data(sph::build_case<D>(in)) {
    const auto prm = sph::solver_params<D>(in, data);
    ex = std::make_unique<sph::SlabExchange<D>>(world(), prm.h);
    ex->wander(wander);
    std::vector<std::uint8_t> halo;
    sph::Particles<D> mine = ex->split(data.particles, halo);
    sim = std::make_unique<sph::Simulation<D>>(std::move(mine), data.walls, prm, data.tags, data.bodies, &world(),
                                               std::move(halo));
    ex->redistribute(*sim);  // the copies' rates from their owners (solver/runner.hpp)
  }
};

// Root's gathered fluid against one process's, array by array.
template <int D>
void expect_same(const sph::SolverState<D>& one, const sph::SolverState<D>& all, const std::string& what) {
  const auto &a = one.P, &b = all.P;
  ASSERT_EQ(one.fluid_count(), all.fluid_count()) << what;
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_EQ(one.time, all.time) << what;
  EXPECT_EQ(one.steps, all.steps) << what;
  EXPECT_EQ(a.id, b.id) << what << ": the fluid's order";
  for (int d = 0; d < D; ++d) {
    EXPECT_EQ(a.x[d], b.x[d]) << what << ", x" << d;
    EXPECT_EQ(a.v[d], b.v[d]) << what << ", v" << d;
    EXPECT_EQ(one.acc[d], all.acc[d]) << what << ", acc" << d;
  }
  EXPECT_EQ(a.rho, b.rho) << what;
  EXPECT_EQ(one.tag_force, all.tag_force) << what << ": the forces on the boundary groups";
  ASSERT_EQ(one.bodies.size(), all.bodies.size()) << what;
  for (std::size_t k = 0; k < one.bodies.size(); ++k) {
    EXPECT_EQ(one.bodies[k].pos, all.bodies[k].pos) << what << ": body " << k;
    EXPECT_EQ(one.bodies[k].vel, all.bodies[k].vel) << what << ": body " << k;
  }
  // (not drho: the step's cell sort leaves it behind, unread until the next pass rewrites it)
}

// `steps` steps of the solver, on root alone and on all ranks.
template <int D>
void same_steps(const std::string& file, const std::vector<std::string>& overrides, int steps, bool release = false) {
  const sph::CaseInput in = case_input(file, overrides);
  std::unique_ptr<sph::test::CaseRun<D>> one;
  if (world().root()) {
    one = std::make_unique<sph::test::CaseRun<D>>(in);
    if (release) one->sim->release_bodies();
    for (int k = 0; k < steps; ++k) one->sim->step(one->sim->stable_dt());
  }
  Distributed<D> all(in);
  if (release) all.sim->release_bodies();
  const sph::SolverState<D>* g = &all.ex->gather(*all.sim);
  for (int k = 0; k < steps; ++k) {
    all.sim->step(world().agree(sph::stable_step(*g)));
    all.ex->redistribute(*all.sim);
    g = &all.ex->gather(*all.sim);
  }
  if (world().root()) expect_same<D>(*one->sim, *g, file + " on " + std::to_string(world().size()) + " ranks");
}

// A whole run (damping phase, main phase) through the runner, on root alone and on all ranks.
template <int D>
void same_run(const std::string& file, const std::vector<std::string>& overrides, const std::string& more = "",
              bool wander = false) {
  const sph::CaseInput in = case_input(file, overrides, more);
  std::unique_ptr<sph::test::CaseRun<D>> one;
  sph::RunResult r1;
  if (world().root()) {
    one = std::make_unique<sph::test::CaseRun<D>>(in);
    r1 = sph::run_case(*one->sim, one->opt);
  }
  Distributed<D> all(in, wander);
  sph::RunOptions opt = sph::run_options(in);
  opt.progress = false;
  const sph::RunResult r = sph::run_case(*all.sim, opt, {}, nullptr, all.ex.get());
  EXPECT_TRUE(r.ok) << r.error;
  if (world().root()) {
    EXPECT_EQ(r1.damping_steps, r.damping_steps);
    EXPECT_EQ(r1.steps, r.steps);
    if (!more.empty()) EXPECT_GT(r1.removed, 0u) << "the outflow took no water: the test tests nothing";
    EXPECT_EQ(r1.removed, r.removed) << "the outflow's ledger";
    EXPECT_EQ(r1.removed_mass, r.removed_mass) << "the outflow's ledger";
    expect_same<D>(*one->sim, all.ex->gather(*all.sim), file + " run on " + std::to_string(world().size()) + " ranks");
  } else {
    all.ex->gather(*all.sim);
  }
}

}  // namespace

// 2D: the dam break of pipelines/dambreak (800 fluid particles, analytic walls), 400 steps
TEST(SlabExchange, DamBreak2DSameStateAsOneProcess) {
  same_steps<2>("pipelines/dambreak/dambreak2d.toml", {"resolution.h=0.005"}, 400);
}
// 3D: the bench dam break at its coarsest (23 k fluid particles), 60 steps
TEST(SlabExchange, DamBreak3DSameStateAsOneProcess) {
  same_steps<3>("pipelines/bench/dambreak3d.toml", {"resolution.h=0.01143"}, 60);
}
// the runner: a jittered 2D still-water tank's damping phase (velocity relaxation) and 0.05 s after it
TEST(SlabExchange, StillWaterRunSameStateAsOneProcess) {
  same_run<2>("pipelines/stillwater/still2d_settled.toml", {"damping.max_time=0.3", "time.end=0.05"});
}
// the cuts decide who computes a particle, never what it becomes: the still-water run (its damping
// phase's rate evaluations) and the dam break's surge with cuts that wander a cell at random every step
TEST(SlabExchange, WanderingCutsChangeNoBit) {
  same_run<2>("pipelines/stillwater/still2d_settled.toml", {"damping.max_time=0.3", "time.end=0.05"}, "", true);
  same_run<2>("pipelines/dambreak/dambreak2d.toml", {"time.end=0.06"}, "", true);
}
// 2D with a falling block (Section 3): the solitary-wave case, its block moved alike on every rank by
// the group forces summed over the ranks; 6.2 k fluid particles, 150 steps after the release
TEST(SlabExchange, SolitaryCase2DFallingBlockSameAsOneProcess) {
  same_steps<2>("pipelines/solitary/solitary.toml", {"resolution.h=0.01"}, 150, true);
}
// 3D with a falling block: the 3D solitary tank at h = 0.03 (4.1 k fluid particles)
TEST(SlabExchange, SolitaryCase3DFallingBlockSameAsOneProcess) {
  same_steps<3>("pipelines/convergence/solitary3d.toml", {"resolution.h=0.03"}, 40, true);
}
// an outflow (each rank removes its particles and copies alike): the 2D dam break's surge leaving
// through a box beside the column
TEST(SlabExchange, OutflowRunSameStateAndLedgerAsOneProcess) {
  same_run<2>("pipelines/dambreak/dambreak2d.toml", {"time.end=0.12"},
              "[[outflow]]\nmin = [0.16, -0.05]\nmax = [0.65, 0.08]\n");
}
// a symmetry plane (the mirror ghosts of the particles near it): the 3D solitary tank, half its width
TEST(SlabExchange, SymmetryPlane3DSameStateAsOneProcess) {
  same_steps<3>("pipelines/convergence/solitary3d.toml",
                {"resolution.h=0.03", "domain.symmetry_axis=\"y\"", "domain.symmetry_at=0.2"}, 40, true);
}
// what is not distributed yet is refused, naming it
TEST(SlabExchange, HingedBodyRefusedNamingTheKey) {
  const sph::CaseInput in = case_input("pipelines/wavemaker/flap_regular.toml", {});
  sph::CaseData<2> data = sph::build_case<2>(in);
  sph::attach_body_motions<2>(in, data.body_tables, data.bodies);
  try {
    sph::check_distributable<2>(in, data, sph::run_options(in), world().size());
    FAIL() << "a case with a hinged flap was accepted";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hinged"), std::string::npos) << e.what();
  }
}

int main(int argc, char** argv) {
  sph::MpiSession mpi(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (!world().root()) {  // one report: root's
    auto& l = ::testing::UnitTest::GetInstance()->listeners();
    delete l.Release(l.default_result_printer());
  }
  const int failed = RUN_ALL_TESTS();
  // every rank's verdict (a failure on another rank shows in root's exit status)
  std::int64_t f = failed != 0;
  world().sum(&f, 1);
  return f != 0;
}
