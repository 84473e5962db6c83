#pragma once
// A prescribed motion's table (CSV, `[[body]] motion = "table"`): rows "t, s" (time in s from
// the release, offset in m along the body's axis), times strictly increasing, two rows or more;
// '#' starts a comment, blank lines are skipped, a first row of names (e.g. "t_s,s_m") is a header.
// Errors name the file, the line and the column, and what is allowed (InputError).
#include <string>
#include <vector>

namespace sph {

struct MotionTable {
  std::vector<double> t, s;
};

MotionTable read_motion_table(const std::string& path);
MotionTable parse_motion_table(const std::string& text, const std::string& name);  // name: for messages

}  // namespace sph
