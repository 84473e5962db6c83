#include "mesh_precheck.hpp"

#include "params/input_error.hpp"

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace sph::mesh {
namespace {

// Reads whitespace-separated tokens, skipping '#' comments to the end of the line.
bool next_token(std::istream& in, std::string& tok) {
  while (in >> tok) {
    if (tok[0] != '#') return true;
    std::string rest;
    std::getline(in, rest);
  }
  return false;
}

void check_off(const std::string& file, std::uintmax_t size) {
  std::ifstream in(file, std::ios::binary);
  std::string tok;
  if (!next_token(in, tok)) return;
  // "OFF", "COFF", "NOFF", "STOFF", ... possibly followed directly by the counts.
  if (tok.find("OFF") == std::string::npos) return;  // let assimp report the format error
  double counts[2] = {0, 0};
  for (double& c : counts) {
    if (!next_token(in, tok)) return;
    try {
      c = std::stod(tok);
    } catch (...) {
      return;
    }
  }
  // An ASCII vertex needs at least "0 0 0\n" (6 bytes), a face at least "3 0 1 2\n" (8).
  const double need = 6.0 * counts[0] + 8.0 * counts[1];
  if (counts[0] < 0 || counts[1] < 0 || need > static_cast<double>(size))
    throw InputError(fmt::format("{}: OFF header declares {:.0f} vertices and {:.0f} faces, which "
                                 "cannot fit in its {} bytes (truncated or corrupt file)",
                                 file, counts[0], counts[1], size));
}

int ply_type_size(const std::string& t) {
  static const std::map<std::string, int> sizes = {
      {"char", 1},   {"uchar", 1},  {"int8", 1},   {"uint8", 1},   {"short", 2},  {"ushort", 2},
      {"int16", 2},  {"uint16", 2}, {"int", 4},    {"uint", 4},    {"int32", 4},  {"uint32", 4},
      {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(t);
  return it == sizes.end() ? 1 : it->second;
}

void check_ply(const std::string& file, std::uintmax_t size) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) return;
  bool ascii = true;
  struct Element {
    std::string name;
    double count = 0;
    double min_bytes = 0;  // per element
  };
  std::vector<Element> elements;
  std::size_t header_bytes = line.size() + 1;
  for (int n = 0; n < 10000 && std::getline(in, line); ++n) {
    header_bytes += line.size() + 1;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "format") {
      std::string f;
      ls >> f;
      ascii = f == "ascii";
    } else if (key == "element") {
      Element e;
      ls >> e.name >> e.count;
      if (!ls) return;
      elements.push_back(e);
    } else if (key == "property" && !elements.empty()) {
      std::string type;
      ls >> type;
      if (type == "list") {
        std::string count_type;
        ls >> count_type;
        elements.back().min_bytes += ascii ? 2 : ply_type_size(count_type);
      } else {
        elements.back().min_bytes += ascii ? 2 : ply_type_size(type);
      }
    } else if (key == "end_header") {
      double need = 0;
      for (const auto& e : elements) {
        if (e.count < 0)
          throw InputError(fmt::format("{}: PLY element '{}' has a negative count", file, e.name));
        need += e.count * e.min_bytes;
      }
      if (need > static_cast<double>(size - std::min<std::uintmax_t>(size, header_bytes)))
        throw InputError(fmt::format("{}: PLY header declares more elements than its {} bytes "
                                     "can hold (truncated or corrupt file)",
                                     file, size));
      return;
    }
  }
}

}  // namespace

void precheck_mesh_file(const std::string& file, const std::string& ext, std::uintmax_t size) {
  if (ext == ".off") check_off(file, size);
  if (ext == ".ply") check_ply(file, size);
}

}  // namespace sph::mesh
