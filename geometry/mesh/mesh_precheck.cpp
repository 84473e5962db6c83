#include "mesh_precheck.hpp"

#include "params/input_error.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <cctype>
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

// A whole token as a finite number (integer: no fraction, >= 0).
bool read_number(const std::string& t, double& x) {
  char* end = nullptr;
  x = std::strtod(t.c_str(), &end);
  return !t.empty() && end == t.c_str() + t.size() && std::isfinite(x);
}
bool read_count(const std::string& t, double& x) { return read_number(t, x) && x >= 0 && x == std::floor(x); }

// The body of an ASCII OFF file, line by line as assimp reads it: the header, the counts,
// one vertex per line (at least x y z), one face per line (n >= 3, then n indices below the
// vertex count). assimp 5.2's OFF importer reads out of bounds on some files that break this
// layout (found by fuzz/mesh_loader_fuzz.cpp), so they are refused here with the line.
void check_off_body(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  int line_no = 0;
  std::vector<std::string> t;
  auto next_line = [&] {
    while (std::getline(in, line)) {
      ++line_no;
      std::istringstream ls(line);
      t.clear();
      for (std::string w; ls >> w;) {
        if (w[0] == '#') break;
        t.push_back(w);
      }
      if (!t.empty()) return true;
    }
    return false;
  };
  auto bad = [&](const std::string& what) {
    std::string shown;
    for (unsigned char c : line.substr(0, 60)) shown += c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?';
    throw InputError(fmt::format("{}: OFF line {}: {}, got '{}' (corrupt file)", file, line_no, what, shown));
  };
  if (!next_line()) throw InputError(fmt::format("{}: OFF file has no header (corrupt file)", file));
  const auto off = t[0].find("OFF");
  if (off == std::string::npos) bad("expected the header 'OFF'");
  if (t[0].find("BINARY") != std::string::npos || (t.size() > 1 && t[1] == "BINARY"))
    bad("binary OFF is not supported; use ASCII OFF, STL, OBJ or PLY");
  const std::string rest = t[0].substr(off + 3);
  t.erase(t.begin());
  if (!rest.empty()) t.insert(t.begin(), rest);
  if (t.empty() && !next_line()) bad("the file ends before the counts 'VERTICES FACES EDGES'");
  double nv = 0, nf = 0;
  if (t.size() < 2 || !read_count(t[0], nv) || !read_count(t[1], nf))
    bad("expected the counts 'VERTICES FACES EDGES' (non-negative integers)");
  for (double v = 0; v < nv; ++v) {
    if (!next_line())
      throw InputError(fmt::format("{}: OFF file ends after {:.0f} of its {:.0f} vertices (truncated file)", file,
                                   v, nv));
    double x;
    if (t.size() < 3 || !read_number(t[0], x) || !read_number(t[1], x) || !read_number(t[2], x))
      bad(fmt::format("expected vertex {:.0f} as 'x y z' (finite numbers)", v));
  }
  for (double f = 0; f < nf; ++f) {
    if (!next_line())
      throw InputError(fmt::format("{}: OFF file ends after {:.0f} of its {:.0f} faces (truncated file)", file, f,
                                   nf));
    double n = 0, idx = 0;
    if (!read_count(t[0], n) || n < 3)
      bad(fmt::format("expected face {:.0f} as 'N i1 ... iN' with N >= 3 vertex indices", f));
    if (static_cast<double>(t.size()) < n + 1)
      bad(fmt::format("face {:.0f} announces {:.0f} vertex indices but has {}", f, n, t.size() - 1));
    for (std::size_t k = 1; k <= static_cast<std::size_t>(n); ++k)
      if (!read_count(t[k], idx) || idx >= nv)
        bad(fmt::format("face {:.0f}: vertex index '{}' is not one of 0 to {:.0f}", f, t[k], nv - 1));
  }
}

