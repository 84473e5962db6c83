#include "io/hdf5_file.hpp"

#include <algorithm>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "io/hdf5_chunk_check.hpp"
#include "io/output_error.hpp"
#include "params/input_error.hpp"

namespace sph::h5 {

namespace {

struct Quiet {  // silence HDF5's own error stack printing; we report errors ourselves
  Quiet() {
    // A file whose close failed (a full disk) stays open inside HDF5, and the library's shutdown
    // at exit then crashed closing it again (SIGSEGV in H5F__close_cb). Every File is closed by
    // its owner, so the library is not shut down at exit; the process's end releases it.
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
};
// constructed before any other static object, so that H5dont_atexit precedes the library's start
__attribute__((init_priority(101))) const Quiet quiet;

// ": No space left on device" after a failed call, or "" where the call set no errno
std::string errno_text(int e) { return e ? std::string(": ") + std::strerror(e) : std::string(); }

void check(herr_t e, const std::string& what) {
  if (e < 0) throw OutputError("HDF5: " + what + " (disk full?)");
}

// Rows per chunk of a compressed dataset of n rows: its deflate and shuffle buffers are of that
// size, so a quarter of the dataset, between 4,096 and 16,384 rows (larger chunks: more peak
// memory, slightly smaller frames; a small run's peak is its first frame's buffers;
// pipelines/bench/README.md).
std::size_t chunk_rows(std::size_t n) { return std::clamp<std::size_t>(n / 4, 4096, 16384); }

// Whether a failure to open an object is the input's fault (a corrupt file: InputError, exit 1)
// or the output's (a full disk: OutputError, exit 2); a std::runtime_error was "internal error".
enum class Side { Reading, Writing };

struct Handle {  // closes any HDF5 object id
  hid_t id;
  explicit Handle(hid_t i, const std::string& what, Side side) : id(i) {
    if (i < 0 && side == Side::Reading) throw InputError("HDF5: " + what + " (truncated or corrupt file?)");
    if (i < 0) throw OutputError("HDF5: " + what + " (disk full?)");
  }
  ~Handle() {
    if (id >= 0) H5Oclose(id);
  }
  operator hid_t() const { return id; }
};
struct Space {
  hid_t id;
  explicit Space(hid_t i) : id(i) {}
  ~Space() { H5Sclose(id); }
  operator hid_t() const { return id; }
};
struct Type {
  hid_t id;
  explicit Type(hid_t i) : id(i) {}
  ~Type() { H5Tclose(id); }
  operator hid_t() const { return id; }
};

// The transfer properties of every read and write: type-conversion buffers of 64 KiB, not 1 MiB
// each (libhdf5 allocates the two for a converted transfer, such as a frame's variable-length part
// names; with the smaller chunks they were the largest part of a small run's peak; larger
// conversions go in strips).
hid_t transfer() {
  static const hid_t dxpl = [] {
    const hid_t p = H5Pcreate(H5P_DATASET_XFER);
    H5Pset_buffer(p, 64 * 1024, nullptr, nullptr);
    return p;
  }();
  return dxpl;
}

// A dataset of rows x cols (rank 1 when cols = 1), chunked and compressed as `deflate` says.
hid_t create_dataset(hid_t file, const std::string& path, const std::string& name, std::size_t rows,
                     std::size_t cols, hid_t file_type, int deflate) {
  hsize_t dims[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(cols)};
  const int rank = cols > 1 ? 2 : 1;
  Space space(H5Screate_simple(rank, dims, nullptr));
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (deflate > 0 && dims[0] >= 64) {  // chunks of chunk_rows() rows
    hsize_t chunk[2] = {std::min<hsize_t>(dims[0], chunk_rows(rows)), dims[1]};
    H5Pset_chunk(dcpl, rank, chunk);
    H5Pset_shuffle(dcpl);
    H5Pset_deflate(dcpl, static_cast<unsigned>(deflate));
  }
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t d = H5Dcreate2(file, name.c_str(), file_type, space, lcpl, dcpl, H5P_DEFAULT);
  H5Pclose(dcpl);
  H5Pclose(lcpl);
  if (d < 0) throw OutputError(fmt::format("{}: cannot create dataset {} (disk full?)", path, name));
  return d;
}

template <class T>
void write_numbers(hid_t file, const std::string& path, const std::string& name, const std::vector<T>& v,
                   std::size_t cols, hid_t mem_type, hid_t file_type, int deflate) {
  if (cols == 0 || v.size() % cols) throw std::logic_error("HDF5 write: size not a multiple of columns");
  Handle ds(create_dataset(file, path, name, v.size() / cols, cols, file_type, deflate),
            fmt::format("cannot create dataset {} in {}", name, path), Side::Writing);
  if (!v.empty()) check(H5Dwrite(ds, mem_type, H5S_ALL, H5S_ALL, transfer(), v.data()),
                        fmt::format("cannot write dataset {} in {}", name, path));
}

double physical_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 1e18;
}

// A numeric dataset of rank 1 or 2, opened and checked: rows, columns (1 for rank 1) and the
// bytes of its elements of size `elem` within what this machine could hold.
struct NumericDataset {
  Handle ds;
  hsize_t rows = 0, cols = 1;
  int rank = 1;
  NumericDataset(hid_t file, const std::string& path, const std::string& name, std::size_t elem)
      : ds(open(file, path, name), fmt::format("cannot open {} in {}", name, path), Side::Reading) {
    Space space(H5Dget_space(ds));
    hsize_t dims[2] = {0, 1};
    rank = H5Sget_simple_extent_ndims(space);
    if (rank < 1 || rank > 2) throw InputError(fmt::format("{}: dataset {} has rank {}", path, name, rank));
    H5Sget_simple_extent_dims(space, dims, nullptr);
    rows = dims[0];
    cols = rank == 2 ? dims[1] : 1;
    // a corrupt header may claim any size: more than the memory could hold is refused, not bad_alloc
    const double bytes = static_cast<double>(rows) * static_cast<double>(cols) * static_cast<double>(elem);
    if (bytes > 0.5 * physical_memory())
      throw InputError(fmt::format("{}: dataset {} claims {} x {} elements, more than this machine's memory "
                                   "(corrupt file?)", path, name, rows, cols));
    if (rows * cols > 0) check_chunks(path, name, ds);  // libhdf5 1.10.8 trusts a chunk's filter mask
  }
  // the dataset's id (negative if it cannot be opened: the Handle says so), once it exists
  static hid_t open(hid_t file, const std::string& path, const std::string& name) {
    if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0)
      throw InputError(fmt::format("{}: dataset {} is missing", path, name));
    return H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  }
};

template <class T>
std::vector<T> read_numbers(hid_t file, const std::string& path, const std::string& name, hid_t mem_type,
                            std::size_t* cols) {
  const NumericDataset d(file, path, name, sizeof(T));
  if (cols) *cols = d.cols;
  std::vector<T> v(d.rows * d.cols);
  if (!v.empty() && H5Dread(d.ds, mem_type, H5S_ALL, H5S_ALL, transfer(), v.data()) < 0)
    throw InputError(fmt::format("{}: dataset {} cannot be read (truncated or corrupt file?)", path, name));
  return v;
}

}  // namespace

