#pragma once
// Checkpoint files (issue 9): everything a run needs to go on bit for bit from the end of a
// step, in one HDF5 file written atomically (temporary file, fsync, rename).
//   /particles/{x,v} (N x dim), /particles/{rho,p,mass,id,kind,tag} (N): the arrays in their
//       current order, each in the element type the solver keeps it in
//   /rates/{acc,xsph} (fluid particles x dim), /rates/drho (fluid particles): the rates of the last evaluation, which the
//       next step starts from; /rates/tag_force (groups x dim)
//   /bodies/{pos,vel,force} (bodies x dim), /bodies/{held,stopped,work_in,angle,omega,moment};
//       /walls/active (gates)
//   /monitors/{name,next}: each monitor's next sample time
//   /series/{file,bytes,lines}: the mark of every CSV series (truncated to it on a restart)
//   root attributes: format, dim, kernel, time, steps, alpha, open_work, pair_count, the run
//       state (run.*: phase, next frame time and number, outflow and inflow ledger, damping
//       summary), mass0,
//       case_id (a fingerprint of the case file) and parameters (the run's parameters)
// The particle and rate arrays are written and read generically (templated on the element
// type of the solver's vectors); a checkpoint whose element types differ from the build's is
// refused, since a conversion would not continue bit for bit.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <fmt/format.h>

#include "io/csv_series.hpp"
#include "io/hdf5_file.hpp"
#include "params/case_input.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"
#include "solver/run_state.hpp"
#include "solver/simulation.hpp"

namespace sph {

// What the checkpoint holds besides the solver: the runner's and sphrun's state.
struct CheckpointMeta {
  RunState run;
  std::vector<std::string> monitor_names;
  std::vector<double> monitor_next;
  std::vector<SeriesMark> series;
  double mass0 = 0;        // fluid mass at the start of the run (the outflow ledger in run.log)
  std::string case_id;     // case_fingerprint() of the case file
  std::string parameters;  // run_parameters() of the run
};

void write_meta(h5::File& f, const CheckpointMeta& m);
CheckpointMeta read_meta(const h5::File& f);

// FNV-1a 64 of a case file's TOML source and overrides, as 16 hex digits.
std::string case_fingerprint(const std::string& source, const std::string& overrides);
// Every parameter of the [section]s of a run, one "section.key = value" line each.
std::string run_parameters(const CaseInput& in, const Schema& schema);
// The lines of `now` that differ from `saved`, except those of keys a restart may change (scope
// Restart in the schema: time.end and [checkpoint]), as "key: VALUE then, VALUE now; ..."; empty
// when none.
std::string parameter_changes(const std::string& saved, const std::string& now,
                              const Schema& schema = case_schema());

namespace ckpt {

template <class T>
std::string type_code() {
  if constexpr (std::is_same_v<T, double>) return "f8";
  else if constexpr (std::is_same_v<T, float>) return "f4";
  else if constexpr (std::is_same_v<T, std::int64_t>) return "i8";
  else if constexpr (std::is_same_v<T, std::int32_t>) return "i4";
  else if constexpr (std::is_same_v<T, std::uint8_t>) return "u1";
  else static_assert(sizeof(T) == 0, "no HDF5 type for this element type");
}

template <class T>
std::vector<T> read_typed(const h5::File& f, const std::string& name, std::size_t* cols) {
  const std::string have = f.type_code(name);
  if (have != type_code<T>())
    throw InputError(fmt::format("{}: {} holds {} values but this build of sphrun keeps them as {}: restart with "
                                 "the build that wrote the checkpoint", f.path(), name, have, type_code<T>()));
  std::size_t c = 1;
  std::vector<T> v;
  if constexpr (std::is_same_v<T, double>) v = f.read_double(name, &c);
  else if constexpr (std::is_same_v<T, float>) v = f.read_float(name, &c);
  else if constexpr (std::is_same_v<T, std::int64_t>) v = f.read_int64(name);
  else if constexpr (std::is_same_v<T, std::int32_t>) v = f.read_int32(name);
  else v = f.read_uint8(name);
  if (cols) *cols = c;
  return v;
}

// One array of n rows and `cols` columns; throws InputError when the size differs.
template <class T>
std::vector<T> get(const h5::File& f, const std::string& name, std::size_t n, std::size_t cols = 1) {
  std::size_t c = 1;
  std::vector<T> v = read_typed<T>(f, name, &c);
  if (v.size() != n * cols || (n > 0 && c != cols))
    throw InputError(fmt::format("{}: {} has {} values, expected {} x {}: a truncated or inconsistent checkpoint",
                                 f.path(), name, v.size(), n, cols));
  return v;
}

// Arrays as the solver keeps them: one vector, D vectors (structure of arrays), or a vector of
// fixed-size Eigen vectors (array of structures); on file always N x cols, row-major.
template <class T>
void put(h5::File& f, const std::string& name, const std::vector<T>& v) {
  f.write(name, v);
}
template <class T, std::size_t D>
void put(h5::File& f, const std::string& name, const std::array<std::vector<T>, D>& a) {
  const std::size_t n = a[0].size();
  std::vector<T> buf(n * D);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t d = 0; d < D; ++d) buf[i * D + d] = a[d][i];
  f.write(name, buf, D);
}
template <class T, int R>
void put(h5::File& f, const std::string& name, const std::vector<Eigen::Matrix<T, R, 1>>& a) {
  std::vector<T> buf(a.size() * R);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int d = 0; d < R; ++d) buf[i * R + d] = a[i][d];
  f.write(name, buf, R);
}

