#include "params/case_input.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "params/case_source.hpp"
#include "params/did_you_mean.hpp"
#include "params/input_error.hpp"
#include "params/param_scope.hpp"
#include "params/name_rule.hpp"
#include "params/unit_hint.hpp"

namespace sph {

const ParamSet& CaseInput::operator[](const std::string& s) const {
  auto it = single.find(s);
  if (it == single.end()) throw std::logic_error("no section [" + s + "]");
  return it->second;
}

const std::vector<ParamSet>& CaseInput::list(const std::string& s) const {
  static const std::vector<ParamSet> empty;
  auto it = arrays.find(s);
  return it == arrays.end() ? empty : it->second;
}

namespace {

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

std::string allowed_keys(const SectionDecl& s) {
  std::string out;
  for (const auto& p : s.params) out += (out.empty() ? "" : ", ") + p.key;
  return out;
}

// "; did you mean 'end'?" for a key close to one of the section's, else ""
std::string key_suggestion(const SectionDecl& s, const std::string& key) {
  std::vector<std::string> keys;
  for (const auto& p : s.params) keys.push_back(p.key);
  const std::string k = closest_name(key, keys);
  return k.empty() ? "" : fmt::format("; did you mean '{}'?", k);
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& what) {
  throw InputError(fmt::format("{}:{}: {}", file, line, what));
}

std::vector<double> read_numbers(const toml::node& n, const std::string& file, const std::string& ctx) {
  const toml::array* a = n.as_array();
  if (!a) fail(file, line_of(n), ctx + ": expected an array of numbers such as [0.0, 1.0]");
  std::vector<double> v;
  for (const auto& e : *a) {
    if (auto d = e.value<double>()) {
      if (!std::isfinite(*d)) fail(file, line_of(e), ctx + ": values must be finite numbers");
      v.push_back(*d);
    } else {
      fail(file, line_of(e), ctx + ": expected a number in the array");
    }
  }
  return v;
}

ParamValue read_value(const ParamDecl& d, const toml::node& n, const std::string& file, const std::string& sec) {
  const std::string ctx = fmt::format("[{}] {}", sec, d.key);
  ParamValue v;
  v.type = d.type;
  v.line = line_of(n);
  auto type_error = [&] {
    std::ostringstream os;
    n.visit([&](auto&& el) { os << el; });
    std::ostringstream ty;
    ty << n.type();
    std::string hint;
    // a number written with its unit, h = "0.01 m": say how to write it
    if (n.is_string() && (d.type == ParamType::Real || d.type == ParamType::Integer)) {
      const std::string sv = n.value<std::string>().value_or("");
      if (const auto num = value_in_unit(sv, d.unit))  // "2 cm" -> 0.02 (unit_hint.hpp)
        hint = fmt::format("; write the number without quotes or unit: {} = {:g}{}", d.key, *num,
                           d.unit == "-" ? "" : " (the unit is " + d.unit + ")");
      else if (d.unit != "-")
        hint = fmt::format("; write the number in {} without quotes or unit, e.g. {} = {}", d.unit, d.key,
                           d.default_text().empty() ? "1.0" : d.default_text());
    }
    fail(file, v.line, fmt::format("{}: expected {} ({}), got {} {}{}", ctx, type_name(d.type), d.range_text(),
                                   ty.str(), os.str(), hint));
  };
  switch (d.type) {
    case ParamType::Real: {
      auto x = n.value<double>();
      if (!x || n.is_boolean()) type_error();
      v.num = *x;
      break;
    }
    case ParamType::Integer: {
      if (!n.is_integer()) type_error();
      v.num = static_cast<double>(*n.value<int64_t>());
      break;
    }
    case ParamType::Boolean: {
      if (!n.is_boolean()) type_error();
      v.num = *n.value<bool>() ? 1.0 : 0.0;
      break;
    }
    case ParamType::String:
    case ParamType::Choice: {
      if (!n.is_string()) type_error();
      v.str = *n.value<std::string>();
      break;
    }
    case ParamType::Vector: v.vecs.push_back(read_numbers(n, file, ctx)); break;
    case ParamType::ChoiceList: {
      const toml::array* a = n.as_array();
      if (!a) type_error();
      for (const auto& e : *a) {
        if (!e.is_string())
          fail(file, line_of(e), fmt::format("{}: expected an array of strings ({})", ctx, d.range_text()));
        v.strs.push_back(*e.value<std::string>());
      }
      break;
    }
    case ParamType::VectorList: {
      const toml::array* a = n.as_array();
      if (!a) type_error();
      for (const auto& e : *a) v.vecs.push_back(read_numbers(e, file, ctx));
      break;
    }
  }
  return v;
}

// A value for a message: control and non-ASCII bytes as \xNN (a newline would break the line).
std::string printable(const std::string& s) {
  std::string out;
  for (unsigned char c : s) out += c >= 0x20 && c < 0x7f ? std::string(1, static_cast<char>(c)) : fmt::format("\\x{:02x}", c);
  return out;
}

void check_value(const ParamDecl& d, const ParamValue& v, const std::string& file, const std::string& sec) {
  const std::string ctx = fmt::format("[{}] {}", sec, d.key);
  if (d.type == ParamType::Real || d.type == ParamType::Integer) {
    bool ok = std::isfinite(v.num) && v.num <= d.max && (d.min_exclusive ? v.num > d.min : v.num >= d.min);
    if (!ok) fail(file, v.line, fmt::format("{} = {:g} is out of range; allowed: {}{}", ctx, v.num,
                                            d.range_text(), d.unit == "-" ? "" : " " + d.unit));
  }
  if (d.type == ParamType::String && d.name != NameUse::None && !(v.str.empty() && !d.required && d.def_text.empty())) {
    const std::string why = name_problem(v.str, d.name == NameUse::Pattern);
    if (!why.empty())
      fail(file, v.line, fmt::format("{} = \"{}\" is not a valid name ({}); allowed: {}", ctx, printable(v.str), why,
                                     d.range_text()));
  }
  if (d.type == ParamType::Choice) {
    for (const auto& c : d.choices)
      if (c == v.str) return;
    fail(file, v.line, fmt::format("{} = \"{}\" is not allowed; {}", ctx, v.str, d.range_text()));
  }
  if (d.type == ParamType::ChoiceList)
    for (std::size_t k = 0; k < v.strs.size(); ++k) {
      if (std::find(d.choices.begin(), d.choices.end(), v.strs[k]) == d.choices.end())
        fail(file, v.line, fmt::format("{}: \"{}\" is not allowed; {}", ctx, v.strs[k], d.range_text()));
      if (std::find(v.strs.begin(), v.strs.begin() + k, v.strs[k]) != v.strs.begin() + k)
        fail(file, v.line, fmt::format("{}: \"{}\" is listed twice", ctx, v.strs[k]));
    }
}

ParamValue default_value(const ParamDecl& d) {
  ParamValue v;
  v.type = d.type;
  v.num = d.def;
  v.str = d.def_text;
  if ((d.type == ParamType::Vector) && !d.def_text.empty()) {
    auto t = toml::parse("v = " + d.def_text);
    v.vecs.push_back(read_numbers(*t.get("v"), "<default>", d.key));
  }
  if (d.type == ParamType::ChoiceList) {
    auto t = toml::parse("v = " + d.def_text);
    for (const auto& e : *t.get("v")->as_array()) v.strs.push_back(*e.value<std::string>());
  }
  return v;
}

ParamSet read_section(const SectionDecl& s, const toml::table* t, int header_line, const std::string& file) {
  ParamSet ps;
  ps.section = s.name;
  ps.file = file;
  ps.line = header_line;
  if (t) {
    for (const auto& [k, node] : *t) {
      const std::string key(k.str());
      const ParamDecl* d = s.find(key);
      if (!d)
        fail(file, line_of(node),
             fmt::format("unknown key '{}' in [{}]{}; allowed keys: {}", key, s.name, key_suggestion(s, key),
                         allowed_keys(s)));
      ParamValue v = read_value(*d, node, file, s.name);
      check_value(*d, v, file, s.name);
      ps.values[key] = std::move(v);
    }
  }
  for (const auto& d : s.params) {
    if (ps.values.count(d.key)) continue;
    if (d.required)
      fail(file, header_line,
           fmt::format("[{}] is missing required key '{}' ({}{}: {})", s.name, d.key, type_name(d.type),
                       d.unit == "-" ? "" : ", " + d.unit, d.help));
    ps.values[d.key] = default_value(d);
  }
  return ps;
}

void check_dims(ParamSet& ps, const SectionDecl& s, int dim) {
  for (const auto& d : s.params) {
    const auto& v = ps.values.at(d.key);
    if (d.type != ParamType::Vector && d.type != ParamType::VectorList) continue;
    for (const auto& row : v.vecs)
      if (static_cast<int>(row.size()) != dim)
        fail(ps.file, v.line ? v.line : ps.line,
             fmt::format("[{}] {}: expected {} numbers (the case is {}D), got {}", s.name, d.key, dim, dim,
                         row.size()));
  }
}

// Names declared NameUse::Unique: no two entries of one [[section]] alike (two monitors would
// write one CSV, two bodies one column of bodies.csv).
void check_unique_names(const CaseInput& in, const Schema& schema) {
  for (const auto& [name, list] : in.arrays) {
    const SectionDecl& s = *schema.find(name);
    for (const auto& d : s.params) {
      if (d.name != NameUse::Unique) continue;
      for (std::size_t b = 1; b < list.size(); ++b)
        for (std::size_t a = 0; a < b; ++a) {
          const ParamValue &va = list[a].get(d.key), &vb = list[b].get(d.key);
          if (va.str != vb.str) continue;
          const auto at = [](const ParamSet& ps, const ParamValue& v) {
            return v.line ? fmt::format("{}:{}", ps.file, v.line) : fmt::format("{}:{} (the default or --set)", ps.file, ps.line);
          };
          throw InputError(fmt::format("{}: [{}] {} = \"{}\" is already used by the [[{}]] entry at {}; each [[{}]] "
                                       "needs a {} of its own ({})", at(list[b], vb), name, d.key, printable(vb.str),
                                       name, at(list[a], va), name, d.key, d.range_text()));
        }
    }
  }
}

}  // namespace

CaseInput parse_case_text(const std::string& text, const std::string& file, const Schema& schema,
                          const std::string& dim_key) {
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    fail(file, static_cast<int>(e.source().begin.line), fmt::format("TOML syntax error: {}", e.description()));
  }
  CaseInput in;
  in.file = file;
  for (const auto& [k, node] : root) {
    const std::string name(k.str());
    const SectionDecl* s = schema.find(name);
    if (!s) {
      std::string names;
      std::vector<std::string> all;
      for (const auto& sd : schema.sections) {
        names += (names.empty() ? "" : ", ") + sd.name;
        all.push_back(sd.name);
      }
      std::string hint;
      if (const std::string c = closest_name(name, all); !c.empty()) {
        const bool arr = schema.find(c)->is_array;
        hint = fmt::format("; did you mean {}{}{}?", arr ? "[[" : "[", c, arr ? "]]" : "]");
      }
      fail(file, line_of(node), fmt::format("unknown section '{}'{}; allowed sections: {}", name, hint, names));
    }
    if (s->is_array) {
      const toml::array* a = node.as_array();
      if (!a || !a->is_array_of_tables())
        fail(file, line_of(node), fmt::format("'{}' must be written as [[{}]] entries", name, name));
      for (const auto& e : *a) in.arrays[name].push_back(read_section(*s, e.as_table(), line_of(e), file));
    } else {
      const toml::table* t = node.as_table();
      if (!t) fail(file, line_of(node), fmt::format("'{}' must be a table written as [{}]", name, name));
      in.single[name] = read_section(*s, t, line_of(node), file);
    }
  }
  for (const auto& s : schema.sections)
    if (!s.is_array && !in.single.count(s.name)) in.single[s.name] = read_section(s, nullptr, 1, file);

