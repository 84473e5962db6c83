// sphrun's XDMF index (RUN/frames/series.xdmf, issue 24): parsed as XML with VTK's parser, every
// dataset it references exists in the frame files with the dimensions and number type it states,
// the cells' side-car (vertices.h5) holds 0, 1, 2, ... for at least each frame's particles,
// its times are the frames' times, its tag names are the frames' /tags; the index that a restart
// rebuilds from the frame files is the one the run wrote.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include "../tools/tiny_tank.hpp"
#include "../tools/tool_runner.hpp"
#include "io/frame.hpp"
#include "io/frame_list.hpp"
#include "io/hdf5_file.hpp"
#include "io/xdmf_index.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  fs::path p = fs::path(SPH_BINARY_DIR) / "test_scratch" / "post" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::vector<vtkXMLDataElement*> nested(vtkXMLDataElement* e, const std::string& name) {
  std::vector<vtkXMLDataElement*> r;
  for (int k = 0; k < e->GetNumberOfNestedElements(); ++k)
    if (name == e->GetNestedElement(k)->GetName()) r.push_back(e->GetNestedElement(k));
  return r;
}

std::string trim(std::string s) {
  const auto a = s.find_first_not_of(" \n\t"), b = s.find_last_not_of(" \n\t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// Rows and columns of an HDF5 dataset, and its type as XDMF names it ("Float 8", "Int 4", ...).
struct Shape {
  std::size_t rows = 0, cols = 1;
  std::string type;
};
Shape shape_of(const sph::h5::File& h, const std::string& ds) {
  Shape s;
  const std::string t = h.type_code(ds);
  if (t == "f8") {
    s.rows = h.read_double(ds, &s.cols).size();
    s.type = "Float 8";
  } else if (t == "i8") {
    s.rows = h.read_int64(ds).size();
    s.type = "Int 8";
  } else if (t == "i4") {
    s.rows = h.read_int32(ds).size();
    s.type = "Int 4";
  } else if (t == "u1") {
    s.rows = h.read_uint8(ds).size();
    s.type = "UChar 1";
  }
  if (s.cols > 1) s.rows /= s.cols;
  return s;
}

// The tiny tank with a tagged box, so that the frames hold part names.
const std::string kCase = sph::test::kTinyTankWater + R"([[box]]
min = [0.14, 0.14]
max = [0.18, 0.2]
tag = "pillar"
)";

}  // namespace

