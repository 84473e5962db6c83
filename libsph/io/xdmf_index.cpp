#include "io/xdmf_index.hpp"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "io/hdf5_file.hpp"
#include "io/output_target.hpp"
#include "params/input_error.hpp"

namespace sph {

namespace {

bool holds(const std::vector<std::string>& fields, const char* name) {
  return std::find(fields.begin(), fields.end(), name) != fields.end();
}

// The XML escapes of a string in an attribute value.
std::string xml_escape(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      default: r += c;
    }
  }
  return r;
}

// One HDF5 dataset reference: dims "N" or "N C", number type and precision as XDMF spells them.
std::string data_item(const XdmfFrame& f, const char* dataset, std::size_t cols, const char* type, int precision) {
  const std::string dims = cols > 1 ? fmt::format("{} {}", f.n, cols) : fmt::format("{}", f.n);
  return fmt::format("<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" Format=\"HDF\">{}:{}</DataItem>",
                     dims, type, precision, xml_escape(f.file), dataset);
}

}  // namespace

XdmfFrame xdmf_frame(const std::string& file, const FrameView& f) {
  return {file, f.time, f.n, f.dim, f.fields};
}

XdmfFrame read_xdmf_frame(const std::string& path) {
  const h5::File h = h5::File::open(path);
  XdmfFrame e;
  e.file = std::filesystem::path(path).filename().string();
  e.time = h.attr_double("/", "time");
  e.dim = static_cast<int>(h.attr_int("/", "dim"));
  e.n = h.read_uint8("/particles/kind").size();
  if (h.has_attr("/", "fields")) {
    const std::string list = h.attr_string("/", "fields");
    for (std::size_t a = 0; a <= list.size();) {
      const std::size_t b = std::min(list.find(',', a), list.size());
      e.fields.push_back(list.substr(a, b - a));
      a = b + 1;
    }
  } else {
    e.fields = frame_fields();
  }
  return e;
}

std::string xdmf_text(const std::vector<XdmfFrame>& frames, const std::vector<std::string>& tag_names,
                      std::size_t vertices) {
  std::string names;
  for (const auto& t : tag_names) names += (names.empty() ? "" : ",") + t;
  std::string s =
      "<?xml version=\"1.0\" ?>\n"
      "<!-- sphrun: the frames of this run (frame_NNNNNN.h5); open in ParaView (Xdmf3 reader), VisIt, or read with h5py -->\n"
      "<Xdmf Version=\"3.0\">\n"
      "  <Domain>\n";
  s += fmt::format("    <Information Name=\"tag_names\" Value=\"{}\"/>\n", xml_escape(names));
  s += "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& f : frames) {
    const std::size_t D = static_cast<std::size_t>(f.dim);
    s += fmt::format("      <Grid Name=\"{}\" GridType=\"Uniform\">\n", xml_escape(f.file));
    s += fmt::format("        <Time Value=\"{}\"/>\n", f.time);
    // one vertex cell per particle: the first n entries of the side-car's 0, 1, 2, ... (readers
    // of XDMF 3 make no cells without a connectivity)
    s += fmt::format("        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\">\n"
                     "          <DataItem ItemType=\"HyperSlab\" Dimensions=\"{}\" Type=\"HyperSlab\">\n"
                     "            <DataItem Dimensions=\"3 1\" Format=\"XML\">0 1 {}</DataItem>\n"
                     "            <DataItem Dimensions=\"{}\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">{}:/vertices</DataItem>\n"
                     "          </DataItem>\n        </Topology>\n",
                     f.n, f.n, f.n, vertices, XdmfIndex::kVertexFile);
    s += fmt::format("        <Geometry GeometryType=\"{}\">\n          {}\n        </Geometry>\n", D == 2 ? "XY" : "XYZ",
                     data_item(f, "/particles/x", D, "Float", 8));
    auto attribute = [&](const char* field, const char* name, const char* dataset, std::size_t cols, const char* type,
                         int precision) {
      if (!holds(f.fields, field)) return;
      s += fmt::format("        <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n          {}\n"
                       "        </Attribute>\n",
                       name, cols > 1 ? "Vector" : "Scalar", data_item(f, dataset, cols, type, precision));
    };
    // The names of the VTU output (post/vtu_writer.hpp).
    attribute("v", "velocity", "/particles/v", D, "Float", 8);
    attribute("rho", "density", "/particles/rho", 1, "Float", 8);
    attribute("p", "pressure", "/particles/p", 1, "Float", 8);
    attribute("mass", "mass", "/particles/mass", 1, "Float", 8);
    attribute("id", "id", "/particles/id", 1, "Int", 8);
    attribute("kind", "kind", "/particles/kind", 1, "UChar", 1);
    attribute("tag", "tag", "/particles/tag", 1, "Int", 4);
    s += "      </Grid>\n";
  }
  s += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return s;
}

XdmfIndex::XdmfIndex(std::string frames_dir, std::int64_t first, std::vector<std::string> tag_names)
    : dir_(std::move(frames_dir)), tags_(std::move(tag_names)) {
  for (std::int64_t k = 0; k < first; ++k) {
    const auto p = std::filesystem::path(dir_) / fmt::format("frame_{:06d}.h5", k);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) continue;
    try {
      frames_.push_back(read_xdmf_frame(p.string()));
    } catch (const InputError&) {  // a damaged earlier frame is left out (sphpost check names it), not fatal
    }
  }
  if (first > 0) write();
}

void XdmfIndex::add(const std::string& file, const FrameView& f) {
  frames_.push_back(xdmf_frame(file, f));
  write();
}

void XdmfIndex::write() {
  std::size_t n = 0;
  for (const auto& f : frames_) n = std::max(n, f.n);
  const std::string side = (std::filesystem::path(dir_) / kVertexFile).string();
  if (vertices_ == 0 && std::filesystem::exists(side)) vertices_ = h5::File::open(side).read_int64("/vertices").size();
  if (n > vertices_ || vertices_ == 0) {  // the side-car grows when a frame has more particles
    std::vector<std::int64_t> v(std::max<std::size_t>(n, 1));
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::int64_t>(i);
    h5::write_atomically(side, [&](h5::File& h) { h.write("/vertices", v, 1); });
    vertices_ = v.size();
  }
  write_text_file((std::filesystem::path(dir_) / kFileName).string(), xdmf_text(frames_, tags_, vertices_));
}

}  // namespace sph
