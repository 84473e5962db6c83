#pragma once
// The stored chunks of a chunked dataset, checked before H5Dread reads them. libhdf5 1.10.8
// trusts a chunk's index and filters: a chunk whose filter mask says "filters not applied" is
// taken as raw data, and a deflated chunk as whatever it inflates to, and a whole chunk is
// copied out of either, reading past the buffer when it is smaller (tests/bad_input/
// fuzz_case_*_filter_mask.h5 and frame_fuzz_short_chunk.h5, found by fuzz/hdf5_reader_fuzz.cpp).
#include <string>

#include <hdf5.h>

namespace sph::h5 {

// Throws InputError naming `path`, dataset `name` and the chunk unless the dataset's filters
// are shuffle and deflate only and every stored chunk lies inside the file and has all of its
// filters applied (its deflate stream inflating to exactly a chunk) or none (no filter, or all
// skipped) with exactly the chunk's size. Contiguous and compact datasets pass. The chunks are
// inflated once here, so a deflated dataset is inflated twice in all.
void check_chunks(const std::string& path, const std::string& name, hid_t ds);

}  // namespace sph::h5
