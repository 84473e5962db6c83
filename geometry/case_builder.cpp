#include "case_builder.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include <unistd.h>

#include <fmt/format.h>

#include "crop.hpp"
#include "absorber_check.hpp"
#include "box_faces.hpp"
#include "fluid_from_frame.hpp"
#include "initial_solitary_wave.hpp"
#include "body/motion_from_case.hpp"
#include "dummy_layers.hpp"
#include "lattice_fill.hpp"
#include "open_region_check.hpp"
#include "opening_check.hpp"
#include "lattice_jitter.hpp"
#include "mesh_part_name.hpp"
#include "neighbour/cell_list.hpp"
#include "params/derived_params.hpp"
#include "params/input_error.hpp"
#include "params/ordered_pairs.hpp"
#include "patch_sampler.hpp"
#include "placement_checks.hpp"
#include "point_dedup.hpp"
#include "solid_provider.hpp"
#include "symmetry_cut.hpp"
#include "symmetry/symmetry_input.hpp"
#include "wall_gap.hpp"

namespace sph {

namespace {

template <int D>
struct Builder {
  const CaseInput& in;
  double h, dx, ds, r0, g, rho0, c;
  std::map<std::string, int> tag_index;
  std::vector<std::string> tags;
  std::vector<AnalyticWall<D>> walls;
  std::vector<Vec<D>> bpts;  // boundary particles
  std::vector<int> btag;
  std::vector<std::pair<Vec<D>, Vec<D>>> solids;  // boxes (fluid is kept out of them)
  std::vector<AnalyticWall<D>> ground;            // patches with solid ground behind them
  std::vector<std::unique_ptr<SolidProvider>> meshes;  // [[mesh]] solids (3D; fluid is kept out of them)
  std::vector<const ParamSet*> wall_decl;              // the [[wall]] entry of each analytic wall
  // Each declared part's boundary particles: bpts[begin, end) (body_pts for a body); every part
  // must keep some inside the domain, or the case is refused naming it.
  struct Part {
    std::string where, what;
    std::size_t begin, end;
    bool body;
  };
  std::vector<Part> parts;
  std::vector<std::string> warnings;  // printed by sphgeom
  std::vector<std::string> nesting;   // wave = "from_frame": what each nested box holds (fluid_from_frame.hpp)
  // physics.boundary = "dummy" (dummy_layers.hpp): every wall as layers of particles at dx to the
  // depth `depth`, on the lattice of `anchor` (the first fluid box's, cell-centred); the walls
  // kept as surfaces for the fluid's placement
  bool dummy = false;
  double depth = 0;
  Vec<D> anchor = Vec<D>::Zero();
  std::vector<AnalyticWall<D>> dummy_walls;
  MirrorPlane<D> mirror;  // [domain] symmetry_axis, symmetry_at (symmetry_cut.hpp)

  explicit Builder(const CaseInput& i) : in(i) {
    h = in["resolution"].real("h");
    dx = lattice_spacing(in["resolution"]);
    ds = dx * in["resolution"].real("boundary_spacing");
    r0 = repulsion_constants(in["physics"], dx, 0.0).r0;  // D once the fluid height is known
    g = in["physics"].real("g");
    dummy = in["physics"].str("boundary") == "dummy";
    if (dummy) {
      if (lattice_kind(in["resolution"].str("lattice")) != LatticeKind::Square)
        throw InputError(in["resolution"].where("lattice") +
                         ": boundary = \"dummy\" needs the square lattice (allowed: lattice = \"square\")");
      ds = dx;
      depth = dummy_layer_count(h, dx) * dx;
      if (!in.list("fluid").empty()) anchor = Vec<D>(in.list("fluid").front().vec<D>("min").array() + 0.5 * dx);
    }
    mirror = mirror_plane<D>(in["domain"]);
    if (mirror.on()) anchor[mirror.axis] += lattice_shift(anchor[mirror.axis], mirror.at, dx);
    rho0 = in["physics"].real("rho0");
    c = in["physics"].real("c");
    if (r0 >= 2 * h)
      throw InputError(fmt::format("{}: r0 = {:g} m must be smaller than the kernel support 2h = {:g} m",
                                   in["physics"].where("r0"), r0, 2 * h));
  }

  int tag(const std::string& name) {
    auto it = tag_index.find(name);
    if (it != tag_index.end()) return it->second;
    tag_index[name] = static_cast<int>(tags.size());
    tags.push_back(name);
    return static_cast<int>(tags.size()) - 1;
  }

  void add_walls() {
    for (const ParamSet& w : in.list("wall")) {
      AnalyticWall<D> aw;
      aw.type = w.str("type") == "plane" ? AnalyticWall<D>::Type::Plane : AnalyticWall<D>::Type::Patch;
      aw.point = w.vec<D>("point");
      const Vec<D> n = w.vec<D>("normal");
      if (n.norm() < 1e-12) throw InputError(w.where("normal") + ": the normal must not be zero");
      aw.normal = n.normalized();
      aw.tag = tag(w.str("tag"));
      aw.gate = w.flag("gate");
      if (aw.type == AnalyticWall<D>::Type::Patch) {
        const auto e = w.vec_list<D>("edges");
        if (static_cast<int>(e.size()) != D - 1)
          throw InputError(fmt::format("{}: a patch in {}D needs {} edge vector(s), got {}", w.where("edges"), D,
                                       D - 1, e.size()));
        for (int k = 0; k < D - 1; ++k) {
          if (e[k].norm() < 1e-12) throw InputError(w.where("edges") + ": an edge vector is zero");
          if (std::abs(e[k].normalized().dot(aw.normal)) > 1e-6)
            throw InputError(w.where("edges") + ": the edges must be perpendicular to the normal");
          aw.edges[k] = e[k];
        }
        if constexpr (D == 3)
          if (std::abs(e[0].normalized().dot(e[1].normalized())) > 1e-6)
            throw InputError(w.where("edges") + ": the two edges of a patch must be perpendicular");
      } else if (w.has("edges") && !w.vec_list<D>("edges").empty()) {
        throw InputError(w.where("edges") + ": 'edges' is for type = \"patch\" only");
      }
      if (dummy) {
        if (aw.gate && aw.type != AnalyticWall<D>::Type::Patch)
          throw InputError(w.where("gate") + ": a gate of dummy particles must be a patch (type = \"patch\")");
        if (aw.gate) {  // its particles are removed at t = 0; the wall itself never acts
          aw.active = false;
          walls.push_back(aw);
          wall_decl.push_back(&w);
        }
        dummy_walls.push_back(aw);
        dummy_solid.push_back(aw.type == AnalyticWall<D>::Type::Plane || w.flag("solid_behind"));
        dummy_decl.push_back(&w);
        continue;
      }
      if (w.flag("solid_behind")) {
        if (aw.type != AnalyticWall<D>::Type::Patch)
          throw InputError(w.where("solid_behind") + ": only a patch can have solid ground behind it");
        ground.push_back(aw);
      }
      if (w.str("representation") == "analytic") {
        walls.push_back(aw);
        wall_decl.push_back(&w);
      } else {
        if (aw.gate)
          throw InputError(w.where("gate") + ": a gate must be an analytic wall (representation = \"analytic\")");
        if (aw.type == AnalyticWall<D>::Type::Plane)
          throw InputError(w.where("representation") +
                           ": an infinite plane cannot be made of particles; use type = \"patch\" with 'edges'");
        const std::size_t begin = bpts.size();
        for (const auto& p : sample_patch<D>(aw.point, aw.edges, ds)) {
          bpts.push_back(p);
          btag.push_back(aw.tag);
        }
        parts.push_back({w.where("point"), fmt::format("the [[wall]] patch '{}'", w.str("tag")), begin, bpts.size(),
                         false});
      }
    }
    if (dummy) add_dummy_walls();
  }

