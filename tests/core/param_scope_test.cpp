// What a run may do with each key, declared once in the schema (its scope): every entry has
// one; sphrun's --set filter, what a restart may change, --describe and the template are
// derived from it.
#include <gtest/gtest.h>

#include <sstream>

#include "io/checkpoint.hpp"
#include "params/case_input.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"
#include "params/param_scope.hpp"

namespace {

using sph::ParamScope;

const sph::Schema& schema() { return sph::case_schema(); }

std::string set_error(const std::string& assignment) {
  try {
    sph::check_run_time_set(schema(), assignment);
  } catch (const sph::InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kBase = "[case]\ndim = 2\n[resolution]\nh = 0.01\n[time]\nend = 1.0\n[domain]\nmin = [0, 0]\n"
                          "max = [1, 1]\n";

}  // namespace

TEST(ParamScope, EveryEntryHasItsScope) {
  for (const auto& s : schema().sections)
    for (const auto& p : s.params) EXPECT_TRUE(p.scope.has_value()) << "[" << s.name << "] " << p.key;
}

// The rules sphrun had written by hand (sphrun.cpp, checkpoint.cpp) before they were flags.
TEST(ParamScope, AllowedKeysAsDeclared) {
  EXPECT_EQ(sph::keys_allowed(schema(), ParamScope::RunTime),
            "physics.g, physics.c, physics.alpha, physics.epsilon, physics.kernel, physics.delta, time.*, damping.*, "
            "output.*, checkpoint.*");
  EXPECT_EQ(sph::keys_allowed(schema(), ParamScope::Restart), "time.end, checkpoint.*");
  // every [[section]] entry is part of the case sphgeom builds
  for (const auto& s : schema().sections) {
    if (!s.is_array) continue;
    for (const auto& p : s.params) EXPECT_EQ(p.scope, ParamScope::Geometry) << "[[" << s.name << "]] " << p.key;
  }
}

TEST(ParamScope, FindParamNamesKeysOfSectionsAndEntries) {
  const sph::ParamDecl* c = sph::find_param(schema(), "physics.c=30");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->key, "c");
  const sph::ParamDecl* gate = sph::find_param(schema(), "wall[1].gate=true");
  ASSERT_NE(gate, nullptr);
  EXPECT_EQ(gate->key, "gate");
  EXPECT_EQ(sph::find_param(schema(), "time.ned=1"), nullptr);
  EXPECT_EQ(sph::find_param(schema(), "nonsense"), nullptr);
}

// sphrun --set: a Geometry key is refused, listing the keys the schema allows; others pass
// (an unknown key is left to apply_override, which names the allowed keys of its section).
TEST(ParamScope, RunTimeSetRefusesGeometryKeys) {
  const std::string allowed = sph::keys_allowed(schema(), ParamScope::RunTime);
  for (const std::string a : {"resolution.h=0.02", "physics.r0=0.01", "physics.D=5", "physics.rho0=1025",
                              "physics.initial_density=\"hydrostatic\"", "case.dim=3", "domain.max=[2, 2]",
                              "wall[0].gate=true", "fluid.max=[1, 1]"}) {
    const std::string e = set_error(a);
    EXPECT_NE(e.find("--set '" + a + "': only " + allowed + " can change at run time"), std::string::npos) << e;
    EXPECT_NE(e.find("re-run sphgeom"), std::string::npos) << e;
  }
  for (const std::string a : {"physics.c=30", "physics.alpha=0.01", "physics.kernel=\"wendland_c2\"", "time.end=2",
                              "time.cfl=0.2", "damping.enabled=false", "output.interval=0.1", "checkpoint.keep=3",
                              "time.ned=1", "nonsense"})
    EXPECT_EQ(set_error(a), "") << a;
}

// A restart may change exactly the Restart keys: each parameter of a run changed in turn.
TEST(ParamScope, RestartChangesOnlyRestartKeys) {
  const auto in = sph::parse_case_text(kBase, "ok.toml", schema());
  const std::string saved = sph::run_parameters(in, schema());
  std::istringstream lines(saved);
  int restart_keys = 0;
  for (std::string line; std::getline(lines, line);) {
    const std::string key = line.substr(0, line.find(" = "));
    const std::string now = std::string(saved).replace(saved.find(line), line.size(), key + " = changed");
    const bool may = sph::restart_may_change(schema(), key);
    restart_keys += may;
    EXPECT_EQ(sph::parameter_changes(saved, now, schema()).empty(), may) << key;
    EXPECT_EQ(may, sph::find_param(schema(), key)->scope == ParamScope::Restart) << key;
  }
  EXPECT_EQ(restart_keys, 4);  // time.end and the three of [checkpoint]
  EXPECT_FALSE(sph::restart_may_change(schema(), "time.ned"));
}

// --describe has a column with each key's scope, the template says it for each key.
TEST(ParamScope, DescribeAndTemplateShowTheScope) {
  const std::string d = sph::describe_schema(schema());
  for (const auto s : {ParamScope::Geometry, ParamScope::RunTime, ParamScope::Restart})
    EXPECT_NE(d.find(std::string(sph::scope_name(s)) + " = " + sph::scope_help(s)), std::string::npos) << d;
  EXPECT_NE(d.find("default 0.25         sphrun   dt <= cfl"), std::string::npos) << d;  // time.cfl
  EXPECT_NE(d.find("default 2            restart  checkpoints kept"), std::string::npos) << d;  // checkpoint.keep
  const std::string t = sph::template_toml(schema());
  for (const auto& s : schema().sections)
    for (const auto& p : s.params) {
      const std::string line = "# " + p.help;
      const auto at = t.find(line);
      ASSERT_NE(at, std::string::npos) << p.key;
      EXPECT_NE(t.substr(at, t.find('\n', at) - at).find(sph::scope_help(*p.scope)), std::string::npos) << p.key;
    }
}
