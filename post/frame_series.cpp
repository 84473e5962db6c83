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
#include "params/input_error.hpp"
#include "pvd_writer.hpp"
#include "vtu_writer.hpp"

namespace sph::post {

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

sph::Frame fluid_part(const sph::Frame& f) {
  sph::Frame r;
  r.dim = f.dim;
  r.time = f.time;
  r.step = f.step;
  r.tag_names = f.tag_names;
  const std::size_t D = static_cast<std::size_t>(f.dim);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.kind[i] != 0) continue;
    r.x.insert(r.x.end(), f.x.begin() + i * D, f.x.begin() + (i + 1) * D);
    r.v.insert(r.v.end(), f.v.begin() + i * D, f.v.begin() + (i + 1) * D);
    r.rho.push_back(f.rho[i]);
    r.p.push_back(f.p[i]);
    r.id.push_back(f.id[i]);
    r.kind.push_back(f.kind[i]);
    r.tag.push_back(f.tag[i]);
  }
  return r;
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
