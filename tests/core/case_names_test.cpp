// Names that become file names or CSV fields (issue 20): the monitor, body, case and group
// names of a case file follow one rule, declared once in the schema (NameUse), and the
// monitor and body names are unique; a refusal names the file, line, key and the rule.
#include <gtest/gtest.h>

#include <string>

#include "params/case_input.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"
#include "params/name_rule.hpp"

namespace {

const std::string kBase = R"([case]
dim = 2
[resolution]
h = 0.01
[time]
end = 1.0
[domain]
min = [0, 0]
max = [1, 1]
)";  // 9 lines

std::string error_of(const std::string& text) {
  try {
    sph::parse_case_text(text, "names.toml", sph::case_schema());
  } catch (const sph::InputError& e) {
    return e.what();
  }
  return "";
}

std::string monitor(const std::string& name) {
  return "[[monitor]]\nname = \"" + name + "\"\ntype = \"gauge\"\npoint = [0.5, 0]\n";
}

}  // namespace

TEST(NameRule, AllowsPlainNamesOnly) {
  for (const std::string ok : {"gauge", "house_front-1", "a.b", "F2"}) EXPECT_EQ(sph::name_problem(ok), "") << ok;
  EXPECT_EQ(sph::name_problem(std::string(sph::kNameMax, 'x')), "");
  for (const std::string bad : {"", "../x", "a/b", ".hidden", "-rf", "a,b", "a\nb", "a b", "..", "\xc3\xa9"})
    EXPECT_NE(sph::name_problem(bad), "") << bad;
  EXPECT_NE(sph::name_problem(std::string(sph::kNameMax + 1, 'x')), "");
  EXPECT_EQ(sph::name_problem("house_*", true), "");
  EXPECT_NE(sph::name_problem("house_*", false), "");
  EXPECT_NE(sph::name_problem("*", true), "");
}

TEST(CaseNames, MonitorNameOutsideTheRuleIsRefusedWithLineKeyAndRule) {
  for (const char* bad : {"../energy", "../../../../tmp/x", "/tmp/abs", "a,b", "a\\nb", ".hidden", "-x"}) {
    const std::string e = error_of(kBase + monitor(bad));
    EXPECT_NE(e.find("names.toml:11"), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("[monitor] name"), std::string::npos) << e;
    EXPECT_NE(e.find("A-Z a-z 0-9"), std::string::npos) << e;  // the rule
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;           // one line, even for a newline in the name
  }
  EXPECT_NE(error_of(kBase + monitor(std::string(sph::kNameMax + 1, 'm'))).find("more than"), std::string::npos);
}

TEST(CaseNames, EveryNameThatBecomesAFileOrFieldIsChecked) {
  const std::string body = "[[body]]\nmin = [0.1, 0.1]\nmax = [0.2, 0.2]\ntag = \"../b\"\n";
  EXPECT_NE(error_of(kBase + body).find("[body] tag"), std::string::npos);
  EXPECT_NE(error_of(kBase + "[[wall]]\npoint = [0, 0]\nnormal = [0, 1]\ntag = \"a,b\"\n").find("[wall] tag"),
            std::string::npos);
  EXPECT_NE(error_of(kBase + "[[box]]\nmin = [0, 0]\nmax = [1, 1]\ntag = \"x/y\"\n").find("[box] tag"),
            std::string::npos);
  EXPECT_NE(error_of(kBase + "[[monitor]]\nname = \"f\"\ntag = \"../w*\"\n").find("[monitor] tag"),
            std::string::npos);
  EXPECT_EQ(error_of(kBase + "[[monitor]]\nname = \"f\"\ntag = \"front_*\"\n"), "");  // a pattern
  std::string named = kBase;
  named.replace(0, 7, "[case]\nname = \"../../up\"\n");
  EXPECT_NE(error_of(named).find("[case] name"), std::string::npos) << error_of(named);
}

TEST(CaseNames, TwoMonitorsOrBodiesWithOneNameAreRefused) {
  std::string e = error_of(kBase + monitor("g") + monitor("g"));
  EXPECT_NE(e.find("names.toml:15"), std::string::npos) << e;  // the second one
  EXPECT_NE(e.find("names.toml:11"), std::string::npos) << e;  // and where the first is
  EXPECT_NE(e.find("[monitor] name = \"g\""), std::string::npos) << e;
  EXPECT_NE(e.find("unique"), std::string::npos) << e;
  // two bodies, the second one with the default tag "body" as the first
  const std::string b = "[[body]]\nmin = [0.1, 0.1]\nmax = [0.2, 0.2]\n";
  e = error_of(kBase + b + "tag = \"body\"\n" + b);
  EXPECT_NE(e.find("[body] tag = \"body\""), std::string::npos) << e;
  // walls share their group name
  const std::string w = "[[wall]]\npoint = [0, 0]\nnormal = [0, 1]\ntag = \"floor\"\n";
  EXPECT_EQ(error_of(kBase + w + w), "");
}

TEST(CaseNames, SetCannotBringInABadOrRepeatedName) {
  auto in = sph::parse_case_text(kBase + monitor("a") + monitor("b"), "names.toml", sph::case_schema());
  EXPECT_THROW(sph::apply_override(in, sph::case_schema(), "monitor[1].name=\"a\""), sph::InputError);
  EXPECT_THROW(sph::apply_override(in, sph::case_schema(), "monitor[1].name=\"../a\""), sph::InputError);
  EXPECT_NO_THROW(sph::apply_override(in, sph::case_schema(), "monitor[1].name=\"c\""));
}
