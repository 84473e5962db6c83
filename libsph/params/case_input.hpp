#pragma once
// A case file read and validated against a Schema: unknown sections or keys, wrong types,
// values out of range and vectors of the wrong length are refused with an InputError that
// names the file, line, key and the allowed values.
#include <map>
#include <string>
#include <vector>

#include "params/param_set.hpp"
#include "params/parameter.hpp"

namespace sph {

struct CaseInput {
  std::string file;
  int dim = 0;
  std::map<std::string, ParamSet> single;               // [section]
  std::map<std::string, std::vector<ParamSet>> arrays;  // [[section]]

  const ParamSet& operator[](const std::string& section) const;
  const std::vector<ParamSet>& list(const std::string& section) const;
};

// Parse TOML text (file names the source in messages). `dim_key` is "section.key" of the
// integer that fixes the length of every Vector parameter (e.g. "case.dim").
CaseInput parse_case_text(const std::string& text, const std::string& file, const Schema& schema,
                          const std::string& dim_key = "case.dim");
CaseInput parse_case_file(const std::string& path, const Schema& schema,
                          const std::string& dim_key = "case.dim");

// Apply "section.key=value" overrides (command line), validated as if in the file.
void apply_override(CaseInput& in, const Schema& schema, const std::string& assignment);

// Human-readable listing of every parameter (for --describe) and the annotated TOML template.
std::string describe_schema(const Schema& schema);
std::string template_toml(const Schema& schema);

}  // namespace sph
