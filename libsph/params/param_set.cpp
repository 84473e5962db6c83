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

std::string ParamSet::where(const std::string& key) const {
  auto it = values.find(key);
  int l = (it != values.end() && it->second.line) ? it->second.line : line;
  return fmt::format("{}:{}: [{}] {}", file, l, section, key);
}

}  // namespace sph
