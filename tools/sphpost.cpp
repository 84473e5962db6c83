// sphpost: analyses and ParaView output from sphrun's frames.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "analysis/block_motion.hpp"
#include "analysis/force_spectrum.hpp"
#include "analysis/free_surface.hpp"
#include "analysis/solitary_wave.hpp"
#include "analysis/surge_front.hpp"
#include "analysis/wave_tracking.hpp"
#include "io/csv_check.hpp"
#include "io/frame.hpp"
#include "io/frame_list.hpp"
#include "io/output_error.hpp"
#include "io/output_target.hpp"
#include "io/run_check.hpp"
#include "io/run_dir.hpp"
#include "params/input_error.hpp"
#ifdef SPH_HAVE_VTK
#include "frame_series.hpp"
#include "isosurface.hpp"
#endif

namespace {

// One frame as CSV: id, kind, then the columns of the fields the frame holds.
int frame_csv(const std::string& in, const std::string& out) {
  const sph::Frame f = sph::read_frame(in);
  std::ostringstream o;
  const int D = f.dim;
  const char* ax[] = {"x", "y", "z"};
  std::string header = "id,kind";
  if (f.has("tag")) header += ",tag";
  for (int d = 0; d < D; ++d) header += fmt::format(",{}", ax[d]);
  if (f.has("v"))
    for (int d = 0; d < D; ++d) header += fmt::format(",v{}", ax[d]);
  for (const char* q : {"rho", "p", "mass"})
    if (f.has(q)) header += fmt::format(",{}", q);
  o << header << '\n';
  for (std::size_t i = 0; i < f.size(); ++i) {
    o << f.id[i] << ',' << int(f.kind[i]);
    if (f.has("tag")) o << ',' << f.tag[i];
    for (int d = 0; d < D; ++d) o << ',' << f.x[i * D + d];
    if (f.has("v"))
      for (int d = 0; d < D; ++d) o << ',' << f.v[i * D + d];
    if (f.has("rho")) o << ',' << f.rho[i];
    if (f.has("p")) o << ',' << f.p[i];
    if (f.has("mass")) o << ',' << f.m[i];
    o << '\n';
  }
  sph::write_text_file(out, o.str());
  return 0;
}

// The frames of a run in order, each read (and so checked) and after the one before in time.
template <class Fn>
void for_each_frame(const std::string& run_dir, Fn&& fn) {
  std::string prev;
  double prev_t = 0;
  for (const auto& path : sph::list_frames(run_dir)) {
    const sph::Frame f = sph::read_frame(path);
    sph::check_frame_order(path, f.time, prev, prev_t);
    prev = path;
    prev_t = f.time;
    fn(f);
  }
}

// Surge front per frame: time, T = t sqrt(2g/a), Z = front/a.
int front_csv(const std::string& run_dir, const std::string& out, double a, double layer, double g) {
  std::vector<std::string> rows;
  for_each_frame(run_dir, [&](const sph::Frame& f) {
    const double xf = sph::surge_front(f, layer);
    rows.push_back(fmt::format("{:.6f},{:.6f},{:.6f},{:.6f}", f.time, f.time * std::sqrt(2 * g / a), xf / a, xf));
  });
  std::ostringstream o;
  o << "time_s,T,Z,front_m\n";
  for (const auto& r : rows) o << r << "\n";
  sph::write_text_file(out, o.str());
  return 0;
}

// Free-surface elevation along x of one frame (2D; in 3D along the line y = y0).
int surface_csv(const std::string& frame, const std::string& out, double x0, double x1, double step, double y0) {
  const sph::Frame f = sph::read_frame(frame);
  sph::FreeSurface fs(f);
  std::ostringstream o;
  o << "x_m,eta_m\n";
  for (double x = x0; x <= x1 + 1e-12; x += step) {
    const double xh[2] = {x, y0};
    const double e = fs.eta(xh);
    if (std::isfinite(e)) o << fmt::format("{:.5f},{:.6f}\n", x, e);
  }
  sph::write_text_file(out, o.str());
  return 0;
}

// Crest position and amplitude per frame, with the window summary (A, celerity).
int wave_csv(const std::string& run_dir, const std::string& out, double d, double x0, double x1, double w0,
             double w1, double g, const std::string& summary, double y0) {
  std::vector<sph::CrestSample> s;
  double level = std::nan("");  // still-water level measured at t = 0 (before the wave)
  for_each_frame(run_dir, [&](const sph::Frame& f) {
    if (f.time < 0) return;
    if (!std::isfinite(level)) level = sph::still_level(f, x0, x1, f.dx, y0);
    s.push_back(sph::find_crest(f, level, x0, x1, 0.25 * f.dx, y0));
  });
  const sph::WaveSummary w = sph::summarize_wave(s, w0, w1, 0.05 * d);
  std::ostringstream o;
  o << "time_s,crest_x_m,A_m,A_over_d\n";  // A above the still level measured at t = 0
  for (const auto& c : w.samples) o << fmt::format("{:.5f},{:.5f},{:.6f},{:.5f}\n", c.time, c.x, c.A, c.A / d);
  sph::write_text_file(out, o.str());
  const double c10 = sph::solitary::celerity(w.A, d, g);
  if (!summary.empty()) {
    std::ostringstream sm;
    sm << "A_m,A_over_d,A_std_m,frames,celerity_m_s,celerity_eq10_m_s,still_level_m,A_above_nominal_d_over_d\n";
    sm << fmt::format("{:.5f},{:.4f},{:.5f},{},{:.4f},{:.4f},{:.5f},{:.4f}\n", w.A, w.A / d, w.A_std,
                      w.frames_in_window, w.celerity, c10, level, (w.A + level - d) / d);
    sph::write_text_file(summary, sm.str());
  }
  std::cout << fmt::format("A = {:.4f} m above the still level {:.4f} m measured at t = 0 (A/d = {:.3f}; above the "
                           "nominal d = {:g} m: {:.3f}), std {:.4f} m over {} frames with the crest in [{:g}, {:g}] m; "
                           "celerity {:.3f} m/s, eq. (10) gives {:.3f} m/s ({:+.1f} %)\n",
                           w.A, level, w.A / d, d, (w.A + level - d) / d, w.A_std, w.frames_in_window, w0, w1,
                           w.celerity, c10, 100 * (w.celerity / c10 - 1));
  return w.frames_in_window > 0 ? 0 : 5;
}

// Block motion against eq. (11), for Fig. 2.
int block_csv(const std::string& run_dir, const std::string& out, const std::string& name, double d, double g,
              double mass, double width, double L, double rho) {
  const std::string bodies = (std::filesystem::path(run_dir) / "bodies.csv").string();
  if (std::filesystem::exists(bodies)) sph::check_series_csv(bodies);
  const auto s = sph::read_block_motion(bodies, name, 0.0);
  const double mpw = mass / width;
  std::ostringstream o;
  o << "time_s,Z_m,V_m_s,Z_over_d,V_over_sqrt_gd,eq11_V_over_sqrt_gd\n";
  const double sg = std::sqrt(g * d);
  for (std::size_t k = 0; k < s.size(); k += 1) {
    const auto& b = s[k];
    o << fmt::format("{:.6f},{:.6f},{:.6f},{:.5f},{:.5f},{:.5f}\n", b.time, b.Z, b.V, b.Z / d, b.V / sg,
                     sph::solitary::sinking_velocity(b.Z / d, mpw, rho, L));
  }
  sph::write_text_file(out, o.str());
  const auto moving = std::count_if(s.begin(), s.end(), [](const sph::BlockSample& b) { return !b.stopped; });
  std::cout << fmt::format("block: RMS of V/sqrt(gd) - eq. (11) = {:.4f} over 0.05 < Z/d < 1 while it moves ({} of {} "
                           "samples); peak V = {:.3f} m/s\n", sph::block_rms_deviation(s, d, g, mpw, rho, L), moving,
                           s.size(),
                           [&] { double m = 0; for (const auto& b : s) m = std::max(m, b.V); return m; }());
  return 0;
}

// The amplitude spectrum of one column of a monitor CSV (analysis/force_spectrum.hpp), as CSV
// (freq_Hz, amplitude), and on stdout the energy above f_cut and the raw / w-averaged peak ratio.
int spectrum_csv(const std::string& in, const std::string& out, const std::string& column, double t0, double t1,
                 double f_cut, double w) {
  sph::check_series_csv(in);
  std::ifstream f(in);
  std::string line;
  std::getline(f, line);
  std::vector<std::string> cols;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) cols.push_back(line);
  const auto it = std::find(cols.begin(), cols.end(), column);
  if (it == cols.end() || it == cols.begin()) {
    std::string allowed;
    for (std::size_t k = 1; k < cols.size(); ++k) allowed += (k > 1 ? ", " : "") + cols[k];
    throw sph::InputError(fmt::format("{}: no column '{}'; allowed: {}", in, column, allowed));
  }
  const std::size_t c = static_cast<std::size_t>(it - cols.begin());
  std::vector<double> t, v;
  while (std::getline(f, line)) {
    std::vector<std::string> cells;
    for (std::stringstream ss(line); std::getline(ss, line, ',');) cells.push_back(line);
    const double ti = std::stod(cells.at(0)), vi = std::stod(cells.at(c));
    if (ti < t0 || ti > t1 || !std::isfinite(vi)) continue;
    t.push_back(ti);
    v.push_back(vi);
  }
  if (t.size() < 8)
    throw sph::InputError(fmt::format("{}: {} samples of '{}' in [{:g}, {:g}] s; allowed: 8 or more", in, t.size(),
                                      column, t0, t1));
  const sph::Spectrum s = sph::force_spectrum(t, v);
  std::ostringstream o;
  o << "freq_Hz,amplitude\n";
  for (std::size_t k = 0; k < s.amplitude.size(); ++k) o << fmt::format("{:.6g},{:.6e}\n", k * s.df, s.amplitude[k]);
  sph::write_text_file(out, o.str());
  double raw = -1e300, avg = -1e300;  // the peak of the samples and of their centred w-average
  double sum = 0;  // of v[lo, end): the window slides, each sample added and removed once
  for (std::size_t i = 0, lo = 0, end = 0; i < t.size(); ++i) {
    raw = std::max(raw, v[i]);
    for (; end < t.size() && t[end] <= t[i] + w / 2; ++end) sum += v[end];
    for (; t[lo] < t[i] - w / 2; ++lo) sum -= v[lo];
    avg = std::max(avg, sum / static_cast<double>(end - lo));
  }
  std::cout << fmt::format("spectrum: {} samples resampled at dt = {:.3g} s, df = {:.3g} Hz; energy above {:g} Hz: "
                           "{:.1f} %; peak raw {:.4g}, of the {:g} s average {:.4g} (ratio {:.2f})\n",
                           s.samples, s.dt, s.df, f_cut, 100 * s.energy_above(f_cut), raw, w, avg, raw / avg);
  return 0;
}

