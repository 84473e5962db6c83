#pragma once
// The one rule for names that become file names or CSV fields (monitor, body, case, group
// names): letters, digits, '_', '-' and '.', not starting with '-' or '.', at most
// kNameMax characters. So no name reaches outside RUN/ ("../x"), hides a file or breaks a CSV.
#include <cstddef>
#include <string>

namespace sph {

constexpr std::size_t kNameMax = 64;

// The rule in words, for messages and --describe ("pattern": a trailing '*' is allowed too).
std::string name_rule_text(bool pattern = false);
// "" when `name` follows the rule, else what is wrong with it (e.g. "character '/' not allowed").
std::string name_problem(const std::string& name, bool pattern = false);

}  // namespace sph
