// sphpostlib: VTU/PVD export of a run's frames, read back with VTK's own reader.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkStringArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVariant.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "frame_series.hpp"
#include "io/frame.hpp"
#include "params/input_error.hpp"
#include "pvd_writer.hpp"
#include "vtu_writer.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
#ifdef SPH_BINARY_DIR
  fs::path p = fs::path(SPH_BINARY_DIR) / "test_scratch" / "post" / name;
#else
  fs::path p = fs::temp_directory_path() / "sph_test_post" / name;
#endif
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream i(p, std::ios::binary);
  std::stringstream s;
  s << i.rdbuf();
  return s.str();
}

// 2D: two fluid particles, one fixed boundary, one body particle; ids beyond 32 bits.
sph::Frame frame2d(double t, double shift) {
  sph::Frame f;
  f.dim = 2;
  f.time = t;
  f.step = 100;
  f.x = {0.0 + shift, 1.0, 2.0, 3.0, 4.5, -1.0, 7.0, 8.0};
  f.v = {3.0, 4.0, -1.0, 0.0, 0.0, 0.0, 0.5, -0.5};
  f.rho = {1000.0, 1001.5, 999.0, 1002.25};
  f.p = {10.0, -2.5, 0.0, 12345.678};
  f.m = {0.1, 0.1, 0.1, 0.1};
  f.id = {0, 1, (std::int64_t{1} << 40) + 7, 42};
  f.kind = {0, 0, 1, 2};
  f.tag = {-1, -1, 0, 1};
  f.tag_names = {"walls", "box"};
  return f;
}

sph::Frame frame3d(double t) {
  sph::Frame f;
  f.dim = 3;
  f.time = t;
  f.step = 7;
  f.x = {0.1, 0.2, 0.3, 1.1, 1.2, 1.3, -2.0, -3.0, -4.0};
  f.v = {1.0, 2.0, 2.0, 0.0, 0.0, -3.0, 0.0, 0.0, 0.0};
  f.rho = {998.0, 1000.0, 1003.0};
  f.p = {1.0, 2.0, 3.0};
  f.m = {1e-3, 1e-3, 1e-3};
  f.id = {5, 6, 7};
  f.kind = {0, 2, 1};
  f.tag = {-1, 1, 0};
  f.tag_names = {"floor", "ball"};
  return f;
}

fs::path make_run(const std::string& name, const std::vector<sph::Frame>& frames) {
  const fs::path run = scratch(name) / "run";
  fs::create_directories(run / "frames");
  for (std::size_t k = 0; k < frames.size(); ++k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "frame_%06zu.h5", k);
    sph::write_frame((run / "frames" / buf).string(), frames[k]);
  }
  return run;
}

struct Grid {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  vtkUnstructuredGrid* g = nullptr;
  explicit Grid(const fs::path& p) {
    reader->SetFileName(p.string().c_str());
    reader->Update();
    g = reader->GetOutput();
  }
  vtkDataArray* array(const char* name) const {
    vtkDataArray* a = g->GetPointData()->GetArray(name);
    EXPECT_NE(a, nullptr) << "point-data array " << name << " missing";
    return a;
  }
};

