#pragma once
// The three 1/25-scale coastal house models of Liang et al. (2010), Sec. 6 and Table 2:
// traditional (continuous walls, small door and windows), original tsunami-resistant
// (0.11 m openings in the middle of both end walls, 0.05 m doors in both side walls, base
// floor raised 0.02 m) and modified tsunami-resistant (openings and doors, floor on the
// ground). Frame: x downstream (the wave comes from -x), house x in [0, floor_length],
// y in [-floor_width/2, floor_width/2], z up with z = 0 the ground. "Left" is +y (on the left
// looking downstream). Every part is a closed solid of its own; parts touch but do not
// overlap. Part names: see meshes/README.md; everything on the upstream (front) face is
// named "front_*", so a front-wall force monitor selects parts by that prefix.
#include "tri_mesh.hpp"

namespace sph::mesh {

enum class HouseDesign { Traditional, Original, Modified };

struct HouseDims {
  // Table 2 of the paper.
  double floor_length = 0.36;  // base floor area 0.36 m x 0.20 m (x by y)
  double floor_width = 0.20;
  double wall_length = 0.30;   // "cross section 0.30 m x 0.20 m": outer plan of the walls
  double wall_width = 0.20;
  double roof_length = 0.36;   // horizontal projected area of roof 0.36 m x 0.20 m
  double roof_width = 0.20;
  double height = 0.15;        // base floor (its underside) to roof top
  double floor_gap = 0.02;     // gap between base floor and ground, original design only
  double roof_slope_deg = 24.0;
  double side_door_width = 0.05;     // doors in the side walls (normal to y), resistant designs
  double end_opening_width = 0.11;   // openings in the end walls (normal to x), resistant designs
  // Choices Table 2 leaves open (documented in meshes/README.md).
  double wall_thickness = 0.01;      // 0.25 m brick wall at full scale
  double floor_thickness = 0.01;     // base floor slab
  bool ridge_along_x = true;         // ridge normal to the end walls: the end walls are gables
  double pier_size = 0.02;           // original design: square piers under the wall corners
  double trad_door_width = 0.04;     // traditional: one door centred in each side wall,
  double trad_door_height = 0.07;    //   from the floor up
  double trad_window_width = 0.04;   // traditional: one window centred in each end wall
  double trad_window_height = 0.03;
  double trad_window_sill = 0.035;   //   sill above the floor top
};

// Heights derived from the dimensions for a design.
double house_floor_bottom(HouseDesign d, const HouseDims& h);  // gap or 0
double house_eave_height(HouseDesign d, const HouseDims& h);   // top of the walls
double house_roof_top(HouseDesign d, const HouseDims& h);

// Throws sph::InputError when the dimensions do not make a house (openings wider than the
// walls, non-positive sizes, ...).
TriMesh make_house(HouseDesign design, const HouseDims& dims = {});

const char* house_design_name(HouseDesign d);  // "traditional", "original", "modified"

}  // namespace sph::mesh
