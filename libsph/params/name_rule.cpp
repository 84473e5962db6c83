#include "params/name_rule.hpp"

#include <fmt/format.h>

namespace sph {

namespace {
bool allowed(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
         c == '.';
}
}  // namespace

std::string name_rule_text(bool pattern) {
  return fmt::format("a name of 1 to {} characters A-Z a-z 0-9 _ - . not starting with '-' or '.'{}", kNameMax,
                     pattern ? ", optionally ending with '*'" : "");
}

std::string name_problem(const std::string& name, bool pattern) {
  std::string s = name;
  if (pattern && !s.empty() && s.back() == '*') s.pop_back();
  if (s.empty()) return "empty";
  if (name.size() > kNameMax) return fmt::format("{} characters, more than {}", name.size(), kNameMax);
  if (s[0] == '-' || s[0] == '.') return fmt::format("starts with '{}'", s[0]);
  for (char c : s)
    if (!allowed(c)) {
      const auto u = static_cast<unsigned char>(c);
      return u >= 0x20 && u < 0x7f ? fmt::format("character '{}' not allowed", c)
                                   : fmt::format("character 0x{:02x} not allowed", u);
    }
  return "";
}

}  // namespace sph
