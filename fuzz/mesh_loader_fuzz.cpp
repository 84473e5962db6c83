// libFuzzer target: the first byte picks the format (.stl, .obj, .ply, .off) and the
// open-mesh policy, the rest is written to a temporary file that sph::mesh::load_mesh reads.
// Every input must end in a mesh or sph::InputError; anything else is a bug.
// Built by fuzz/build.sh (clang, -fsanitize=fuzzer,address,undefined).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "mesh_import.hpp"
#include "params/input_error.hpp"

namespace {

std::string temp_base() {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/sph_mesh_fuzz_" + std::to_string(::getpid());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const ext[] = {".stl", ".obj", ".ply", ".off"};
  static const std::string base = temp_base();
  const std::string file = base + ext[data[0] & 3];
  if (std::FILE* f = std::fopen(file.c_str(), "wb")) {
    if (size > 1) std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
  } else {
    return 0;
  }
  sph::mesh::MeshPlacement pl;
  pl.file = file;
  pl.allow_open = (data[0] & 4) != 0;
  try {
    (void)sph::mesh::load_mesh(pl);
  } catch (const sph::InputError&) {
  }
  std::remove(file.c_str());
  return 0;
}
