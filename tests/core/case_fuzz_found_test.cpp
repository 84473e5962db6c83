// Case files found by fuzz/hdf5_reader_fuzz.cpp whose chunk's filter mask says "filters skipped"
// on a compressed chunk: libhdf5 1.10.8 copied a whole chunk out of the smaller stored bytes
// (ASan heap-buffer-overflow under H5Dread). Now refused by check_chunks before H5Dread.
#include <gtest/gtest.h>

#include <string>

#include "io/case_file.hpp"
#include "params/input_error.hpp"

namespace {
const std::string kBad = std::string(SPH_SOURCE_DIR) + "/tests/bad_input/";

// read_case_file must throw an InputError naming the file, the dataset and the chunk's sizes
void expect_refused(const std::string& file, const std::string& dataset, const std::string& sizes) {
  const std::string path = kBad + file;
  try {
    sph::read_case_file<2>(path);
    FAIL() << "read " << path;
  } catch (const sph::InputError& e) {
    const std::string why = e.what();
    EXPECT_NE(why.find(path), std::string::npos) << why;
    EXPECT_NE(why.find("dataset " + dataset), std::string::npos) << why;
    EXPECT_NE(why.find("filters skipped"), std::string::npos) << why;
    EXPECT_NE(why.find(sizes), std::string::npos) << why;
  }
}
}  // namespace

// /particles/id (190 int64): its 214 deflated bytes marked unfiltered (mask 0x70657473)
TEST(CaseFuzzFound, Int64ChunkMarkedUnfilteredIsRefused) {
  expect_refused("fuzz_case_int64_filter_mask.h5", "/particles/id", "in 214 bytes, but a chunk holds 1520 bytes");
}

// /particles/v (190 x 2 double): its 25 deflated bytes marked unfiltered (mask 0xf8ffffff)
TEST(CaseFuzzFound, DoubleChunkMarkedUnfilteredIsRefused) {
  expect_refused("fuzz_case_double_filter_mask.h5", "/particles/v", "in 25 bytes, but a chunk holds 3040 bytes");
}