// The monitor CSVs of a run (RUN/monitors/*.csv): rows, time range and columns of each.
int list_monitors(const std::string& run_dir) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(run_dir) / "monitors";
  if (!fs::is_directory(dir)) throw sph::InputError(fmt::format("{}: no monitors/ folder (the case has no [[monitor]])",
                                                                run_dir));
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".csv") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<sph::CsvSummary> sums;
  for (const auto& f : files) sums.push_back(sph::check_series_csv(f.string()));  // all checked before any is listed
  std::cout << fmt::format("{:<24} {:>8} {:>11} {:>11}  {}\n", "monitor", "rows", "t_first_s", "t_last_s", "columns");
  for (std::size_t k = 0; k < files.size(); ++k) {
    const auto& c = sums[k];
    auto t = [&](double v) { return c.rows ? fmt::format("{:.6f}", v) : std::string("-"); };
    std::cout << fmt::format("{:<24} {:>8} {:>11} {:>11}  {}\n", files[k].stem().string(), c.rows, t(c.t_first),
                             t(c.t_last), c.header);
  }
  return 0;
}

// The whole output of a run (io/run_check.hpp): one line per part, then every problem found.
int check_run(const std::string& run_dir) {
  const sph::RunCheck rc = sph::check_run_dir(run_dir);
  for (const auto& l : rc.summary) std::cout << l << "\n";
  if (!rc.ok()) {
    for (const auto& p : rc.problems) std::cerr << "sphpost: error: " << p << "\n";
    std::cerr << fmt::format("sphpost check: {} is not complete: {} problem{}\n", run_dir, rc.problems.size(),
                             rc.problems.size() == 1 ? "" : "s");
    return 1;
  }
  std::cout << "sphpost check: " << run_dir << " is complete and consistent\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sphpost: analyses and ParaView output from sphrun's frames.\n"
               "A frame that is not valid HDF5, incomplete or with arrays of different lengths, frames out of time\n"
               "order, a CSV series with a cut-off last line or with time going back, or a frame without a field\n"
               "the subcommand needs (output.fields) are refused with the file named and exit status 1.",
               "sphpost"};
  app.require_subcommand(1);
  std::string in, out;
  auto* csv = app.add_subcommand("csv", "write one frame as CSV (one row per particle: id, kind, then the fields "
                                        "the frame holds)");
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
  std::string surf_frame;
  double sx0 = 0, sx1 = 3, sstep = 0.005, sy0 = 0;
  auto* surface = app.add_subcommand("surface", "free-surface elevation eta(x) of one frame, as CSV (x_m, eta_m); "
                                                "eta is where the kernel-interpolated fluid fraction falls to 0.5");
  surface->add_option("frame", surf_frame, "frame file (HDF5)")->required();
  surface->add_option("-o,--output", out, "CSV file to write")->required();
  surface->add_option("--x-min", sx0, "first x [m]")->capture_default_str();
  surface->add_option("--x-max", sx1, "last x [m]")->capture_default_str();
  surface->add_option("--step", sstep, "spacing of the x positions [m]")->capture_default_str()->check(CLI::PositiveNumber);
  surface->add_option("--y", sy0, "3D only: the line y = this [m]")->capture_default_str();

  std::string wave_run;
  double depth = 0.21, wx0 = 0.5, wx1 = 3.0, ww0 = 1.0, ww1 = 2.4;
  auto* wave = app.add_subcommand("wave", "solitary-wave crest per frame (time_s, crest_x_m, A_m, A_over_d) and the "
                                          "amplitude and celerity over a window of crest positions (Table 1, eq. 10)");
  wave->add_option("run_dir", wave_run, "sphrun output directory")->required();
  wave->add_option("-o,--output", out, "CSV file to write")->required();
  wave->add_option("--depth", depth, "still-water depth d [m]")->capture_default_str()->check(CLI::PositiveNumber);
  wave->add_option("--x-min", wx0, "search the crest from this x [m] (leave out the block region)")->capture_default_str();
  wave->add_option("--x-max", wx1, "search the crest up to this x [m]")->capture_default_str();
  wave->add_option("--window-min", ww0, "average A over frames whose crest lies beyond this x [m]")->capture_default_str();
  wave->add_option("--window-max", ww1, "... and before this x [m] (before the reflection)")->capture_default_str();
  wave->add_option("--g", gravity, "gravitational acceleration [m/s^2]")->capture_default_str();
  std::string wave_summary;
  wave->add_option("--summary", wave_summary, "also write A, A/d and the celerity (with eq. 10) to this CSV file");
  double wave_y = 0;
  wave->add_option("--y", wave_y, "3D only: track the crest along the line y = this [m] (e.g. the flume centreline)")
      ->capture_default_str();
  std::string block_run, block_name;
  double bmass = 38.2, bwidth = 0.4, blen = 0.3, brho = 1000;
  auto* block = app.add_subcommand("block", "falling-block penetration Z(t) and speed V(t) from RUN/bodies.csv, "
                                            "with eq. (11) (Fig. 2), as CSV");
  block->add_option("run_dir", block_run, "sphrun output directory")->required();
  block->add_option("-o,--output", out, "CSV file to write")->required();
  block->add_option("--body", block_name, "body tag (default: the only body)");
  block->add_option("--depth", depth, "still-water depth d [m]")->capture_default_str();
  block->add_option("--mass", bmass, "block mass M [kg]")->capture_default_str();
  block->add_option("--width", bwidth, "block (tank) width W [m]")->capture_default_str();
  block->add_option("--length", blen, "block length L [m]")->capture_default_str();
  block->add_option("--rho0", brho, "water density [kg/m^3]")->capture_default_str();
  block->add_option("--g", gravity, "gravitational acceleration [m/s^2]")->capture_default_str();
  std::string spec_in, spec_col;
  double spec_t0 = -1e300, spec_t1 = 1e300, spec_cut = 50.0, spec_w = 0.02;
  auto* spectrum = app.add_subcommand("spectrum", "amplitude spectrum of one column of a monitor CSV (e.g. a force "
                                                  "sampled every step), as CSV (freq_Hz, amplitude); prints the energy "
                                                  "above a cut frequency and the raw / averaged peak ratio");
  spectrum->add_option("csv", spec_in, "monitor CSV (RUN/monitors/NAME.csv)")->required();
  spectrum->add_option("-o,--output", out, "CSV file to write")->required();
  spectrum->add_option("--column", spec_col, "column name, e.g. Fx_N")->required();
  spectrum->add_option("--t0", spec_t0, "first time [s]");
  spectrum->add_option("--t1", spec_t1, "last time [s]");
  spectrum->add_option("--cut", spec_cut, "cut frequency [Hz] for the energy above it")->capture_default_str();
  spectrum->add_option("--average", spec_w, "width [s] of the centred moving average for the peak ratio")
      ->capture_default_str();
  std::string mon_run;
  auto* monitors = app.add_subcommand("monitors", "list the monitor CSVs of a run (RUN/monitors/NAME.csv, already "
                                                  "the export format): rows, first and last time, columns");
  monitors->add_option("run_dir", mon_run, "sphrun output directory")->required();
  std::string check_dir;
  auto* check = app.add_subcommand("check", "check the output of a run and report every gap: every frame readable, "
                                            "flagged complete, finite, with arrays of one length, later than the one "
                                            "before, none missing from the numbered sequence; the series run.log names "
                                            "(energy.csv, bodies.csv, monitors/NAME.csv) there, complete (no cut-off "
                                            "last line), with time never going back; exit 1 on any problem");
  check->add_option("run_dir", check_dir, "sphrun output directory")->required();
