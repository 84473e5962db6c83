#include "io/run_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <tuple>

#include <fmt/format.h>

#include "io/csv_check.hpp"
#include "io/frame.hpp"
#include "io/frame_list.hpp"
#include "io/run_dir.hpp"
#include "params/input_error.hpp"

namespace sph {

namespace fs = std::filesystem;

namespace {

// N of frames/frame_N.h5, or none for another name.
std::optional<std::uint64_t> frame_number(const std::string& path) {
  const std::string name = fs::path(path).filename().string();
  const std::string num = name.substr(6, name.size() - 9);
  if (num.empty() || num.size() > 18 || !std::all_of(num.begin(), num.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  return std::stoull(num);
}

// The first non-finite value of a frame's arrays, as "x of particle id 12", or "".
std::string non_finite(const Frame& f) {
  const std::size_t n = f.size(), D = static_cast<std::size_t>(f.dim);
  auto id = [&](std::size_t i) { return i < f.id.size() ? f.id[i] : static_cast<std::int64_t>(i); };
  for (const auto& [name, a, per] : {std::tuple{"x", &f.x, D}, std::tuple{"v", &f.v, D}, std::tuple{"rho", &f.rho, 1ul},
                                     std::tuple{"p", &f.p, 1ul}, std::tuple{"mass", &f.m, 1ul}})
    for (std::size_t k = 0; k < a->size() && k < n * per; ++k)
      if (!std::isfinite((*a)[k])) return fmt::format("{} = {} of particle id {}", name, (*a)[k], id(k / per));
  return "";
}

// The frame count of the last "done: ... N frames" line of run.log (a run that ended), if any.
std::optional<std::uint64_t> frames_done(const fs::path& log) {
  std::ifstream in(log);
  std::optional<std::uint64_t> n;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("sphrun ", 0) == 0) n.reset();  // a restart: only its own end counts
    if (line.rfind("done: ", 0) != 0) continue;
    const auto end = line.find(" frames");
    const auto start = line.rfind(' ', end - 1);
    if (end == std::string::npos || start == std::string::npos) continue;
    try {
      n = std::stoull(line.substr(start + 1, end - start - 1));
    } catch (const std::exception&) {
    }
  }
  return n;
}

}  // namespace

RunCheck check_run_dir(const std::string& run_dir) {
  RunCheck rc;
  const fs::path dir(run_dir);
  std::error_code ec;
  const bool have_log = fs::is_regular_file(dir / "run.log", ec);
  if (!have_log) rc.problems.push_back(fmt::format("{}: missing (every sphrun output has one)", (dir / "run.log").string()));

  // frames: each one read, in order, numbered 0, 1, 2, ... without a gap
  std::vector<std::string> frames;
  try {
    frames = list_frames(run_dir);
  } catch (const InputError& e) {
    rc.problems.push_back(e.what());
  }
  std::size_t good = 0, from_zero = 0;
  double t0 = 0, t1 = 0, prev_t = 0;
  std::string fields, prev;
  std::uint64_t expect = 0;
  for (const auto& path : frames) {
    const auto num = frame_number(path);
    if (!num) {
      rc.problems.push_back(fmt::format("{}: not a numbered frame name (frame_NNNNNN.h5)", path));
      continue;
    }
    for (; expect < *num; ++expect)
      rc.problems.push_back(fmt::format("{}: missing: a gap in the numbered frames",
                                        (dir / "frames" / fmt::format("frame_{:06d}.h5", expect)).string()));
    expect = *num + 1;
    try {
      const Frame f = read_frame(path);
      check_frame_order(path, f.time, prev, prev_t);
      if (const std::string bad = non_finite(f); !bad.empty())
        throw InputError(fmt::format("{}: not a finite number: {}", path, bad));
      if (good++ == 0) t0 = f.time;
      t1 = f.time;
      if (f.time >= 0) ++from_zero;
      prev = path;
      prev_t = f.time;
      fields.clear();
      for (const auto& q : f.fields) fields += (fields.empty() ? "" : ",") + q;
    } catch (const InputError& e) {
      rc.problems.push_back(e.what());
    }
  }
  if (const auto done = have_log ? frames_done(dir / "run.log") : std::nullopt; done && expect < *done)
    rc.problems.push_back(fmt::format("{}: missing: run.log says the run wrote {} frames ({} to {}), the last one "
                                      "here is {}", (dir / "frames").string(), *done, fmt::format("frame_{:06d}.h5", 0),
                                      fmt::format("frame_{:06d}.h5", *done - 1),
                                      expect ? fmt::format("frame_{:06d}.h5", expect - 1) : std::string("none")));
  rc.summary.push_back(fmt::format("frames: {} from t = {:.6f} to {:.6f} s (fields {})", good, t0, t1, fields));

  // series: those run.log names (energy.csv at least), and every CSV that is there
  std::vector<std::string> named = have_log ? series_in_log(run_dir) : std::vector<std::string>{};
  if (have_log && named.empty()) named.push_back("energy.csv");  // a run.log from before the series line
  for (const auto& n : named)
    if (!fs::exists(dir / n, ec))
      rc.problems.push_back(fmt::format("{}: missing, but run.log names it as a series of this run",
                                        (dir / n).string()));
  std::vector<fs::path> csvs, mons;
  for (const char* n : {"energy.csv", "bodies.csv"})
    if (fs::exists(dir / n, ec)) csvs.push_back(dir / n);
  if (fs::is_directory(dir / "monitors", ec))
    for (fs::directory_iterator it(dir / "monitors", ec), end; !ec && it != end; it.increment(ec))
      if (it->path().extension() == ".csv") mons.push_back(it->path());
  std::sort(mons.begin(), mons.end());
  csvs.insert(csvs.end(), mons.begin(), mons.end());
  for (const auto& p : csvs) {
    try {
      const CsvSummary c = check_series_csv(p.string());
      rc.summary.push_back(fmt::format("{}: {} rows, t = {:.6f} to {:.6f} s", fs::relative(p, dir).generic_string(),
                                       c.rows, c.t_first, c.t_last));
      if (p.filename() == "energy.csv" && p.parent_path() == dir && c.rows < from_zero)
        rc.problems.push_back(fmt::format("{}: {} rows, but {} frames from t = 0 (one row each): rows are missing",
                                          p.string(), c.rows, from_zero));
    } catch (const InputError& e) {
      rc.problems.push_back(e.what());
    }
  }
  return rc;
}

}  // namespace sph
