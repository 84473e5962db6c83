#include "params/param_set.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace sph {

const ParamValue& ParamSet::get(const std::string& key) const {
  auto it = values.find(key);
  if (it == values.end()) throw std::logic_error("no parameter '" + key + "' in section [" + section + "]");
  return it->second;
}

bool ParamSet::has(const std::string& key) const {
  auto it = values.find(key);
  if (it == values.end()) return false;
  if (it->second.type == ParamType::Vector || it->second.type == ParamType::VectorList)
    return !it->second.vecs.empty();
  return true;
}

std::string value_text(const ParamValue& v) {
  switch (v.type) {
    case ParamType::Real:
    case ParamType::Integer: return fmt::format("{}", v.num);
    case ParamType::Boolean: return v.num != 0 ? "true" : "false";
    case ParamType::String:
    case ParamType::Choice: return "\"" + v.str + "\"";
    case ParamType::ChoiceList: {
      std::string t = "[";
      for (std::size_t k = 0; k < v.strs.size(); ++k) t += fmt::format("{}\"{}\"", k ? ", " : "", v.strs[k]);
      return t + "]";
    }
    case ParamType::Vector:
    case ParamType::VectorList: {
      std::string t;
      for (const auto& row : v.vecs) {
        t += t.empty() ? "[" : ", [";
        for (std::size_t k = 0; k < row.size(); ++k) t += fmt::format("{}{}", k ? ", " : "", row[k]);
        t += "]";
      }
      if (v.type == ParamType::VectorList) t = "[" + t + "]";
      return t;
    }
  }
  return "";
}

std::string ParamSet::where(const std::string& key) const {
  auto it = values.find(key);
  int l = (it != values.end() && it->second.line) ? it->second.line : line;
  return fmt::format("{}:{}: [{}] {}", file, l, section, key);
}

}  // namespace sph