// Checks every point and array of `g` against the particles of `f` (those with keep[i]).
void expect_matches(const Grid& grid, const sph::Frame& f, bool fluid_only) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (!fluid_only || f.kind[i] == 0) idx.push_back(i);
  vtkUnstructuredGrid* g = grid.g;
  ASSERT_NE(g, nullptr);
  ASSERT_EQ(g->GetNumberOfPoints(), vtkIdType(idx.size()));
  ASSERT_EQ(g->GetNumberOfCells(), vtkIdType(idx.size()));
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) EXPECT_EQ(g->GetCellType(c), VTK_VERTEX);

  vtkDataArray* vel = grid.array("velocity");
  vtkDataArray* speed = grid.array("speed");
  vtkDataArray* rho = grid.array("density");
  vtkDataArray* p = grid.array("pressure");
  vtkDataArray* id = grid.array("id");
  vtkDataArray* kind = grid.array("kind");
  vtkDataArray* tag = grid.array("tag");
  ASSERT_TRUE(vel && speed && rho && p && id && kind && tag);
  EXPECT_EQ(vel->GetNumberOfComponents(), 3);
  EXPECT_EQ(vel->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(rho->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(id->GetDataTypeSize(), 8);   // Int64
  EXPECT_TRUE(id->GetDataType() == VTK_LONG || id->GetDataType() == VTK_LONG_LONG ||
              id->GetDataType() == VTK_ID_TYPE);
  EXPECT_EQ(kind->GetDataType(), VTK_UNSIGNED_CHAR);  // UInt8
  EXPECT_EQ(tag->GetDataType(), VTK_INT);             // Int32
  EXPECT_EQ(tag->GetDataTypeSize(), 4);

  // the part names as field data, entry k = the name of tag k (issue 24)
  auto* names = vtkStringArray::SafeDownCast(g->GetFieldData()->GetAbstractArray("tag_names"));
  ASSERT_NE(names, nullptr) << "no field data tag_names";
  ASSERT_EQ(names->GetNumberOfValues(), vtkIdType(f.tag_names.size()));
  for (std::size_t t = 0; t < f.tag_names.size(); ++t) EXPECT_EQ(names->GetValue(vtkIdType(t)), f.tag_names[t]);

  const int D = f.dim;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const std::size_t i = idx[k];
    double x[3];
    g->GetPoint(vtkIdType(k), x);
    double v2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double xe = d < D ? f.x[i * D + d] : 0.0;
      const double ve = d < D ? f.v[i * D + d] : 0.0;
      EXPECT_EQ(x[d], xe) << "point " << k << " coordinate " << d;
      EXPECT_EQ(vel->GetComponent(vtkIdType(k), d), ve) << "velocity " << k << "," << d;
      v2 += ve * ve;
    }
    EXPECT_DOUBLE_EQ(speed->GetTuple1(vtkIdType(k)), std::sqrt(v2));
    EXPECT_EQ(rho->GetTuple1(vtkIdType(k)), f.rho[i]);
    EXPECT_EQ(p->GetTuple1(vtkIdType(k)), f.p[i]);
    EXPECT_EQ(id->GetVariantValue(vtkIdType(k)).ToTypeInt64(), f.id[i]);
    EXPECT_EQ(kind->GetVariantValue(vtkIdType(k)).ToInt(), int(f.kind[i]));
    EXPECT_EQ(tag->GetVariantValue(vtkIdType(k)).ToInt(), f.tag[i]);
  }
}

// (timestep, file) of each DataSet in a .pvd, in order.
std::vector<std::pair<double, std::string>> pvd_entries(const fs::path& p) {
  const std::string s = slurp(p);
  std::vector<std::pair<double, std::string>> r;
  const std::regex ds(R"re(<DataSet\s+timestep="([^"]*)"[^>]*\sfile="([^"]*)"\s*/>)re");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), ds); it != std::sregex_iterator(); ++it)
    r.emplace_back(std::stod((*it)[1].str()), (*it)[2].str());
  return r;
}

bool has_tmp_files(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".tmp") return true;
  return false;
}

}  // namespace

