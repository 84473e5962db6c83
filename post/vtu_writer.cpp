#include "vtu_writer.hpp"

#include <cmath>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "params/input_error.hpp"

namespace sph::post {

void write_vtu(const sph::Frame& f, const std::string& path) {
  const vtkIdType n = static_cast<vtkIdType>(f.size());
  const int D = f.dim;
  if ((D != 2 && D != 3) || f.x.size() != std::size_t(n) * D || f.v.size() != std::size_t(n) * D ||
      f.p.size() != std::size_t(n) || f.id.size() != std::size_t(n) || f.kind.size() != std::size_t(n) ||
      f.tag.size() != std::size_t(n))
    throw InputError(fmt::format("{}: inconsistent frame (dim {} or array lengths differ), not written", path, D));

  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> vel, speed, rho, p;
  vel->SetName("velocity");
  vel->SetNumberOfComponents(3);
  vel->SetNumberOfTuples(n);
  speed->SetName("speed");
  speed->SetNumberOfTuples(n);
  rho->SetName("density");
  rho->SetNumberOfTuples(n);
  p->SetName("pressure");
  p->SetNumberOfTuples(n);
  vtkNew<vtkTypeInt64Array> id;
  id->SetName("id");
  id->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> kind;
  kind->SetName("kind");
  kind->SetNumberOfTuples(n);
  vtkNew<vtkTypeInt32Array> tag;
  tag->SetName("tag");
  tag->SetNumberOfTuples(n);

  // One VTK_VERTEX per particle: offsets 0..n, connectivity 0..n-1.
  vtkNew<vtkIdTypeArray> offsets, conn;
  offsets->SetNumberOfTuples(n + 1);
  conn->SetNumberOfTuples(n);
  offsets->SetValue(0, 0);

  for (vtkIdType i = 0; i < n; ++i) {
    double xi[3] = {0.0, 0.0, 0.0}, vi[3] = {0.0, 0.0, 0.0};
    for (int d = 0; d < D; ++d) {
      xi[d] = f.x[std::size_t(i) * D + d];
      vi[d] = f.v[std::size_t(i) * D + d];
    }
    pts->SetPoint(i, xi);
    vel->SetTypedTuple(i, vi);
    speed->SetValue(i, std::sqrt(vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2]));
    rho->SetValue(i, f.rho[i]);
    p->SetValue(i, f.p[i]);
    id->SetValue(i, f.id[i]);
    kind->SetValue(i, f.kind[i]);
    tag->SetValue(i, f.tag[i]);
    conn->SetValue(i, i);
    offsets->SetValue(i + 1, i + 1);
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, conn);

  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(pts);
  grid->SetCells(VTK_VERTEX, cells);
  vtkPointData* pd = grid->GetPointData();
  pd->AddArray(vel);
  pd->AddArray(speed);
  pd->AddArray(rho);
  pd->AddArray(p);
  pd->AddArray(id);
  pd->AddArray(kind);
  pd->AddArray(tag);
  pd->SetActiveVectors("velocity");
  pd->SetActiveScalars("density");

  const std::string tmp = path + ".tmp";
  {
    // Catch the common failure here, with a plain message instead of VTK's error log.
    const std::filesystem::path parent = std::filesystem::absolute(std::filesystem::path(path)).parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(parent, ec))
      throw InputError(fmt::format("{}: cannot write the VTU file: directory {} does not exist", path, parent.string()));
  }
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetInputData(grid);
  w->SetFileName(tmp.c_str());
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();  // raw binary, not base64
  w->SetCompressorTypeToZLib();
  w->SetHeaderTypeToUInt64();  // no 4 GiB limit per array
  const int ok = w->Write();
  std::error_code ec;
  if (ok != 1 || w->GetErrorCode() != 0) {
    std::filesystem::remove(tmp, ec);
    throw InputError(fmt::format("{}: cannot write the VTU file (directory missing, not writable, or disk full?)", path));
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(fmt::format("{}: cannot rename {} into place: {}", path, tmp, ec.message()));
  }
}

}  // namespace sph::post
