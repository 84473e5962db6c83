// libFuzzer target: bytes -> a file -> the HDF5 readers sphrun and sphpost use on files a user
// gives them: the case file (sph::case_file_dim, sph::read_case_file<2|3>) when the first byte
// is even, a frame (sph::read_frame) when it is odd. Every input must end in success or
// sph::InputError; a crash, another exception or a sanitizer report is a bug. Seeds: a case file
// and a frame from sphgeom and sphrun (Makefile.cases fuzz).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "io/case_file.hpp"
#include "io/frame.hpp"
#include "params/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const std::string path = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") +
                                   "/sph_hdf5_fuzz_" + std::to_string(::getpid()) + ".h5";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data + 1, 1, size - 1, f);
  std::fclose(f);
  try {
    if (data[0] % 2 == 0) {
      if (sph::case_file_dim(path) == 2)
        sph::read_case_file<2>(path);
      else
        sph::read_case_file<3>(path);
    } else {
      sph::read_frame(path);
    }
  } catch (const sph::InputError&) {
  }
  std::remove(path.c_str());
  return 0;
}