// libhdf5 keeps the blocks it frees on free lists for reuse, unbounded by default, and they were a
// large share of a small run's peak heap (pipelines/bench/README.md): capped before the first file
// is opened.
void limit_free_lists() {
  static const bool once = [] {
    H5set_free_list_limits(256 * 1024, 64 * 1024, 256 * 1024, 64 * 1024, 256 * 1024, 64 * 1024);
    return true;
  }();
  (void)once;
}

File File::create(const std::string& path, int deflate) {
  limit_free_lists();
  // the 1.8 object-header format stores an attribute of any size (a case file's TOML source, the
  // run parameters of a checkpoint); the 1.6 default refuses attributes over 64 KB
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  errno = 0;
  hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  const int e = errno;
  H5Pclose(fapl);
  if (id < 0) throw OutputError(fmt::format("{}: cannot create HDF5 file{} (disk full, or no write permission?)",
                                            path, errno_text(e)));
  return File(id, path, deflate);
}

void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int e = errno;
    if (fd >= 0) ::close(fd);
    throw OutputError(fmt::format("{}: cannot flush to disk: {}", path, std::strerror(e)));
  }
  ::close(fd);
}

File File::open(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(fmt::format("{}: no such file", path));
  limit_free_lists();
  hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw InputError(fmt::format("{}: not a readable HDF5 file (truncated or corrupt?)", path));
  return File(id, path);
}

File::~File() {
  if (id_ >= 0) H5Fclose(id_);
}

void File::close() {
  if (id_ >= 0) {
    const herr_t e = H5Fclose(id_);
    id_ = -1;
    if (e < 0) throw OutputError(fmt::format("{}: cannot write the HDF5 file (disk full?)", path_));
  }
}

