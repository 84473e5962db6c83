#pragma once
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace sph::h5 {

template <class Fn>
void write_atomically(const std::string& path, Fn&& fill) {
  const std::string tmp = path + ".tmp";
  try {
    File f = File::create(tmp);
    fill(f);
    f.close();
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace sph::h5
