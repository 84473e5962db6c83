#pragma once
// The stored chunks of a chunked dataset, checked before H5Dread reads them: libhdf5 1.10.8
// takes a chunk whose filter mask says "filters not applied" as raw data and copies a whole
// chunk out of its (smaller) stored bytes, reading past its buffer (tests/bad_input/
// fuzz_case_*_filter_mask.h5, found by fuzz/hdf5_reader_fuzz.cpp).
#include <string>

#include <hdf5.h>

namespace sph::h5 {

// Throws InputError naming `path`, dataset `name` and the chunk unless every stored chunk of
// `ds` has all of its filters applied, or none (no filter, or all skipped) and exactly the
// chunk's size in bytes, and lies inside the file. Contiguous and compact datasets pass.
void check_chunks(const std::string& path, const std::string& name, hid_t ds);

}  // namespace sph::h5