void File::group(const std::string& name) {
  if (exists(name)) return;
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t g = H5Gcreate2(id_, name.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(lcpl);
  if (g < 0) throw OutputError(fmt::format("{}: cannot create group {}", path_, name));
  H5Gclose(g);
}

bool File::exists(const std::string& name) const {
  if (name == "/") return true;
  // check each path component so that H5Lexists never sees a missing parent
  std::string cur;
  size_t pos = 0;
  while (pos != std::string::npos) {
    size_t next = name.find('/', pos + 1);
    cur = name.substr(0, next);
    if (!cur.empty() && cur != "/" && H5Lexists(id_, cur.c_str(), H5P_DEFAULT) <= 0) return false;
    pos = next;
  }
  return true;
}

void File::write(const std::string& n, const std::vector<double>& v, std::size_t c) {
  write_numbers(id_, path_, n, v, c, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, deflate_);
}
void File::write(const std::string& n, const std::vector<float>& v, std::size_t c) {
  write_numbers(id_, path_, n, v, c, H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, deflate_);
}
void File::write(const std::string& n, const std::vector<std::int64_t>& v, std::size_t c) {
  write_numbers(id_, path_, n, v, c, H5T_NATIVE_INT64, H5T_STD_I64LE, deflate_);
}
void File::write(const std::string& n, const std::vector<std::int32_t>& v, std::size_t c) {
  write_numbers(id_, path_, n, v, c, H5T_NATIVE_INT32, H5T_STD_I32LE, deflate_);
}
void File::write(const std::string& n, const std::vector<std::uint8_t>& v, std::size_t c) {
  write_numbers(id_, path_, n, v, c, H5T_NATIVE_UINT8, H5T_STD_U8LE, deflate_);
}

void File::write_columns(const std::string& name, const std::vector<Column>& cols, std::size_t n) {
  const std::size_t nc = cols.size();
  if (nc == 0) throw std::logic_error("HDF5 write_columns: no columns");
  Handle ds(create_dataset(id_, path_, name, n, nc, H5T_IEEE_F64LE, deflate_),
            fmt::format("cannot create dataset {} in {}", name, path_), Side::Writing);
  Space file_space(H5Dget_space(ds));
  const std::size_t chunk = chunk_rows(n);
  std::vector<double> buf(std::min(n, chunk) * nc);  // one chunk of rows at a time
  for (std::size_t first = 0; first < n; first += chunk) {
    const std::size_t rows = std::min(chunk, n - first);
    for (std::size_t i = 0; i < rows; ++i)
      for (std::size_t c = 0; c < nc; ++c) buf[i * nc + c] = cols[c].p[(first + i) * cols[c].stride];
    hsize_t start[2] = {first, 0}, count[2] = {rows, nc};
    check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr),
          "select rows of " + name);
    Space mem(H5Screate_simple(nc > 1 ? 2 : 1, count, nullptr));
    check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, mem, file_space, transfer(), buf.data()),
          fmt::format("cannot write dataset {} in {}", name, path_));
  }
}

void File::write(const std::string& name, const std::vector<std::string>& v) {
  std::vector<const char*> ptrs;
  for (const auto& s : v) ptrs.push_back(s.c_str());
  hsize_t dims[1] = {v.size()};
  Space space(H5Screate_simple(1, dims, nullptr));
  Type t(H5Tcopy(H5T_C_S1));
  H5Tset_size(t, H5T_VARIABLE);
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  Handle ds(H5Dcreate2(id_, name.c_str(), t, space, lcpl, H5P_DEFAULT, H5P_DEFAULT),
            fmt::format("cannot create {} in {}", name, path_), Side::Writing);
  H5Pclose(lcpl);
  if (!v.empty()) check(H5Dwrite(ds, t, H5S_ALL, H5S_ALL, transfer(), ptrs.data()), "write strings " + name);
}

