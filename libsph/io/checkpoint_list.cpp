#include "io/checkpoint_list.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

namespace sph {

namespace fs = std::filesystem;

namespace {
// The step of a checkpoint file name, or -1 when the name is not one.
std::int64_t step_of(const std::string& name) {
  const std::string pre = "checkpoint_", post = ".h5";
  if (name.size() <= pre.size() + post.size() || name.rfind(pre, 0) != 0 ||
      name.compare(name.size() - post.size(), post.size(), post) != 0)
    return -1;
  const std::string num = name.substr(pre.size(), name.size() - pre.size() - post.size());
  if (num.empty() || num.size() > 18 || !std::all_of(num.begin(), num.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return -1;
  return std::stoll(num);
}

std::vector<std::pair<std::int64_t, std::string>> scan(const std::string& run_dir) {
  std::vector<std::pair<std::int64_t, std::string>> out;
  std::error_code ec;
  for (fs::directory_iterator it(checkpoint_dir(run_dir), ec), end; !ec && it != end; it.increment(ec)) {
    const std::int64_t s = step_of(it->path().filename().string());
    std::error_code ec2;
    if (s >= 0 && it->is_regular_file(ec2)) out.emplace_back(s, it->path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

std::string checkpoint_dir(const std::string& run_dir) { return (fs::path(run_dir) / "checkpoints").string(); }

std::string checkpoint_path(const std::string& run_dir, std::int64_t step) {
  return (fs::path(checkpoint_dir(run_dir)) / fmt::format("checkpoint_{:012d}.h5", step)).string();
}

std::vector<std::string> list_checkpoints(const std::string& run_dir) {
  std::vector<std::string> r;
  for (auto& [s, p] : scan(run_dir)) r.push_back(p);
  return r;
}

void prune_checkpoints(const std::string& run_dir, int keep) {
  const auto all = scan(run_dir);
  std::error_code ec;
  for (std::size_t k = 0; k + static_cast<std::size_t>(std::max(keep, 1)) < all.size(); ++k) fs::remove(all[k].second, ec);
  for (fs::directory_iterator it(checkpoint_dir(run_dir), ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".tmp") {
      std::error_code ec2;
      fs::remove(it->path(), ec2);
    }
}

void remove_checkpoints_after(const std::string& run_dir, std::int64_t step) {
  std::error_code ec;
  for (const auto& [s, p] : scan(run_dir))
    if (s > step) fs::remove(p, ec);
}

}  // namespace sph
