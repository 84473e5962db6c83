#include "io/run_dir.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "io/output_error.hpp"

namespace sph {

namespace fs = std::filesystem;

std::vector<std::string> run_outputs(const std::string& run_dir) {
  std::vector<std::string> r;
  for (const char* p : {"frames", "checkpoints", "monitors", "energy.csv", "bodies.csv"})
    r.push_back((fs::path(run_dir) / p).string());
  return r;
}

void remove_run_outputs(const std::string& run_dir) {
  for (const auto& p : run_outputs(run_dir)) {
    std::error_code ec;
    fs::remove_all(p, ec);
    if (ec) throw OutputError(fmt::format("{}: cannot remove the output of an earlier run: {}", p, ec.message()));
  }
}

void remove_frames_from(const std::string& run_dir, std::int64_t first) {
  const fs::path dir = fs::path(run_dir) / "frames";
  std::error_code ec;
  std::vector<fs::path> doomed;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (it->path().extension() == ".tmp") {
      doomed.push_back(it->path());
      continue;
    }
    if (name.rfind("frame_", 0) != 0 || it->path().extension() != ".h5") continue;
    const std::string num = name.substr(6, name.size() - 9);
    if (num.empty() || num.size() > 18 || !std::all_of(num.begin(), num.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    if (std::stoll(num) >= first) doomed.push_back(it->path());
  }
  for (const auto& p : doomed) {
    std::error_code ec2;
    fs::remove(p, ec2);
    if (ec2) throw OutputError(fmt::format("{}: cannot remove a frame written after the checkpoint: {}", p.string(),
                                           ec2.message()));
  }
}

}  // namespace sph