#ifdef SPH_HAVE_VTK
  std::string run_dir, vtk_dir;
  bool fluid_only = false;
  auto* vtk = app.add_subcommand(
      "vtk",
      "write every frame of a run as ParaView files: frame_NNNNNN.vtu (points with velocity, speed, "
      "density, pressure, id, kind, tag, those the frame holds) and series.pvd (open this one in ParaView)");
  vtk->add_option("run_dir", run_dir, "sphrun output directory (the one holding frames/frame_*.h5)")
      ->required();
  vtk->add_option("-o,--output", vtk_dir, "directory for the .vtu files and series.pvd (default: run_dir/vtk)");
  vtk->add_flag("--fluid-only", fluid_only, "write only fluid particles (leave out boundary and body particles)");
  std::string iso_run, iso_dir;
  double iso_spacing = 0;
  auto* iso = app.add_subcommand(
      "isosurface",
      "the free surface of every frame as a closed mesh: the kernel-interpolated fluid fraction (as in sphpost surface) "
      "on an image grid, contoured at 0.5; frame_NNNNNN.vtp and series.pvd (open this one in ParaView)");
  iso->add_option("run_dir", iso_run, "sphrun output directory (frames need x, kind, rho, mass)")->required();
  iso->add_option("-o,--output", iso_dir, "directory for the .vtp files and series.pvd (default: run_dir/isosurface)");
  iso->add_option("--spacing", iso_spacing, "grid spacing [m] (default: half the run's dx)")->check(CLI::PositiveNumber);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    // -o is never an input, a device or a file of another kind (io/output_target.hpp)
    auto run_inputs = [](const std::string& run) {
      std::vector<std::string> v = sph::run_outputs(run);
      v.push_back((std::filesystem::path(run) / "run.log").string());
      return v;
    };
    if (*csv) sph::check_output_file(out, sph::OutputKind::Csv, {in});
    if (*surface) sph::check_output_file(out, sph::OutputKind::Csv, {surf_frame});
    if (*front) sph::check_output_file(out, sph::OutputKind::Csv, run_inputs(front_run));
    if (*block) sph::check_output_file(out, sph::OutputKind::Csv, run_inputs(block_run));
    if (*spectrum) sph::check_output_file(out, sph::OutputKind::Csv, {spec_in});
    if (*wave) {
      sph::check_output_file(out, sph::OutputKind::Csv, run_inputs(wave_run));
      sph::check_output_file(wave_summary, sph::OutputKind::Csv, run_inputs(wave_run));
      if (!wave_summary.empty() && wave_summary == out)
        throw sph::OutputError(fmt::format("{}: given as both -o and --summary", out));
    }
    if (*csv) return frame_csv(in, out);
    if (*monitors) return list_monitors(mon_run);
    if (*spectrum) return spectrum_csv(spec_in, out, spec_col, spec_t0, spec_t1, spec_cut, spec_w);
    if (*check) return check_run(check_dir);
    if (*front) return front_csv(front_run, out, width, layer, gravity);
    if (*block) return block_csv(block_run, out, block_name, depth, gravity, bmass, bwidth, blen, brho);
    if (*surface) return surface_csv(surf_frame, out, sx0, sx1, sstep, sy0);
    if (*wave) return wave_csv(wave_run, out, depth, wx0, wx1, ww0, ww1, gravity, wave_summary, wave_y);