  // The layers of each wall (dummy_layers.hpp); a site that only the grown outline of its patch
  // reaches is kept where another wall has it behind (a concave corner), not where it would
  // stand in the fluid (a convex one).
  std::vector<const ParamSet*> dummy_decl;
  std::vector<bool> dummy_solid;  // a plane, or a patch with solid_behind: solid to any depth behind
  void add_dummy_walls() {
    const ParamSet& dom = in["domain"];
    const Vec<D> dlo = dom.vec<D>("min"), dhi = dom.vec<D>("max");
    for (std::size_t k = 0; k < dummy_walls.size(); ++k) {
      const AnalyticWall<D>& w = dummy_walls[k];
      const std::size_t begin = bpts.size();
      for (const auto& p : wall_layers<D>(w, anchor, dx, depth, dlo, dhi)) {
        bool keep = within_outline(w, p, 0.0);
        // (not a gate's: its corners would go with it and leave holes in its neighbours)
        for (std::size_t m = 0; m < dummy_walls.size() && !keep && !w.gate; ++m)
          keep = m != k && depth_behind(dummy_walls[m], p) > 0 && within_outline(dummy_walls[m], p, 0.0);
        if (!keep) continue;
        bpts.push_back(p);
        btag.push_back(w.tag);
      }
      parts.push_back({dummy_decl[k]->where("point"), fmt::format("the [[wall]] '{}'", tags[w.tag]), begin,
                       bpts.size(), false});
    }
  }

  std::vector<RigidBody<D>> bodies;
  std::vector<MotionTable> body_tables;  // of a motion = "table" (empty for the others)
  std::vector<std::pair<Vec<D>, std::int32_t>> body_pts;  // body particles (kept apart: kind Body)

  // Rigid bodies (Section 2.3): boxes of boundary particles, kept out of the fluid like solids.
  void add_bodies() {
    const double two_h = 2.0 * h;
    for (const ParamSet& e : in.list("body")) {
      const auto [lo, hi] = box_corners<D>(e);  // placement_checks.hpp
      if (tag_index.count(e.str("tag")))
        throw InputError(fmt::format("{}: the tag '{}' is already used; a body needs a tag of its own",
                                     e.where("tag"), e.str("tag")));
      RigidBody<D> b;
      b.name = e.str("tag");
      b.tag = tag(b.name);
      b.mass = D == 2 ? e.real("mass") / e.real("width") : e.real("mass");
      const std::string motion = e.str("motion");
      for (int d = 0; d < D; ++d)
        b.free[d] = motion == "translation" || (motion == "vertical" && d == up_axis<D>());
      b.pos = lo;
      b.floor = e.real("floor");
      b.stop_gap = e.real("stop_gap") > 0 ? e.real("stop_gap") : two_h;
      body_tables.push_back(body_motion_table(e));  // a prescribed motion (body/motion_from_case.hpp)
      b.motion = motion_from_case<D>(e, body_tables.back(), g);
      if (b.motion && b.motion->hinge()) {  // its moment comes from eq. (6) on its own particles only
        const char* why = e.str("representation") == "analytic" ? "representation = \"analytic\" (allowed: \"particles\")"
                          : dummy ? "boundary = \"dummy\" (allowed: \"repulsive\")"
                          : mirror.on() ? "a symmetry plane (allowed: symmetry_axis = \"none\")" : nullptr;
        if (why)
          throw InputError(fmt::format("{}: motion = \"{}\" turns the body about its hinge, which is not done with {}",
                                       e.where("motion"), e.str("motion"), why));
      }
      if (!b.motion && lo[up_axis<D>()] - b.floor < b.stop_gap)
        throw InputError(fmt::format("{}: the body's bottom is already within stop_gap = {:g} m of the floor",
                                     e.where("min"), b.stop_gap));
      bodies.push_back(b);
      if (e.str("representation") == "analytic") {
        if (dummy)
          throw InputError(e.where("representation") + ": an analytic body exerts eq. (6), and boundary = \"dummy\" "
                                                        "needs its particles (allowed: representation = \"particles\")");
        for (const auto& f : box_faces<D>(lo, hi, b.tag)) {  // they move with it (Simulation, by the tag)
          walls.push_back(f);
          wall_decl.push_back(&e);
        }
        solids.emplace_back(lo, hi);
        continue;
      }
      const std::size_t begin = body_pts.size();
      for (const auto& p : dummy ? box_layers<D>(lo, hi, dx, depth) : sample_box_surface<D>(lo, hi, ds))
        body_pts.emplace_back(p, b.tag);
      parts.push_back({e.where("min"), fmt::format("the [[body]] '{}'", b.name), begin, body_pts.size(), true});
      solids.emplace_back(lo, hi);
    }
  }

