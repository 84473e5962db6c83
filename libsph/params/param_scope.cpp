#include "params/param_scope.hpp"

#include <fmt/format.h>

#include "params/input_error.hpp"

namespace sph {

const char* scope_name(ParamScope s) {
  switch (s) {
    case ParamScope::Geometry: return "sphgeom";
    case ParamScope::RunTime: return "sphrun";
    case ParamScope::Restart: return "restart";
  }
  return "?";
}

const char* scope_help(ParamScope s) {
  switch (s) {
    case ParamScope::Geometry: return "set when sphgeom builds the case";
    case ParamScope::RunTime: return "sphrun --set may change it";
    case ParamScope::Restart: return "sphrun --set and --restart may change it";
  }
  return "?";
}

const ParamDecl* find_param(const Schema& schema, const std::string& name) {
  const auto dot = name.find('.');
  if (dot == std::string::npos) return nullptr;
  std::string sec = name.substr(0, dot);
  if (const auto br = sec.find('['); br != std::string::npos) sec.resize(br);  // section[N]
  const SectionDecl* s = schema.find(sec);
  return s ? s->find(name.substr(dot + 1, name.find('=') - dot - 1)) : nullptr;
}

std::string keys_allowed(const Schema& schema, ParamScope at) {
  std::string out;
  auto add = [&](const std::string& k) { out += (out.empty() ? "" : ", ") + k; };
  for (const auto& s : schema.sections) {
    std::size_t n = 0;
    for (const auto& p : s.params) n += scope_allows(p.scope.value(), at);
    if (n == s.params.size() && n > 0) {
      add(s.name + ".*");
      continue;
    }
    for (const auto& p : s.params)
      if (scope_allows(p.scope.value(), at)) add(s.name + "." + p.key);
  }
  return out;
}

void check_run_time_set(const Schema& schema, const std::string& assignment) {
  const ParamDecl* p = find_param(schema, assignment);
  if (!p || scope_allows(p->scope.value(), ParamScope::RunTime)) return;
  throw InputError(fmt::format("--set '{}': only {} can change at run time; re-run sphgeom for the rest", assignment,
                               keys_allowed(schema, ParamScope::RunTime)));
}

bool restart_may_change(const Schema& schema, const std::string& name) {
  const ParamDecl* p = find_param(schema, name);
  return p && scope_allows(p->scope.value(), ParamScope::Restart);
}

}  // namespace sph