std::vector<double> File::read_double(const std::string& n, std::size_t* cols) const {
  return read_numbers<double>(id_, path_, n, H5T_NATIVE_DOUBLE, cols);
}
void File::read_columns(const std::string& name, const std::vector<std::vector<double>*>& out) const {
  const NumericDataset d(id_, path_, name, sizeof(double));
  const std::size_t nc = out.size();
  for (auto* c : out) c->resize(d.rows);
  if (d.rows == 0) return;
  if (d.cols != nc)
    throw InputError(fmt::format("{}: dataset {} has {} columns, expected {}", path_, name, d.cols, nc));
  Space file_space(H5Dget_space(d.ds));
  const std::size_t n = d.rows, chunk = chunk_rows(n);
  std::vector<double> buf(std::min(n, chunk) * nc);  // one chunk of rows at a time
  for (std::size_t first = 0; first < n; first += chunk) {
    const std::size_t rows = std::min(chunk, n - first);
    hsize_t start[2] = {first, 0}, count[2] = {rows, nc};
    Space mem(H5Screate_simple(d.rank, count, nullptr));
    if (H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
        H5Dread(d.ds, H5T_NATIVE_DOUBLE, mem, file_space, transfer(), buf.data()) < 0)
      throw InputError(fmt::format("{}: dataset {} cannot be read (truncated or corrupt file?)", path_, name));
    for (std::size_t i = 0; i < rows; ++i)
      for (std::size_t c = 0; c < nc; ++c) (*out[c])[first + i] = buf[i * nc + c];
  }
}

std::vector<float> File::read_float(const std::string& n, std::size_t* cols) const {
  return read_numbers<float>(id_, path_, n, H5T_NATIVE_FLOAT, cols);
}
std::vector<std::int64_t> File::read_int64(const std::string& n) const {
  return read_numbers<std::int64_t>(id_, path_, n, H5T_NATIVE_INT64, nullptr);
}
std::vector<std::int32_t> File::read_int32(const std::string& n) const {
  return read_numbers<std::int32_t>(id_, path_, n, H5T_NATIVE_INT32, nullptr);
}
std::vector<std::uint8_t> File::read_uint8(const std::string& n) const {
  return read_numbers<std::uint8_t>(id_, path_, n, H5T_NATIVE_UINT8, nullptr);
}

namespace {

// The variable-length strings of dataset `name` (n of them), checked against HDF5's global heap
// before H5Dread reads them: libhdf5 1.10 copies as many bytes as a heap object claims to hold
// without checking that claim against its collection or the string's length (H5HG_read), so
// a few changed bytes of a frame made it overflow (fuzz/run_check_fuzz.cpp; tests/bad_input/
// frame_fuzz_heap_object_size.h5). Here each string's heap object must lie inside its
// collection and hold exactly the string's bytes. Only the layout our writer makes is checked
// (a contiguous dataset, 8-byte addresses and sizes, no user block); others go to H5Dread as
// before.
void check_vlen_strings(const std::string& path, const std::string& name, hid_t file, hid_t ds, hsize_t n) {
  auto bad = [&](const std::string& why) {
    return InputError(fmt::format("{}: dataset {}: {} (truncated or corrupt file?)", path, name, why));
  };
  const hid_t ft = H5Dget_type(ds);
  if (ft < 0) throw bad("no readable type");
  const H5T_class_t cls = H5Tget_class(ft);
  const htri_t var = H5Tis_variable_str(ft);
  H5Tclose(ft);
  if (cls == H5T_VLEN) throw bad("variable-length sequences, not strings");
  if (var <= 0) return;  // fixed-length strings are read without the heap
  std::size_t sa = 0, ss = 0;
  hsize_t ub = 0;
  const hid_t fcpl = H5Fget_create_plist(file);
  if (fcpl < 0) return;
  H5Pget_sizes(fcpl, &sa, &ss);
  H5Pget_userblock(fcpl, &ub);
  H5Pclose(fcpl);
  const haddr_t off = H5Dget_offset(ds);
  if (sa != 8 || ss != 8 || ub != 0 || off == HADDR_UNDEF) return;
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const std::uint64_t fsize = std::filesystem::file_size(path, ec);
  if (!in || ec) throw bad("cannot be read");
  auto read_at = [&](std::uint64_t at, std::uint64_t len) {
    if (at > fsize || len > fsize - at) throw bad(fmt::format("{} bytes at {} lie past the end of the file", len, at));
    std::string b(static_cast<std::size_t>(len), '\0');
    in.seekg(static_cast<std::streamoff>(at));
    in.read(b.data(), static_cast<std::streamsize>(len));
    if (!in) throw bad(fmt::format("{} bytes at {} cannot be read", len, at));
    return b;
  };
  auto le = [](const std::string& b, std::size_t at, int bytes) {
    std::uint64_t v = 0;
    for (int k = bytes - 1; k >= 0; --k) v = v << 8 | static_cast<unsigned char>(b[at + static_cast<std::size_t>(k)]);
    return v;
  };
  if (n > fsize / 16) throw bad(fmt::format("{} strings, more than the file can hold", n));
  const std::string el = read_at(off, n * 16);  // per string: length (4), heap address (8), index (4)
  std::map<std::uint64_t, std::map<std::uint64_t, std::uint64_t>> heaps;  // collection -> object -> size
  for (hsize_t i = 0; i < n; ++i) {
    const std::uint64_t len = le(el, 16 * i, 4), addr = le(el, 16 * i + 4, 8), idx = le(el, 16 * i + 12, 4);
    if (addr == 0) continue;  // a null string: HDF5 reads nothing
    auto it = heaps.find(addr);
    if (it == heaps.end()) {
      const std::string h = read_at(addr, 16);  // "GCOL", version 1, 3 reserved, collection size (8)
      const std::uint64_t size = le(h, 8, 8);
      if (h.compare(0, 4, "GCOL") != 0 || h[4] != 1 || size < 16)
        throw bad(fmt::format("string {} points to no heap collection at {}", i, addr));
      const std::string c = read_at(addr, size);
      std::map<std::uint64_t, std::uint64_t> objs;
      for (std::uint64_t q = 16; q < size;) {
        if (size - q < 16) break;  // too small for an object header: free space
        const std::uint64_t oi = le(c, q, 2), os = le(c, q + 8, 8);
        if (os > size) throw bad(fmt::format("heap object {} at {} claims {} bytes, its collection holds {}", oi, addr, os, size));
        const std::uint64_t need = oi == 0 ? os : 16 + ((os + 7) & ~std::uint64_t{7});
        if (need < 16 || need > size - q)
          throw bad(fmt::format("heap object {} at {} claims {} bytes, its collection holds {}", oi, addr, os, size));
        if (oi != 0) objs[oi] = os;
        q += need;
      }
      it = heaps.emplace(addr, std::move(objs)).first;
    }
    const auto o = it->second.find(idx);
    if (o == it->second.end() || o->second != len)
      throw bad(fmt::format("string {} ({} bytes) has no heap object of that size", i, len));
  }
}

}  // namespace

