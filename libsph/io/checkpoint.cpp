#include "io/checkpoint.hpp"

#include <map>
#include <sstream>

#include "params/param_scope.hpp"
#include "io/run_dir.hpp"
#include "params/name_rule.hpp"

namespace sph {

namespace {
constexpr std::int64_t kFormat = 1;
}

void write_meta(h5::File& f, const CheckpointMeta& m) {
  const RunState& r = m.run;
  f.attr("/", "format", kFormat);
  f.attr("/", "run.phase", static_cast<std::int64_t>(r.phase));
  f.attr("/", "run.damp_t0", r.damp_t0);
  f.attr("/", "run.damp_next_check", r.damp_next_check);
  f.attr("/", "run.damp_equilibrium", static_cast<std::int64_t>(r.damp_equilibrium));
  f.attr("/", "run.alpha_normal", r.alpha_normal);
  f.attr("/", "run.next_out", r.next_out);
  f.attr("/", "run.frame_no", r.frame_no);
  f.attr("/", "run.damping_steps", r.damping_steps);
  f.attr("/", "run.main_start_steps", r.main_start_steps);
  f.attr("/", "run.damping_time", r.damping_time);
  f.attr("/", "run.damp_end_rms", r.damp_end_rms);
  f.attr("/", "run.damp_end_accel", r.damp_end_accel);
  f.attr("/", "run.removed", r.removed);
  f.attr("/", "run.removed_mass", r.removed_mass);
  f.attr("/", "run.added", r.added);
  f.attr("/", "run.added_mass", r.added_mass);
  f.attr("/", "mass0", m.mass0);
  f.attr("/", "case_id", m.case_id);
  f.attr("/", "parameters", m.parameters);
  f.group("/monitors");
  f.write("/monitors/name", m.monitor_names);
  f.write("/monitors/next", m.monitor_next);
  std::vector<std::string> files;
  std::vector<std::int64_t> bytes, lines;
  for (const auto& s : m.series) {
    files.push_back(s.file);
    bytes.push_back(static_cast<std::int64_t>(s.bytes));
    lines.push_back(static_cast<std::int64_t>(s.lines));
  }
  f.group("/series");
  f.write("/series/file", files);
  f.write("/series/bytes", bytes);
  f.write("/series/lines", lines);
  f.attr("/", "complete", std::int64_t{1});
}

CheckpointMeta read_meta(const h5::File& f) {
  if (!f.has_attr("/", "complete") || !f.has_attr("/", "run.phase"))
    throw InputError(fmt::format("{}: not a complete sphrun checkpoint", f.path()));
  if (f.attr_int("/", "format") != kFormat)
    throw InputError(fmt::format("{}: checkpoint format {}, this sphrun reads format {}", f.path(),
                                 f.attr_int("/", "format"), kFormat));
  CheckpointMeta m;
  RunState& r = m.run;
  const std::int64_t phase = f.attr_int("/", "run.phase");
  if (phase != 0 && phase != 1) throw InputError(fmt::format("{}: run.phase = {} (expected 0 or 1)", f.path(), phase));
  r.phase = static_cast<RunState::Phase>(phase);
  r.damp_t0 = f.attr_double("/", "run.damp_t0");
  r.damp_next_check = f.attr_double("/", "run.damp_next_check");
  r.damp_equilibrium = f.attr_int("/", "run.damp_equilibrium") != 0;
  r.alpha_normal = f.attr_double("/", "run.alpha_normal");
  r.next_out = f.attr_double("/", "run.next_out");
  r.frame_no = f.attr_int("/", "run.frame_no");
  r.damping_steps = f.attr_int("/", "run.damping_steps");
  r.main_start_steps = f.attr_int("/", "run.main_start_steps");
  r.damping_time = f.attr_double("/", "run.damping_time");
  r.damp_end_rms = f.attr_double("/", "run.damp_end_rms");
  r.damp_end_accel = f.attr_double("/", "run.damp_end_accel");
  r.removed = f.attr_int("/", "run.removed");
  r.removed_mass = f.attr_double("/", "run.removed_mass");
  if (f.has_attr("/", "run.added")) {  // (checkpoints before inflows had none)
    r.added = f.attr_int("/", "run.added");
    r.added_mass = f.attr_double("/", "run.added_mass");
  }
  m.mass0 = f.attr_double("/", "mass0");
  m.case_id = f.attr_string("/", "case_id");
  m.parameters = f.attr_string("/", "parameters");
  m.monitor_names = f.read_strings("/monitors/name");
  m.monitor_next = f.read_double("/monitors/next");
  const auto files = f.read_strings("/series/file");
  const auto bytes = f.read_int64("/series/bytes");
  const auto lines = f.read_int64("/series/lines");
  if (m.monitor_next.size() != m.monitor_names.size() || bytes.size() != files.size() || lines.size() != files.size())
    throw InputError(fmt::format("{}: inconsistent monitor or series arrays", f.path()));
  // names and marks are checked before a restart uses them: a tampered checkpoint must not cut
  // a file outside RUN (a series "../x.csv") or past its end
  for (const auto& name : m.monitor_names)
    if (const std::string why = name_problem(name); !why.empty())
      throw InputError(fmt::format("{}: monitor name '{}' is not a valid name ({}): not an sphrun checkpoint, or a "
                                   "changed one", f.path(), name, why));
  for (std::size_t k = 0; k < files.size(); ++k) {
    if (const std::string why = series_file_problem(files[k]); !why.empty())
      throw InputError(fmt::format("{}: series file '{}' is refused ({}): not an sphrun checkpoint, or a changed one",
                                   f.path(), files[k], why));
    if (bytes[k] < 0 || lines[k] < 0 || lines[k] > bytes[k])
      throw InputError(fmt::format("{}: series file '{}' has the mark {} bytes, {} lines: not an sphrun checkpoint, "
                                   "or a changed one", f.path(), files[k], bytes[k], lines[k]));
    m.series.push_back({files[k], static_cast<std::uint64_t>(bytes[k]), static_cast<std::uint64_t>(lines[k])});
  }
  return m;
}

std::string case_fingerprint(const std::string& source, const std::string& overrides) {
  std::uint64_t h = 1469598103934665603ull;
  for (const std::string* s : {&source, &overrides}) {
    for (unsigned char c : *s) {
      h ^= c;
      h *= 1099511628211ull;
    }
    h ^= 0xff;  // separator
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

std::string run_parameters(const CaseInput& in, const Schema& schema) {
  std::string out;
  for (const auto& s : schema.sections) {
    if (s.is_array) continue;
    const ParamSet& ps = in[s.name];
    for (const auto& p : s.params) out += fmt::format("{}.{} = {}\n", s.name, p.key, value_text(ps.get(p.key)));
  }
  return out;
}

std::string parameter_changes(const std::string& saved, const std::string& now, const Schema& schema) {
  auto parse = [](const std::string& t) {
    std::map<std::string, std::string> m;
    std::istringstream in(t);
    for (std::string line; std::getline(in, line);) {
      const auto eq = line.find(" = ");
      if (eq != std::string::npos) m[line.substr(0, eq)] = line.substr(eq + 3);
    }
    return m;
  };
  const auto a = parse(saved), b = parse(now);
  std::string out;
  for (const auto& [k, v] : b) {
    if (restart_may_change(schema, k)) continue;
    const auto it = a.find(k);
    const std::string then = it == a.end() ? "(none)" : it->second;
    if (then != v) out += fmt::format("{}{}: {} then, {} now", out.empty() ? "" : "; ", k, then, v);
  }
  return out;
}

}  // namespace sph
