// Checkpoints found by fuzz/checkpoint_reader_fuzz.cpp (issue 20), read back into the fuzzer's
// case (tests/bad_input/checkpoint_fuzz_case.toml): each must be refused with an InputError
// naming the file, never crash the solver (tests/bad_input/README.md lists them). Also: a
// checkpoint of the case is read back, and one with a value no run saves is refused.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>

#include "case_builder.hpp"
#include "io/checkpoint.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"
#include "solver/setup.hpp"
#include "solver/simulation.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kBad = std::string(SPH_SOURCE_DIR) + "/tests/bad_input/";

struct FuzzCase {
  sph::CaseInput in = sph::parse_case_file(kBad + "checkpoint_fuzz_case.toml", sph::case_schema());
  sph::CaseData<2> cd = sph::build_case<2>(in);
  std::unique_ptr<sph::Simulation<2>> make() const {
    return std::make_unique<sph::Simulation<2>>(cd.particles, cd.walls, sph::solver_params<2>(in, cd), cd.tags,
                                                cd.bodies);
  }
};

// The message of read_checkpoint's refusal of `path`, "" when it was read.
std::string refusal(const std::string& path, sph::Simulation<2>& sim) {
  try {
    sph::read_checkpoint<2>(path, sim);
  } catch (const sph::InputError& e) {
    return e.what();
  }
  return "";
}

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("sph_ck_fuzz_" + std::to_string(::getpid()) + "_" + name);
}

}  // namespace

TEST(CheckpointFuzzFound, InfinitePositionIsRefusedNamingTheFile) {
  // a flipped bit made a particle's x 2.2e307: the cell index of the neighbour grid overflowed
  // (UBSan: inf is outside the range of long); now refused before the solver is changed
  const FuzzCase c;
  auto sim = c.make();
  const std::string path = kBad + "checkpoint_fuzz_infinite_position.h5";
  const std::string why = refusal(path, *sim);
  EXPECT_NE(why.find(path), std::string::npos) << why;
  EXPECT_NE(why.find("/particles/x[20]"), std::string::npos) << why;
  EXPECT_NE(why.find("far outside the domain"), std::string::npos) << why;
}

TEST(CheckpointFuzzFound, ACheckpointOfTheCaseIsReadBack) {
  const FuzzCase c;
  auto sim = c.make();
  sim->compute_rates();
  const fs::path path = temp("good.h5");
  sph::CheckpointMeta m;
  m.case_id = sph::case_fingerprint(c.cd.source, c.cd.overrides);
  sph::write_checkpoint<2>(path.string(), *sim, m, 0);
  auto again = c.make();
  EXPECT_EQ(refusal(path.string(), *again), "");
  const sph::SolverState<2>& s = *again;
  EXPECT_EQ(s.P.size(), c.cd.particles.size());
  fs::remove(path);
}

TEST(CheckpointFuzzFound, ValuesNoRunSavesAreRefused) {
  const FuzzCase c;
  const fs::path path = temp("bad.h5");
  auto write_with = [&](auto change) {
    auto sim = c.make();
    sim->compute_rates();
    sph::SolverState<2>& s = sim->restore_state();
    change(s);
    sph::write_checkpoint<2>(path.string(), s, sph::CheckpointMeta{}, 0);
    auto fresh = c.make();
    return refusal(path.string(), *fresh);
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(write_with([&](auto& s) { s.P.x[1][3] = nan; }).find("far outside the domain"), std::string::npos);
  EXPECT_NE(write_with([&](auto& s) { s.P.v[0][0] = INFINITY; }).find("/particles/v[0] of row 0"), std::string::npos);
  EXPECT_NE(write_with([&](auto& s) { s.P.tag[0] = 7; }).find("/particles/tag[0] = 7"), std::string::npos);
  EXPECT_NE(write_with([&](auto& s) { s.P.kind[0] = 9; }).find("/particles/kind[0] = 9"), std::string::npos);
  ASSERT_FALSE(c.cd.bodies.empty());
  EXPECT_NE(write_with([&](auto& s) { s.bodies[0].pos[0] = nan; }).find("/bodies/pos of row 0"), std::string::npos);
  const std::string why = write_with([&](auto& s) { s.P.rho[2] = nan; });
  EXPECT_NE(why.find(path.string()), std::string::npos) << why;
  EXPECT_NE(why.find("/particles/rho"), std::string::npos) << why;
  fs::remove(path);
}

TEST(CheckpointFuzzFound, EveryFoundCheckpointIsRefused) {
  const FuzzCase c;
  int n = 0;
  for (const auto& e : fs::directory_iterator(kBad)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("checkpoint_fuzz_", 0) != 0 || e.path().extension() != ".h5") continue;
    SCOPED_TRACE(name);
    auto sim = c.make();
    const std::string why = refusal(e.path().string(), *sim);
    EXPECT_NE(why.find(name), std::string::npos) << why;
    ++n;
  }
  EXPECT_GE(n, 1);
}
