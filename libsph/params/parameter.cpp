#include "params/parameter.hpp"

#include <cmath>
#include <fmt/format.h>

#include "params/name_rule.hpp"

namespace sph {

const char* type_name(ParamType t) {
  switch (t) {
    case ParamType::Real: return "number";
    case ParamType::Integer: return "integer";
    case ParamType::Boolean: return "boolean";
    case ParamType::String: return "string";
    case ParamType::Choice: return "string";
    case ParamType::Vector: return "array of numbers";
    case ParamType::VectorList: return "array of arrays of numbers";
    case ParamType::ChoiceList: return "array of strings";
  }
  return "?";
}

static std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:g}", v);
}

std::string ParamDecl::range_text() const {
  switch (type) {
    case ParamType::Boolean: return "true or false";
    case ParamType::String:
      if (name == NameUse::None) return "any text";
      return name_rule_text(name == NameUse::Pattern) + (name == NameUse::Unique ? ", unique" : "") +
             (!required && def_text.empty() ? "; empty = none" : "");
    case ParamType::Choice:
    case ParamType::ChoiceList: {
      std::string s = type == ParamType::Choice ? "one of" : "any of";
      for (size_t i = 0; i < choices.size(); ++i) s += fmt::format("{}\"{}\"", i ? ", " : " ", choices[i]);
      return s;
    }
    case ParamType::Vector: return "one number per dimension";
    case ParamType::VectorList: return "list of vectors, one number per dimension each";
    default: break;
  }
  if (std::isinf(min) && std::isinf(max)) return "any value";
  return fmt::format("{}{}, {}]", min_exclusive ? "(" : "[", num(min), num(max));
}

std::string ParamDecl::default_text() const {
  if (required) return "";
  switch (type) {
    case ParamType::Real: return num(def);
    case ParamType::Integer: return fmt::format("{}", static_cast<long long>(def));
    case ParamType::Boolean: return def != 0 ? "true" : "false";
    case ParamType::String:
    case ParamType::Choice: return "\"" + def_text + "\"";
    default: return def_text;
  }
}

const ParamDecl* SectionDecl::find(const std::string& k) const {
  for (const auto& p : params)
    if (p.key == k) return &p;
  return nullptr;
}

const SectionDecl* Schema::find(const std::string& n) const {
  for (const auto& s : sections)
    if (s.name == n) return &s;
  return nullptr;
}

ParamDecl real(ParamScope scope, std::string key, std::string unit, double def, double min, double max,
               std::string help) {
  ParamDecl p;
  p.scope = scope;
  p.key = std::move(key); p.unit = std::move(unit); p.def = def; p.min = min; p.max = max; p.help = std::move(help);
  return p;
}
ParamDecl real_pos(ParamScope scope, std::string key, std::string unit, double def, double max,
                   std::string help) {
  ParamDecl p = real(scope, std::move(key), std::move(unit), def, 0.0, max, std::move(help));
  p.min_exclusive = true;
  return p;
}
ParamDecl real_req(ParamScope scope, std::string key, std::string unit, double min, double max, std::string help) {
  ParamDecl p = real(scope, std::move(key), std::move(unit), 0.0, min, max, std::move(help));
  p.required = true;
  return p;
}
ParamDecl integer(ParamScope scope, std::string key, double def, double min, double max, std::string help) {
  ParamDecl p = real(scope, std::move(key), "-", def, min, max, std::move(help));
  p.type = ParamType::Integer;
  return p;
}
ParamDecl boolean(ParamScope scope, std::string key, bool def, std::string help) {
  ParamDecl p = real(scope, std::move(key), "-", def ? 1 : 0, 0, 1, std::move(help));
  p.type = ParamType::Boolean;
  return p;
}
ParamDecl text(ParamScope scope, std::string key, std::string def, std::string help, bool required) {
  ParamDecl p;
  p.scope = scope;
  p.key = std::move(key); p.type = ParamType::String; p.def_text = std::move(def); p.help = std::move(help);
  p.required = required;
  return p;
}
ParamDecl name(ParamScope scope, std::string key, NameUse use, std::string def, std::string help, bool required) {
  ParamDecl p = text(scope, std::move(key), std::move(def), std::move(help), required);
  p.name = use;
  return p;
}
ParamDecl choice(ParamScope scope, std::string key, std::string def, std::vector<std::string> choices,
                 std::string help) {
  ParamDecl p;
  p.scope = scope;
  p.key = std::move(key); p.type = ParamType::Choice; p.def_text = std::move(def);
  p.choices = std::move(choices); p.help = std::move(help);
  return p;
}
ParamDecl vec(ParamScope scope, std::string key, std::string unit, std::string help, bool required,
              std::string def) {
  ParamDecl p;
  p.scope = scope;
  p.key = std::move(key); p.type = ParamType::Vector; p.unit = std::move(unit); p.help = std::move(help);
  p.required = required; p.def_text = std::move(def);
  return p;
}
ParamDecl vec_list(ParamScope scope, std::string key, std::string unit, std::string help, bool required) {
  ParamDecl p = vec(scope, std::move(key), std::move(unit), std::move(help), required);
  p.type = ParamType::VectorList;
  return p;
}
ParamDecl choice_list(ParamScope scope, std::string key, std::vector<std::string> def,
                      std::vector<std::string> choices, std::string help) {
  ParamDecl p;
  p.scope = scope;
  p.key = std::move(key); p.type = ParamType::ChoiceList; p.choices = std::move(choices); p.help = std::move(help);
  std::string list;
  for (std::size_t i = 0; i < def.size(); ++i) list += fmt::format("{}\"{}\"", i ? ", " : "", def[i]);
  p.def_text = fmt::format("[{}]", list);
  return p;
}

}  // namespace sph
