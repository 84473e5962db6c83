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
  static File create(const std::string& path);  // truncates
  static File open(const std::string& path);    // read-only; throws InputError if it is not HDF5
  File(File&& o) noexcept : id_(o.id_), path_(std::move(o.path_)) { o.id_ = -1; }
  File& operator=(File&&) = delete;
  ~File();
  void close();
  const std::string& path() const { return path_; }

  void group(const std::string& name);  // create (parents too)
  bool exists(const std::string& name) const;

  // Datasets; `cols` > 1 makes an N x cols dataset from a row-major buffer. Chunked and
  // deflate-compressed (level 4) when large.
  void write(const std::string& name, const std::vector<double>& v, std::size_t cols = 1);
  void write(const std::string& name, const std::vector<std::int64_t>& v, std::size_t cols = 1);
  void write(const std::string& name, const std::vector<std::int32_t>& v, std::size_t cols = 1);
  void write(const std::string& name, const std::vector<std::uint8_t>& v, std::size_t cols = 1);
  void write(const std::string& name, const std::vector<std::string>& v);

  std::vector<double> read_double(const std::string& name, std::size_t* cols = nullptr) const;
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

 private:
  File(hid_t id, std::string path) : id_(id), path_(std::move(path)) {}
  hid_t id_ = -1;
  std::string path_;
};

// Write through "<path>.tmp" and rename, so that `path` only ever holds a complete file.
template <class Fn>
void write_atomically(const std::string& path, Fn&& fill);

}  // namespace sph::h5

#include "io/hdf5_file_atomic.hpp"
