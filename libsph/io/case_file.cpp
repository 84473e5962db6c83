#include "io/case_file.hpp"

#include <cmath>

#include <fmt/format.h>

#include "io/hdf5_file.hpp"
#include "params/input_error.hpp"

namespace sph {

namespace {
constexpr std::int64_t kFormat = 1;

// Every boundary-group index (particles, walls, bodies) names an entry of /tags: the solver
// looks the names up without a check (an empty /tags made sphrun SIGSEGV).
template <int D>
void check_tags(const std::string& path, const CaseData<D>& c) {
  const auto n = static_cast<std::int64_t>(c.tags.size());
  const auto& P = c.particles;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool fluid = P.kind[i] == static_cast<std::uint8_t>(Kind::Fluid);
    if (P.tag[i] >= n || P.tag[i] < (fluid ? -1 : 0))
      throw InputError(fmt::format("{}: /particles/tag[{}] = {} ({} particle); allowed: -1 (fluid) to {} (the "
                                   "{} names in /tags), 0 and up for boundary and body particles (corrupt case file: "
                                   "write it again with sphgeom)", path, i, P.tag[i], fluid ? "a fluid" : "a boundary",
                                   n - 1, n));
  }
  auto named = [&](std::int32_t t, const std::string& what) {
    if (t < 0 || t >= n)
      throw InputError(fmt::format("{}: {} = {} has no name in /tags ({} names; corrupt case file: write it again "
                                   "with sphgeom)", path, what, t, n));
  };
  for (std::size_t k = 0; k < c.walls.size(); ++k) named(c.walls[k].tag, fmt::format("/walls/tag[{}]", k));
  for (std::size_t k = 0; k < c.bodies.size(); ++k) named(c.bodies[k].tag, fmt::format("/bodies/tag[{}]", k));
}
}  // namespace

template <int D>
void write_case_file(const std::string& path, const CaseData<D>& c, const CaseInput& in, const Schema& schema) {
  h5::write_atomically(path, [&](h5::File& f) {
    const auto& P = c.particles;
    const std::size_t n = P.size();
    std::vector<double> x(n * D), v(n * D);
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < D; ++d) {
        x[i * D + d] = P.x[d][i];
        v[i * D + d] = P.v[d][i];
      }
    f.write("/particles/x", x, D);
    f.write("/particles/v", v, D);
    f.write("/particles/rho", P.rho);
    f.write("/particles/mass", P.m);
    f.write("/particles/id", P.id);
    f.write("/particles/kind", P.kind);
    f.write("/particles/tag", P.tag);
    std::vector<std::uint8_t> type, active, gate;
    std::vector<double> point, normal, edges;
    std::vector<std::int32_t> tag;
    for (const auto& w : c.walls) {
      type.push_back(static_cast<std::uint8_t>(w.type));
      active.push_back(w.active ? 1 : 0);
      gate.push_back(w.gate ? 1 : 0);
      for (int d = 0; d < D; ++d) {
        point.push_back(w.point[d]);
        normal.push_back(w.normal[d]);
      }
      for (const auto& e : w.edges)
        for (int d = 0; d < D; ++d) edges.push_back(e[d]);
      tag.push_back(w.tag);
    }
    f.group("/walls");
    f.write("/walls/type", type);
    f.write("/walls/active", active);
    f.write("/walls/gate", gate);
    f.write("/walls/point", point, D);
    f.write("/walls/normal", normal, D);
    f.write("/walls/edges", edges, (D - 1) * D);
    f.write("/walls/tag", tag);
    std::vector<std::string> bname;
    std::vector<std::int32_t> btag;
    std::vector<double> bmass, bpos, bfloor, bgap;
    std::vector<std::uint8_t> bfree;
    for (const auto& b : c.bodies) {
      bname.push_back(b.name);
      btag.push_back(b.tag);
      bmass.push_back(b.mass);
      bfloor.push_back(b.floor);
      bgap.push_back(b.stop_gap);
      for (int d = 0; d < D; ++d) {
        bfree.push_back(b.free[d] ? 1 : 0);
        bpos.push_back(b.pos[d]);
      }
    }
    f.group("/bodies");
    f.write("/bodies/name", bname);
    f.write("/bodies/tag", btag);
    f.write("/bodies/mass", bmass);
    f.write("/bodies/free", bfree, D);
    f.write("/bodies/pos", bpos, D);
    f.write("/bodies/floor", bfloor);
    f.write("/bodies/stop_gap", bgap);
    for (std::size_t k = 0; k < c.body_tables.size(); ++k) {
      const MotionTable& t = c.body_tables[k];
      if (t.t.empty()) continue;
      std::vector<double> rows;
      for (std::size_t r = 0; r < t.t.size(); ++r) rows.insert(rows.end(), {t.t[r], t.s[r]});
      f.write(fmt::format("/bodies/table_{}", k), rows, 2);
    }
    f.write("/tags", c.tags);
    f.group("/parameters");
    for (const auto& s : schema.sections) {
      if (s.is_array) continue;
      const ParamSet& ps = in[s.name];
      for (const auto& p : s.params) {
        const std::string key = s.name + "." + p.key;
        const ParamValue& val = ps.get(p.key);
        switch (p.type) {
          case ParamType::Real:
          case ParamType::Integer:
          case ParamType::Boolean: f.attr("/parameters", key, val.num); break;
          case ParamType::String:
          case ParamType::Choice: f.attr("/parameters", key, val.str); break;
          default: f.attr("/parameters", key, value_text(val));
        }
        if (p.unit != "-") f.attr("/parameters", key + ".unit", p.unit);
      }
    }
    f.attr("/", "format", kFormat);
    f.attr("/", "dim", static_cast<std::int64_t>(D));
    f.attr("/", "dx", c.dx);
    f.attr("/", "r0", c.r0);
    f.attr("/", "D", c.D_rep);
    f.attr("/", "source", c.source);
    f.attr("/", "source_file", c.source_file);
    f.attr("/", "overrides", c.overrides);
  });
}

