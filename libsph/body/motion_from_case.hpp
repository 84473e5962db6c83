#pragma once
// A [[body]] entry's motion (case_schema.cpp, section "body"): "vertical", "translation" and
// "fixed" are free under eq. (7) along those axes (a null motion); "sine", "table",
// "piston_solitary", "piston_regular" and "flap_regular" (a turn about a hinge, hinged_motion.hpp)
// are prescribed (prescribed_motion.hpp). sphgeom builds
// them to check the entry (and keeps a table in the case file); sphrun builds them again.
#include <memory>
#include <string>
#include <vector>

#include "body/body_motion.hpp"
#include "body/motion_table.hpp"
#include "params/case_input.hpp"

namespace sph {

bool prescribed_motion_name(const std::string& motion);

// The table of an entry with motion = "table", read from its file (relative to the case file's
// folder); empty for the other motions.
MotionTable body_motion_table(const ParamSet& e);

// The prescribed motion of an entry (null when free); InputError naming the key when a value it
// needs is missing or out of range.
template <int D>
std::shared_ptr<const BodyMotion<D>> motion_from_case(const ParamSet& e, const MotionTable& table, double g);

// Every body of a case its motion, matched to its [[body]] entry by name (tables[k]: body k's).
template <int D>
void attach_body_motions(const CaseInput& in, const std::vector<MotionTable>& tables, std::vector<RigidBody<D>>& bodies);

}  // namespace sph