  void add_boxes() {
    for (const ParamSet& b : in.list("box")) {
      const auto [lo, hi] = box_corners<D>(b);
      const int t = tag(b.str("tag"));
      const std::size_t begin = bpts.size();
      for (const auto& p : dummy ? box_layers<D>(lo, hi, dx, depth) : sample_box_surface<D>(lo, hi, ds)) {
        bpts.push_back(p);
        btag.push_back(t);
      }
      parts.push_back({b.where("min"), fmt::format("the [[box]] '{}'", b.str("tag")), begin, bpts.size(), false});
      solids.emplace_back(lo, hi);
    }
  }

  void add_meshes() {
    const auto& list = in.list("mesh");
    if (list.empty()) return;
    if constexpr (D != 3) {
      throw InputError(fmt::format("{}:{}: [[mesh]] is for 3D cases only; this case is {}D", list.front().file,
                                   list.front().line, D));
    } else {
      const MeshLoader& load = mesh_loader();
      if (!load)
        throw InputError(list.front().where("file") +
                         ": this program was built without mesh support (configure with SPH_WITH_MESH=ON)");
      for (const ParamSet& m : list) {
        namespace fs = std::filesystem;
        fs::path file(m.str("file"));
        if (file.empty()) throw InputError(m.where("file") + ": no mesh file given");
        if (file.is_relative()) file = fs::path(in.file).parent_path() / file;
        std::error_code ec;
        if (!fs::is_regular_file(file, ec))
          throw InputError(fmt::format("{}: mesh file '{}' not found", m.where("file"), file.string()));
        MeshRequest req;
        req.file = file.string();
        req.where = m.where("file");
        req.scale = m.real("scale");
        req.translate = m.vec<3>("translate");
        req.rotate_z_deg = m.real("rotate_z");
        req.rotate_deg = m.vec<3>("rotate");
        for (int d = 0; d < 3; ++d)
          if (!(std::abs(req.rotate_deg[d]) <= 360.0))
            throw InputError(fmt::format("{} = [{:g}, {:g}, {:g}] is out of range; allowed: each angle in [-360, 360] "
                                         "deg", m.where("rotate"), req.rotate_deg[0],
                                         req.rotate_deg[1], req.rotate_deg[2]));
        if (req.rotate_z_deg != 0.0 && !req.rotate_deg.isZero(0.0))
          throw InputError(fmt::format("{}: rotate_z and rotate are both given; allowed: one of them (rotate_z "
                                       "turns about the file's origin, rotate = [0, 0, angle] about the part's centre)",
                                       m.where("rotate")));
        req.has_centre = m.has("centre");
        if (req.has_centre) req.centre = m.vec<3>("centre");
        req.tag = m.str("tag");
        req.solid = m.str("fill") == "solid";
        req.allow_open = m.flag("allow_open");
        req.spacing = ds;
        req.inset = m.real("inset") * dx;
        if (dummy && req.inset > 0)
          throw InputError(fmt::format("{} = {:g}: the dummy model already fills the solid and keeps the fluid dx/2 "
                                       "from its surface (allowed: inset = 0 with boundary = \"dummy\")",
                                       m.where("inset"), m.real("inset")));
        if (dummy) {
          req.dummy_depth = depth;
          for (int d = 0; d < 3; ++d) req.dummy_anchor[d] = anchor[d];
        }
        auto solid = load(req);
        if (solid->points.empty())
          throw InputError(fmt::format("{}: the mesh '{}' yields no boundary particle at the boundary spacing {:g} m "
                                       "(scale = {:g}: is it smaller than the spacing?); allowed: a solid several "
                                       "spacings across (check scale, or decrease [resolution] h)",
                                       m.where("file"), m.str("file"), ds, req.scale));
        const std::size_t begin = bpts.size();
        std::vector<std::size_t> per_part(solid->part_names.size(), 0);
        for (int k : solid->point_part) ++per_part.at(static_cast<std::size_t>(k));
        for (std::size_t k = 0; k < per_part.size(); ++k)
          if (per_part[k] == 0)  // a wall thinner than the rows of particles that would make it
            throw InputError(fmt::format(
                "{}: the part '{}' of mesh '{}' holds no boundary particle at {} = {:g} m{}; allowed: parts at "
                "least that thick (decrease [resolution] h){}", m.where("file"), solid->part_names[k], m.str("file"),
                dummy ? "dx" : "the boundary spacing", ds,
                dummy ? " (boundary = \"dummy\" fills each solid with rows of particles at dx)" : "",
                dummy ? ", or boundary = \"repulsive\", whose particles lie on the surface" : ""));
        std::vector<int> part_tag;
        for (const auto& name : solid->part_names) {
          check_mesh_part_name(m.where("file"), req.file, name, m.str("prefix"));
          part_tag.push_back(tag(m.str("prefix") + name));
        }
        for (std::size_t k = 0; k < solid->points.size(); ++k) {
          bpts.push_back(solid->points[k]);
          btag.push_back(part_tag.at(solid->point_part[k]));
        }
        parts.push_back({m.where("file"), fmt::format("the mesh '{}'", m.str("file")), begin, bpts.size(), false});
        check_openings(m, *solid);
        meshes.push_back(std::move(solid));
      }
    }
  }