std::vector<std::string> File::read_strings(const std::string& name) const {
  if (!exists(name)) throw InputError(fmt::format("{}: dataset {} is missing", path_, name));
  Handle ds(H5Dopen2(id_, name.c_str(), H5P_DEFAULT), fmt::format("cannot open {} in {}", name, path_),
            Side::Reading);
  Space space(H5Dget_space(ds));
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  Type t(H5Tcopy(H5T_C_S1));
  H5Tset_size(t, H5T_VARIABLE);
  if (n) check_vlen_strings(path_, name, id_, ds, n);
  if (n) check_chunks(path_, name, ds);
  std::vector<char*> ptrs(n, nullptr);
  std::vector<std::string> out;
  if (n && H5Dread(ds, t, H5S_ALL, H5S_ALL, transfer(), ptrs.data()) < 0)
    throw InputError(fmt::format("{}: dataset {} cannot be read", path_, name));
  for (auto* p : ptrs) out.emplace_back(p ? p : "");
  if (n) H5Dvlen_reclaim(t, space, H5P_DEFAULT, ptrs.data());
  return out;
}

void File::attr(const std::string& obj, const std::string& name, double v) {
  Space s(H5Screate(H5S_SCALAR));
  if (H5Aexists_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT) > 0)
    H5Adelete_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT);
  hid_t a = H5Acreate_by_name(id_, obj.c_str(), name.c_str(), H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) throw OutputError(fmt::format("{}: cannot create attribute {} on {}", path_, name, obj));
  H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
}
void File::attr(const std::string& obj, const std::string& name, std::int64_t v) {
  Space s(H5Screate(H5S_SCALAR));
  if (H5Aexists_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT) > 0)
    H5Adelete_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT);
  hid_t a = H5Acreate_by_name(id_, obj.c_str(), name.c_str(), H5T_STD_I64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) throw OutputError(fmt::format("{}: cannot create attribute {} on {}", path_, name, obj));
  H5Awrite(a, H5T_NATIVE_INT64, &v);
  H5Aclose(a);
}
void File::attr(const std::string& obj, const std::string& name, const std::string& v) {
  Space s(H5Screate(H5S_SCALAR));
  Type t(H5Tcopy(H5T_C_S1));
  H5Tset_size(t, v.size() + 1);
  H5Tset_strpad(t, H5T_STR_NULLTERM);
  if (H5Aexists_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT) > 0)
    H5Adelete_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT);
  hid_t a = H5Acreate_by_name(id_, obj.c_str(), name.c_str(), t, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) throw OutputError(fmt::format("{}: cannot create attribute {} on {}", path_, name, obj));
  H5Awrite(a, t, v.c_str());
  H5Aclose(a);
}

