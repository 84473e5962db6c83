// Frames found by fuzz/run_check_fuzz.cpp (issue 20; tests/bad_input/README.md lists them).
#include <gtest/gtest.h>

#include <string>

#include "io/frame.hpp"
#include "params/input_error.hpp"

namespace {
const std::string kBad = std::string(SPH_SOURCE_DIR) + "/tests/bad_input/";
}  // namespace

// NOT FIXED (disabled): a frame whose global-heap object (the variable-length string of
// /tag_names) claims a size of about 2^32 bytes; Debian's libhdf5 1.10.8 copies that many bytes
// in H5HG_read (ASan: memcpy-param-overlap, a heap overflow) before our reader sees a value.
// read_frame, sphpost and sphpost check all go through it. Enable once the HDF5 layer refuses
// it (a check of the heap collection before H5Dread, or a libhdf5 that checks object sizes).
TEST(FrameFuzzFound, DISABLED_HeapObjectSizeIsRefusedNamingTheFile) {
  const std::string path = kBad + "frame_fuzz_heap_object_size.h5";
  try {
    sph::read_frame(path);
    FAIL() << "read";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}
