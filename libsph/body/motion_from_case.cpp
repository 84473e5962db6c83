#include "body/motion_from_case.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "body/flap_regular_motion.hpp"
#include "body/piston_solitary_motion.hpp"
#include "body/prescribed_motion.hpp"
#include "body/regular_wave_motion.hpp"
#include "params/input_error.hpp"

namespace sph {

namespace {

// a value the motion needs: > 0 (its default 0 means "not given")
double needed(const ParamSet& e, const std::string& key, const char* unit) {
  const double v = e.real(key);
  if (!(v > 0))
    throw InputError(fmt::format("{}: motion = \"{}\" needs {} > 0 ({}); allowed: a positive number",
                                 e.where(key), e.str("motion"), key, unit));
  return v;
}

template <int D>
int axis_of(const ParamSet& e) {
  const std::string& a = e.str("axis");
  const int k = a == "x" ? 0 : a == "y" ? 1 : 2;
  if (k >= D) throw InputError(fmt::format("{} = \"{}\": the case is {}D; allowed: x, y", e.where("axis"), a, D));
  return k;
}

// a flap's hinge: given, on the paddle along its axis, the axis horizontal
template <int D>
Hinge<D> hinge_of(const ParamSet& e, int axis) {
  const char* names[] = {"x", "y", "z"};
  if (axis == up_axis<D>())
    throw InputError(fmt::format("{} = \"{}\": a flap turns about a horizontal line normal to 'axis', which must be "
                                 "horizontal; allowed: {}", e.where("axis"), e.str("axis"), D == 2 ? "x" : "x, y"));
  if (!e.has("hinge"))
    throw InputError(fmt::format("{}: motion = \"flap_regular\" needs hinge = [{}] (m), the point on the bed the "
                                 "flap turns about", e.where("hinge"), D == 2 ? "x, y" : "x, y, z"));
  Hinge<D> h{e.vec<D>("hinge"), axis};
  const double lo = e.vec<D>("min")[axis], hi = e.vec<D>("max")[axis];
  if (h.point[axis] < lo || h.point[axis] > hi)
    throw InputError(fmt::format("{}: the hinge's {} = {:g} m is off the paddle; allowed: {} from {:g} to {:g} m (the "
                                 "box's min and max)", e.where("hinge"), names[axis], h.point[axis], names[axis], lo, hi));
  return h;
}

}  // namespace

bool prescribed_motion_name(const std::string& m) {
  return m == "sine" || m == "table" || m == "piston_solitary" || m == "piston_regular" || m == "flap_regular";
}

MotionTable body_motion_table(const ParamSet& e) {
  if (e.str("motion") != "table") return {};
  const std::string& name = e.str("table");
  if (name.empty())
    throw InputError(fmt::format("{}: motion = \"table\" needs table = \"FILE.csv\" (rows t, s)", e.where("table")));
  namespace fs = std::filesystem;
  fs::path p(name);
  if (p.is_relative()) p = fs::path(e.file).parent_path() / p;
  try {
    return read_motion_table(p.string());
  } catch (const InputError& err) {
    throw InputError(fmt::format("{}: {}", e.where("table"), err.what()));
  }
}

template <int D>
std::shared_ptr<const BodyMotion<D>> motion_from_case(const ParamSet& e, const MotionTable& table, double g) {
  const std::string& m = e.str("motion");
  if (!prescribed_motion_name(m)) return nullptr;
  const int axis = axis_of<D>(e);
  if (m == "sine") return std::make_shared<SineMotion<D>>(axis, needed(e, "amplitude", "m"), needed(e, "period", "s"));
  if (m == "table") {
    std::vector<Vec<D>> s;
    for (double v : table.s) {
      Vec<D> o = Vec<D>::Zero();
      o[axis] = v - table.s.front();  // offsets from the first row: the body starts where it stands
      s.push_back(o);
    }
    return std::make_shared<TableMotion<D>>(table.t, std::move(s));
  }
  const double H = needed(e, "wave_height", "m"), d = needed(e, "depth", "m");
  if (m == "piston_solitary") {
    if (H / d > 0.6)
      throw InputError(fmt::format("{}: H/d = {:g} for a solitary wave; allowed: H/d <= 0.6 (Goring's first-order "
                                   "trajectory; the highest solitary wave is H/d = 0.78)", e.where("wave_height"), H / d));
    return std::make_shared<PistonSolitaryMotion<D>>(axis, H, d, g);
  }
  if (m == "flap_regular") return std::make_shared<FlapRegularMotion<D>>(hinge_of<D>(e, axis), H, needed(e, "period", "s"), d, g,
                                                                        e.real("ramp_periods") * e.real("period"));
  return std::make_shared<PistonRegularMotion<D>>(axis, H, needed(e, "period", "s"), d, g,
                                                   e.real("ramp_periods") * e.real("period"));
}

template <int D>
void attach_body_motions(const CaseInput& in, const std::vector<MotionTable>& tables, std::vector<RigidBody<D>>& bodies) {
  const double g = in["physics"].real("g");
  for (std::size_t k = 0; k < bodies.size(); ++k)
    for (const ParamSet& e : in.list("body"))
      if (e.str("tag") == bodies[k].name)
        bodies[k].motion = motion_from_case<D>(e, k < tables.size() ? tables[k] : MotionTable{}, g);
}

template std::shared_ptr<const BodyMotion<2>> motion_from_case<2>(const ParamSet&, const MotionTable&, double);
template std::shared_ptr<const BodyMotion<3>> motion_from_case<3>(const ParamSet&, const MotionTable&, double);
template void attach_body_motions<2>(const CaseInput&, const std::vector<MotionTable>&, std::vector<RigidBody<2>>&);
template void attach_body_motions<3>(const CaseInput&, const std::vector<MotionTable>&, std::vector<RigidBody<3>>&);

}  // namespace sph