  const auto dot = dim_key.find('.');
  in.dim = static_cast<int>(in.single.at(dim_key.substr(0, dot)).integer(dim_key.substr(dot + 1)));
  for (const auto& [name, list] : in.arrays) {
    const SectionDecl& s = *schema.find(name);
    if (s.only_dim && s.only_dim != in.dim && !list.empty())
      fail(file, list.front().line,
           fmt::format("[[{}]] is for {}D cases only; this case is {}D", name, s.only_dim, in.dim));
  }
  for (auto& [name, ps] : in.single) check_dims(ps, *schema.find(name), in.dim);
  for (auto& [name, list] : in.arrays)
    for (auto& ps : list) check_dims(ps, *schema.find(name), in.dim);
  check_unique_names(in, schema);
  return in;
}

CaseInput parse_case_file(const std::string& path, const Schema& schema, const std::string& dim_key) {
  return parse_case_text(read_case_source(path), path, schema, dim_key);
}

void apply_override(CaseInput& in, const Schema& schema, const std::string& a) {
  if (a.find_first_of("\n\r") != std::string::npos)
    throw InputError(fmt::format("--set '{}': the value has a newline; a --set value is one line "
                                 "(section.key=value)", a));
  const auto eq = a.find('=');
  const auto dot = a.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    throw InputError(fmt::format("--set '{}': expected section.key=value, e.g. time.end=1.5, or "
                                 "section[N].key=value for the N-th (from 0) [[section]] entry", a));
  std::string sec = a.substr(0, dot);
  const std::string key = a.substr(dot + 1, eq - dot - 1), val = a.substr(eq + 1);
  long index = -1;  // entry of an array section; -1: none given
  if (const auto br = sec.find('['); br != std::string::npos) {
    const auto close = sec.find(']', br);
    try {
      index = std::stol(sec.substr(br + 1, close - br - 1));
    } catch (...) {
      index = -2;
    }
    if (close == std::string::npos || index < 0)
      throw InputError(fmt::format("--set '{}': expected section[N] with N a number from 0", a));
    sec = sec.substr(0, br);
  }
  const SectionDecl* s = schema.find(sec);
  if (!s) {
    std::vector<std::string> all;
    for (const auto& sd : schema.sections) all.push_back(sd.name);
    const std::string c = closest_name(sec, all);
    throw InputError(fmt::format("--set '{}': no section [{}]{}", a, sec,
                                 c.empty() ? "" : fmt::format("; did you mean {}.{}?", c, key)));
  }
  const ParamDecl* d = s->find(key);
  if (!d) throw InputError(fmt::format("--set '{}': unknown key '{}' in [{}]{}; allowed keys: {}", a, key, sec,
                                       key_suggestion(*s, key), allowed_keys(*s)));
  if (sec + "." + key == "case.dim")  // it fixed the length of every vector when the file was read
    throw InputError(fmt::format("--set '{}': case.dim cannot be changed on the command line; allowed: the "
                                 "dim of the case file ({}), whose vectors have {} numbers each", a, in.dim, in.dim));
  toml::table t;
  // A string key takes a bare word or path as it is (mesh.file=/abs/path); a quoted one is TOML.
  const bool text_key = d->type == ParamType::String || d->type == ParamType::Choice;
  if (text_key && (val.empty() || (val.front() != '"' && val.front() != '\''))) {
    t.insert("v", val);
  } else {
    try {
      t = toml::parse("v = " + val, std::string("--set"));
    } catch (const toml::parse_error& e) {
      throw InputError(fmt::format("--set '{}': value is not valid TOML ({})", a, e.description()));
    }
  }
  ParamValue v = read_value(*d, *t.get("v"), "--set", sec);
  v.line = 0;
  check_value(*d, v, "--set", sec);
  if (!s->is_array) {
    if (index >= 0) throw InputError(fmt::format("--set '{}': [{}] is not a [[list]] section", a, sec));
    in.single[sec].values[key] = v;
    check_dims(in.single[sec], *s, in.dim);
    return;
  }
  auto& list = in.arrays[sec];
  if (index < 0) {
    if (list.size() != 1)
      throw InputError(fmt::format("--set '{}': the case has {} [[{}]] entries; say which, e.g. {}[0].{}=...", a,
                                   list.size(), sec, sec, key));
    index = 0;
  }
  if (index >= static_cast<long>(list.size()))
    throw InputError(fmt::format("--set '{}': the case has only {} [[{}]] entries", a, list.size(), sec));
  list[index].values[key] = v;
  check_dims(list[index], *s, in.dim);
  check_unique_names(in, schema);
}

