#pragma once
// The case file that sphgeom writes and sphrun reads (HDF5): particles, analytic walls,
// boundary-group names, the case's TOML source and every parameter as an attribute with its
// unit. Layout:
//   /particles/{x,v} (N x dim), /particles/{rho,mass} (N), /particles/{id,kind,tag}
//   /walls/{type,active,gate} (uint8), /walls/{point,normal} (Nw x dim), /walls/edges (Nw x (dim-1)*dim), /walls/tag
//   /bodies/{name (strings), tag, mass, free (N x dim uint8), pos (N x dim), floor, stop_gap}
//   /bodies/table_K (rows x 2: t, s) for body K with motion = "table"
//   /tags (strings); /parameters: attributes "<section>.<key>" and "<section>.<key>.unit"
//   root attributes: dim, dx, r0, D (resolved values), source (TOML text), source_file, overrides, format
#include <string>
#include <vector>

#include "body/motion_table.hpp"
#include "body/rigid_body.hpp"
#include "boundary/analytic_wall.hpp"
#include "core/particles.hpp"
#include "params/case_input.hpp"

namespace sph {

template <int D>
struct CaseData {
  Particles<D> particles;
  std::vector<AnalyticWall<D>> walls;
  std::vector<RigidBody<D>> bodies;
  std::vector<MotionTable> body_tables;  // per body: its motion's table (empty unless motion = "table")
  std::vector<std::string> tags;
  std::string source, source_file;  // TOML text of the case and where it came from
  std::string overrides;            // "section.key=value" lines applied on top of the source
  double dx = 0, r0 = 0, D_rep = 0;  // resolved lattice spacing and eq. (6) constants
};

template <int D>
void write_case_file(const std::string& path, const CaseData<D>& c, const CaseInput& in, const Schema& schema);

int case_file_dim(const std::string& path);  // throws InputError if the file is not a case file

template <int D>
CaseData<D> read_case_file(const std::string& path);

}  // namespace sph
