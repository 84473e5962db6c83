// The run-time choice of the SIMD path (simd_path.hpp).
#include "neighbour/simd_path.hpp"

#include <fstream>
#include <stdexcept>

namespace sph {

namespace {
SimdPath& chosen() {
  static SimdPath p = best_simd_path();
  return p;
}
bool explicitly = false;
}  // namespace

const char* simd_path_name(SimdPath p) {
  switch (p) {
    case SimdPath::Avx2: return "avx2";
    case SimdPath::Avx512: return "avx512";
    case SimdPath::Scalar: break;
  }
  return "scalar";
}

std::optional<SimdPath> parse_simd_path(std::string_view name) {
  for (SimdPath p : {SimdPath::Scalar, SimdPath::Avx2, SimdPath::Avx512})
    if (name == simd_path_name(p)) return p;
  return std::nullopt;
}

bool simd_path_supported(SimdPath p) {
#if defined(SPH_SIMD_PATHS) && (defined(__GNUC__) || defined(__clang__))
  switch (p) {
    case SimdPath::Scalar: return true;
    case SimdPath::Avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case SimdPath::Avx512:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("avx512f") &&
             __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512cd");
  }
  return false;
#else
  return p == SimdPath::Scalar;  // a build without the x86-64 paths (libsph/CMakeLists.txt)
#endif
}

SimdPath best_simd_path() {
  for (SimdPath p : {SimdPath::Avx512, SimdPath::Avx2})
    if (simd_path_supported(p)) return p;
  return SimdPath::Scalar;
}

SimdPath selected_simd_path() { return chosen(); }

void select_simd_path(SimdPath p) {
  if (!simd_path_supported(p))
    throw std::invalid_argument(std::string("SIMD path ") + simd_path_name(p) +
                                " cannot run here: this CPU (or build) lacks " +
                                (p == SimdPath::Avx2 ? "avx2/fma" : "avx512f/vl/bw/dq/cd") + "; this CPU has: " +
                                cpu_description());
  chosen() = p;
  explicitly = true;
}

std::string simd_path_note() {
  return std::string(simd_path_name(chosen())) + (explicitly ? " (chosen)" : " (the fastest this CPU runs)");
}

std::string cpu_description() {
  std::ifstream in("/proc/cpuinfo");
  std::string model = "unknown CPU", flags;
  for (std::string line; std::getline(in, line);) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(0, line.find_last_not_of(" \t", colon - 1) + 1);
    const std::string value = colon + 2 <= line.size() ? line.substr(colon + 2) : "";
    if (key == "model name" && model == "unknown CPU") model = value;
    if (key == "flags" && flags.empty()) flags = " " + value + " ";
  }
  std::string out = model + "; flags:";
  for (const char* f : {"sse4_2", "avx2", "fma", "avx512f", "avx512vl"})
    if (flags.find(std::string(" ") + f + " ") != std::string::npos) out += std::string(" ") + f;
  return out;
}

}  // namespace sph