std::string describe_schema(const Schema& schema) {
  std::string out = schema.title + "\n";
  out += fmt::format("After each default, who may set the key: {} = {}; {} = {}; {} = {}.\n",
                     scope_name(ParamScope::Geometry), scope_help(ParamScope::Geometry),
                     scope_name(ParamScope::RunTime), scope_help(ParamScope::RunTime),
                     scope_name(ParamScope::Restart), scope_help(ParamScope::Restart));
  for (const auto& s : schema.sections) {
    out += fmt::format("\n{}{}{}  {}\n", s.is_array ? "[[" : "[", s.name, s.is_array ? "]]" : "]", s.help);
    for (const auto& p : s.params)
      out += fmt::format("  {:<22} {:<8} {:<26} default {:<12} {:<8} {}\n", p.key, p.unit, p.range_text(),
                         p.required ? "(required)" : p.default_text(), scope_name(p.scope.value()), p.help);
  }
  return out;
}

std::string template_toml(const Schema& schema) {
  std::string out = "# " + schema.title + "\n# Generated by `sphgeom --template` from the parameter declarations;\n"
                    "# every key, unit, range and default below comes from libsph/params/case_schema.cpp.\n";
  for (const auto& s : schema.sections) {
    out += fmt::format("\n# {}\n{}{}{}\n", s.help, s.is_array ? "[[" : "[", s.name, s.is_array ? "]]" : "]");
    for (const auto& p : s.params) {
      std::string unit = p.unit == "-" ? "" : " [" + p.unit + "]";
      out += fmt::format("# {}{}; {}{}; {}\n", p.help, unit, p.range_text(), p.required ? "; required" : "",
                         scope_help(p.scope.value()));
      if (p.required || p.default_text().empty())
        out += fmt::format("# {} = ...\n", p.key);
      else
        out += fmt::format("{} = {}\n", p.key, p.default_text());
    }
  }
  return out;
}

}  // namespace sph
