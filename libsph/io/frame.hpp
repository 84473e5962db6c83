#pragma once
// One output frame as plain arrays, independent of dimension at the type level: what sphrun
// writes and what sphpost reads. Positions and velocities are row-major N x dim. A frame holds
// the fields that output.fields selected; x, id and kind are always there.
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace sph {

// Every field a frame can hold, in file order, and those always written.
const std::vector<std::string>& frame_fields();         // x, v, rho, p, mass, id, kind, tag
const std::vector<std::string>& frame_fields_always();  // x, id, kind

struct Frame {
  int dim = 0;
  double time = 0.0;            // simulated time [s] (0 = end of the damping phase)
  std::int64_t step = 0;
  std::vector<double> x, v;     // N*dim, row-major
  std::vector<double> rho, p;   // N
  std::vector<double> m;        // N, particle mass [kg, kg/m in 2D] (field "mass")
  double h = 0.0, dx = 0.0;     // smoothing length and lattice spacing of the run [m]
  std::vector<std::int64_t> id;
  std::vector<std::uint8_t> kind;   // 0 fluid, 1 fixed boundary, 2 rigid-body boundary
  std::vector<std::int32_t> tag;    // boundary group index, -1 for fluid
  std::vector<std::string> tag_names;
  std::vector<std::string> fields = frame_fields();  // the fields this frame holds
  std::string path;                                  // the file it was read from ("" if none)

  std::size_t size() const { return kind.size(); }
  bool has(const std::string& field) const;
  // Throws InputError naming the file and the missing fields when one of `needed` is absent;
  // `what` says who needs them (e.g. "sphpost surface").
  void require(std::initializer_list<const char*> needed, const std::string& what) const;
};

// What write_frame needs of a frame, as views of arrays that stay where they are: the solver
// writes its structure-of-arrays state through one without copying it into a Frame (which
// would add about 85 bytes per particle to a run's peak memory). Column d of x (and v) is
// x[d].p[i * x[d].stride]; the other arrays are used when `fields` names them.
struct FrameView {
  struct Column {
    const double* p = nullptr;
    std::size_t stride = 1;
  };
  int dim = 0;
  double time = 0.0;
  std::int64_t step = 0;
  double h = 0.0, dx = 0.0;
  std::size_t n = 0;
  Column x[3], v[3];
  const std::vector<double>*rho = nullptr, *p = nullptr, *m = nullptr;
  const std::vector<std::int64_t>* id = nullptr;
  const std::vector<std::uint8_t>* kind = nullptr;
  const std::vector<std::int32_t>* tag = nullptr;
  const std::vector<std::string>* tag_names = nullptr;
  std::vector<std::string> fields;

  // The per-particle arrays rho, p, m, id, kind, tag of `a` (a Frame or the solver's Particles).
  template <class Arrays>
  void bind(const Arrays& a, const std::vector<std::string>& names) {
    rho = &a.rho;
    p = &a.p;
    m = &a.m;
    id = &a.id;
    kind = &a.kind;
    tag = &a.tag;
    tag_names = &names;
  }
};

// The header of a frame (dimension, time, step, h, dx, field list), from a Frame or a
// FrameView into either.
template <class From, class To>
void copy_header(const From& from, To& to) {
  to.dim = from.dim;
  to.time = from.time;
  to.step = from.step;
  to.h = from.h;
  to.dx = from.dx;
  to.fields = from.fields;
}

FrameView view_of(const Frame& f);
Frame frame_of(const FrameView& w);  // a copy into a Frame (row-major x and v)

// Frame file layout (HDF5): /particles/{x,v} (N x dim double), /particles/{rho,p,mass} (N double),
// /particles/id (int64), /particles/kind (uint8), /particles/tag (int32), /tags (strings), each
// particle array only when its field is in f.fields (x, id, kind always); root attributes time
// (double), step (int64), dim (int), h, dx (double), fields (comma-separated), complete (int, 1
// once fully written). Datasets chunked with shuffle and deflate at level `deflate` (0: none).
// Files are written to "<name>.tmp" and renamed, so a file that exists is complete.
void write_frame(const std::string& path, const Frame& f, int deflate = 4);
void write_frame(const std::string& path, const FrameView& f, int deflate = 4);
Frame read_frame(const std::string& path);  // throws InputError on a missing, truncated or inconsistent file

// Bytes of the particle arrays of a frame of n particles in `dim` dimensions with `fields`
// (uncompressed: an upper bound on the file's size less a few kB of metadata).
double frame_bytes(std::size_t n, int dim, const std::vector<std::string>& fields);

}  // namespace sph
