#pragma once
// The SIMD path of the pair passes, chosen at run time for the CPU the binary runs on: the pair
// passes are compiled once per path (libsph/CMakeLists.txt: x86-64-v2, -v3, -v4 flags), and a
// pass tagged with its path (OnSimdPath) gets instantiations of its own, so the three copies of
// the loop engine never share a symbol.
#include <optional>
#include <string>
#include <string_view>

namespace sph {

enum class SimdPath { Scalar, Avx2, Avx512 };

// "scalar", "avx2", "avx512".
const char* simd_path_name(SimdPath p);
std::optional<SimdPath> parse_simd_path(std::string_view name);
// True when this CPU can run path p (and the build compiled it).
bool simd_path_supported(SimdPath p);
// The fastest path this CPU supports.
SimdPath best_simd_path();
// The path of the passes set up from now on (default: best_simd_path()); select_simd_path
// throws std::invalid_argument, naming the CPU's lack, for a path this CPU cannot run.
SimdPath selected_simd_path();
void select_simd_path(SimdPath p);
// The selected path and why, for run.log: "avx512 (the fastest this CPU runs)" or "avx2 (chosen)".
std::string simd_path_note();
// The CPU's model name and which of sse4.2 avx2 fma avx512f avx512vl it has, one line.
std::string cpu_description();

// A pair pass tagged with the SIMD path its loop engine is compiled for.
template <class Pass, SimdPath S>
struct OnSimdPath : Pass {
  static constexpr SimdPath kSimdPath = S;
};
template <SimdPath S, class Pass>
OnSimdPath<Pass, S> on_simd_path(const Pass& p) {
  return OnSimdPath<Pass, S>{p};
}

// The path a translation unit's own flags allow: that of untagged passes.
#if defined(__AVX512F__) && defined(__AVX512VL__)
inline constexpr SimdPath kBuildSimdPath = SimdPath::Avx512;
#elif defined(__AVX2__) && defined(__FMA__)
inline constexpr SimdPath kBuildSimdPath = SimdPath::Avx2;
#else
inline constexpr SimdPath kBuildSimdPath = SimdPath::Scalar;
#endif

// A pass's path: its tag, else the translation unit's.
template <class Pass>
constexpr SimdPath simd_path_of() {
  if constexpr (requires { Pass::kSimdPath; })
    return Pass::kSimdPath;
  else
    return kBuildSimdPath;
}

}  // namespace sph
