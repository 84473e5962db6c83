// libFuzzer target: bytes -> sph::parse_case_text (the case-file schema) -> for inputs that
// parse and describe a small case, sph::build_case<2|3>. Every input must end in success or
// sph::InputError; anything else (a crash, another exception, a sanitizer report, a hang)
// is a bug. Built by fuzz/build.sh (clang, -fsanitize=fuzzer,address,undefined).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "case_builder.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"

namespace {

// Rough particle count of the case (fluid lattice + boundary particles on boxes and patches),
// so that only small cases are built: the fuzzer looks for bugs, not for memory limits
// (those are checked by Builder::build itself and tested in tests/tools/bad_input_test.cpp).
double estimate(const sph::CaseInput& in) {
  const int D = in.dim;
  const double h = in["resolution"].real("h");
  const double dx = h / in["resolution"].real("h_over_dx");
  const double ds = dx * in["resolution"].real("boundary_spacing");
  double n = 0;
  for (const auto& f : in.list("fluid")) {
    const auto& lo = f.get("min").vecs.at(0);
    const auto& hi = f.get("max").vecs.at(0);
    double c = 1;
    for (int d = 0; d < D; ++d) c *= std::max(0.0, std::floor((hi[d] - lo[d]) / dx)) + 1;
    n += c;
  }
  for (const std::string sec : {"box", "body"})
  for (const auto& b : in.list(sec)) {
    const auto& lo = b.get("min").vecs.at(0);
    const auto& hi = b.get("max").vecs.at(0);
    double c = 1;
    for (int d = 0; d < D; ++d) c *= std::abs(hi[d] - lo[d]) / ds + 2;
    n += 2 * D * c;
  }
  for (const auto& w : in.list("wall")) {
    double c = 1;
    for (const auto& e : w.get("edges").vecs) {
      double l = 0;
      for (double x : e) l += x * x;
      c *= std::sqrt(l) / ds + 2;
    }
    n += c;
  }
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sph::CaseInput in = sph::parse_case_text(text, "fuzz.toml", sph::case_schema());
    if (!in.list("mesh").empty()) return 0;  // no mesh loader here: mesh_loader_fuzz covers meshes
    if (estimate(in) > 20000) return 0;
    if (in.dim == 2)
      sph::build_case<2>(in);
    else
      sph::build_case<3>(in);
  } catch (const sph::InputError&) {
  }
  return 0;
}
