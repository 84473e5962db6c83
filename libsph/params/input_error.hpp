#pragma once
// The one exception type for bad user input (case file, mesh, command line). Its message
// names the file, line and field, and the allowed values; tools print it and exit non-zero.
#include <stdexcept>
#include <string>

namespace sph {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace sph
