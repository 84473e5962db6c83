// libFuzzer target: bytes -> a file -> sph::read_checkpoint<2> into a small 2D simulation (a
// tiny case built once from tests/bad_input/checkpoint_fuzz_case.toml), the reader `sphrun --restart` uses on every file
// of RUN/checkpoints. Every input must end in success or sph::InputError / sph::OutputError;
// a crash, another exception or a sanitizer report is a bug. SPH_FUZZ_VERBOSE=1 prints the outcome.
// Seeds: SPH_FUZZ_WRITE_SEED=PATH checkpoint_reader_fuzz writes a checkpoint of that
// simulation (sph::write_checkpoint) to PATH and exits (Makefile.cases fuzz).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "case_builder.hpp"
#include "io/checkpoint.hpp"
#include "io/output_error.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"
#include "solver/setup.hpp"
#include "solver/simulation.hpp"

namespace {

// the case (a TOML file of tests/bad_input/, which the regression tests of what this fuzzer
// found read too)
const std::string kCaseFile = std::string(SPH_SOURCE_DIR) + "/tests/bad_input/checkpoint_fuzz_case.toml";

struct Case {
  sph::CaseInput in;
  sph::CaseData<2> cd;
  std::unique_ptr<sph::Simulation<2>> sim;
  void make() {
    sim = std::make_unique<sph::Simulation<2>>(cd.particles, cd.walls, sph::solver_params<2>(in, cd), cd.tags,
                                               cd.bodies);
  }
};

Case& the_case() {
  static Case* c = [] {
    auto* k = new Case{sph::parse_case_file(kCaseFile, sph::case_schema()), {}, {}};
    k->cd = sph::build_case<2>(k->in);
    k->make();
    return k;
  }();
  return *c;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  Case& c = the_case();
  if (const char* seed = std::getenv("SPH_FUZZ_WRITE_SEED")) {
    sph::CheckpointMeta m;
    m.case_id = sph::case_fingerprint(c.cd.source, c.cd.overrides);
    m.parameters = sph::run_parameters(c.in, sph::case_schema());
    m.mass0 = 1;
    c.sim->compute_rates();
    sph::write_checkpoint<2>(seed, *c.sim, m, 0);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") +
                                   "/sph_checkpoint_fuzz_" + std::to_string(::getpid()) + ".h5";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  Case& c = the_case();
  try {
    sph::read_checkpoint<2>(path, *c.sim);
    c.make();  // the read changed the simulation: the next input starts from the case again
    if (std::getenv("SPH_FUZZ_VERBOSE")) std::fprintf(stderr, "read\n");
  } catch (const sph::InputError& e) {
    if (std::getenv("SPH_FUZZ_VERBOSE")) std::fprintf(stderr, "InputError: %s\n", e.what());
  } catch (const sph::OutputError& e) {
    if (std::getenv("SPH_FUZZ_VERBOSE")) std::fprintf(stderr, "OutputError: %s\n", e.what());
  }
  std::remove(path.c_str());
  return 0;
}