template <class T>
void get_into(const h5::File& f, const std::string& name, std::size_t n, std::vector<T>& v) {
  v = get<T>(f, name, n);
}
template <class T, std::size_t D>
void get_into(const h5::File& f, const std::string& name, std::size_t n, std::array<std::vector<T>, D>& a) {
  const std::vector<T> buf = get<T>(f, name, n, D);
  for (std::size_t d = 0; d < D; ++d) {
    a[d].resize(n);
    for (std::size_t i = 0; i < n; ++i) a[d][i] = buf[i * D + d];
  }
}
template <class T, int R>
void get_into(const h5::File& f, const std::string& name, std::size_t n, std::vector<Eigen::Matrix<T, R, 1>>& a) {
  const std::vector<T> buf = get<T>(f, name, n, R);
  a.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < R; ++d) a[i][d] = buf[i * R + d];
}

// Throws InputError naming the file and the first value that no run could have saved: a
// non-finite number (`what` names the array; `per` values per row), which would reach the
// neighbour grid or a body's motion (an infinite position crashed the cell index).
template <class T>
void check_finite(const std::string& path, const std::string& what, const std::vector<T>& v, std::size_t per = 1) {
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(static_cast<double>(v[k])))
      throw InputError(fmt::format("{}: {} of row {} is {}: not a finite number (a corrupt or changed checkpoint)",
                                   path, what, k / per, static_cast<double>(v[k])));
}
template <class T, std::size_t D>
void check_finite(const std::string& path, const std::string& what, const std::array<std::vector<T>, D>& a) {
  for (std::size_t d = 0; d < D; ++d) check_finite(path, fmt::format("{}[{}]", what, d), a[d]);
}
template <class T, int R>
void check_finite(const std::string& path, const std::string& what, const std::vector<Eigen::Matrix<T, R, 1>>& a) {
  for (std::size_t k = 0; k < a.size(); ++k)
    if (!a[k].allFinite())
      throw InputError(fmt::format("{}: {} of row {} is not finite (a corrupt or changed checkpoint)", path, what, k));
}

