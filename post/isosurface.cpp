#include "isosurface.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <vtkContourFilter.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLPolyDataWriter.h>

#include "analysis/free_surface.hpp"
#include "io/frame_list.hpp"
#include "io/output_target.hpp"
#include "kernel/cubic_spline.hpp"
#include "params/input_error.hpp"
#include "pvd_writer.hpp"

namespace sph::post {

namespace fs = std::filesystem;

namespace {

// C at the grid points: each particle adds vol * W to the points within 2h of it.
template <int D>
void scatter_fraction(const sph::FluidCloud& c, const double* lo, const int* n, double s, double* C) {
  const CubicSpline<D> W(c.h);
  const double R = 2.0 * c.h;
  const int reach = static_cast<int>(std::ceil(R / s));
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double* xi = &c.x[i * D];
    int mid[3] = {0, 0, 0};
    for (int d = 0; d < D; ++d) mid[d] = static_cast<int>(std::lround((xi[d] - lo[d]) / s));
    const int zlo = D == 3 ? std::max(mid[2] - reach, 0) : 0, zhi = D == 3 ? std::min(mid[2] + reach, n[2] - 1) : 0;
    for (int k = zlo; k <= zhi; ++k)
      for (int j = std::max(mid[1] - reach, 0); j <= std::min(mid[1] + reach, n[1] - 1); ++j)
        for (int a = std::max(mid[0] - reach, 0); a <= std::min(mid[0] + reach, n[0] - 1); ++a) {
          const double dx = lo[0] + a * s - xi[0], dy = lo[1] + j * s - xi[1];
          const double dz = D == 3 ? lo[2] + k * s - xi[2] : 0.0;
          const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
          if (r < R) C[(std::size_t(k) * n[1] + j) * n[0] + a] += c.vol[i] * W.W(r);
        }
  }
}

void write_vtp(vtkPolyData* surface, const std::string& path) {
  // encoded into memory, then written by write_text_file (path.tmp never a followed symlink,
  // a link at path replaced): VTK opening the file itself wrote through a planted link
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(surface);
  w->WriteToOutputStringOn();
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToZLib();
  if (w->Write() != 1 || w->GetErrorCode() != 0)
    throw InputError(fmt::format("{}: VTK could not encode the VTP file", path));
  write_text_file(path, w->GetOutputString());
}

}  // namespace

vtkSmartPointer<vtkPolyData> free_surface_mesh(const sph::Frame& f, double spacing, double max_points) {
  const sph::FluidCloud c = sph::fluid_cloud(f);  // refuses a frame without x, kind, rho, mass
  const int D = f.dim;
  const double s = spacing > 0 ? spacing : 0.5 * c.dx;
  auto out = vtkSmartPointer<vtkPolyData>::New();
  if (c.size() == 0) return out;  // no fluid: an empty surface
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (int d = 0; d < D; ++d) {
    lo[d] = hi[d] = c.x[d];
    for (std::size_t i = 0; i < c.size(); ++i) {
      lo[d] = std::min(lo[d], c.x[i * D + d]);
      hi[d] = std::max(hi[d], c.x[i * D + d]);
    }
    lo[d] -= 2.0 * c.h + 2.0 * s;  // beyond the kernel's reach: C = 0 on the border
    hi[d] += 2.0 * c.h + 2.0 * s;
  }
  int n[3] = {1, 1, 1};
  double points = 1;
  for (int d = 0; d < D; ++d) {
    n[d] = static_cast<int>(std::ceil((hi[d] - lo[d]) / s)) + 1;
    points *= n[d];
  }
  if (points > max_points)
    throw InputError(fmt::format("{}: the isosurface grid would have {:.3g} points at spacing {:g} m (at most {:.3g}); "
                                 "give a larger --spacing", f.path.empty() ? "frame" : f.path, points, s, max_points));
  vtkNew<vtkImageData> img;
  img->SetDimensions(n[0], n[1], n[2]);
  img->SetOrigin(lo[0], lo[1], lo[2]);
  img->SetSpacing(s, s, s);
  vtkNew<vtkDoubleArray> C;
  C->SetName("fluid_fraction");
  C->SetNumberOfTuples(static_cast<vtkIdType>(points));
  C->Fill(0.0);
  if (D == 2)
    scatter_fraction<2>(c, lo, n, s, C->GetPointer(0));
  else
    scatter_fraction<3>(c, lo, n, s, C->GetPointer(0));
  img->GetPointData()->SetScalars(C);
  vtkNew<vtkContourFilter> contour;
  contour->SetInputData(img);
  contour->SetValue(0, 0.5);
  contour->ComputeScalarsOff();
  contour->ComputeNormalsOn();
  contour->Update();
  out->ShallowCopy(contour->GetOutput());
  return out;
}

void export_isosurface(const std::string& run_dir, const std::string& out_dir, double spacing) {
  const auto frames = sph::list_frames(run_dir);
  std::vector<std::pair<double, std::string>> series;
  std::string prev;
  double prev_t = 0;
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const sph::Frame f = sph::read_frame(frames[k]);
    sph::check_frame_order(frames[k], f.time, prev, prev_t);
    prev = frames[k];
    prev_t = f.time;
    const std::string name = fs::path(frames[k]).stem().string() + ".vtp";
    const auto surface = free_surface_mesh(f, spacing);  // a bad frame stops here, before anything is written
    fs::create_directories(out_dir);
    write_vtp(surface, (fs::path(out_dir) / name).string());
    series.emplace_back(f.time, name);
    const auto now = std::chrono::steady_clock::now();
    if (now - last >= std::chrono::seconds(3) && k + 1 < frames.size()) {
      std::cerr << fmt::format("sphpost isosurface: {}/{} frames ({:.0f} s)\n", k + 1, frames.size(),
                               std::chrono::duration<double>(now - start).count());
      last = now;
    }
  }
  write_pvd(series, (fs::path(out_dir) / "series.pvd").string());
}

}  // namespace sph::post
