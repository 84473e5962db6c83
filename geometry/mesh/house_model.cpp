#include "house_model.hpp"

#include "box_solid.hpp"
#include "mesh_topology.hpp"
#include "params/input_error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace sph::mesh {
namespace {

Box box(double x0, double x1, double y0, double y1, double z0, double z1) {
  return {Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1)};
}

// Solid gable roof: a triangular prism along the ridge. The attic is part of the roof solid,
// its flat underside rests on the wall tops at eave height.
TriMesh gable_roof(const HouseDims& h, double eave, double top) {
  TriMesh m;
  m.source = "house roof";
  m.part_names = {"roof"};
  const double x0 = 0.5 * (h.floor_length - h.roof_length), x1 = x0 + h.roof_length;
  const double y0 = -0.5 * h.roof_width, y1 = 0.5 * h.roof_width;
  if (h.ridge_along_x) {
    for (double x : {x0, x1}) {
      m.vertices.emplace_back(x, y0, eave);
      m.vertices.emplace_back(x, y1, eave);
      m.vertices.emplace_back(x, 0.0, top);
    }
  } else {  // ridge along y: gables on the side walls
    const double xm = 0.5 * (x0 + x1);
    for (double y : {y0, y1}) {
      m.vertices.emplace_back(x0, y, eave);
      m.vertices.emplace_back(x1, y, eave);
      m.vertices.emplace_back(xm, y, top);
    }
  }
  // Two gable triangles and three rectangles; orient_outward fixes the winding.
  m.triangles = {{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}};
  m.tri_part.assign(m.triangles.size(), 0);
  orient_outward(m);
  return m;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("house dimensions: " + what);
}

}  // namespace

const char* house_design_name(HouseDesign d) {
  switch (d) {
    case HouseDesign::Traditional: return "traditional";
    case HouseDesign::Original: return "original";
    case HouseDesign::Modified: return "modified";
  }
  return "?";
}

double house_floor_bottom(HouseDesign d, const HouseDims& h) {
  return d == HouseDesign::Original ? h.floor_gap : 0.0;
}

double house_roof_top(HouseDesign d, const HouseDims& h) {
  return house_floor_bottom(d, h) + h.height;
}

double house_eave_height(HouseDesign d, const HouseDims& h) {
  const double half_span = 0.5 * (h.ridge_along_x ? h.roof_width : h.roof_length);
  return house_roof_top(d, h) - half_span * std::tan(h.roof_slope_deg * M_PI / 180.0);
}

