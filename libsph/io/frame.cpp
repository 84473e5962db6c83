#include "io/frame.hpp"

#include <fmt/format.h>

#include "io/hdf5_file.hpp"
#include "params/input_error.hpp"

namespace sph {

void write_frame(const std::string& path, const Frame& f) {
  h5::write_atomically(path, [&](h5::File& h) {
    const std::size_t d = static_cast<std::size_t>(f.dim);
    h.write("/particles/x", f.x, d);
    h.write("/particles/v", f.v, d);
    h.write("/particles/rho", f.rho);
    h.write("/particles/p", f.p);
    h.write("/particles/mass", f.m);
    h.attr("/", "h", f.h);
    h.attr("/", "dx", f.dx);
    h.write("/particles/id", f.id);
    h.write("/particles/kind", f.kind);
    h.write("/particles/tag", f.tag);
    h.write("/tags", f.tag_names);
    h.attr("/", "time", f.time);
    h.attr("/", "step", f.step);
    h.attr("/", "dim", static_cast<std::int64_t>(f.dim));
    h.attr("/", "complete", std::int64_t{1});
  });
}

Frame read_frame(const std::string& path) {
  h5::File h = h5::File::open(path);
  if (!h.has_attr("/", "complete"))
    throw InputError(fmt::format("{}: incomplete frame (no 'complete' mark): the run was interrupted while writing it", path));
  Frame f;
  f.dim = static_cast<int>(h.attr_int("/", "dim"));
  if (f.dim != 2 && f.dim != 3) throw InputError(fmt::format("{}: dim = {} (expected 2 or 3)", path, f.dim));
  f.time = h.attr_double("/", "time");
  f.step = h.attr_int("/", "step");
  std::size_t cx = 0, cv = 0;
  f.x = h.read_double("/particles/x", &cx);
  f.v = h.read_double("/particles/v", &cv);
  f.rho = h.read_double("/particles/rho");
  f.p = h.read_double("/particles/p");
  f.m = h.read_double("/particles/mass");
  f.h = h.attr_double("/", "h");
  f.dx = h.attr_double("/", "dx");
  f.id = h.read_int64("/particles/id");
  f.kind = h.read_uint8("/particles/kind");
  f.tag = h.read_int32("/particles/tag");
  f.tag_names = h.read_strings("/tags");
  const std::size_t n = f.rho.size();
  const bool ok = (n == 0 || (cx == static_cast<std::size_t>(f.dim) && cv == cx)) && f.x.size() == n * f.dim &&
                  f.v.size() == n * f.dim && f.p.size() == n && f.m.size() == n && f.id.size() == n && f.kind.size() == n &&
                  f.tag.size() == n;
  if (!ok) throw InputError(fmt::format("{}: inconsistent frame (array lengths differ)", path));
  return f;
}

}  // namespace sph
