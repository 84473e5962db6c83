#include "io/frame_list.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <system_error>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "params/input_error.hpp"

namespace sph {

namespace fs = std::filesystem;

namespace {

bool is_frame_name(const std::string& name) {
  return name.size() > 9 && name.compare(0, 6, "frame_") == 0 && name.compare(name.size() - 3, 3, ".h5") == 0;
}

// Sort key: numbered frames by number, anything else after them by name.
std::tuple<int, std::uint64_t, std::string> frame_key(const std::string& name) {
  const std::string num = name.substr(6, name.size() - 9);
  const bool digits = !num.empty() && num.size() <= 18 &&
                      std::all_of(num.begin(), num.end(), [](char c) { return c >= '0' && c <= '9'; });
  return {digits ? 0 : 1, digits ? std::stoull(num) : 0, name};
}

}  // namespace

std::vector<std::string> list_frames(const std::string& run_dir) {
  const fs::path dir = fs::path(run_dir) / "frames";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(fmt::format("{}: no such directory (is {} an sphrun output directory?)", dir.string(), run_dir));
  std::vector<std::pair<std::tuple<int, std::uint64_t, std::string>, std::string>> found;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code ec2;
    if (is_frame_name(name) && it->is_regular_file(ec2)) found.emplace_back(frame_key(name), it->path().string());
  }
  if (ec) throw InputError(fmt::format("{}: cannot list the directory: {}", dir.string(), ec.message()));
  if (found.empty()) throw InputError(fmt::format("{}: no frame files (frame_*.h5) in this directory", dir.string()));
  std::sort(found.begin(), found.end());
  std::vector<std::string> r;
  r.reserve(found.size());
  for (auto& f : found) r.push_back(std::move(f.second));
  return r;
}

void check_frame_order(const std::string& path, double time, const std::string& prev_path, double prev_time) {
  if (prev_path.empty() || time > prev_time) return;
  throw InputError(fmt::format("{}: time {} s is not after the {} s of {}: the frames are inconsistent (from two "
                               "runs?)", path, time, prev_time, fs::path(prev_path).filename().string()));
}

}  // namespace sph