  // opening_check.hpp: a region the fluid cannot enter at this h because every opening to it is
  // narrower than one column of particles between the gaps it keeps from the walls (2 keep + dx);
  // said with the h that opens it (a geometric rule: how wide an opening must be to carry the
  // flow as at a fine h is for the convergence study, issue 21).
  void check_openings(const ParamSet& m, const SolidProvider& solid) {
    const double keep = dummy ? 0.5 * dx : r0 - solid.inset, pass = keep + 0.5 * dx;
    for (const ClosedRegion& r : closed_regions(solid, pass, std::pow(3.0 * pass, 3))) {
      std::size_t near = 0;  // the part nearest the opening
      for (std::size_t k = 1; k < solid.points.size(); ++k)
        if ((solid.points[k] - r.opening).squaredNorm() < (solid.points[near] - r.opening).squaredNorm()) near = k;
      const std::string part = solid.points.empty() ? "?" : m.str("prefix") + solid.part_names.at(solid.point_part.at(near));
      warnings.push_back(fmt::format(
          "{}: warning: mesh '{}': a region of {:.2g} m^3 around ({:.3g}, {:.3g}, {:.3g}) is reached only through "
          "openings narrower than {:.2g} m, the widest about {:.2g} m near ({:.3g}, {:.3g}, {:.3g}) (part '{}'): the "
          "fluid keeps {:g} m ({}) from every surface, and one column of particles (dx = {:g} m) does not fit between, "
          "so at h = {:g} m the region stays dry or fills late. It opens below about h = {:.2g} m",
          m.where("file"), m.str("file"), r.volume, r.inside[0], r.inside[1], r.inside[2], 2 * pass,
          2 * r.half_width, r.opening[0], r.opening[1], r.opening[2], part, keep,
          dummy ? "dx/2" : solid.inset > 0 ? "r0 - inset" : "r0", dx, h, h * r.half_width / pass));
    }
  }

  // Bytes per particle while building and running (positions, velocities, density, mass, kind,
  // tag, id, cell lists, neighbour work arrays): the figure sphgeom also prints.
  static constexpr double kBytesPerParticle = 200.0;

  static double physical_memory_bytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
    return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
  }

  // Refuses, before anything is allocated, a case whose particles would not fit in half of
  // the machine's memory (e.g. h = 1e-5 m in a 10 m box): the estimate counts the fluid
  // lattice of every [[fluid]] box and the boundary particles of every [[box]] and particle
  // patch; the error names the entry that contributes most.
  void check_memory() const {
    double total = 0, worst = -1;
    std::string worst_where, worst_what;
    auto account = [&](double n, const std::string& where, const std::string& what) {
      total += n;
      if (n > worst) { worst = n; worst_where = where; worst_what = what; }
    };
    const ParamSet& dom = in["domain"];
    const bool cropped = dom.has("crop_min") && dom.has("crop_max");
    for (const ParamSet& f : in.list("fluid")) {
      Vec<D> lo = f.vec<D>("min"), hi = f.vec<D>("max");
      if (cropped) {  // what the crop keeps
        lo = lo.cwiseMax(dom.vec<D>("crop_min"));
        hi = hi.cwiseMin(dom.vec<D>("crop_max"));
      }
      double n = 1;
      for (int d = 0; d < D; ++d) n *= hi[d] > lo[d] ? std::floor((hi[d] - lo[d]) / dx + 1e-9) + 1 : 0;
      account(n, f.where("min"),
              fmt::format("the [[fluid]] box [{}] - [{}] at dx = {:g} m holds {:.3g} lattice particles", str(lo), str(hi),
                          dx, n));
    }
    for (const std::string sec : {"box", "body"})
    for (const ParamSet& b : in.list(sec)) {
      const Vec<D> lo = b.vec<D>("min"), hi = b.vec<D>("max");
      double n = 0;
      for (int axis = 0; axis < D; ++axis) {
        double face = 1;
        for (int d = 0; d < D; ++d)
          if (d != axis) face *= std::ceil(std::abs(hi[d] - lo[d]) / ds) + 1;
        n += 2 * face;
      }
      account(n, b.where("min"),
              fmt::format("the [[{}]] [{}] - [{}] at a boundary spacing of {:g} m has {:.3g} surface particles",
                          sec, str(lo), str(hi), ds, n));
    }
    for (const ParamSet& w : in.list("wall")) {
      if (w.str("representation") != "particles") continue;
      double n = 1;
      for (const auto& e : w.get("edges").vecs) {
        double l2 = 0;
        for (double x : e) l2 += x * x;
        n *= std::ceil(std::sqrt(l2) / ds) + 1;
      }
      account(n, w.where("edges"),
              fmt::format("the [[wall]] patch at a boundary spacing of {:g} m has {:.3g} particles", ds, n));
    }
    const double mem = physical_memory_bytes();
    if (mem <= 0) return;
    const double limit = 0.5 * mem / kBytesPerParticle;
    if (total > limit)
      throw InputError(fmt::format(
          "{}: too many particles: {}, {:.3g} particles in all, about {:.3g} GB at ~{:g} bytes/particle; "
          "allowed: at most {:.3g} particles (half of this machine's {:.3g} GB of memory); "
          "increase [resolution] h or make the boxes smaller",
          worst_where, worst_what, total, total * kBytesPerParticle / 1e9, kBytesPerParticle, limit, mem / 1e9));
  }

