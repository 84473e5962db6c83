#include "solver/output_budget.hpp"

#include <cmath>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "io/frame.hpp"

namespace sph {

namespace fs = std::filesystem;

std::string human_bytes(double b) {
  const char* unit[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int k = 0;
  while (b >= 1000 && k < 6) {
    b /= 1000;
    ++k;
  }
  return k == 0 ? fmt::format("{:.0f} B", b) : fmt::format("{:.3g} {}", b, unit[k]);
}

std::string OutputBudget::describe() const {
  return fmt::format("about {}: {:.0f} frames x {} (uncompressed, at most), {:.0f} checkpoints x {}, CSV series {}",
                     human_bytes(total()), frames, human_bytes(frame_bytes), checkpoints, human_bytes(checkpoint_bytes),
                     human_bytes(csv_bytes));
}

OutputBudget estimate_output(const CaseInput& in, const RunOptions& o, std::size_t n, int dim, std::size_t bodies,
                             double ckpt_bytes, const RunState* resume) {
  OutputBudget b;
  const bool fresh = !resume || resume->phase == RunState::Phase::Damping;
  const double next = fresh ? 0.0 : resume->next_out;
  const double t_left = fresh ? o.t_end : std::max(0.0, o.t_end - next);
  double frames = next <= o.t_end + 1e-12 ? std::floor((o.t_end - next) / o.out_interval + 1e-9) + 1 : 0;
  if (fresh && o.damping && o.damping_frames) frames += std::ceil(o.damp_max / o.out_interval);
  b.frames = frames;
  b.frame_bytes = frame_bytes(n, dim, o.fields);
  const bool periodic = o.checkpoint_steps > 0 || o.checkpoint_wall_s > 0;
  b.checkpoints = periodic ? in["checkpoint"].integer("keep") + 1 : 1;  // at least the one of a SIGINT/SIGTERM
  b.checkpoint_bytes = ckpt_bytes;
  // steps: dt at rest (the CFL limit) is the largest; the motion makes it smaller
  const double h = in["resolution"].real("h"), c = in["physics"].real("c");
  const double dt = in["time"].real("dt") > 0 ? in["time"].real("dt") : 0.8 * in["time"].real("cfl") * h / c;
  const double steps = t_left / dt;
  const double row = 14.0;  // bytes per number
  double csv = frames * (8 * row);                        // energy.csv
  csv += steps * static_cast<double>(bodies) * (3 * dim + 3) * row;  // bodies.csv
  for (const auto& m : in.list("monitor")) {
    const std::string type = m.str("type");
    const double iv = m.real("interval") > 0 ? m.real("interval") : (type == "force" ? 0.0 : o.out_interval);
    const double rows = iv > 0 ? t_left / iv : steps;
    csv += rows * (type == "gauge" ? 2 : dim + 1) * row;
  }
  b.csv_bytes = csv;
  return b;
}

double free_bytes(const std::string& dir, std::string* where) {
  fs::path p = fs::absolute(dir);
  std::error_code ec;
  while (!fs::exists(p, ec) && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
  if (where) *where = p.string();
  const fs::space_info s = fs::space(p, ec);
  return ec ? INFINITY : static_cast<double>(s.available);
}

double bytes_under(const std::vector<std::string>& paths) {
  double b = 0;
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) {
      b += static_cast<double>(fs::file_size(p, ec));
      continue;
    }
    if (!fs::is_directory(p, ec)) continue;
    for (fs::recursive_directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
      std::error_code ec2;
      if (it->is_regular_file(ec2)) b += static_cast<double>(it->file_size(ec2));
    }
  }
  return b;
}

}  // namespace sph
