#pragma once
// Validated values of one case-file section ([name] or one [[name]] entry). Every key the
// schema declares is present (defaults filled in), so the accessors never fail on a
// validated set; a wrong key is a programming error and throws std::logic_error.
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "params/parameter.hpp"

namespace sph {

struct ParamValue {
  ParamType type = ParamType::Real;
  double num = 0.0;  // Real, Integer, Boolean
  std::string str;   // String, Choice
  std::vector<std::vector<double>> vecs;  // Vector (one row), VectorList
  std::vector<std::string> strs;          // ChoiceList
  int line = 0;      // source line, 0 = default
};

class ParamSet {
 public:
  std::string section;  // section name
  std::string file;     // source file
  int line = 0;         // line of the section header (0 = section absent, all defaults)
  std::map<std::string, ParamValue> values;

  double real(const std::string& key) const { return get(key).num; }
  long integer(const std::string& key) const { return static_cast<long>(get(key).num); }
  bool flag(const std::string& key) const { return get(key).num != 0.0; }
  const std::string& str(const std::string& key) const { return get(key).str; }
  const std::vector<std::string>& strs(const std::string& key) const { return get(key).strs; }
  bool has(const std::string& key) const;  // present and not an empty optional vector
  template <int D>
  Eigen::Matrix<double, D, 1> vec(const std::string& key) const {
    const auto& v = get(key).vecs.at(0);
    Eigen::Matrix<double, D, 1> out;
    for (int d = 0; d < D; ++d) out[d] = v.at(d);
    return out;
  }
  template <int D>
  std::vector<Eigen::Matrix<double, D, 1>> vec_list(const std::string& key) const {
    std::vector<Eigen::Matrix<double, D, 1>> out;
    for (const auto& v : get(key).vecs) {
      Eigen::Matrix<double, D, 1> e;
      for (int d = 0; d < D; ++d) e[d] = v.at(d);
      out.push_back(e);
    }
    return out;
  }
  // "file:line: [section] key" for error messages about a value that passed the schema
  std::string where(const std::string& key) const;
  const ParamValue& get(const std::string& key) const;
};

// A value as TOML text (numbers with all their digits): 0.05, "cubic_spline", [0, 1], ["x", "v"].
std::string value_text(const ParamValue& v);

}  // namespace sph
