#include "params/case_source.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "params/input_error.hpp"

namespace sph {

std::string read_case_source(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(fmt::format("{}: cannot open the case file: no such file", path));
  if (fs::is_directory(st))
    throw InputError(fmt::format("{}: is a directory; give a case file (TOML), e.g. pipelines/template.toml", path));
  if (!fs::is_regular_file(st))
    throw InputError(fmt::format("{}: not a regular file (a device, pipe or socket); give a case file (TOML)", path));
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxCaseFileBytes)
    throw InputError(fmt::format("{}: {} bytes is too large for a case file; allowed: at most {} MiB of TOML", path,
                                 size, kMaxCaseFileBytes >> 20));
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(fmt::format("{}: cannot open the case file", path));
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace sph
