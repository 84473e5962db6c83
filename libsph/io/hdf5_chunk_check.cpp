#include "io/hdf5_chunk_check.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

#include <zlib.h>

#include <fmt/format.h>

#include "params/input_error.hpp"

namespace sph::h5 {

namespace {

// The bytes a zlib stream inflates to, counted up to `limit` + 1 (a larger stream is not read to
// its end); -1 when it is no complete stream (libhdf5's deflate filter fails on it too).
double inflated_size(const std::vector<unsigned char>& in, double limit) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return -1;
  z.next_in = const_cast<unsigned char*>(in.data());
  z.avail_in = static_cast<uInt>(in.size());
  std::vector<unsigned char> out(65536);
  double total = 0;
  int rc = Z_OK;
  while (rc == Z_OK && total <= limit) {
    z.next_out = out.data();
    z.avail_out = static_cast<uInt>(out.size());
    rc = inflate(&z, Z_NO_FLUSH);
    total += static_cast<double>(out.size() - z.avail_out);
  }
  inflateEnd(&z);
  return rc == Z_STREAM_END || total > limit ? total : -1;
}

}  // namespace

void check_chunks(const std::string& path, const std::string& name, hid_t ds) {
  auto bad = [&](const std::string& why) {
    return InputError(fmt::format("{}: dataset {}: {} (truncated or corrupt file?)", path, name, why));
  };
  const hid_t dcpl = H5Dget_create_plist(ds);
  if (dcpl < 0) throw bad("no readable creation properties");
  hsize_t chunk[H5S_MAX_RANK] = {};
  const bool chunked = H5Pget_layout(dcpl) == H5D_CHUNKED;
  const int rank = chunked ? H5Pget_chunk(dcpl, H5S_MAX_RANK, chunk) : 0;
  const int nfilters = chunked ? H5Pget_nfilters(dcpl) : 0;
  bool deflate = false, other_filter = false;  // the writer uses shuffle and deflate only
  for (int k = 0; k < nfilters && k < 32; ++k) {
    unsigned flags = 0, cd[8] = {};
    std::size_t ncd = 8;
    const H5Z_filter_t f = H5Pget_filter2(dcpl, static_cast<unsigned>(k), &flags, &ncd, cd, 0, nullptr, nullptr);
    deflate = deflate || f == H5Z_FILTER_DEFLATE;
    other_filter = other_filter || (f != H5Z_FILTER_DEFLATE && f != H5Z_FILTER_SHUFFLE);
  }
  H5Pclose(dcpl);
  if (!chunked) return;
  if (rank < 1 || nfilters < 0 || nfilters > 32) throw bad("a chunked layout HDF5 cannot describe");
  if (other_filter) throw bad("a filter other than shuffle and deflate; allowed: the filters sphcoast writes");
  const hid_t ft = H5Dget_type(ds);
  const std::size_t type_size = ft < 0 ? 0 : H5Tget_size(ft);
  if (ft >= 0) H5Tclose(ft);
  if (type_size == 0) throw bad("no readable type");
  double chunk_bytes = static_cast<double>(type_size);
  for (int k = 0; k < rank; ++k) chunk_bytes *= static_cast<double>(chunk[k]);
  std::error_code ec;
  const auto file_size = static_cast<double>(std::filesystem::file_size(path, ec));
  const hid_t space = H5Dget_space(ds);
  hsize_t n = 0;
  const herr_t counted = space < 0 ? -1 : H5Dget_num_chunks(ds, space, &n);
  if (counted < 0) {
    if (space >= 0) H5Sclose(space);
    throw bad("its chunk index cannot be read");
  }
  // the bits of the mask that name this dataset's filters; a set bit: that filter was skipped
  const unsigned all = nfilters == 32 ? ~0u : (1u << nfilters) - 1u;
  for (hsize_t i = 0; i < n; ++i) {
    hsize_t offset[H5S_MAX_RANK] = {};
    unsigned mask = 0;
    haddr_t addr = HADDR_UNDEF;
    hsize_t size = 0;
    if (H5Dget_chunk_info(ds, space, i, offset, &mask, &addr, &size) < 0) {
      H5Sclose(space);
      throw bad(fmt::format("chunk {} of {} cannot be located", i, n));
    }
    const unsigned skipped = mask & all;
    std::string why;
    if (!ec && (addr == HADDR_UNDEF || static_cast<double>(addr) + static_cast<double>(size) > file_size))
      why = fmt::format("chunk {} ({} bytes at byte {}) lies past the end of the file ({} bytes)", i, size,
                        addr, static_cast<std::uint64_t>(file_size));
    else if (skipped != 0 && skipped != all)
      why = fmt::format("chunk {} has only some of its {} filters applied (filter mask {:#x}); allowed: all "
                        "filters applied, or none", i, nfilters, mask);
    else if ((nfilters == 0 || skipped == all) && static_cast<double>(size) != chunk_bytes)
      why = fmt::format("chunk {} is stored unfiltered{} in {} bytes, but a chunk holds {} bytes; allowed: "
                        "an unfiltered chunk of exactly {} bytes, or one with its filters applied",
                        i, nfilters ? fmt::format(" (filter mask {:#x}: its {} filters skipped)", mask, nfilters) : "",
                        size, chunk_bytes, chunk_bytes);
    // filters applied: libhdf5 1.10.8 copies a whole chunk out of whatever the deflate filter
    // gives, so the stream must inflate to exactly a chunk (tests/bad_input/frame_fuzz_short_chunk.h5)
    if (why.empty() && skipped == 0 && deflate) {
      std::vector<unsigned char> raw(static_cast<std::size_t>(size));
      std::uint32_t mask_read = 0;
      const double got = H5Dread_chunk(ds, H5P_DEFAULT, offset, &mask_read, raw.data()) < 0
                             ? -2 : inflated_size(raw, chunk_bytes);
      if (got == -2)
        why = fmt::format("chunk {} ({} bytes at byte {}) cannot be read", i, size, addr);
      else if (got < 0)
        why = fmt::format("chunk {} ({} bytes at byte {}) is no complete deflate stream", i, size, addr);
      else if (got != chunk_bytes)
        why = fmt::format("chunk {} inflates to {}{} bytes, but a chunk holds {} bytes; allowed: a chunk that "
                          "inflates to exactly {} bytes", i, got > chunk_bytes ? "more than " : "",
                          got > chunk_bytes ? chunk_bytes : got, chunk_bytes, chunk_bytes);
    }
    if (!why.empty()) {
      H5Sclose(space);
      throw bad(why);
    }
  }
  H5Sclose(space);
}

}  // namespace sph::h5
