#pragma once
// Test helper: build a case from TOML text and make a solver for it, in-process.
#include <memory>
#include <stdexcept>
#include <string>

#include "case_builder.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"
#include "solver/runner.hpp"
#include "solver/setup.hpp"

namespace sph::test {

// TOML of the three analytic walls of a 2D tank: the bed y = 0 and end walls x = 0 and x = length.
inline std::string tank_walls_2d(double length) {
  return "[[wall]]\npoint = [0, 0]\nnormal = [0, 1]\ntag = \"bottom\"\n"
         "[[wall]]\npoint = [0, 0]\nnormal = [1, 0]\ntag = \"left\"\n"
         "[[wall]]\npoint = [" + std::to_string(length) + ", 0]\nnormal = [-1, 0]\ntag = \"right\"\n";
}

// The solver of a case (its physics.kernel, the cubic spline by default).
template <int D>
struct CaseRun {
  CaseInput in;
  CaseData<D> data;
  std::unique_ptr<Simulation<D>> sim;
  RunOptions opt;

  explicit CaseRun(const std::string& toml) : CaseRun(parse_case_text(toml, "test.toml", case_schema())) {}

  // A case file of the repository with --set style overrides.
  CaseRun(const std::string& file, const std::vector<std::string>& overrides)
      : CaseRun([&] {
          CaseInput i = parse_case_file(file, case_schema());
          for (const auto& o : overrides) apply_override(i, case_schema(), o);
          return i;
        }()) {}

  explicit CaseRun(CaseInput input) : in(std::move(input)) {
    data = build_case<D>(in);
    sim = std::make_unique<Simulation<D>>(data.particles, data.walls, solver_params<D>(in, data),
                                                         data.tags, data.bodies);
    opt = run_options(in);
    opt.progress = false;
  }
};

// The message with which building and setting up a case refuses it ("" when it does not).
template <int D>
std::string case_refusal(const std::string& toml) {
  try {
    CaseRun<D> c(toml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace sph::test