  CaseData<D> build(BuildSummary* sum) {
    check_has_fluid(in);  // placement_checks.hpp
    const ParamSet& dom = in["domain"];
    const auto [dlo, dhi] = box_corners<D>(dom);
    check_ordered_pairs(in);
    check_bodies<D>(in);
    check_monitor_points<D>(in);
    check_outflows<D>(in);
    check_absorbers<D>(in);
    check_open_regions<D>(in);
    check_memory();
    add_walls();
    add_boxes();
    add_bodies();
    add_meshes();
    // boundary particles: remove duplicates along shared edges (bodies kept apart)
    const std::size_t nfixed = bpts.size();
    for (const auto& [p, t] : body_pts) {
      bpts.push_back(p);
      btag.push_back(t);
    }
    auto keep = unique_points<D>(bpts, 0.25 * ds);
    check_parts_in_domain(keep, nfixed, dlo, dhi);
    std::vector<Vec<D>> bp;
    std::vector<int> bt;
    for (auto k : keep) {
      bp.push_back(bpts[k]);
      bt.push_back(btag[k]);
    }
    std::array<std::vector<double>, D> bx;
    for (int d = 0; d < D; ++d)
      for (const auto& p : bp) bx[d].push_back(p[d]);
    CellList<D> bcells;
    bcells.build(bx, bp.size(), r0);

    // the fluid's gap to the walls: r0 (eq. 6), or dx/2 in front of the dummy walls' surface
    const double keep_dist = (dummy ? 0.5 * dx : r0) * (1.0 - 1e-6);
    const bool hydro = in["physics"].str("initial_density") == "hydrostatic";
    const double mass = rho0 * std::pow(dx, D);
    const LatticeKind kind = lattice_kind(in["resolution"].str("lattice"));
    const auto lattice = make_lattice<D>(kind, dx);
    struct FluidBox {
      Vec<D> lo, hi, vel;
      InitialSolitaryWave<D> wave;  // wave = "solitary" (initial_solitary_wave.hpp)
      bool nested = false;          // wave = "from_frame": its points' state is in fsample
    };
    std::vector<FluidBox> boxes;
    std::vector<Vec<D>> fpts;
    std::vector<std::uint32_t> fsrc;  // the fluid box of each point
    std::vector<FrameSample> fsample;  // wave = "from_frame": the 2D frame's state at each point (fluid_from_frame.hpp)
    double max_height = 0;
    for (const ParamSet& f : in.list("fluid")) {
      const Vec<D> lo = f.vec<D>("min"), hi = f.vec<D>("max");
      for (int d = 0; d < D; ++d) {
        if (!(hi[d] > lo[d])) throw InputError(f.where("max") + ": must exceed 'min' in every coordinate");
        if (lo[d] < dlo[d] || hi[d] > dhi[d])
          throw InputError(fmt::format("{}: the fluid box [{}] - [{}] is not inside the domain [{}] - [{}]",
                                       f.where("min"), str(lo), str(hi), str(dlo), str(dhi)));
      }
      const Vec<D> vel = f.has("velocity") ? f.vec<D>("velocity") : Vec<D>::Zero();
      const InitialSolitaryWave<D> wave(f, g, dx);
      if (wave.on && in["damping"].flag("enabled"))
        warnings.push_back(f.where("wave") + ": warning: the damping phase (damping.enabled = true) would take the "
                                             "wave's velocity away before t = 0; set damping.enabled = false");
      max_height = std::max(max_height, hi[up_axis<D>()] - lo[up_axis<D>()]);
      std::size_t kept = 0;
      // the square lattice starts at min (its first row off a wall through min is at dx = r0); the
      // hexagonal one, whose rows are closer than dx, at min + r0 in every axis, so a box drawn to
      // the walls has whole rows at r0 from them rather than a gap of up to 2 dx
      // with dummy walls, cell-centred: the rows at dx/2 inside the box's faces
      Vec<D> origin = dummy ? Vec<D>(lo.array() + 0.5 * dx) : kind == LatticeKind::Square ? lo : Vec<D>(lo.array() + r0);
      if (mirror.on() && kind == LatticeKind::Square)  // the plane on a row or midway (symmetry_cut.hpp)
        origin[mirror.axis] += lattice_shift(origin[mirror.axis], mirror.at, dx);
      Vec<D> top = dummy ? Vec<D>(hi.array() - 0.5 * dx) : hi;
      top[up_axis<D>()] = wave.top(top[up_axis<D>()]);
      const std::unique_ptr<FluidFromFrame> from = fluid_from_frame(f);
      if (from) top[up_axis<D>()] = std::max(top[up_axis<D>()], from->top() + dx);
      const double lift = from && !dummy ? 0.5 * (dx - from->dx()) : 0.0;  // (fluid_from_frame.hpp)
      for (const auto& p : lattice_points<D>(origin, top, lattice)) {
        FrameSample sample;
        if (from && (sample = from->at(p[0], p[up_axis<D>()] - lift)).phi < 0.5) continue;
        if (!wave.holds(p) || !clear_of_boundaries(p, bp, bcells, keep_dist)) continue;
        fpts.push_back(p);
        fsrc.push_back(static_cast<std::uint32_t>(boxes.size()));
        fsample.push_back(sample);
        ++kept;
      }
      if (from) nesting_note(f, *from, lo, hi, std::vector<Vec<D>>(fpts.end() - kept, fpts.end()));
      if (kept == 0)
        throw InputError(fmt::format("{}: this fluid box holds no particle once those within {:g} m of a "
                                     "boundary are removed", f.where("min"), dummy ? 0.5 * dx : r0));
      check_wall_gaps(f, lo, hi, std::vector<Vec<D>>(fpts.end() - kept, fpts.end()), kind);
      boxes.push_back({lo, hi, vel, wave, from != nullptr});
    }
    // overlapping fluid boxes: keep the first particle at a site
    const auto fkeep = unique_points<D>(fpts, 0.25 * dx);
    // resolution.jitter: each kept site moved by its random offset, unless that takes it out of
    // its box or within r0 of a boundary
    const ParamSet& res = in["resolution"];
    const double jitter_amp = res.real("jitter") * dx;
    LatticeJitter<D> jitter(jitter_amp, static_cast<std::uint64_t>(res.integer("seed")));
    if (jitter_amp > 0)
      for (auto k : fkeep) {
        const Vec<D> moved = fpts[k] + jitter.next();
        const FluidBox& b = boxes[fsrc[k]];
        if ((moved.array() >= b.lo.array()).all() && (moved.array() <= b.hi.array()).all() &&
            clear_of_boundaries(moved, bp, bcells, keep_dist))
          fpts[k] = moved;
      }

    CaseData<D> cd;
    cd.dx = dx;
    cd.r0 = r0;
    cd.D_rep = repulsion_constants(in["physics"], dx, max_height).D;
    cd.walls = walls;
    cd.tags = tags;
    auto& P = cd.particles;
    for (auto k : fkeep) {
      const FluidBox& b = boxes[fsrc[k]];
      const double surf = b.wave.surface(fpts[k], b.hi[up_axis<D>()]);
      double rho = hydro ? rho0 + rho0 * g * (surf - fpts[k][up_axis<D>()]) / (c * c) : rho0;
      Vec<D> vel = b.vel + b.wave.velocity(fpts[k]);
      if (b.nested) {  // the 2D frame's state (fluid_from_frame.hpp)
        rho = fsample[k].rho;
        vel[0] += fsample[k].u;
        vel[up_axis<D>()] += fsample[k].w;
      }
      P.push(fpts[k], vel, mass, rho, Kind::Fluid, -1);
    }
    for (std::size_t k = 0; k < bp.size(); ++k)
      P.push(bp[k], Vec<D>::Zero(), mass, rho0, keep[k] >= nfixed ? Kind::Body : Kind::Boundary, bt[k]);
    cd.bodies = bodies;
    cd.body_tables = body_tables;
    const CropResult<D> cr = crop(cd, dom);
    const std::string sym = mirror.on() ? halve(cd) : "";
    if (sum) {
      summarize(cd, *sum);
      sum->warnings = warnings;
      sum->crop = cr.text() + crop_notes(cr) + sym;
      for (const auto& n : nesting) sum->crop += n + "\n";
    }
    return cd;
  }

