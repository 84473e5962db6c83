// sphpost: analyses and ParaView output from sphrun's frames.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "analysis/surge_front.hpp"
#include "io/frame.hpp"
#include "io/frame_list.hpp"
#include "params/input_error.hpp"
#ifdef SPH_HAVE_VTK
#include "frame_series.hpp"
#endif

namespace {

int frame_csv(const std::string& in, const std::string& out) {
  const sph::Frame f = sph::read_frame(in);
  std::ofstream o(out);
  const int D = f.dim;
  o << (D == 2 ? "id,kind,tag,x,y,vx,vy,rho,p\n" : "id,kind,tag,x,y,z,vx,vy,vz,rho,p\n");
  for (std::size_t i = 0; i < f.size(); ++i) {
    o << f.id[i] << ',' << int(f.kind[i]) << ',' << f.tag[i];
    for (int d = 0; d < D; ++d) o << ',' << f.x[i * D + d];
    for (int d = 0; d < D; ++d) o << ',' << f.v[i * D + d];
    o << ',' << f.rho[i] << ',' << f.p[i] << '\n';
  }
  return 0;
}

// Surge front per frame: time, T = t sqrt(2g/a), Z = front/a.
int front_csv(const std::string& run_dir, const std::string& out, double a, double layer, double g) {
  const auto frames = sph::list_frames(run_dir);
  std::vector<std::string> rows;
  for (const auto& path : frames) {
    const sph::Frame f = sph::read_frame(path);
    const double xf = sph::surge_front(f, layer);
    rows.push_back(fmt::format("{:.6f},{:.6f},{:.6f},{:.6f}", f.time, f.time * std::sqrt(2 * g / a), xf / a, xf));
  }
  std::ofstream o(out + ".tmp");
  o << "time_s,T,Z,front_m\n";
  for (const auto& r : rows) o << r << "\n";
  o.close();
  std::filesystem::rename(out + ".tmp", out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sphpost: analyses and ParaView output from sphrun's frames.", "sphpost"};
  app.require_subcommand(1);
  std::string in, out;
  auto* csv = app.add_subcommand("csv", "write one frame as CSV (one row per particle)");
  csv->add_option("frame", in, "frame file (HDF5) from sphrun")->required();
  csv->add_option("-o,--output", out, "CSV file to write")->required();
  std::string front_run;
  double width = 0.1, layer = 0.015, gravity = 9.8;
  auto* front = app.add_subcommand("front", "surge front of a dam break per frame, as CSV (time_s, T, Z, front_m)");
  front->add_option("run_dir", front_run, "sphrun output directory")->required();
  front->add_option("-o,--output", out, "CSV file to write")->required();
  front->add_option("--width", width, "initial column width a [m], for T = t sqrt(2g/a) and Z = front/a")
      ->capture_default_str()->check(CLI::PositiveNumber);
  front->add_option("--layer", layer, "height of the bottom layer whose particles define the front [m]")
      ->capture_default_str()->check(CLI::PositiveNumber);
  front->add_option("--g", gravity, "gravitational acceleration [m/s^2]")->capture_default_str()->check(CLI::PositiveNumber);
#ifdef SPH_HAVE_VTK
  std::string run_dir, vtk_dir;
  bool fluid_only = false;
  auto* vtk = app.add_subcommand(
      "vtk",
      "write every frame of a run as ParaView files: frame_NNNNNN.vtu (points with velocity, speed, "
      "density, pressure, id, kind, tag) and series.pvd (open this one in ParaView)");
  vtk->add_option("run_dir", run_dir, "sphrun output directory (the one holding frames/frame_*.h5)")
      ->required();
  vtk->add_option("-o,--output", vtk_dir, "directory for the .vtu files and series.pvd (default: run_dir/vtk)");
  vtk->add_flag("--fluid-only", fluid_only, "write only fluid particles (leave out boundary and body particles)");
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*csv) return frame_csv(in, out);
    if (*front) return front_csv(front_run, out, width, layer, gravity);
#ifdef SPH_HAVE_VTK
    if (*vtk) {
      if (vtk_dir.empty()) vtk_dir = (std::filesystem::path(run_dir) / "vtk").string();
      sph::post::export_vtk(run_dir, vtk_dir, fluid_only);
      std::cerr << fmt::format("sphpost: wrote {}\n", (std::filesystem::path(vtk_dir) / "series.pvd").string());
      return 0;
    }
#endif
  } catch (const sph::InputError& e) {
    std::cerr << "sphpost: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "sphpost: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