TEST(XdmfIndex, EveryReferencedDatasetIsInTheFrames) {
  const fs::path dir = scratch("xdmf");
  std::ofstream(dir / "case.toml") << kCase;
  ASSERT_EQ(sph::test::run_tool("sphgeom", {(dir / "case.toml").string(), "-o", (dir / "case.h5").string()}, dir).code, 0);
  const auto r = sph::test::run_tool("sphrun", {(dir / "case.h5").string(), "-o", (dir / "run").string(), "-q"}, dir);
  ASSERT_EQ(r.code, 0) << r.err;

  const fs::path index = dir / "run" / "frames" / sph::XdmfIndex::kFileName;
  ASSERT_TRUE(fs::exists(index));
  EXPECT_FALSE(fs::exists(index.string() + ".tmp"));
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(index.c_str());
  ASSERT_EQ(parser->Parse(), 1) << "not well-formed XML: " << index;
  vtkXMLDataElement* root = parser->GetRootElement();
  ASSERT_STREQ(root->GetName(), "Xdmf");
  const auto domains = nested(root, "Domain");
  ASSERT_EQ(domains.size(), 1u);
  const auto series = nested(domains[0], "Grid");
  ASSERT_EQ(series.size(), 1u);
  EXPECT_STREQ(series[0]->GetAttribute("GridType"), "Collection");
  EXPECT_STREQ(series[0]->GetAttribute("CollectionType"), "Temporal");

  const auto files = sph::list_frames((dir / "run").string());
  const auto grids = nested(series[0], "Grid");
  ASSERT_EQ(grids.size(), files.size());
  ASSERT_EQ(files.size(), 5u);  // t = 0 .. 0.02 every 0.005
  for (std::size_t k = 0; k < grids.size(); ++k) {
    const sph::Frame f = sph::read_frame(files[k]);
    const auto time = nested(grids[k], "Time");
    ASSERT_EQ(time.size(), 1u);
    EXPECT_DOUBLE_EQ(std::stod(time[0]->GetAttribute("Value")), f.time) << files[k];
    const auto topo = nested(grids[k], "Topology");
    ASSERT_EQ(topo.size(), 1u);
    EXPECT_STREQ(topo[0]->GetAttribute("TopologyType"), "Polyvertex");
    EXPECT_EQ(std::stoul(topo[0]->GetAttribute("NumberOfElements")), f.size());
    {  // the cells: the first n of the side-car's 0, 1, 2, ... (a hyperslab: start 0, stride 1, count n)
      const auto slab = nested(topo[0], "DataItem");
      ASSERT_EQ(slab.size(), 1u);
      EXPECT_STREQ(slab[0]->GetAttribute("ItemType"), "HyperSlab");
      EXPECT_EQ(std::stoul(slab[0]->GetAttribute("Dimensions")), f.size());
      const auto parts = nested(slab[0], "DataItem");
      ASSERT_EQ(parts.size(), 2u);
      EXPECT_EQ(trim(parts[0]->GetCharacterData()), fmt::format("0 1 {}", f.size()));
      const std::string ref = trim(parts[1]->GetCharacterData());
      ASSERT_EQ(ref, "vertices.h5:/vertices");
      const auto v = sph::h5::File::open((index.parent_path() / "vertices.h5").string()).read_int64("/vertices");
      EXPECT_EQ(std::to_string(v.size()), parts[1]->GetAttribute("Dimensions"));
      ASSERT_GE(v.size(), f.size());
      for (std::size_t i = 0; i < v.size(); ++i) ASSERT_EQ(v[i], std::int64_t(i));
    }
    const auto geo = nested(grids[k], "Geometry");
    ASSERT_EQ(geo.size(), 1u);
    EXPECT_STREQ(geo[0]->GetAttribute("GeometryType"), "XY");
    std::vector<vtkXMLDataElement*> items = nested(geo[0], "DataItem");
    std::vector<std::string> names;
    for (auto* a : nested(grids[k], "Attribute")) {
      names.push_back(a->GetAttribute("Name"));
      for (auto* d : nested(a, "DataItem")) items.push_back(d);
    }
    // the default output.fields: every field
    EXPECT_EQ(names, (std::vector<std::string>{"velocity", "density", "pressure", "mass", "id", "kind", "tag"}));
    ASSERT_EQ(items.size(), 8u);
    for (auto* d : items) {
      const std::string ref = trim(d->GetCharacterData() ? d->GetCharacterData() : "");
      const auto colon = ref.find(':');
      ASSERT_NE(colon, std::string::npos) << ref;
      const fs::path file = index.parent_path() / ref.substr(0, colon);
      const std::string ds = ref.substr(colon + 1);
      EXPECT_EQ(file.lexically_normal(), fs::path(files[k]).lexically_normal());
      EXPECT_STREQ(d->GetAttribute("Format"), "HDF");
      const sph::h5::File h = sph::h5::File::open(file.string());
      ASSERT_TRUE(h.exists(ds)) << ref;
      const Shape s = shape_of(h, ds);
      const std::string dims = s.cols > 1 ? fmt::format("{} {}", s.rows, s.cols) : fmt::format("{}", s.rows);
      EXPECT_EQ(d->GetAttribute("Dimensions"), dims) << ref;
      EXPECT_EQ(fmt::format("{} {}", d->GetAttribute("NumberType"), d->GetAttribute("Precision")), s.type) << ref;
    }
  }
  // part names: the frames' /tags, in tag order
  const sph::Frame f0 = sph::read_frame(files[0]);
  ASSERT_FALSE(f0.tag_names.empty());
  std::string names;
  for (const auto& t : f0.tag_names) names += (names.empty() ? "" : ",") + t;
  EXPECT_NE(names.find("pillar"), std::string::npos) << names;
  const auto info = nested(domains[0], "Information");
  ASSERT_EQ(info.size(), 1u);
  EXPECT_STREQ(info[0]->GetAttribute("Name"), "tag_names");
  EXPECT_EQ(info[0]->GetAttribute("Value"), names);

  // What a restart rebuilds from the frame files is the index the run wrote.
  std::vector<sph::XdmfFrame> entries;
  for (const auto& p : files) entries.push_back(sph::read_xdmf_frame(p));
  const std::size_t nv = sph::h5::File::open((index.parent_path() / "vertices.h5").string()).read_int64("/vertices").size();
  EXPECT_EQ(sph::xdmf_text(entries, f0.tag_names, nv), sph::test::slurp(index));
}

// A restart's index from the frames kept: one that is damaged (or gone) is left out, not fatal.
TEST(XdmfIndex, RestartLeavesOutADamagedEarlierFrame) {
  const fs::path dir = scratch("xdmf_restart") / "frames";
  fs::create_directories(dir);
  sph::Frame f;
  f.dim = 2;
  f.h = f.dx = 0.01;
  f.x = {0.0, 0.0, 0.01, 0.0};
  f.v = {0, 0, 0, 0};
  f.rho = {1000, 1000};
  f.p = {0, 0};
  f.m = {0.1, 0.1};
  f.id = {0, 1};
  f.kind = {0, 0};
  f.tag = {-1, -1};
  for (int k = 0; k < 3; ++k) {
    f.time = 0.1 * k;
    sph::write_frame((dir / fmt::format("frame_{:06d}.h5", k)).string(), f);
  }
  std::ofstream(dir / "frame_000001.h5", std::ios::trunc) << "not a frame";
  const sph::XdmfIndex index(dir.string(), 3, {"wall"});
  const std::string text = sph::test::slurp(dir / sph::XdmfIndex::kFileName);
  EXPECT_NE(text.find("frame_000000.h5:/particles/x"), std::string::npos);
  EXPECT_EQ(text.find("frame_000001.h5"), std::string::npos) << "the damaged frame is listed";
  EXPECT_NE(text.find("frame_000002.h5:/particles/x"), std::string::npos);
  EXPECT_NE(text.find("<Time Value=\"0.2\"/>"), std::string::npos);
  EXPECT_NE(text.find("Value=\"wall\""), std::string::npos);
}