  // wave = "from_frame": the 2D frame the box samples (fluid_from_frame.hpp), or none.
  std::unique_ptr<FluidFromFrame> fluid_from_frame(const ParamSet& f) {
    if (f.str("wave") != "from_frame") return nullptr;
    const std::string& name = f.str("frame");
    if (name.empty())
      throw InputError(f.where("frame") + ": wave = \"from_frame\" needs frame = \"RUN/frames/frame_NNNNNN.h5\" "
                                          "(a frame of a 2D run)");
    if (in["damping"].flag("enabled"))
      warnings.push_back(f.where("wave") + ": warning: the damping phase (damping.enabled = true) would take the "
                                           "frame's velocity away before t = 0; set damping.enabled = false");
    namespace fs = std::filesystem;
    fs::path p(name);
    if (p.is_relative()) p = fs::path(f.file).parent_path() / p;
    try {
      return std::make_unique<FluidFromFrame>(p.string());
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", f.where("frame"), e.what()));
    }
  }

  // What the nested box holds against the frame's water over the box's x-range, per unit width: in
  // 3D over the width its rows of particles cover (a row of dx each), which the gaps at side walls
  // make narrower than the box.
  void nesting_note(const ParamSet& f, const FluidFromFrame& from, const Vec<D>& lo, const Vec<D>& hi,
                    const std::vector<Vec<D>>& pts) {
    std::set<long> rows;
    for (const auto& p : pts) rows.insert(std::lround(p[1] / (0.25 * dx)));
    const double width = D == 3 ? static_cast<double>(rows.size()) * dx : 1.0;
    const std::size_t kept = pts.size();
    const double filled = static_cast<double>(kept) * std::pow(dx, D) / width, frame = from.area(lo[0], hi[0]);
    nesting.push_back(fmt::format(
        "{}: fluid from a 2D run's frame (t = {:g} s, h = {:g} m, {} fluid particles): {:.5g} m^2 of water over x = "
        "[{:g}, {:g}], filled with {} particles = {:.5g} m^2{} ({:+.2f} %); this run's t = 0 is the frame's t = {:g} s",
        f.where("frame"), from.time(), from.h(), from.count(), frame, lo[0], hi[0], kept, filled,
        D == 3 ? " per metre of width" : "", 100.0 * (filled / frame - 1.0), from.time()));
  }

  // Every declared part keeps some boundary particle inside the domain (`keep`: the indices into
  // bpts, then body_pts from nfixed on, that survived the removal of duplicates); a mesh scaled or
  // moved out of the domain vanished without a word.
  void check_parts_in_domain(const std::vector<std::size_t>& keep, std::size_t nfixed, const Vec<D>& dlo,
                             const Vec<D>& dhi) const {
    std::vector<char> inside(bpts.size(), 0);
    for (auto k : keep) inside[k] = (bpts[k].array() >= dlo.array()).all() && (bpts[k].array() <= dhi.array()).all();
    for (const Part& p : parts) {
      const std::size_t b = p.begin + (p.body ? nfixed : 0), e = p.end + (p.body ? nfixed : 0);
      if (std::find(inside.begin() + b, inside.begin() + e, 1) != inside.begin() + e) continue;
      Vec<D> lo = Vec<D>::Constant(1e300), hi = Vec<D>::Constant(-1e300);
      for (std::size_t k = b; k < e; ++k) {
        lo = lo.cwiseMin(bpts[k]);
        hi = hi.cwiseMax(bpts[k]);
      }
      throw InputError(fmt::format("{}: {} has no particle inside the domain [{}] - [{}] (its {} particles lie in "
                                   "[{}] - [{}]); allowed: a part with particles within [domain] min, max",
                                   p.where, p.what, str(dlo), str(dhi), e - b, str(lo), str(hi)));
    }
  }

  // wall_gap.hpp: the gap between the box's kept particles and each plane wall that chops it
  // should be r0 on every face; a warning says where it is wider and by how much.
  void check_wall_gaps(const ParamSet& f, const Vec<D>& lo, const Vec<D>& hi, const std::vector<Vec<D>>& pts,
                       LatticeKind kind) {
    const char* ax[] = {"x", "y", "z"};
    const double tol = 0.05 * dx;
    for (std::size_t k = 0; k < walls.size(); ++k) {
      if (mirror.on() && std::abs(walls[k].normal[mirror.axis]) > 0.999 && walls[k].point[mirror.axis] > mirror.at)
        continue;  // beyond the symmetry plane: the fluid there is dropped
      const auto gap = wall_gap<D>(lo, hi, pts, walls[k], r0);
      // wider than r0 + dx: the fluid does not reach this wall (a ramp or a solid lies between)
      if (!gap || *gap - r0 <= tol || *gap > r0 + dx + tol) continue;
      const Vec<D>& n = walls[k].normal;
      int axis = -1;
      for (int d = 0; d < D; ++d)
        if (std::abs(std::abs(n[d]) - 1) < 1e-9) axis = d;
      std::string face = axis >= 0 ? fmt::format("{} {} face", ax[axis], n[axis] < 0 ? "max" : "min")
                                   : fmt::format("face toward the wall of normal [{}]", str(n));
      std::string fix;
      if (axis >= 0 && kind == LatticeKind::Square) {  // the wall r0 beyond the last column, or the next
        double last = n[axis] < 0 ? -1e300 : 1e300;
        for (const auto& p : pts) last = n[axis] < 0 ? std::max(last, p[axis]) : std::min(last, p[axis]);
        const double s = n[axis] < 0 ? 1.0 : -1.0;
        fix = fmt::format(" (e.g. the wall at {} = {:g} or {:g})", ax[axis], last + s * r0, last + s * (r0 + dx));
      }
      warnings.push_back(fmt::format(
          "{}: warning: the fluid leaves a gap of {:.3g} m on its {} to the wall of {}, {:.3g} m more than r0 = {:g} m, "
          "the gap at a wall the lattice meets after a whole number of rows: the water falls into it and shoots up "
          "the wall; make the box a whole number of dx = {:g} m long between the walls{}", f.where("max"), *gap, face, wall_decl[k]->where("point"), *gap - r0,
          r0, dx, fix));
    }
  }