TriMesh make_house(HouseDesign design, const HouseDims& h) {
  const double t = h.wall_thickness;
  const double zf0 = house_floor_bottom(design, h), zf1 = zf0 + h.floor_thickness;
  const double ze = house_eave_height(design, h), ztop = house_roof_top(design, h);
  const double xw0 = 0.5 * (h.floor_length - h.wall_length), xw1 = xw0 + h.wall_length;
  const double yw = 0.5 * h.wall_width, xc = 0.5 * h.floor_length;
  const bool resistant = design != HouseDesign::Traditional;

  require(h.floor_length > 0 && h.floor_width > 0 && h.height > 0 && t > 0 &&
              h.floor_thickness > 0,
          "sizes must be positive");
  require(h.roof_slope_deg > 0 && h.roof_slope_deg < 90, "roof slope must be in (0, 90) degrees");
  require(h.wall_length <= h.floor_length && h.wall_width <= h.floor_width,
          "the walls must stand on the floor");
  require(h.wall_length > 4 * t && h.wall_width > 4 * t, "walls too short for their thickness");
  require(ze > zf1 + 1e-9, fmt::format("eave height {:.4g} m is below the floor top {:.4g} m "
                                       "(roof too steep or house too low)", ze, zf1));
  if (resistant) {
    require(h.end_opening_width > 0 && yw - 0.5 * h.end_opening_width > t,
            "end-wall opening leaves no wall beside it");
    require(h.side_door_width > 0 && xc - 0.5 * h.side_door_width > xw0 + 2 * t,
            "side door leaves no wall beside it");
  } else {
    require(h.trad_door_width < h.wall_length - 4 * t && h.trad_door_height < ze - zf1,
            "traditional door does not fit the side wall");
    require(h.trad_window_width < h.wall_width - 4 * t &&
                h.trad_window_sill + h.trad_window_height < ze - zf1,
            "traditional window does not fit the end wall");
  }
  if (design == HouseDesign::Original)
    require(h.floor_gap > 0 && h.pier_size > 0 && 2 * h.pier_size < h.wall_width,
            "raised floor needs a positive gap and piers");

  TriMesh house;
  house.source = fmt::format("make_house({})", house_design_name(design));
  auto add = [&](const std::string& name, std::vector<Box> boxes, std::vector<Box> cuts = {}) {
    append(house, box_solid(boxes, cuts, name));
  };

  add("floor", {box(0, h.floor_length, -0.5 * h.floor_width, 0.5 * h.floor_width, zf0, zf1)});
  // End walls span the full width (corners included); side walls fit between them.
  const double sx0 = xw0 + t, sx1 = xw1 - t;
  if (!resistant) {
    const double wy = 0.5 * h.trad_window_width;
    const double wz0 = zf1 + h.trad_window_sill, wz1 = wz0 + h.trad_window_height;
    add("front_wall", {box(xw0, xw0 + t, -yw, yw, zf1, ze)}, {box(xw0, xw0 + t, -wy, wy, wz0, wz1)});
    add("rear_wall", {box(xw1 - t, xw1, -yw, yw, zf1, ze)}, {box(xw1 - t, xw1, -wy, wy, wz0, wz1)});
    const double dx = 0.5 * h.trad_door_width, dz1 = zf1 + h.trad_door_height;
    add("side_wall_left", {box(sx0, sx1, yw - t, yw, zf1, ze)}, {box(xc - dx, xc + dx, yw - t, yw, zf1, dz1)});
    add("side_wall_right", {box(sx0, sx1, -yw, -yw + t, zf1, ze)}, {box(xc - dx, xc + dx, -yw, -yw + t, zf1, dz1)});
  } else {
    // The openings and doors run from the floor to the eaves and break the outer wall into
    // four corner columns (Sec. 6): each is an end-wall piece plus a side-wall piece.
    const double oy = 0.5 * h.end_opening_width, dx = 0.5 * h.side_door_width;
    add("front_column_left", {box(xw0, xw0 + t, oy, yw, zf1, ze)});
    add("front_column_right", {box(xw0, xw0 + t, -yw, -oy, zf1, ze)});
    add("rear_column_left", {box(xw1 - t, xw1, oy, yw, zf1, ze)});
    add("rear_column_right", {box(xw1 - t, xw1, -yw, -oy, zf1, ze)});
    add("side_wall_left_front", {box(sx0, xc - dx, yw - t, yw, zf1, ze)});
    add("side_wall_left_rear", {box(xc + dx, sx1, yw - t, yw, zf1, ze)});
    add("side_wall_right_front", {box(sx0, xc - dx, -yw, -yw + t, zf1, ze)});
    add("side_wall_right_rear", {box(xc + dx, sx1, -yw, -yw + t, zf1, ze)});
  }
  if (design == HouseDesign::Original) {
    // The raised floor rests on four square piers under the outer wall corners.
    const double p = h.pier_size;
    add("pier_front_left", {box(xw0, xw0 + p, yw - p, yw, 0, zf0)});
    add("pier_front_right", {box(xw0, xw0 + p, -yw, -yw + p, 0, zf0)});
    add("pier_rear_left", {box(xw1 - p, xw1, yw - p, yw, 0, zf0)});
    add("pier_rear_right", {box(xw1 - p, xw1, -yw, -yw + p, 0, zf0)});
  }
  append(house, gable_roof(h, ze, ztop));
  house.source = fmt::format("make_house({})", house_design_name(design));
  house.closed = true;
  house.warnings.clear();
  return house;
}

}  // namespace sph::mesh
