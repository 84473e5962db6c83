#pragma once
// Force monitor: the fluid force of eq. (8) on a set of boundary groups (all components),
// sampled every step or at an interval and appended to RUN/monitors/NAME.csv (a CsvSeries:
// complete rows only, resumable after a restart).
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/vec.hpp"
#include "io/csv_series.hpp"
#include "params/input_error.hpp"
#include "symmetry/mirror_plane.hpp"

namespace sph {

// Indices of the tags that `pattern` names: an exact name, or a prefix followed by '*'.
inline std::vector<int> match_tags(const std::vector<std::string>& tags, const std::string& pattern) {
  std::vector<int> out;
  const bool prefix = !pattern.empty() && pattern.back() == '*';
  const std::string stem = prefix ? pattern.substr(0, pattern.size() - 1) : pattern;
  for (std::size_t t = 0; t < tags.size(); ++t)
    if (prefix ? tags[t].rfind(stem, 0) == 0 : tags[t] == stem) out.push_back(static_cast<int>(t));
  return out;
}

template <int D>
class ForceMonitor {
 public:
  // append: go on with an existing file (a restart), else create it.
  ForceMonitor(std::string name, const std::vector<std::string>& tags, const std::string& pattern, double interval,
               const std::string& path, bool append = false)
      : name_(std::move(name)), interval_(interval), ids_(match_tags(tags, pattern)) {
    if (ids_.empty()) {
      std::string all;
      for (const auto& t : tags) all += (all.empty() ? "" : ", ") + t;
      throw InputError(fmt::format("[[monitor]] '{}': tag '{}' matches no boundary group; groups: {}", name_,
                                   pattern, all));
    }
    out_ = CsvSeries(path, D == 2 ? "time_s,Fx_N_per_m,Fy_N_per_m" : "time_s,Fx_N,Fy_N,Fz_N", append);
  }
  // Record the force at time t if the interval has passed; under a symmetry plane m, the force
  // on the groups together with their mirror images (the whole of a part across the plane).
  void sample(double t, const std::vector<Vec<D>>& tag_force, const MirrorPlane<D>& m = {}) {
    if (t + 1e-12 < next_) return;
    next_ = t + interval_;
    Vec<D> f = Vec<D>::Zero();
    for (int i : ids_) f += tag_force[i];
    f = m.with_image(f);
    std::string row = fmt::format("{:.6f}", t);
    for (int d = 0; d < D; ++d) row += fmt::format(",{:.6e}", f[d]);
    out_.row(row);
  }
  const std::string& name() const { return name_; }
  std::size_t groups() const { return ids_.size(); }
  double next_sample() const { return next_; }
  void set_next_sample(double t) { next_ = t; }
  const CsvSeries& series() const { return out_; }

 private:
  std::string name_;
  double interval_, next_ = -1e300;
  std::vector<int> ids_;
  CsvSeries out_;
};

}  // namespace sph