bool File::has_attr(const std::string& obj, const std::string& name) const {
  return H5Aexists_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

double File::attr_double(const std::string& obj, const std::string& name) const {
  if (!has_attr(obj, name)) throw InputError(fmt::format("{}: attribute {} of {} is missing", path_, name, obj));
  hid_t a = H5Aopen_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  double v = 0;
  H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  return v;
}
std::int64_t File::attr_int(const std::string& obj, const std::string& name) const {
  if (!has_attr(obj, name)) throw InputError(fmt::format("{}: attribute {} of {} is missing", path_, name, obj));
  hid_t a = H5Aopen_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  std::int64_t v = 0;
  H5Aread(a, H5T_NATIVE_INT64, &v);
  H5Aclose(a);
  return v;
}
std::string File::attr_string(const std::string& obj, const std::string& name) const {
  if (!has_attr(obj, name)) throw InputError(fmt::format("{}: attribute {} of {} is missing", path_, name, obj));
  hid_t a = H5Aopen_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  Type ft(H5Aget_type(a));
  const size_t n = H5Tget_size(ft);
  std::string s(n, '\0');
  Type mt(H5Tcopy(H5T_C_S1));
  H5Tset_size(mt, n);
  H5Aread(a, mt, s.data());
  H5Aclose(a);
  s.resize(std::strlen(s.c_str()));
  return s;
}

namespace {
herr_t collect_attr(hid_t, const char* name, const H5A_info_t*, void* op) {
  static_cast<std::vector<std::string>*>(op)->emplace_back(name);
  return 0;
}
herr_t collect_link(hid_t, const char* name, const H5L_info_t*, void* op) {
  static_cast<std::vector<std::string>*>(op)->emplace_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> File::attr_names(const std::string& obj) const {
  std::vector<std::string> out;
  H5Aiterate_by_name(id_, obj.c_str(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_attr, &out, H5P_DEFAULT);
  return out;
}

std::string File::type_code(const std::string& name) const {
  if (!exists(name)) throw InputError(fmt::format("{}: dataset {} is missing", path_, name));
  Handle ds(H5Dopen2(id_, name.c_str(), H5P_DEFAULT), fmt::format("cannot open {} in {}", name, path_),
            Side::Reading);
  Type t(H5Dget_type(ds));
  const std::size_t size = H5Tget_size(t);
  switch (H5Tget_class(t)) {
    case H5T_FLOAT: return fmt::format("f{}", size);
    case H5T_INTEGER: return fmt::format("{}{}", H5Tget_sign(t) == H5T_SGN_NONE ? "u" : "i", size);
    case H5T_STRING: return "str";
    default: return "?";
  }
}

File::Layout File::layout(const std::string& name) const {
  if (!exists(name)) throw InputError(fmt::format("{}: dataset {} is missing", path_, name));
  Handle ds(H5Dopen2(id_, name.c_str(), H5P_DEFAULT), fmt::format("cannot open {} in {}", name, path_),
            Side::Reading);
  const hid_t dcpl = H5Dget_create_plist(ds);
  Layout l;
  l.chunked = H5Pget_layout(dcpl) == H5D_CHUNKED;
  const int nf = H5Pget_nfilters(dcpl);
  for (int k = 0; k < nf; ++k) {
    unsigned flags = 0, cd[8] = {};
    std::size_t ncd = 8;
    const H5Z_filter_t f = H5Pget_filter2(dcpl, static_cast<unsigned>(k), &flags, &ncd, cd, 0, nullptr, nullptr);
    if (f == H5Z_FILTER_DEFLATE) l.deflate = ncd > 0 ? static_cast<int>(cd[0]) : 1;
    if (f == H5Z_FILTER_SHUFFLE) l.shuffle = true;
  }
  H5Pclose(dcpl);
  return l;
}

std::vector<std::string> File::children(const std::string& g) const {
  std::vector<std::string> out;
  if (!exists(g)) return out;
  H5Literate_by_name(id_, g.c_str(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_link, &out, H5P_DEFAULT);
  return out;
}

}  // namespace sph::h5
