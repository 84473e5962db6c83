#include "pvd_writer.hpp"

#include <filesystem>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "io/output_target.hpp"
#include "params/input_error.hpp"

namespace sph::post {

namespace {

std::string xml_escape(const std::string& s) {
  std::string r;
  r.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      case '\'': r += "&apos;"; break;
      default: r += c;
    }
  }
  return r;
}

}  // namespace

void write_pvd(const std::vector<std::pair<double, std::string>>& time_file, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(fs::path(path)).parent_path();
  // written through write_text_file: path.tmp is never a followed symlink, and a symlink at
  // path is replaced by the rename, not written through
  std::string o =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& [t, file] : time_file) {
    fs::path rel(file);
    if (rel.is_absolute()) rel = rel.lexically_relative(dir);
    // fmt's "{}" for double is the shortest representation that reads back exactly.
    o += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t,
                     xml_escape(rel.generic_string()));
  }
  o += "  </Collection>\n"
       "</VTKFile>\n";
  write_text_file(path, o);
}

}  // namespace sph::post