#ifdef SPH_HAVE_VTK
    if (*vtk) {
      if (vtk_dir.empty()) vtk_dir = (std::filesystem::path(run_dir) / "vtk").string();
      sph::check_output_folder(vtk_dir, run_inputs(run_dir));
      sph::post::export_vtk(run_dir, vtk_dir, fluid_only);
      std::cerr << fmt::format("sphpost: wrote {}\n", (std::filesystem::path(vtk_dir) / "series.pvd").string());
      return 0;
    }
    if (*iso) {
      if (iso_dir.empty()) iso_dir = (std::filesystem::path(iso_run) / "isosurface").string();
      sph::check_output_folder(iso_dir, run_inputs(iso_run));
      sph::post::export_isosurface(iso_run, iso_dir, iso_spacing);
      std::cerr << fmt::format("sphpost: wrote {}\n", (std::filesystem::path(iso_dir) / "series.pvd").string());
      return 0;
    }
#endif
  } catch (const sph::InputError& e) {
    std::cerr << "sphpost: error: " << e.what() << "\n";
    return 1;
  } catch (const sph::OutputError& e) {
    std::cerr << "sphpost: error: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {  // an output path that cannot be made or written
    std::cerr << fmt::format("sphpost: error: {}: {}\n", e.path1().string(), e.code().message());
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sphpost: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