// The particles of a checkpoint as the solver may take them: a known kind, a boundary group
// that names an entry of the case's tags (-1 only for fluid), finite values, and positions
// within the domain widened by its size on every side (a run removes or stops the fluid that
// leaves it; anything farther, or not finite, would make the neighbour grid overflow).
template <int D>
void check_particles(const std::string& path, const Particles<D>& Q, std::size_t n_tags, const Vec<D>& lo,
                     const Vec<D>& hi) {
  const auto nt = static_cast<std::int64_t>(n_tags);
  for (std::size_t i = 0; i < Q.size(); ++i) {
    if (Q.kind[i] > static_cast<std::uint8_t>(Kind::Body))
      throw InputError(fmt::format("{}: /particles/kind[{}] = {}: allowed 0 (fluid), 1 (boundary), 2 (body) (a "
                                   "corrupt or changed checkpoint)", path, i, static_cast<int>(Q.kind[i])));
    const bool fluid = Q.kind[i] == static_cast<std::uint8_t>(Kind::Fluid);
    if (Q.tag[i] >= nt || Q.tag[i] < (fluid ? -1 : 0))
      throw InputError(fmt::format("{}: /particles/tag[{}] = {} ({} particle); allowed: {} to {} (the case's {} "
                                   "boundary groups) (a corrupt or changed checkpoint)", path, i, Q.tag[i],
                                   fluid ? "a fluid" : "a boundary", fluid ? -1 : 0, nt - 1, nt));
  }
  check_finite(path, "/particles/v", Q.v);
  check_finite(path, "/particles/rho", Q.rho);
  check_finite(path, "/particles/p", Q.p);
  check_finite(path, "/particles/mass", Q.m);
  for (int d = 0; d < D; ++d) {
    const double w = hi[d] - lo[d], a = lo[d] - w, b = hi[d] + w;
    for (std::size_t i = 0; i < Q.size(); ++i)
      if (!(Q.x[d][i] >= a && Q.x[d][i] <= b))  // false for NaN
        throw InputError(fmt::format("{}: /particles/x[{}] = {} (axis {}) is far outside the domain [{}, {}] (a "
                                     "corrupt or changed checkpoint)", path, i, Q.x[d][i], d, lo[d], hi[d]));
  }
}

template <class T>
double bytes_of(const std::vector<T>& v) {
  return static_cast<double>(v.size() * sizeof(T));
}
template <class T, std::size_t D>
double bytes_of(const std::array<std::vector<T>, D>& a) {
  double b = 0;
  for (const auto& v : a) b += bytes_of(v);
  return b;
}

}  // namespace ckpt

// Bytes of a checkpoint of `s` (uncompressed; an upper bound less a few kB).
template <int D>
double checkpoint_bytes(const SolverState<D>& s) {
  using ckpt::bytes_of;
  const auto& P = s.P;
  return bytes_of(P.x) + bytes_of(P.v) + bytes_of(P.rho) + bytes_of(P.p) + bytes_of(P.m) + bytes_of(P.id) +
         bytes_of(P.kind) + bytes_of(P.tag) + bytes_of(s.acc) + bytes_of(s.xsph) + bytes_of(s.drho) +
         bytes_of(s.dv_prev) + bytes_of(s.drho_prev) + 65536.0;
}

template <int D>
void write_checkpoint(const std::string& path, const SolverState<D>& s, const CheckpointMeta& m, int deflate) {
  h5::write_atomically(path, [&](h5::File& f) {
    using ckpt::put;
    const auto& P = s.P;
    put(f, "/particles/x", P.x);
    put(f, "/particles/v", P.v);
    put(f, "/particles/rho", P.rho);
    put(f, "/particles/p", P.p);
    put(f, "/particles/mass", P.m);
    put(f, "/particles/id", P.id);
    put(f, "/particles/kind", P.kind);
    put(f, "/particles/tag", P.tag);
    put(f, "/rates/acc", s.acc);
    put(f, "/rates/xsph", s.xsph);
    put(f, "/rates/drho", s.drho);
    put(f, "/rates/tag_force", s.tag_force);
    if (s.scheme() == TimeScheme::Verlet) {  // the Verlet scheme's step before
      put(f, "/verlet/dv_prev", s.dv_prev);
      put(f, "/verlet/drho_prev", s.drho_prev);
    }
    std::vector<Vec<D>> pos, vel, force;
    std::vector<std::uint8_t> held, stopped, active;
    std::vector<double> work_in, angle, omega, moment;
    for (const auto& b : s.bodies) {
      work_in.push_back(b.work_in);
      angle.push_back(b.angle);
      omega.push_back(b.omega);
      moment.push_back(b.moment);
      pos.push_back(b.pos);
      vel.push_back(b.vel);
      force.push_back(b.force);
      held.push_back(b.held ? 1 : 0);
      stopped.push_back(b.stopped ? 1 : 0);
    }
    f.group("/bodies");
    put(f, "/bodies/pos", pos);
    put(f, "/bodies/vel", vel);
    put(f, "/bodies/force", force);
    put(f, "/bodies/held", held);
    put(f, "/bodies/stopped", stopped);
    put(f, "/bodies/work_in", work_in);
    put(f, "/bodies/angle", angle);
    put(f, "/bodies/omega", omega);
    put(f, "/bodies/moment", moment);
    for (const auto& w : s.walls) active.push_back(w.active ? 1 : 0);
    f.group("/walls");
    put(f, "/walls/active", active);
    f.attr("/", "dim", static_cast<std::int64_t>(D));
    f.attr("/", "kernel", std::string(kernel_name(s.prm.kernel)));
    f.attr("/", "time", s.time);
    f.attr("/", "steps", static_cast<std::int64_t>(s.steps));
    f.attr("/", "alpha", s.alpha);
    f.attr("/", "open_work", s.open_work);
    f.attr("/", "pair_count", static_cast<std::int64_t>(s.pair_count));
    write_meta(f, m);
  }, deflate, /*sync=*/true);
}

