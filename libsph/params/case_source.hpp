#pragma once
// Reading a case file's TOML text: only a regular file of bounded size is read, so that a
// directory, a device (/dev/urandom never ends, /dev/zero exhausts memory) or a pipe is refused
// with a message naming it instead of hanging, crashing or parsing as an empty case.
#include <cstdint>
#include <string>

namespace sph {

inline constexpr std::uintmax_t kMaxCaseFileBytes = 64u << 20;  // 64 MiB of TOML is no case file

std::string read_case_source(const std::string& path);  // throws InputError

}  // namespace sph
