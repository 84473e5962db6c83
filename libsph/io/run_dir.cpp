#include "io/run_dir.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "io/output_error.hpp"
#include "params/name_rule.hpp"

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

std::string series_line(const std::vector<std::string>& files) {
  std::string s = "series:";
  for (const auto& f : files) s += " " + f;
  return s;
}

std::vector<std::string> series_in_log(const std::string& run_dir) {
  std::ifstream in(fs::path(run_dir) / "run.log");
  std::vector<std::string> files;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("series:", 0) != 0) continue;
    files.clear();
    for (std::size_t a = 7; a < line.size();) {
      const std::size_t b = std::min(line.find(' ', a), line.size());
      if (b > a) files.push_back(line.substr(a, b - a));
      a = b + 1;
    }
  }
  return files;
}

std::string series_file_problem(const std::string& file) {
  if (file == "energy.csv" || file == "bodies.csv") return "";
  const std::string dir = "monitors/", ext = ".csv";
  if (file.rfind(dir, 0) != 0 || file.size() <= dir.size() + ext.size() ||
      file.compare(file.size() - ext.size(), ext.size(), ext) != 0)
    return "not energy.csv, bodies.csv or monitors/NAME.csv";
  const std::string name = file.substr(dir.size(), file.size() - dir.size() - ext.size());
  const std::string why = name_problem(name);
  return why.empty() ? "" : fmt::format("the monitor name is not a valid name ({})", why);
}

}  // namespace sph
