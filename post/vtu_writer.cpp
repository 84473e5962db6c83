#include "vtu_writer.hpp"

#include <cmath>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "io/output_target.hpp"
#include "params/input_error.hpp"

namespace sph::post {

void write_vtu(const sph::Frame& f, const std::string& path) {
  const vtkIdType n = static_cast<vtkIdType>(f.size());
  const int D = f.dim;
  const bool hv = f.has("v"), hrho = f.has("rho"), hp = f.has("p"), htag = f.has("tag");
  if ((D != 2 && D != 3) || f.x.size() != std::size_t(n) * D || (hv && f.v.size() != std::size_t(n) * D) ||
      (hrho && f.rho.size() != std::size_t(n)) || (hp && f.p.size() != std::size_t(n)) ||
      f.id.size() != std::size_t(n) || f.kind.size() != std::size_t(n) || (htag && f.tag.size() != std::size_t(n)))
    throw InputError(fmt::format("{}: inconsistent frame (dim {} or array lengths differ), not written", path, D));

  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> vel, speed, rho, p;
  vel->SetName("velocity");
  vel->SetNumberOfComponents(3);
  vel->SetNumberOfTuples(hv ? n : 0);
  speed->SetName("speed");
  speed->SetNumberOfTuples(hv ? n : 0);
  rho->SetName("density");
  rho->SetNumberOfTuples(hrho ? n : 0);
  p->SetName("pressure");
  p->SetNumberOfTuples(hp ? n : 0);
  vtkNew<vtkTypeInt64Array> id;
  id->SetName("id");
  id->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> kind;
  kind->SetName("kind");
  kind->SetNumberOfTuples(n);
  vtkNew<vtkTypeInt32Array> tag;
  tag->SetName("tag");
  tag->SetNumberOfTuples(htag ? n : 0);

  // One VTK_VERTEX per particle: offsets 0..n, connectivity 0..n-1.
  vtkNew<vtkIdTypeArray> offsets, conn;
  offsets->SetNumberOfTuples(n + 1);
  conn->SetNumberOfTuples(n);
  offsets->SetValue(0, 0);

  for (vtkIdType i = 0; i < n; ++i) {
    double xi[3] = {0.0, 0.0, 0.0}, vi[3] = {0.0, 0.0, 0.0};
    for (int d = 0; d < D; ++d) {
      xi[d] = f.x[std::size_t(i) * D + d];
      if (hv) vi[d] = f.v[std::size_t(i) * D + d];
    }
    pts->SetPoint(i, xi);
    if (hv) {
      vel->SetTypedTuple(i, vi);
      speed->SetValue(i, std::sqrt(vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2]));
    }
    if (hrho) rho->SetValue(i, f.rho[i]);
    if (hp) p->SetValue(i, f.p[i]);
    id->SetValue(i, f.id[i]);
    kind->SetValue(i, f.kind[i]);
    if (htag) tag->SetValue(i, f.tag[i]);
    conn->SetValue(i, i);
    offsets->SetValue(i + 1, i + 1);
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, conn);

  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(pts);
  grid->SetCells(VTK_VERTEX, cells);
  vtkPointData* pd = grid->GetPointData();
  if (hv) {
    pd->AddArray(vel);
    pd->AddArray(speed);
    pd->SetActiveVectors("velocity");
  }
  if (hrho) pd->AddArray(rho);
  if (hp) pd->AddArray(p);
  pd->AddArray(id);
  pd->AddArray(kind);
  if (htag) pd->AddArray(tag);
  pd->SetActiveScalars(hrho ? "density" : "kind");
  // The part names, index = tag number, as field data: ParaView's Information panel lists them.
  vtkNew<vtkStringArray> names;
  names->SetName("tag_names");
  for (const auto& t : f.tag_names) names->InsertNextValue(t);
  grid->GetFieldData()->AddArray(names);

  {
    // Catch the common failure here, with a plain message instead of VTK's error log.
    const std::filesystem::path parent = std::filesystem::absolute(std::filesystem::path(path)).parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(parent, ec))
      throw InputError(fmt::format("{}: cannot write the VTU file: directory {} does not exist", path, parent.string()));
  }
  // VTK writes into memory, not to a file it opens itself (it follows a symlink planted at its
  // file name); write_text_file then writes path.tmp without following a link (a link there is
  // refused) and renames it over path (a link there is replaced, its target untouched).
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetInputData(grid);
  w->WriteToOutputStringOn();
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();  // raw binary, not base64
  w->SetCompressorTypeToZLib();
  w->SetHeaderTypeToUInt64();  // no 4 GiB limit per array
  if (w->Write() != 1 || w->GetErrorCode() != 0)
    throw InputError(fmt::format("{}: VTK could not encode the VTU file", path));
  write_text_file(path, w->GetOutputString());
}

}  // namespace sph::post
