#pragma once
// One declaration per case-file parameter: name, type, unit, default, allowed range, help and
// what a run may do with it (its scope). The case-file parser, its validation, `--describe`,
// the annotated template in pipelines/, sphrun's --set filter and what a restart may change
// are all generated from these declarations (see case_schema.cpp).
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace sph {

enum class ParamType { Real, Integer, Boolean, String, Choice, Vector, VectorList, ChoiceList };

// A String parameter whose value becomes a file name or a CSV field follows the name rule
// (params/name_rule.hpp): Shared (one group name on many entries), Unique (no two entries of the
// section alike: a monitor's file, a body's column), Pattern (Shared, with an optional trailing '*').
enum class NameUse { None, Shared, Unique, Pattern };

const char* type_name(ParamType t);

// What a run may do with a key (param_scope.hpp derives sphrun's rules from it):
//   Geometry: fixed when sphgeom builds the case (it shapes the particles or is kept with them);
//   RunTime:  `sphrun --set` may change it at the start of a run;
//   Restart:  it may also change on `sphrun --restart` (a restart refuses changes of the others).
enum class ParamScope { Geometry, RunTime, Restart };

struct ParamDecl {
  std::string key;
  ParamType type = ParamType::Real;
  std::string unit = "-";
  bool required = false;
  double def = 0.0;                 // Real, Integer, Boolean (0/1)
  std::string def_text;             // String, Choice; textual default for Vector and ChoiceList types ("" = none)
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;       // range (min, max] instead of [min, max]
  std::vector<std::string> choices; // Choice, ChoiceList
  NameUse name = NameUse::None;     // String: a name (an empty value only where it is the default)
  std::string help;
  std::optional<ParamScope> scope;  // declared on every entry; none is a declaration error (a test checks)

  std::string range_text() const;   // human-readable allowed values
  std::string default_text() const; // TOML text of the default ("" when required / none)
};

struct SectionDecl {
  std::string name;
  bool is_array = false;  // [[name]] (any number of entries) rather than [name]
  std::string help;
  std::vector<ParamDecl> params;
  int only_dim = 0;  // [[array]] sections: 0 = any dimension; 2 or 3 = refused in cases of another dimension
  const ParamDecl* find(const std::string& key) const;
};

struct Schema {
  std::string title;
  std::vector<SectionDecl> sections;
  const SectionDecl* find(const std::string& name) const;
};

// Builder helpers that keep the declaration tables short and readable; each takes the scope first.
ParamDecl real(ParamScope scope, std::string key, std::string unit, double def, double min, double max,
               std::string help);
ParamDecl real_pos(ParamScope scope, std::string key, std::string unit, double def, double max,
                   std::string help);  // (0, max]
ParamDecl real_req(ParamScope scope, std::string key, std::string unit, double min, double max, std::string help);
ParamDecl integer(ParamScope scope, std::string key, double def, double min, double max, std::string help);
ParamDecl boolean(ParamScope scope, std::string key, bool def, std::string help);
ParamDecl text(ParamScope scope, std::string key, std::string def, std::string help, bool required = false);
// A String parameter that is a name (see NameUse); an empty default means "none" and is allowed.
ParamDecl name(ParamScope scope, std::string key, NameUse use, std::string def, std::string help,
               bool required = false);
ParamDecl choice(ParamScope scope, std::string key, std::string def, std::vector<std::string> choices,
                 std::string help);
ParamDecl vec(ParamScope scope, std::string key, std::string unit, std::string help, bool required = true,
              std::string def = "");
ParamDecl vec_list(ParamScope scope, std::string key, std::string unit, std::string help, bool required = true);
// An array of strings, each one of `choices`, without repeats; the default lists `def`.
ParamDecl choice_list(ParamScope scope, std::string key, std::vector<std::string> def,
                      std::vector<std::string> choices, std::string help);

}  // namespace sph