// Restore `s` (made from the same case file) to the checkpoint's state and return the rest.
// Throws InputError naming the file when it is not a readable checkpoint of this case.
template <int D>
CheckpointMeta read_checkpoint(const std::string& path, Simulation<D>& sim) {
  const h5::File f = h5::File::open(path);
  CheckpointMeta m = read_meta(f);
  if (f.attr_int("/", "dim") != D)
    throw InputError(fmt::format("{}: a {}D checkpoint, the case is {}D", path, f.attr_int("/", "dim"), D));
  const SolverState<D>& s = sim;
  if (f.attr_string("/", "kernel") != kernel_name(s.prm.kernel))
    throw InputError(fmt::format("{}: written with kernel {}, the run uses {}", path, f.attr_string("/", "kernel"),
                                 kernel_name(s.prm.kernel)));
  using ckpt::get;
  using ckpt::get_into;
  const auto& P = s.P;
  const std::size_t nb_case = P.size() - P.count(Kind::Fluid);
  std::size_t cols = 1;
  const std::size_t n = ckpt::read_typed<std::uint8_t>(f, "/particles/kind", &cols).size();
  const bool inflow = std::any_of(s.prm.open.begin(), s.prm.open.end(), [](const auto& r) { return r.inflow(); });
  if (n > P.size() && !inflow)  // (an inflow creates fluid particles)
    throw InputError(fmt::format("{}: {} particles, more than the {} of the case file: not a checkpoint of this case",
                                 path, n, P.size()));
  Particles<D> Q;
  get_into(f, "/particles/kind", n, Q.kind);
  get_into(f, "/particles/x", n, Q.x);
  get_into(f, "/particles/v", n, Q.v);
  get_into(f, "/particles/rho", n, Q.rho);
  get_into(f, "/particles/p", n, Q.p);
  get_into(f, "/particles/mass", n, Q.m);
  get_into(f, "/particles/id", n, Q.id);
  get_into(f, "/particles/tag", n, Q.tag);
  ckpt::check_particles<D>(path, Q, s.tag_names.size(), s.prm.dom_min, s.prm.dom_max);
  if (Q.size() - Q.count(Kind::Fluid) != nb_case)
    throw InputError(fmt::format("{}: {} boundary particles, the case file has {}: not a checkpoint of this case",
                                 path, Q.size() - Q.count(Kind::Fluid), nb_case));
  const std::size_t nw = s.walls.size(), nbod = s.bodies.size();
  const auto active = get<std::uint8_t>(f, "/walls/active", nw);
  std::vector<Vec<D>> pos, vel, force, tag_force;
  get_into(f, "/bodies/pos", nbod, pos);
  get_into(f, "/bodies/vel", nbod, vel);
  get_into(f, "/bodies/force", nbod, force);
  const auto held = get<std::uint8_t>(f, "/bodies/held", nbod);
  const auto stopped = get<std::uint8_t>(f, "/bodies/stopped", nbod);
  // the work of prescribed motions (absent from checkpoints written before they existed: none)
  const auto work_in = f.exists("/bodies/work_in") ? get<double>(f, "/bodies/work_in", nbod) : std::vector<double>(nbod, 0.0);
  // a hinged body's turn (absent from checkpoints written before hinged motions: none)
  auto turn_state = [&](const char* name) {
    return f.exists(name) ? get<double>(f, name, nbod) : std::vector<double>(nbod, 0.0);
  };
  const auto angle = turn_state("/bodies/angle"), omega = turn_state("/bodies/omega"),
             moment = turn_state("/bodies/moment");
  get_into(f, "/rates/tag_force", s.tag_names.size(), tag_force);
  auto acc = s.acc;  // the solver's own types: get_into refuses a file of other element types
  auto xsph = s.xsph;
  auto drho = s.drho;
  const std::size_t nfq = Q.count(Kind::Fluid);  // the rates are of the fluid particles only
  get_into(f, "/rates/acc", nfq, acc);
  get_into(f, "/rates/xsph", nfq, xsph);
  get_into(f, "/rates/drho", nfq, drho);
  decltype(s.dv_prev) dv_prev;  // the solver's own types, as above
  decltype(s.drho_prev) drho_prev;
  // the Verlet scheme runs in the main phase only (Simulation::use_scheme)
  const bool verlet = s.prm.scheme == TimeScheme::Verlet && m.run.phase == RunState::Phase::Main;
  if (verlet != f.exists("/verlet/drho_prev"))
    throw InputError(fmt::format("{}: {} the Verlet scheme's state of the step before, and the run uses time.scheme = "
                                 "\"{}\": not a checkpoint of this run", path, verlet ? "lacks" : "holds",
                                 time_scheme_name(s.prm.scheme)));
  if (verlet) {
    get_into(f, "/verlet/dv_prev", nfq, dv_prev);
    get_into(f, "/verlet/drho_prev", nfq, drho_prev);
  }
  const double time = f.attr_double("/", "time"), alpha = f.attr_double("/", "alpha");
  const double open_work = f.has_attr("/", "open_work") ? f.attr_double("/", "open_work") : 0.0;  // (none before inflows)
  using ckpt::check_finite;
  check_finite(path, "/bodies/pos", pos);
  check_finite(path, "/bodies/vel", vel);
  check_finite(path, "/bodies/force", force);
  check_finite(path, "/bodies/work_in", work_in);
  check_finite(path, "/bodies/angle", angle);
  check_finite(path, "/bodies/omega", omega);
  check_finite(path, "/bodies/moment", moment);
  check_finite(path, "/rates/tag_force", tag_force);
  check_finite(path, "/rates/acc", acc);
  check_finite(path, "/rates/xsph", xsph);
  check_finite(path, "/rates/drho", drho);
  check_finite(path, "/verlet/dv_prev", dv_prev);
  check_finite(path, "/verlet/drho_prev", drho_prev);
  check_finite(path, "time, alpha and open_work", std::vector<double>{time, alpha, open_work});
  const std::int64_t steps = f.attr_int("/", "steps"), pairs = f.attr_int("/", "pair_count");

  // everything is read: only now change the solver (a bad file leaves it as it was)
  sim.use_scheme(verlet ? TimeScheme::Verlet : TimeScheme::Leapfrog);
  sim.adopt_particles(std::move(Q));
  SolverState<D>& st = sim.restore_state();
  st.time = time;
  st.steps = steps;
  st.alpha = alpha;
  st.open_work = open_work;
  for (std::size_t k = 0; k < nw; ++k) st.walls[k].active = active[k] != 0;
  for (std::size_t k = 0; k < nbod; ++k) {
    auto& b = st.bodies[k];
    b.pos = pos[k];
    b.vel = vel[k];
    b.held = held[k] != 0;
    b.stopped = stopped[k] != 0;
    b.work_in = work_in[k];
    b.angle = angle[k];
    b.omega = omega[k];
  }
  // Rebuild what the solver derives from the particles (the neighbour grid, work arrays) with
  // an evaluation of the rates, then put back the saved rates: those of the last step, which
  // the next one starts from (at the checkpoint, v is a half kick past the one they were
  // evaluated with, so they cannot be recomputed).
  sim.compute_rates();
  st.acc = std::move(acc);
  st.xsph = std::move(xsph);
  st.drho = std::move(drho);
  if (verlet) {
    st.dv_prev = std::move(dv_prev);
    st.drho_prev = std::move(drho_prev);
    st.verlet_fresh = false;  // a checkpoint comes after a step: the step before is that step's
  }
  st.tag_force = tag_force;
  st.pair_count = pairs;
  for (std::size_t k = 0; k < nbod; ++k) {
    st.bodies[k].force = force[k];
    st.bodies[k].moment = moment[k];
  }
  return m;
}

}  // namespace sph
