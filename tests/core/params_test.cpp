// Case files: parsing, defaults, and errors that name the file, line, key and allowed values.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "params/case_input.hpp"
#include "params/case_schema.hpp"
#include "params/input_error.hpp"

namespace {

const std::string base = R"([case]
dim = 2
[resolution]
h = 0.01
[time]
end = 1.0
[domain]
min = [0, 0]
max = [1, 1]
)";

std::string error_of(const std::string& text) {
  try {
    sph::parse_case_text(text, "bad.toml", sph::case_schema());
  } catch (const sph::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CaseInput, DefaultsAndValues) {
  const auto in = sph::parse_case_text(base + "[[fluid]]\nmin = [0, 0]\nmax = [0.5, 0.2]\n", "ok.toml",
                                       sph::case_schema());
  EXPECT_EQ(in.dim, 2);
  EXPECT_DOUBLE_EQ(in["resolution"].real("h"), 0.01);
  EXPECT_DOUBLE_EQ(in["physics"].real("c"), 20.0);  // the paper's defaults
  EXPECT_DOUBLE_EQ(in["physics"].real("alpha"), 0.001);
  EXPECT_DOUBLE_EQ(in["physics"].real("epsilon"), 0.5);
  EXPECT_DOUBLE_EQ(in["physics"].real("rho0"), 1000.0);
  EXPECT_EQ(in["physics"].str("kernel"), "cubic_spline");
  ASSERT_EQ(in.list("fluid").size(), 1u);
  EXPECT_DOUBLE_EQ(in.list("fluid")[0].vec<2>("max")[1], 0.2);
}

TEST(CaseInput, ErrorsNameFileLineKeyAndAllowedValues) {
  auto e = error_of(base + "[physics]\nc = -3\n");
  EXPECT_NE(e.find("bad.toml:11"), std::string::npos) << e;
  EXPECT_NE(e.find("[physics] c"), std::string::npos) << e;
  EXPECT_NE(e.find("(0, 10000]"), std::string::npos) << e;

  e = error_of(base + "[physics]\nkernal = \"x\"\n");
  EXPECT_NE(e.find("unknown key 'kernal'"), std::string::npos) << e;
  EXPECT_NE(e.find("kernel"), std::string::npos) << e;  // lists the allowed keys

  e = error_of(base + "[physics]\nkernel = \"gauss\"\n");
  EXPECT_NE(e.find("\"cubic_spline\""), std::string::npos) << e;

  e = error_of(base + "[physics]\nc = \"fast\"\n");
  EXPECT_NE(e.find("expected number"), std::string::npos) << e;

  e = error_of("[case]\ndim = 2\n[time]\nend = 1\n[domain]\nmin=[0,0]\nmax=[1,1]\n");
  EXPECT_NE(e.find("missing required key 'h'"), std::string::npos) << e;

  e = error_of(base + "[[fluid]]\nmin = [0, 0, 0]\nmax = [1, 1]\n");
  EXPECT_NE(e.find("expected 2 numbers"), std::string::npos) << e;

  e = error_of(base + "[resolution\n");
  EXPECT_NE(e.find("TOML syntax error"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.toml:10"), std::string::npos) << e;

  e = error_of(base + "[walls]\n");
  EXPECT_NE(e.find("unknown section 'walls'"), std::string::npos) << e;

  e = error_of(base.substr(0, base.find("[resolution]")) + "[resolution]\nh = 0\n" +
               base.substr(base.find("[time]")));
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
}

TEST(CaseInput, OverridesAreValidated) {
  auto in = sph::parse_case_text(base, "ok.toml", sph::case_schema());
  sph::apply_override(in, sph::case_schema(), "time.end=2.5");
  EXPECT_DOUBLE_EQ(in["time"].real("end"), 2.5);
  EXPECT_THROW(sph::apply_override(in, sph::case_schema(), "time.end=-1"), sph::InputError);
  EXPECT_THROW(sph::apply_override(in, sph::case_schema(), "time.ned=1"), sph::InputError);
  EXPECT_THROW(sph::apply_override(in, sph::case_schema(), "nonsense"), sph::InputError);
}

// --set on a string key takes a bare word or path (issue 24); quoted TOML still works; a bare
// word on a number key is still an error; a bare word not among a choice's values is refused.
TEST(CaseInput, OverridesOfStringsNeedNoQuotes) {
  const std::string base3 = "[case]\ndim = 3\n[resolution]\nh = 0.01\n[time]\nend = 1.0\n[domain]\n"
                            "min = [0, 0, 0]\nmax = [1, 1, 1]\n[[mesh]]\nfile = \"a.stl\"\n";
  auto in = sph::parse_case_text(base3, "ok.toml", sph::case_schema());
  sph::apply_override(in, sph::case_schema(), "mesh.file=/abs/path/house 1.stl");
  EXPECT_EQ(in.list("mesh")[0].str("file"), "/abs/path/house 1.stl");
  sph::apply_override(in, sph::case_schema(), "mesh.file=\"quoted.stl\"");
  EXPECT_EQ(in.list("mesh")[0].str("file"), "quoted.stl");
  sph::apply_override(in, sph::case_schema(), "physics.kernel=wendland_c2");
  EXPECT_EQ(in["physics"].str("kernel"), "wendland_c2");
  EXPECT_THROW(sph::apply_override(in, sph::case_schema(), "physics.kernel=gauss"), sph::InputError);
  try {
    sph::apply_override(in, sph::case_schema(), "time.end=soon");
    FAIL() << "a bare word for a number was taken";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid TOML"), std::string::npos) << e.what();
  }
}

// The annotated template in pipelines/ is the generated one: declarations and template agree.
TEST(CaseInput, CommittedTemplateMatchesDeclarations) {
  std::ifstream f(std::string(SPH_SOURCE_DIR) + "/pipelines/template.toml");
  ASSERT_TRUE(f) << "pipelines/template.toml missing";
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_EQ(ss.str(), sph::template_toml(sph::case_schema()))
      << "regenerate it: build/tools/sphgeom --template > pipelines/template.toml";
  // every declared key appears in --describe
  const std::string d = sph::describe_schema(sph::case_schema());
  for (const auto& s : sph::case_schema().sections)
    for (const auto& p : s.params) EXPECT_NE(d.find(p.key), std::string::npos) << p.key;
}

TEST(CaseInput, OverridesOfListEntries) {
  auto in = sph::parse_case_text(base + "[[fluid]]\nmin = [0, 0]\nmax = [0.5, 0.2]\n", "ok.toml", sph::case_schema());
  sph::apply_override(in, sph::case_schema(), "fluid.max=[0.4, 0.3]");
  EXPECT_DOUBLE_EQ(in.list("fluid")[0].vec<2>("max")[1], 0.3);
  sph::apply_override(in, sph::case_schema(), "fluid[0].max=[0.4, 0.1]");
  EXPECT_DOUBLE_EQ(in.list("fluid")[0].vec<2>("max")[1], 0.1);
  EXPECT_THROW(sph::apply_override(in, sph::case_schema(), "fluid[3].max=[1, 1]"), sph::InputError);
  EXPECT_THROW(sph::apply_override(in, sph::case_schema(), "fluid[x].max=[1, 1]"), sph::InputError);
  EXPECT_THROW(sph::apply_override(in, sph::case_schema(), "wall.tag=\"a\""), sph::InputError);  // no entry
}

// output.fields: an array of field names, each allowed once; the default lists them all.
TEST(CaseInput, OutputFieldsList) {
  const auto def = sph::parse_case_text(base, "ok.toml", sph::case_schema());
  EXPECT_EQ(def["output"].strs("fields"),
            (std::vector<std::string>{"x", "v", "rho", "p", "mass", "id", "kind", "tag"}));
  const auto in = sph::parse_case_text(base + "[output]\nfields = [\"x\", \"rho\"]\n", "ok.toml", sph::case_schema());
  EXPECT_EQ(in["output"].strs("fields"), (std::vector<std::string>{"x", "rho"}));
  std::string e = error_of(base + "[output]\nfields = [\"x\", \"vel\"]\n");
  EXPECT_NE(e.find("bad.toml:11: [output] fields: \"vel\" is not allowed; any of \"x\", \"v\""), std::string::npos) << e;
  e = error_of(base + "[output]\nfields = [\"x\", \"x\"]\n");
  EXPECT_NE(e.find("\"x\" is listed twice"), std::string::npos) << e;
  e = error_of(base + "[output]\nfields = [\"x\", 3]\n");
  EXPECT_NE(e.find("expected an array of strings"), std::string::npos) << e;
  e = error_of(base + "[output]\nfields = \"x\"\n");
  EXPECT_NE(e.find("expected array of strings"), std::string::npos) << e;
  e = error_of(base + "[checkpoint]\nkeep = 0\n");
  EXPECT_NE(e.find("[checkpoint] keep = 0 is out of range; allowed: [1, 1000]"), std::string::npos) << e;
}
