#pragma once
// sphrun's rules, derived from each key's scope (parameter.hpp): which keys `sphrun --set` may
// change at the start of a run, and which a restart may change. The scopes are ordered:
// a Restart key is also a RunTime key.
#include <string>

#include "params/parameter.hpp"

namespace sph {

// Short name of a scope for --describe ("sphgeom", "sphrun", "restart") and its meaning for
// the template ("set when sphgeom builds the case", ...).
const char* scope_name(ParamScope s);
const char* scope_help(ParamScope s);

// true when a key of scope `s` may change where `at` allows (Restart keys also at RunTime).
inline bool scope_allows(ParamScope s, ParamScope at) { return static_cast<int>(s) >= static_cast<int>(at); }

// The declaration named by "section.key" or "section[N].key" (a --set assignment may follow
// with "=value"); nullptr when the schema has no such key.
const ParamDecl* find_param(const Schema& schema, const std::string& name);

// The keys whose scope allows `at`, in schema order: "section.*" for a whole section, else
// "section.key" each ("physics.g, physics.c, time.*, ...").
std::string keys_allowed(const Schema& schema, ParamScope at);

// A --set of sphrun: throws InputError, listing keys_allowed(RunTime), when `assignment` sets a
// Geometry key; an assignment naming no key is left to apply_override() to explain.
void check_run_time_set(const Schema& schema, const std::string& assignment);

// Whether a restart may change "section.key" (a key the schema lacks: no).
bool restart_may_change(const Schema& schema, const std::string& name);

}  // namespace sph
