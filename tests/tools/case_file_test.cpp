// Case files (HDF5) that crashed sphrun or could not be written (issue 20): an empty /tags
// dataset (a boundary tag with no name: SIGSEGV), tags out of range, and a case whose TOML
// source is over 64 KB (the source is stored as an HDF5 attribute: exit 3 "internal error").
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tool_runner.hpp"

namespace fs = std::filesystem;
using sph::test::run_tool;

namespace {

// A tiny 2D tank (200 particles), a few steps without a damping phase.
const char* kTank = R"(
[case]
name = "tiny"
dim = 2
description = "DESCRIPTION"
[resolution]
h = 0.02
[time]
end = 0.002
[output]
interval = 0.001
[damping]
enabled = false
[domain]
min = [-0.1, -0.1]
max = [0.3, 0.3]
[[wall]]
point = [0, 0]
normal = [0, 1]
[[wall]]
point = [0, 0]
normal = [1, 0]
[[fluid]]
min = [0, 0]
max = [0.2, 0.1]
)";

class CaseFile : public ::testing::Test {
 protected:
  fs::path tmp;
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "sph_case_file_XXXXXX").string();
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
    tmp = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(tmp, ec);
  }
  // sphgeom on the tank with `description`; the case file's path
  std::string geom(const std::string& description) {
    std::string text = kTank;
    text.replace(text.find("DESCRIPTION"), 11, description);
    std::ofstream(tmp / "tiny.toml") << text;
    const std::string h5 = (tmp / "tiny.h5").string();
    const auto g = run_tool("sphgeom", {(tmp / "tiny.toml").string(), "-o", h5}, tmp);
    EXPECT_EQ(g.code, 0) << g.err;
    return h5;
  }
  // refused cleanly: exit 1, no signal, the file and every `expect` in the message
  static void expect_refused(const sph::test::ToolResult& r, const std::vector<std::string>& expect) {
    EXPECT_EQ(r.code, 1) << "(128 + n: killed by signal n)\n" << r.err;
    for (const auto& e : expect) EXPECT_NE(r.err.find(e), std::string::npos) << "expected '" << e << "' in:\n" << r.err;
  }
};

// Replaces dataset `name` of `h5` by an empty one of variable-length strings.
void empty_strings(const std::string& h5, const char* name) {
  const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  ASSERT_GE(H5Ldelete(f, name, H5P_DEFAULT), 0);
  hsize_t dims[1] = {0};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  const hid_t d = H5Dcreate2(f, name, t, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(d, 0);
  H5Dclose(d);
  H5Tclose(t);
  H5Sclose(space);
  H5Fclose(f);
}

TEST_F(CaseFile, EmptyTagsRefused) {
  const std::string h5 = geom("tags emptied");
  empty_strings(h5, "/tags");
  expect_refused(run_tool("sphrun", {h5, "-o", (tmp / "run").string(), "-q"}, tmp),
                 {"tiny.h5", "/walls/tag", "has no name in /tags (0 names"});
}

TEST_F(CaseFile, ParticleTagOutOfRangeRefused) {
  const std::string h5 = geom("a corrupt tag");
  {
    const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t d = H5Dopen2(f, "/particles/tag", H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    std::vector<std::int32_t> tag(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    ASSERT_GE(H5Dread(d, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, tag.data()), 0);
    tag.back() = 99;
    ASSERT_GE(H5Dwrite(d, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, tag.data()), 0);
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
  }
  expect_refused(run_tool("sphrun", {h5, "-o", (tmp / "run").string(), "-q"}, tmp),
                 {"tiny.h5", "/particles/tag[", "= 99", "allowed: -1 (fluid) to"});
}

// 200 KB of description (a long comment, many entries): the source is stored whole and sphrun
// reads it back and runs.
TEST_F(CaseFile, SourceOver64KBRoundTrips) {
  const std::string h5 = geom(std::string(200000, 'x'));
  ASSERT_TRUE(fs::exists(h5));
  const auto r = run_tool("sphrun", {h5, "-o", (tmp / "run").string(), "-q"}, tmp);
  EXPECT_EQ(r.code, 0) << r.err;
}

}  // namespace
