#include "io/frame.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "io/hdf5_file.hpp"
#include "params/input_error.hpp"

namespace sph {

const std::vector<std::string>& frame_fields() {
  static const std::vector<std::string> f{"x", "v", "rho", "p", "mass", "id", "kind", "tag"};
  return f;
}
const std::vector<std::string>& frame_fields_always() {
  static const std::vector<std::string> f{"x", "id", "kind"};
  return f;
}

bool Frame::has(const std::string& field) const {
  return std::find(fields.begin(), fields.end(), field) != fields.end();
}

void Frame::require(std::initializer_list<const char*> needed, const std::string& what) const {
  std::string missing, have;
  for (const char* n : needed)
    if (!has(n)) missing += (missing.empty() ? "" : ", ") + std::string(n);
  if (missing.empty()) return;
  for (const auto& f : fields) have += (have.empty() ? "" : ", ") + f;
  std::string all;
  for (const char* n : needed) all += fmt::format("{}\"{}\"", all.empty() ? "" : ", ", n);
  throw InputError(fmt::format("{}: the frame has no {} (it holds {}); {} needs {}: run sphrun with output.fields "
                               "listing them",
                               path.empty() ? "frame" : path, missing, have, what, all));
}

double frame_bytes(std::size_t n, int dim, const std::vector<std::string>& fields) {
  auto has = [&](const char* f) {
    return std::find(fields.begin(), fields.end(), f) != fields.end() ||
           std::find(frame_fields_always().begin(), frame_fields_always().end(), f) != frame_fields_always().end();
  };
  double per = 0;
  if (has("x")) per += 8.0 * dim;
  if (has("v")) per += 8.0 * dim;
  for (const char* f : {"rho", "p", "mass", "id"})
    if (has(f)) per += 8;
  if (has("kind")) per += 1;
  if (has("tag")) per += 4;
  return per * static_cast<double>(n) + 16384.0;  // metadata, tags, chunk index
}

FrameView view_of(const Frame& f) {
  FrameView w;
  copy_header(f, w);
  w.n = f.size();
  const std::size_t d = static_cast<std::size_t>(f.dim);
  for (std::size_t c = 0; c < d; ++c) {
    w.x[c] = {f.x.data() + c, d};
    w.v[c] = {f.v.data() + c, d};
  }
  w.bind(f, f.tag_names);
  return w;
}

Frame frame_of(const FrameView& w) {
  Frame f;
  copy_header(w, f);
  const std::size_t d = static_cast<std::size_t>(w.dim);
  const bool with_v = f.has("v");
  f.x.resize(w.n * d);
  if (with_v) f.v.resize(w.n * d);
  for (std::size_t i = 0; i < w.n; ++i)
    for (std::size_t c = 0; c < d; ++c) {
      f.x[i * d + c] = w.x[c].p[i * w.x[c].stride];
      if (with_v) f.v[i * d + c] = w.v[c].p[i * w.v[c].stride];
    }
  if (f.has("rho")) f.rho = *w.rho;
  if (f.has("p")) f.p = *w.p;
  if (f.has("mass")) f.m = *w.m;
  f.id = *w.id;
  f.kind = *w.kind;
  if (f.has("tag")) f.tag = *w.tag;
  if (w.tag_names) f.tag_names = *w.tag_names;
  return f;
}

void write_frame(const std::string& path, const Frame& f, int deflate) { write_frame(path, view_of(f), deflate); }

void write_frame(const std::string& path, const FrameView& f, int deflate) {
  const auto has = [&](const std::string& name) {
    return std::find(f.fields.begin(), f.fields.end(), name) != f.fields.end();
  };
  auto columns = [&](const FrameView::Column* c) {
    std::vector<h5::File::Column> cols;
    for (int k = 0; k < f.dim; ++k) cols.push_back({c[k].p, c[k].stride});
    return cols;
  };
  static const std::vector<std::string> no_tags;
  h5::write_atomically(path, [&](h5::File& h) {
    std::string list;
    for (const auto& name : frame_fields()) {
      const bool always = std::find(frame_fields_always().begin(), frame_fields_always().end(), name) !=
                          frame_fields_always().end();
      if (!always && !has(name)) continue;
      list += (list.empty() ? "" : ",") + name;
      if (name == "x") h.write_columns("/particles/x", columns(f.x), f.n);
      if (name == "v") h.write_columns("/particles/v", columns(f.v), f.n);
      if (name == "rho") h.write("/particles/rho", *f.rho);
      if (name == "p") h.write("/particles/p", *f.p);
      if (name == "mass") h.write("/particles/mass", *f.m);
      if (name == "id") h.write("/particles/id", *f.id);
      if (name == "kind") h.write("/particles/kind", *f.kind);
      if (name == "tag") h.write("/particles/tag", *f.tag);
    }
    h.attr("/", "h", f.h);
    h.attr("/", "dx", f.dx);
    h.write("/tags", f.tag_names ? *f.tag_names : no_tags);
    h.attr("/", "time", f.time);
    h.attr("/", "step", f.step);
    h.attr("/", "dim", static_cast<std::int64_t>(f.dim));
    h.attr("/", "fields", list);
    h.attr("/", "complete", std::int64_t{1});
  }, deflate);
}

Frame read_frame(const std::string& path) {
  h5::File h = h5::File::open(path);
  if (!h.has_attr("/", "complete"))
    throw InputError(fmt::format("{}: incomplete frame (no 'complete' mark): the run was interrupted while writing it", path));
  if (const auto c = h.attr_int("/", "complete"); c != 1)  // written as 1 last; anything else is not a whole frame
    throw InputError(fmt::format("{}: incomplete frame (flagged complete = {})", path, c));
  Frame f;
  f.path = path;
  f.dim = static_cast<int>(h.attr_int("/", "dim"));
  if (f.dim != 2 && f.dim != 3) throw InputError(fmt::format("{}: dim = {} (expected 2 or 3)", path, f.dim));
  f.time = h.attr_double("/", "time");
  f.step = h.attr_int("/", "step");
  f.h = h.attr_double("/", "h");
  f.dx = h.attr_double("/", "dx");
  f.fields.clear();
  if (h.has_attr("/", "fields")) {  // frames from before output.fields hold every field
    const std::string list = h.attr_string("/", "fields");
    for (std::size_t a = 0; a <= list.size();) {
      const std::size_t b = std::min(list.find(',', a), list.size());
      const std::string name = list.substr(a, b - a);
      if (std::find(frame_fields().begin(), frame_fields().end(), name) == frame_fields().end())
        throw InputError(fmt::format("{}: unknown field '{}' in the 'fields' attribute", path, name));
      f.fields.push_back(name);
      a = b + 1;
    }
  } else {
    f.fields = frame_fields();
  }
  for (const auto& a : frame_fields_always())
    if (!f.has(a)) throw InputError(fmt::format("{}: inconsistent frame: no '{}' array", path, a));
  const std::size_t D = static_cast<std::size_t>(f.dim);
  bool ok = true;
  std::size_t cx = 0, cv = 0;
  f.x = h.read_double("/particles/x", &cx);
  f.id = h.read_int64("/particles/id");
  f.kind = h.read_uint8("/particles/kind");
  const std::size_t n = f.kind.size();
  ok = ok && (n == 0 || cx == D) && f.x.size() == n * D && f.id.size() == n;
  if (f.has("v")) {
    f.v = h.read_double("/particles/v", &cv);
    ok = ok && (n == 0 || cv == D) && f.v.size() == n * D;
  }
  if (f.has("rho")) {
    f.rho = h.read_double("/particles/rho");
    ok = ok && f.rho.size() == n;
  }
  if (f.has("p")) {
    f.p = h.read_double("/particles/p");
    ok = ok && f.p.size() == n;
  }
  if (f.has("mass")) {
    f.m = h.read_double("/particles/mass");
    ok = ok && f.m.size() == n;
  }
  if (f.has("tag")) {
    f.tag = h.read_int32("/particles/tag");
    ok = ok && f.tag.size() == n;
  }
  f.tag_names = h.read_strings("/tags");
  if (!ok) throw InputError(fmt::format("{}: inconsistent frame (array lengths differ)", path));
  return f;
}

}  // namespace sph