int case_file_dim(const std::string& path) {
  h5::File f = h5::File::open(path);
  if (!f.has_attr("/", "format") || !f.has_attr("/", "dim"))
    throw InputError(fmt::format("{}: not a case file written by sphgeom (no 'format'/'dim' attributes)", path));
  return static_cast<int>(f.attr_int("/", "dim"));
}

template <int D>
CaseData<D> read_case_file(const std::string& path) {
  h5::File f = h5::File::open(path);
  if (case_file_dim(path) != D) throw InputError(fmt::format("{}: expected a {}D case", path, D));
  CaseData<D> c;
  c.dx = f.attr_double("/", "dx");
  c.r0 = f.attr_double("/", "r0");
  c.D_rep = f.attr_double("/", "D");
  c.source = f.attr_string("/", "source");
  c.source_file = f.attr_string("/", "source_file");
  c.overrides = f.attr_string("/", "overrides");
  auto& P = c.particles;
  // straight into the particle arrays, column by column: no N x D copy beside them
  std::vector<std::vector<double>*> xc, vc;
  for (int d = 0; d < D; ++d) {
    xc.push_back(&P.x[d]);
    vc.push_back(&P.v[d]);
  }
  f.read_columns("/particles/x", xc);
  f.read_columns("/particles/v", vc);
  P.rho = f.read_double("/particles/rho");
  P.m = f.read_double("/particles/mass");
  P.id = f.read_int64("/particles/id");
  P.kind = f.read_uint8("/particles/kind");
  P.tag = f.read_int32("/particles/tag");
  const std::size_t n = P.rho.size();
  if (P.x[0].size() != n || P.v[0].size() != n || P.m.size() != n || P.id.size() != n || P.kind.size() != n ||
      P.tag.size() != n)
    throw InputError(fmt::format("{}: inconsistent particle arrays", path));
  for (std::size_t i = 0; i < n; ++i)
    if (P.kind[i] > static_cast<std::uint8_t>(Kind::Body))
      throw InputError(fmt::format("{}: /particles/kind[{}] = {}: allowed 0 (fluid), 1 (boundary), 2 (body)", path, i,
                                   static_cast<int>(P.kind[i])));
  P.p.assign(n, 0.0);
  const auto type = f.read_uint8("/walls/type");
  const auto active = f.read_uint8("/walls/active");
  const auto gate = f.read_uint8("/walls/gate");
  const auto point = f.read_double("/walls/point");
  const auto normal = f.read_double("/walls/normal");
  const auto edges = f.read_double("/walls/edges");
  const auto wtag = f.read_int32("/walls/tag");
  const std::size_t nw = type.size();
  if (point.size() != nw * D || normal.size() != nw * D || edges.size() != nw * (D - 1) * D || wtag.size() != nw ||
      active.size() != nw || gate.size() != nw)
    throw InputError(fmt::format("{}: inconsistent wall arrays", path));
  for (std::size_t k = 0; k < nw; ++k) {
    AnalyticWall<D> w;
    w.type = static_cast<typename AnalyticWall<D>::Type>(type[k]);
    w.active = active[k] != 0;
    w.gate = gate[k] != 0;
    for (int d = 0; d < D; ++d) {
      w.point[d] = point[k * D + d];
      w.normal[d] = normal[k * D + d];
    }
    for (int e = 0; e < D - 1; ++e)
      for (int d = 0; d < D; ++d) w.edges[e][d] = edges[(k * (D - 1) + e) * D + d];
    w.tag = wtag[k];
    c.walls.push_back(w);
  }
  if (f.exists("/bodies")) {
    const auto bname = f.read_strings("/bodies/name");
    const auto btag = f.read_int32("/bodies/tag");
    const auto bmass = f.read_double("/bodies/mass");
    const auto bfree = f.read_uint8("/bodies/free");
    const auto bpos = f.read_double("/bodies/pos");
    const auto bfloor = f.read_double("/bodies/floor");
    const auto bgap = f.read_double("/bodies/stop_gap");
    const std::size_t nb = bname.size();
    if (btag.size() != nb || bmass.size() != nb || bfree.size() != nb * D || bpos.size() != nb * D ||
        bfloor.size() != nb || bgap.size() != nb)
      throw InputError(fmt::format("{}: inconsistent body arrays", path));
    for (std::size_t k = 0; k < nb; ++k) {
      RigidBody<D> b;
      b.name = bname[k];
      b.tag = btag[k];
      b.mass = bmass[k];
      b.floor = bfloor[k];
      b.stop_gap = bgap[k];
      for (int d = 0; d < D; ++d) {
        b.free[d] = bfree[k * D + d] != 0;
        b.pos[d] = bpos[k * D + d];
      }
      c.bodies.push_back(b);
      MotionTable t;
      if (const std::string name = fmt::format("/bodies/table_{}", k); f.exists(name)) {
        const auto rows = f.read_double(name);
        if (rows.size() % 2 != 0) throw InputError(fmt::format("{}: {} is not a list of (t, s) rows", path, name));
        for (std::size_t r = 0; r + 1 < rows.size(); r += 2) {
          if (!std::isfinite(rows[r]) || !std::isfinite(rows[r + 1]) || (!t.t.empty() && !(rows[r] > t.t.back())))
            throw InputError(fmt::format("{}: {} row {}: not finite or time not increasing", path, name, r / 2));
          t.t.push_back(rows[r]);
          t.s.push_back(rows[r + 1]);
        }
        if (t.t.size() < 2) throw InputError(fmt::format("{}: {} has fewer than 2 rows", path, name));
      }
      c.body_tables.push_back(t);
    }
  }
  c.tags = f.read_strings("/tags");
  check_tags(path, c);
  return c;
}

template void write_case_file<2>(const std::string&, const CaseData<2>&, const CaseInput&, const Schema&);
template void write_case_file<3>(const std::string&, const CaseData<3>&, const CaseInput&, const Schema&);
template CaseData<2> read_case_file<2>(const std::string&);
template CaseData<3> read_case_file<3>(const std::string&);

}  // namespace sph