  // [domain] crop_min, crop_max (crop.hpp): drop the particles outside the box.
  CropResult<D> crop(CaseData<D>& cd, const ParamSet& dom) const {
    const bool has_lo = dom.has("crop_min"), has_hi = dom.has("crop_max");
    if (!has_lo && !has_hi) return {};
    if (!has_lo || !has_hi)
      throw InputError(dom.where(has_lo ? "crop_min" : "crop_max") +
                       ": give both crop_min and crop_max (the corners of the box to keep)");
    const Vec<D> lo = dom.vec<D>("crop_min"), hi = dom.vec<D>("crop_max");
    for (int d = 0; d < D; ++d)
      if (!(hi[d] > lo[d])) throw InputError(dom.where("crop_max") + ": must exceed 'crop_min' in every coordinate");
    // a body inside the box stays whole; a fixed one of particles wholly outside it is dropped (it
    // cannot act on what is kept: the cut flume of pipelines/houses); any other is refused
    std::vector<std::string> gone;
    for (const ParamSet& b : in.list("body")) {
      const Vec<D> bl = b.vec<D>("min"), bh = b.vec<D>("max");
      bool inside = true, apart = false;
      for (int d = 0; d < D; ++d) {
        inside = inside && bl[d] >= lo[d] && bh[d] <= hi[d];
        apart = apart || bh[d] <= lo[d] || bl[d] >= hi[d];
      }
      if (inside) continue;
      if (apart && b.str("motion") == "fixed" && b.str("representation") == "particles") {
        gone.push_back(b.str("tag"));
        continue;
      }
      if (apart && b.str("motion") == "fixed") continue;  // analytic faces: no particles to cut
      throw InputError(fmt::format("{}: the body '{}' [{}] - [{}] is not inside the crop box [{}] - [{}] "
                                   "([domain] crop_min, crop_max); a body cannot be cut (allowed: a body inside "
                                   "the box, or a fixed one wholly outside it, which is dropped)",
                                   b.where("min"), b.str("tag"), str(bl), str(bh), str(lo), str(hi)));
    }
    for (const std::string& name : gone) drop_body(cd, name);
    CropResult<D> r = crop_particles<D>(cd.particles, lo, hi);
    r.bodies_dropped = gone;
    if (cd.particles.count(Kind::Fluid) == 0)
      throw InputError(fmt::format("{}: the crop box [{}] - [{}] holds no fluid particle", dom.where("crop_min"),
                                   str(lo), str(hi)));
    return r;
  }

  // Removes the body `name` with its particles and motion table.
  static void drop_body(CaseData<D>& cd, const std::string& name) {
    for (std::size_t k = 0; k < cd.bodies.size(); ++k) {
      if (cd.bodies[k].name != name) continue;
      auto& P = cd.particles;
      std::vector<std::uint32_t> rest;
      for (std::size_t i = 0; i < P.size(); ++i)
        if (P.tag[i] != cd.bodies[k].tag) rest.push_back(static_cast<std::uint32_t>(i));
      P.permute(rest);
      cd.bodies.erase(cd.bodies.begin() + static_cast<long>(k));
      if (k < cd.body_tables.size()) cd.body_tables.erase(cd.body_tables.begin() + static_cast<long>(k));
      return;
    }
  }

  // The [[body]] entry of a built body (bodies a crop dropped have none left in cd.bodies).
  const ParamSet& body_decl(const RigidBody<D>& b) const {
    for (const ParamSet& e : in.list("body"))
      if (e.str("tag") == b.name) return e;
    throw std::logic_error("no [[body]] entry for the body '" + b.name + "'");
  }

  // [domain] symmetry_axis (symmetry_cut.hpp): the particles beyond the plane dropped, a body
  // across it keeps the mass of its kept part and cannot move along the normal, one beyond it is
  // dropped; a monitor point beyond it is refused. Returns the report's line.
  std::string halve(CaseData<D>& cd) const {
    const int a = mirror.axis;
    const char* ax[] = {"x", "y", "z"};
    const double tol = 1e-6 * dx;
    for (const ParamSet& m : in.list("monitor"))
      if (m.has("point") && m.vec<D>("point")[a] > mirror.at + tol)
        throw InputError(fmt::format("{}: the point lies beyond the symmetry plane {} = {:g} ([domain] symmetry_axis); "
                                     "allowed: points with {} <= {:g} (the mirror image of this one: {} = {:g})",
                                     m.where("point"), ax[a], mirror.at, ax[a], mirror.at, ax[a],
                                     mirror.reflect(m.vec<D>("point")[a])));
    std::string notes;
    std::vector<std::string> gone;
    for (std::size_t k = 0; k < cd.bodies.size(); ++k) {
      RigidBody<D> b = cd.bodies[k];
      const ParamSet& decl = body_decl(b);
      const double lo = decl.vec<D>("min")[a], hi = decl.vec<D>("max")[a];
      if (lo >= mirror.at - tol) {
        if (decl.str("representation") == "analytic")
          throw InputError(fmt::format("{}: the analytic body '{}' lies beyond the symmetry plane {} = {:g}; allowed: "
                                       "bodies across the plane or on the kept side {} < {:g}", decl.where("min"),
                                       b.name, ax[a], mirror.at, ax[a], mirror.at));
        gone.push_back(b.name);
        notes += fmt::format("  the body '{}' lies beyond the plane: dropped (its mirror twin stands for it)\n", b.name);
        continue;
      }
      if (hi > mirror.at + tol) {
        const double f = (mirror.at - lo) / (hi - lo);
        notes += fmt::format("  the body '{}' across the plane: mass {:g} -> {:g} {} (the kept {:.3g}), fixed along {}\n",
                             b.name, b.mass, b.mass * f, D == 2 ? "kg/m" : "kg", f, ax[a]);
        b.mass *= f;
        b.free[a] = false;
      }
      cd.bodies[k] = b;
    }
    for (const std::string& name : gone) drop_body(cd, name);
    const SymmetryCut c = cut_at_plane<D>(cd.particles, mirror, !dummy, ds);
    return c.text(ax[a], mirror.at) + notes;
  }