int ply_type_size(const std::string& t) {
  static const std::map<std::string, int> sizes = {
      {"char", 1},   {"uchar", 1},  {"int8", 1},   {"uint8", 1},   {"short", 2},  {"ushort", 2},
      {"int16", 2},  {"uint16", 2}, {"int", 4},    {"uint", 4},    {"int32", 4},  {"uint32", 4},
      {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(t);
  return it == sizes.end() ? 0 : it->second;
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
  int line_no = 1;
  for (int n = 0; n < 10000 && std::getline(in, line); ++n) {
    header_bytes += line.size() + 1;
    ++line_no;
    // The header is ASCII text up to an "end_header" line; assimp reads past the end of the
    // file when that line is missing (found by fuzz/mesh_loader_fuzz.cpp), so it is checked here.
    for (unsigned char ch : line)
      if ((ch < 0x20 && ch != '\t' && ch != '\r') || ch == 0x7f)
        throw InputError(fmt::format("{}: PLY header line {} has a byte {:#04x} that is not text; the "
                                     "header must be text lines up to 'end_header' (corrupt file)",
                                     file, line_no, static_cast<unsigned>(ch)));
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "format") {
      std::string f;
      ls >> f;
      if (f != "ascii" && f != "binary_little_endian" && f != "binary_big_endian")
        throw InputError(fmt::format("{}: PLY header line {}: unknown format '{}'; allowed: ascii, "
                                     "binary_little_endian, binary_big_endian",
                                     file, line_no, f));
      ascii = f == "ascii";
    } else if (key == "element") {
      Element e;
      std::string count;
      ls >> e.name >> count;
      std::size_t used = 0;
      try {
        e.count = std::stod(count, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (e.name.empty() || used == 0 || used != count.size() || !(e.count >= 0) || e.count != std::floor(e.count))
        throw InputError(fmt::format("{}: PLY header line {}: expected 'element NAME COUNT' with COUNT a "
                                     "non-negative integer, got '{}' (corrupt file)",
                                     file, line_no, line));
      elements.push_back(e);
    } else if (key == "property" && !elements.empty()) {
      std::string type;
      ls >> type;
      auto check_type = [&](const std::string& t) {
        if (!ply_type_size(t))
          throw InputError(fmt::format("{}: PLY header line {}: unknown property type '{}'; allowed: char, uchar, "
                                       "short, ushort, int, uint, float, double, int8, uint8, int16, uint16, "
                                       "int32, uint32, float32, float64",
                                       file, line_no, t));
      };
      if (type == "list") {
        std::string count_type, item_type;
        ls >> count_type >> item_type;
        check_type(count_type);
        check_type(item_type);
        elements.back().min_bytes += ascii ? 2 : ply_type_size(count_type);
      } else {
        check_type(type);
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
  throw InputError(fmt::format("{}: PLY header has no 'end_header' line (truncated or corrupt file)", file));
}

// Binary STL: an 80-byte header, a uint32 triangle count, 50 bytes per triangle. A file that
// does not start with "solid" is taken as binary (as assimp does), and its size must be the
// one its count announces; otherwise assimp only says it cannot tell the format.
void check_stl(const std::string& file, std::uintmax_t size) {
  std::ifstream in(file, std::ios::binary);
  char head[84] = {};
  in.read(head, sizeof head);
  const std::size_t got = static_cast<std::size_t>(in.gcount());
  std::size_t i = 0;
  while (i < got && (head[i] == ' ' || head[i] == '\t' || head[i] == '\r' || head[i] == '\n')) ++i;
  if (got - i >= 5 && std::string(head + i, 5) == "solid") return;  // ASCII: assimp reports its errors
  if (size < 84)
    throw InputError(fmt::format("{}: not an STL file: {} bytes, shorter than the 84-byte header of a binary "
                                 "STL, and no ASCII 'solid' line (truncated or corrupt file)",
                                 file, size));
  const auto* u = reinterpret_cast<const unsigned char*>(head + 80);
  const std::uint64_t count = std::uint64_t(u[0]) | std::uint64_t(u[1]) << 8 | std::uint64_t(u[2]) << 16 |
                              std::uint64_t(u[3]) << 24;
  const std::uint64_t need = 84 + 50 * count;
  bool text = true;  // a text file that is no ASCII STL (e.g. an OBJ named .stl): say so, not "truncated"
  for (std::size_t k = 0; k < got; ++k)
    text = text && (std::isprint(static_cast<unsigned char>(head[k])) || std::isspace(static_cast<unsigned char>(head[k])));
  if (need != size && text)
    throw InputError(fmt::format("{}: is this an .stl file? it is text but does not start with 'solid' as an ASCII "
                                 "STL does (it starts '{}'); allowed: ASCII or binary STL, or name the file after its "
                                 "format (.obj, .ply, .off)", file,
                                 std::string(head + i, std::min<std::size_t>(got - i, 24)).substr(
                                     0, std::string(head + i, std::min<std::size_t>(got - i, 24)).find('\n'))));
  if (need != size)
    throw InputError(fmt::format("{}: binary STL header declares {} triangles, which need {} bytes "
                                 "(84 + 50 per triangle), but the file has {} bytes ({})",
                                 file, count, need, size, need > size ? "truncated file" : "corrupt file"));
}

}  // namespace

void precheck_mesh_file(const std::string& file, const std::string& ext, std::uintmax_t size) {
  if (ext == ".off") {
    check_off(file, size);
    check_off_body(file);
  }
  if (ext == ".ply") check_ply(file, size);
  if (ext == ".stl") check_stl(file, size);
}

}  // namespace sph::mesh
