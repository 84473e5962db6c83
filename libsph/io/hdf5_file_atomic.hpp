#pragma once
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "io/output_error.hpp"

namespace sph::h5 {

template <class Fn>
void write_atomically(const std::string& path, Fn&& fill, int deflate, bool sync) {
  const std::string tmp = path + ".tmp";
  try {
    File f = File::create(tmp, deflate);
    fill(f);
    f.close();
    if (sync) sync_file(tmp);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = std::filesystem::is_directory(path) ? "it is a directory; allowed: a file name"
                                                                 : ec.value() ? ec.message() : "rename failed";
    std::filesystem::remove(tmp, ec);
    throw OutputError(fmt::format("{}: cannot rename {} to it: {}", path, tmp, why));
  }
}

}  // namespace sph::h5
