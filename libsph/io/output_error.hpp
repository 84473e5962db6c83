#pragma once
// The exception type for output that could not be written (a full disk, a missing directory, an
// I/O error): sphrun reports it with the file, keeps the last checkpoint and exits with status 2.
#include <stdexcept>
#include <string>

namespace sph {

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace sph
