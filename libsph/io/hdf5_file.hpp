#pragma once
// A small RAII layer over the HDF5 C API: the few calls the case, frame and checkpoint
// files need (datasets of numbers and strings, scalar attributes), with errors as exceptions.
#include <cstdint>
#include <string>
#include <vector>

#include <hdf5.h>

namespace sph::h5 {

class File {
 public:
  // Truncates. `deflate` 1-9: datasets of 64 rows or more are chunked with the shuffle filter and
  // deflate (gzip) at that level; 0: contiguous, uncompressed.
  static File create(const std::string& path, int deflate = 4);
  static File open(const std::string& path);    // read-only; throws InputError if it is not HDF5
  File(File&& o) noexcept : id_(o.id_), path_(std::move(o.path_)), deflate_(o.deflate_) { o.id_ = -1; }
  File& operator=(File&&) = delete;
  ~File();
  void close();
  const std::string& path() const { return path_; }

  void group(const std::string& name);  // create (parents too)
  bool exists(const std::string& name) const;

  // Datasets; `cols` > 1 makes an N x cols dataset from a row-major buffer. Chunked and
  // compressed as create() says. Write errors throw OutputError.
  void write(const std::string& name, const std::vector<double>& v, std::size_t cols = 1);
  void write(const std::string& name, const std::vector<float>& v, std::size_t cols = 1);
  void write(const std::string& name, const std::vector<std::int64_t>& v, std::size_t cols = 1);
  void write(const std::string& name, const std::vector<std::int32_t>& v, std::size_t cols = 1);
  void write(const std::string& name, const std::vector<std::uint8_t>& v, std::size_t cols = 1);
  void write(const std::string& name, const std::vector<std::string>& v);
  // An N x cols.size() double dataset (N when there is one column) from columns that need not
  // be contiguous (column c of row i is cols[c].p[i * cols[c].stride]): written in blocks of
  // rows through a small buffer, so that structure-of-arrays data is written without a copy.
  struct Column {
    const double* p;
    std::size_t stride = 1;
  };
  void write_columns(const std::string& name, const std::vector<Column>& cols, std::size_t n);

  std::vector<double> read_double(const std::string& name, std::size_t* cols = nullptr) const;
  std::vector<float> read_float(const std::string& name, std::size_t* cols = nullptr) const;
  // An N x out.size() double dataset (N when there is one column) into one vector per column,
  // in blocks of rows through a small buffer (the mirror of write_columns: no N x cols copy).
  void read_columns(const std::string& name, const std::vector<std::vector<double>*>& out) const;
  std::vector<std::int64_t> read_int64(const std::string& name) const;
  std::vector<std::int32_t> read_int32(const std::string& name) const;
  std::vector<std::uint8_t> read_uint8(const std::string& name) const;
  std::vector<std::string> read_strings(const std::string& name) const;

  // Scalar attributes on an object (a group or dataset path, "/" for the root).
  void attr(const std::string& obj, const std::string& name, double v);
  void attr(const std::string& obj, const std::string& name, std::int64_t v);
  void attr(const std::string& obj, const std::string& name, const std::string& v);
  double attr_double(const std::string& obj, const std::string& name) const;
  std::int64_t attr_int(const std::string& obj, const std::string& name) const;
  std::string attr_string(const std::string& obj, const std::string& name) const;
  bool has_attr(const std::string& obj, const std::string& name) const;
  std::vector<std::string> attr_names(const std::string& obj) const;
  std::vector<std::string> children(const std::string& group) const;
  // Element type of a dataset as numpy spells it: "f8", "f4", "i8", "i4", "u1", "str", "?".
  std::string type_code(const std::string& name) const;
  // Filters of a dataset: chunked, and the deflate level (0 = none), shuffle.
  struct Layout {
    bool chunked = false, shuffle = false;
    int deflate = 0;
  };
  Layout layout(const std::string& name) const;

 private:
  File(hid_t id, std::string path, int deflate = 0) : id_(id), path_(std::move(path)), deflate_(deflate) {}
  hid_t id_ = -1;
  std::string path_;
  int deflate_ = 0;
};

// Write through "<path>.tmp" and rename, so that `path` only ever holds a complete file.
// sync: also flush the file to the disk (fsync) before the rename, so that it survives a crash
// of the machine, not only of the process (checkpoints).
template <class Fn>
void write_atomically(const std::string& path, Fn&& fill, int deflate = 4, bool sync = false);

void sync_file(const std::string& path);  // fsync; throws OutputError

}  // namespace sph::h5

#include "io/hdf5_file_atomic.hpp"
