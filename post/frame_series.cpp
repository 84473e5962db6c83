#include "frame_series.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <system_error>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "io/frame.hpp"
#include "io/frame_list.hpp"
#include "params/input_error.hpp"
#include "pvd_writer.hpp"
#include "vtu_writer.hpp"

namespace sph::post {

namespace fs = std::filesystem;

namespace {

sph::Frame fluid_part(const sph::Frame& f) {
  sph::Frame r;
  sph::copy_header(f, r);
  r.tag_names = f.tag_names;
  r.path = f.path;
  const std::size_t D = static_cast<std::size_t>(f.dim);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.kind[i] != 0) continue;
    r.x.insert(r.x.end(), f.x.begin() + i * D, f.x.begin() + (i + 1) * D);
    if (f.has("v")) r.v.insert(r.v.end(), f.v.begin() + i * D, f.v.begin() + (i + 1) * D);
    if (f.has("rho")) r.rho.push_back(f.rho[i]);
    if (f.has("p")) r.p.push_back(f.p[i]);
    if (f.has("mass")) r.m.push_back(f.m[i]);
    r.id.push_back(f.id[i]);
    r.kind.push_back(f.kind[i]);
    if (f.has("tag")) r.tag.push_back(f.tag[i]);
  }
  return r;
}

}  // namespace

void export_vtk(const std::string& run_dir, const std::string& out_dir, bool fluid_only) {
  const std::vector<std::string> frames = list_frames(run_dir);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir))
    throw InputError(fmt::format("{}: cannot create the output directory{}{}", out_dir, ec ? ": " : "",
                                 ec ? ec.message() : ""));

  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  auto last_report = start;
  bool reported = false;
  std::vector<std::pair<double, std::string>> series;
  series.reserve(frames.size());

  for (std::size_t k = 0; k < frames.size(); ++k) {
    const fs::path in(frames[k]);
    const std::string vtu_name = in.stem().string() + ".vtu";
    const fs::path vtu = fs::path(out_dir) / vtu_name;
    sph::Frame f;
    try {
      f = sph::read_frame(frames[k]);
    } catch (const InputError& e) {
      fs::remove(vtu, ec);  // never leave a stale .vtu beside a frame that is now bad
      fs::remove(vtu.string() + ".tmp", ec);
      throw InputError(fmt::format("{}\n  export stopped at frame {} of {}: frames before it are in {}, "
                                   "{} was not written",
                                   e.what(), k + 1, frames.size(), out_dir,
                                   (fs::path(out_dir) / "series.pvd").string()));
    }
    try {
      check_frame_order(frames[k], f.time, k ? frames[k - 1] : "", series.empty() ? 0.0 : series.back().first);
    } catch (const InputError&) {
      fs::remove(vtu, ec);
      throw;
    }
    write_vtu(fluid_only ? fluid_part(f) : f, vtu.string());
    series.emplace_back(f.time, vtu_name);

    const auto now = clock::now();
    if (now - last_report >= std::chrono::seconds(3) && k + 1 < frames.size()) {
      const double el = std::chrono::duration<double>(now - start).count();
      std::cerr << fmt::format("sphpost vtk: {}/{} frames ({:.0f} s, about {:.0f} s left)\n", k + 1, frames.size(),
                               el, el / double(k + 1) * double(frames.size() - k - 1));
      last_report = now;
      reported = true;
    }
  }
  write_pvd(series, (fs::path(out_dir) / "series.pvd").string());
  if (reported)
    std::cerr << fmt::format("sphpost vtk: {}/{} frames ({:.0f} s)\n", frames.size(), frames.size(),
                             std::chrono::duration<double>(clock::now() - start).count());
}

}  // namespace sph::post
