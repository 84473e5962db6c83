#include "mesh_part_name.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "params/input_error.hpp"
#include "params/name_rule.hpp"

namespace sph {

namespace {

// "FILE:LINE" of the first `g NAME` or `o NAME` line of an OBJ file, or "FILE" if there is none
std::string obj_part_line(const std::string& file, const std::string& part) {
  std::string ext = std::filesystem::path(file).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".obj") return file;
  std::ifstream in(file);
  std::string line;
  for (long no = 1; no <= 10'000'000 && std::getline(in, line); ++no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.size() < 2 || (line[0] != 'g' && line[0] != 'o') || (line[1] != ' ' && line[1] != '\t')) continue;
    const auto b = line.find_first_not_of(" \t", 1), e = line.find_last_not_of(" \t");
    if (b != std::string::npos && line.compare(b, e - b + 1, part) == 0) return fmt::format("{}:{}", file, no);
  }
  return file;
}

// a name for a message: control and non-ASCII bytes as \xNN
std::string printable(const std::string& s) {
  std::string out;
  for (unsigned char c : s) out += c >= 0x20 && c < 0x7f ? std::string(1, static_cast<char>(c)) : fmt::format("\\x{:02x}", c);
  return out;
}

}  // namespace

void check_mesh_part_name(const std::string& where, const std::string& mesh_file, const std::string& part,
                          const std::string& prefix) {
  const std::string name = prefix + part;
  const std::string why = name_problem(name);
  if (why.empty()) return;
  throw InputError(fmt::format(
      "{}: {}: the part '{}' gives the boundary group name '{}'{}, which is not a valid name ({}); allowed: {}; "
      "rename the part in the mesh file or give the whole mesh one name with [mesh] tag",
      where, obj_part_line(mesh_file, part), printable(part), printable(name),
      prefix.empty() ? "" : fmt::format(" ([mesh] prefix = \"{}\")", printable(prefix)), why, name_rule_text()));
}

}  // namespace sph