  // A note for every crop face that cuts through fluid with no analytic plane along it: the water
  // will run out through the cut.
  std::string crop_notes(const CropResult<D>& r) const {
    std::string out;
    const char* ax[] = {"x", "y", "z"};
    for (int f = 0; f < 2 * D; ++f) {
      if (r.fluid_by_face[f] == 0) continue;
      const int d = f / 2;
      const double at = f % 2 ? r.hi[d] : r.lo[d];
      bool wall = false;
      for (const auto& w : walls) {
        if (w.type != AnalyticWall<D>::Type::Plane) continue;
        const double inward = f % 2 ? -w.normal[d] : w.normal[d];
        wall = wall || (inward > 0.999 && std::abs(w.point[d] - at) <= dx);
      }
      if (!wall)
        out += fmt::format("note: the crop cuts through fluid at {} = {:g} ({} fluid particles dropped there) and no "
                           "analytic wall lies along it: the water will run out through the cut; declare a [[wall]] "
                           "there, or an [[outflow]]\n", ax[d], at, r.fluid_by_face[f]);
    }
    return out;
  }

  bool clear_of_boundaries(const Vec<D>& p, const std::vector<Vec<D>>& bp, const CellList<D>& bcells,
                           double keep_dist) const {
    for (const auto& w : walls) {
      Vec<D> n;
      if (w.distance(p, n) < keep_dist) return false;
    }
    for (std::size_t k = 0; k < dummy_walls.size(); ++k) {  // behind a dummy wall, or within keep_dist in front
      const double z = depth_behind(dummy_walls[k], p);       // (a plate: only as deep as its rows)
      if (z > -keep_dist && (dummy_solid[k] || z < depth + keep_dist) && within_outline(dummy_walls[k], p, 0.0))
        return false;
    }
    for (const auto& w : ground) {  // behind the patch and within its outline
      const Vec<D> rel = p - w.point;
      bool within = rel.dot(w.normal) < 0;
      for (const auto& e : w.edges) {
        const double s = rel.dot(e) / e.squaredNorm();
        within = within && s >= 0 && s <= 1;
      }
      if (within) return false;
    }
    for (const auto& [lo, hi] : solids) {
      bool inside = true;
      for (int d = 0; d < D; ++d) inside = inside && p[d] > lo[d] - keep_dist && p[d] < hi[d] + keep_dist;
      if (inside) return false;
    }
    if constexpr (D == 3)
      for (const auto& m : meshes)
        if (m->blocks(p, keep_dist)) return false;
    bool near = false;
    bcells.for_each_near(p, [&](std::uint32_t j) {
      if (!near && (bp[j] - p).norm() < keep_dist) near = true;
    });
    return !near;
  }

  static std::string str(const Vec<D>& v) {
    std::string s;
    for (int d = 0; d < D; ++d) s += fmt::format("{}{:g}", d ? ", " : "", v[d]);
    return s;
  }

  void summarize(const CaseData<D>& cd, BuildSummary& s) const {
    s = {};
    s.dim = D;
    s.dx = dx; s.h = h; s.r0 = r0; s.D_rep = cd.D_rep; s.boundary_spacing = ds;
    const auto& P = cd.particles;
    std::map<std::pair<int, int>, PartSummary> parts;  // (kind, tag)
    for (std::size_t i = 0; i < P.size(); ++i) {
      auto& ps = parts[{P.kind[i], P.tag[i]}];
      if (ps.count == 0) {
        ps.tag = P.tag[i] >= 0 ? tags[P.tag[i]] : "fluid";
        ps.kind = P.kind[i] == 0 ? "fluid" : P.kind[i] == 2 ? "rigid body" : "boundary particles";
        ps.lo.assign(D, 1e300);
        ps.hi.assign(D, -1e300);
      }
      ++ps.count;
      for (int d = 0; d < D; ++d) {
        ps.lo[d] = std::min(ps.lo[d], P.x[d][i]);
        ps.hi[d] = std::max(ps.hi[d], P.x[d][i]);
      }
      if (P.kind[i] == 0) { ++s.fluid; s.fluid_mass += P.m[i]; } else { ++s.boundary; }
    }
    for (auto& [k, ps] : parts) s.parts.push_back(ps);
    for (const auto& w : walls) {
      PartSummary ps;
      ps.tag = tags[w.tag];
      ps.kind = w.type == AnalyticWall<D>::Type::Plane ? "analytic plane" : "analytic patch";
      s.parts.push_back(ps);
    }
    s.walls = walls.size();
  }
};

}  // namespace

std::string BuildSummary::text() const {
  std::string out = fmt::format("h = {:g} m, dx = {:g} m, boundary spacing = {:g} m, r0 = {:g} m, D = {:g} m^2/s^2\n",
                                h, dx, boundary_spacing, r0, D_rep);
  out += fmt::format("{:<20} {:<20} {:>10}  bounding box\n", "part", "kind", "particles");
  for (const auto& p : parts) {
    std::string bb;
    if (!p.lo.empty()) {
      bb = "[";
      for (size_t d = 0; d < p.lo.size(); ++d) bb += fmt::format("{}{:.4g}", d ? ", " : "", p.lo[d]);
      bb += "] - [";
      for (size_t d = 0; d < p.hi.size(); ++d) bb += fmt::format("{}{:.4g}", d ? ", " : "", p.hi[d]);
      bb += "]";
    }
    out += fmt::format("{:<20} {:<20} {:>10}  {}\n", p.tag, p.kind, p.count, bb);
  }
  out += fmt::format("total: {} fluid, {} boundary particles, {} analytic walls; fluid mass {:.4g} {}\n", fluid,
                     boundary, walls, fluid_mass, dim == 2 ? "kg/m (2D: per unit width)" : "kg");
  return out + crop;
}

template <int D>
CaseData<D> build_case(const CaseInput& in, BuildSummary* summary) {
  Builder<D> b(in);
  return b.build(summary);
}

template CaseData<2> build_case<2>(const CaseInput&, BuildSummary*);
template CaseData<3> build_case<3>(const CaseInput&, BuildSummary*);

}  // namespace sph