TEST(VtkExport, TwoDimensionalSeriesReadsBackWithVtk) {
  const std::vector<sph::Frame> frames = {frame2d(0.0, 0.0), frame2d(0.125, 0.5)};
  const fs::path run = make_run("2d", frames);
  const fs::path out = run / "vtk";
  sph::post::export_vtk(run.string(), out.string(), false);

  for (int k = 0; k < 2; ++k) {
    const fs::path vtu = out / (k == 0 ? "frame_000000.vtu" : "frame_000001.vtu");
    ASSERT_TRUE(fs::exists(vtu)) << vtu;
    Grid g(vtu);
    expect_matches(g, frames[k], false);
    // Binary appended, zlib compressed (not ASCII, not base64).
    const std::string head = slurp(vtu).substr(0, 4000);
    EXPECT_NE(head.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    EXPECT_NE(head.find("<AppendedData encoding=\"raw\">"), std::string::npos);
    EXPECT_NE(head.find("format=\"appended\""), std::string::npos);
    EXPECT_EQ(head.find("format=\"ascii\""), std::string::npos);
  }
  const auto pvd = pvd_entries(out / "series.pvd");
  ASSERT_EQ(pvd.size(), 2u);
  EXPECT_EQ(pvd[0].first, 0.0);
  EXPECT_EQ(pvd[0].second, "frame_000000.vtu");
  EXPECT_EQ(pvd[1].first, 0.125);
  EXPECT_EQ(pvd[1].second, "frame_000001.vtu");
  EXPECT_NE(slurp(out / "series.pvd").find("type=\"Collection\""), std::string::npos);
  EXPECT_FALSE(has_tmp_files(run));
}

TEST(VtkExport, ThreeDimensionalAndFluidOnly) {
  const std::vector<sph::Frame> frames = {frame3d(0.0), frame3d(1.0 / 3.0)};
  const fs::path run = make_run("3d", frames);
  sph::post::export_vtk(run.string(), (run / "all").string(), false);
  sph::post::export_vtk(run.string(), (run / "fluid").string(), true);
  {
    Grid g(run / "all" / "frame_000001.vtu");
    expect_matches(g, frames[1], false);
  }
  {
    Grid g(run / "fluid" / "frame_000000.vtu");
    expect_matches(g, frames[0], true);
    EXPECT_EQ(g.g->GetNumberOfPoints(), 1);
  }
  const auto pvd = pvd_entries(run / "fluid" / "series.pvd");
  ASSERT_EQ(pvd.size(), 2u);
  EXPECT_EQ(pvd[1].first, 1.0 / 3.0);  // times are written so that they read back exactly
}

TEST(VtkExport, EmptyFluidSelectionStillWritesAValidFile) {
  sph::Frame f = frame2d(0.0, 0.0);
  f.kind = {1, 1, 1, 2};
  const fs::path run = make_run("nofluid", {f});
  sph::post::export_vtk(run.string(), (run / "vtk").string(), true);
  Grid g(run / "vtk" / "frame_000000.vtu");
  ASSERT_NE(g.g, nullptr);
  EXPECT_EQ(g.g->GetNumberOfPoints(), 0);
}

TEST(VtkExport, TruncatedFrameIsRefusedAndLeavesNoVtu) {
  const fs::path run = make_run("truncated", {frame2d(0.0, 0.0), frame2d(0.5, 1.0)});
  const fs::path out = run / "vtk";
  sph::post::export_vtk(run.string(), out.string(), false);  // a good export first: stale files to clean up
  ASSERT_TRUE(fs::exists(out / "frame_000001.vtu"));
  fs::remove(out / "series.pvd");

  const fs::path bad = run / "frames" / "frame_000001.h5";
  fs::resize_file(bad, fs::file_size(bad) / 2);
  try {
    sph::post::export_vtk(run.string(), out.string(), false);
    FAIL() << "export_vtk accepted a truncated frame";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame_000001.h5"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(out / "frame_000000.vtu"));
  EXPECT_FALSE(fs::exists(out / "frame_000001.vtu"));
  EXPECT_FALSE(fs::exists(out / "series.pvd"));
  EXPECT_FALSE(has_tmp_files(run));
}

TEST(VtkExport, InconsistentFrameIsRefused) {
  sph::Frame f = frame3d(0.0);
  f.p.pop_back();  // one pressure short: read_frame must notice
  const fs::path run = make_run("inconsistent", {f});
  const fs::path out = run / "vtk";
  EXPECT_THROW(sph::post::export_vtk(run.string(), out.string(), false), sph::InputError);
  EXPECT_FALSE(fs::exists(out / "frame_000000.vtu"));
}

TEST(FrameSeries, ListsFramesInOrderAndRefusesEmptyRuns) {
  const fs::path run = scratch("list") / "run";
  fs::create_directories(run / "frames");
  try {
    sph::post::list_frames(run.string());
    FAIL() << "no frames accepted";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find((run / "frames").string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(sph::post::list_frames((run / "missing").string()), sph::InputError);
  for (const char* n : {"frame_000010.h5", "frame_000002.h5", "frame_1000000.h5", "frame_000003.h5.tmp", "notes.txt"})
    std::ofstream(run / "frames" / n) << "x";
  const auto l = sph::post::list_frames(run.string());
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(fs::path(l[0]).filename(), "frame_000002.h5");
  EXPECT_EQ(fs::path(l[1]).filename(), "frame_000010.h5");
  EXPECT_EQ(fs::path(l[2]).filename(), "frame_1000000.h5");
}

TEST(PvdWriter, RelativeNamesAndEscaping) {
  const fs::path dir = scratch("pvd");
  sph::post::write_pvd({{0.0, "a.vtu"}, {2.5, (dir / "sub" / "b&c.vtu").string()}}, (dir / "s.pvd").string());
  const auto e = pvd_entries(dir / "s.pvd");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].second, "a.vtu");
  EXPECT_EQ(e[1].first, 2.5);
  EXPECT_EQ(e[1].second, "sub/b&amp;c.vtu");
  EXPECT_FALSE(fs::exists(dir / "s.pvd.tmp"));
}

TEST(VtuWriter, RefusesInconsistentFrameWithoutWriting) {
  const fs::path dir = scratch("vtu_bad");
  sph::Frame f = frame2d(0.0, 0.0);
  f.id.pop_back();
  EXPECT_THROW(sph::post::write_vtu(f, (dir / "x.vtu").string()), sph::InputError);
  EXPECT_FALSE(fs::exists(dir / "x.vtu"));
  EXPECT_THROW(sph::post::write_vtu(frame2d(0.0, 0.0), (dir / "no" / "such" / "x.vtu").string()), sph::InputError);
}
