// Frames found by fuzz/run_check_fuzz.cpp (issue 20; tests/bad_input/README.md lists them).
#include <gtest/gtest.h>

#include <string>

#include "io/frame.hpp"
#include "params/input_error.hpp"

namespace {
const std::string kBad = std::string(SPH_SOURCE_DIR) + "/tests/bad_input/";
}  // namespace

// A frame whose global-heap object (the variable-length string of /tags) claims about
// 4 GiB: Debian's libhdf5 1.10.8 copied that many bytes in H5HG_read (ASan: memcpy-param-overlap,
// a heap overflow) under read_frame, so under every sphpost subcommand and sphpost check. Now
// refused by read_strings' check of the heap (io/hdf5_file.cpp) before H5Dread.
TEST(FrameFuzzFound, HeapObjectSizeIsRefusedNamingTheFile) {
  const std::string path = kBad + "frame_fuzz_heap_object_size.h5";
  try {
    sph::read_frame(path);
    FAIL() << "read";
  } catch (const sph::InputError& e) {
    const std::string why = e.what();
    EXPECT_NE(why.find(path), std::string::npos) << why;
    EXPECT_NE(why.find("heap object"), std::string::npos) << why;
    EXPECT_NE(why.find("corrupt"), std::string::npos) << why;
  }
}

// A frame whose deflated /particles/x chunk (190 x 2 doubles, 3040 bytes) inflates to 1520 bytes:
// libhdf5 1.10.8 copied 3040 bytes out of the 1520 (ASan heap-buffer-overflow under H5Dread).
// Now refused by check_chunks (io/hdf5_chunk_check.cpp), which inflates each chunk first.
TEST(FrameFuzzFound, ShortChunkIsRefusedNamingTheFile) {
  const std::string path = kBad + "frame_fuzz_short_chunk.h5";
  try {
    sph::read_frame(path);
    FAIL() << "read";
  } catch (const sph::InputError& e) {
    const std::string why = e.what();
    EXPECT_NE(why.find(path), std::string::npos) << why;
    EXPECT_NE(why.find("dataset /particles/x"), std::string::npos) << why;
    EXPECT_NE(why.find("inflates to 1520 bytes, but a chunk holds 3040 bytes"), std::string::npos) << why;
  }
}
