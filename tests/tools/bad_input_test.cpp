// Bad input met with clear errors: every file of tests/bad_input/ (and a few wrong command
// lines) given to the real executables. Each run must exit non-zero (not by a signal, not
// with an "internal error"), name the file (and the line or field where there is one) and
// say what is allowed, and leave no output behind (no case .h5, no frames, no .tmp).
// tests/bad_input/README.md lists the files and the expected messages.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::string kBin = std::string(SPH_BINARY_DIR) + "/tools/";
const std::string kBad = std::string(SPH_SOURCE_DIR) + "/tests/bad_input/";

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// 1-based line of the first line of `file` that starts with `prefix`
int line_of(const std::string& file, const std::string& prefix) {
  std::ifstream f(kBad + file);
  int n = 0;
  for (std::string l; std::getline(f, l);) {
    ++n;
    if (l.rfind(prefix, 0) == 0) return n;
  }
  ADD_FAILURE() << prefix << " not found in " << file;
  return -1;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Result {
  int code = -1;  // exit status; 128 + signal when killed by one
  std::string err, out;
};

// A fresh temporary directory: OUT/ receives whatever the tool is told to write (and must stay
// empty), the captured stdout/stderr lie beside it.
class BadInput : public ::testing::Test {
 protected:
  fs::path tmp, out;
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "sph_bad_input_XXXXXX").string();
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
    tmp = tmpl;
    out = tmp / "out";
    fs::create_directories(out);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(tmp, ec);
  }

  // mem_kb > 0: run under `ulimit -v mem_kb` (address space), to show a refusal allocates nothing large
  Result run(const std::string& tool, const std::vector<std::string>& args, long mem_kb = 0) {
    std::string cmd = "cd " + shell_quote(tmp.string()) + " && " +
                      (mem_kb > 0 ? "ulimit -v " + std::to_string(mem_kb) + " && " : std::string()) +
                      "OMP_NUM_THREADS=1 timeout 60 " + shell_quote(kBin + tool);
    for (const auto& a : args) cmd += " " + shell_quote(a);
    cmd += " > " + shell_quote((tmp / "stdout").string()) + " 2> " + shell_quote((tmp / "stderr").string());
    const int st = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
    r.err = slurp(tmp / "stderr");
    r.out = slurp(tmp / "stdout");
    return r;
  }

  // Refused cleanly: non-zero exit (not a crash, not the 124 of `timeout`, not an internal
  // error), every `expect` in the message, nothing written to OUT.
  void expect_refused(const Result& r, const std::vector<std::string>& expect) {
    EXPECT_NE(r.code, 0) << r.err;
    EXPECT_LT(r.code, 124) << "crashed or hung: " << r.err;
    EXPECT_NE(r.code, 3) << "internal error instead of a clear message: " << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    for (const auto& e : expect) EXPECT_NE(r.err.find(e), std::string::npos) << "expected '" << e << "' in:\n" << r.err;
    for (const auto& p : fs::recursive_directory_iterator(out))
      ADD_FAILURE() << "output left behind: " << p.path();
  }

  // sphgeom CASE -o OUT/case.h5
  void geom(const std::string& file, std::vector<std::string> expect, long mem_kb = 0) {
    SCOPED_TRACE(file);
    const Result r = run("sphgeom", {kBad + file, "-o", (out / "case.h5").string()}, mem_kb);
    expect.insert(expect.begin(), file);
    expect_refused(r, expect);
  }
  std::string at(const std::string& file, const std::string& prefix) {
    return file + ":" + std::to_string(line_of(file, prefix)) + ":";
  }
};

// --- case files --------------------------------------------------------------------------

TEST_F(BadInput, TomlSyntaxError) {
  geom("toml_syntax.toml", {at("toml_syntax.toml", "end ="), "TOML syntax error"});
}

TEST_F(BadInput, MissingRequiredKey) {
  geom("missing_h.toml", {at("missing_h.toml", "[resolution]"), "missing required key 'h'", "m"});
}

TEST_F(BadInput, WrongType) {
  geom("wrong_type.toml", {at("wrong_type.toml", "end ="), "[time] end", "expected number", "[0, 1e+06]",
                           "got string"});
}

TEST_F(BadInput, UnknownKey) {
  geom("unknown_key.toml", {at("unknown_key.toml", "smoothing"), "unknown key 'smoothing' in [resolution]",
                            "allowed keys: h, h_over_dx, boundary_spacing"});
}

TEST_F(BadInput, UnitTypo) {
  geom("unit_typo.toml", {at("unit_typo.toml", "h ="), "[resolution] h", "expected number", "[1e-05, 10]",
                          "write the number without quotes or unit: h = 0.01", "the unit is m"});
}

TEST_F(BadInput, NegativeH) {
  geom("negative_h.toml", {at("negative_h.toml", "h ="), "[resolution] h = -0.01 is out of range",
                           "allowed: [1e-05, 10] m"});
}

TEST_F(BadInput, ZeroH) {
  geom("zero_h.toml", {at("zero_h.toml", "h ="), "[resolution] h = 0 is out of range", "allowed: [1e-05, 10] m"});
}

TEST_F(BadInput, WrongVectorLength) {
  geom("wrong_vector_length.toml", {at("wrong_vector_length.toml", "min = [0.1, 0.1, 0.1]"), "[fluid] min",
                                    "expected 2 numbers (the case is 2D), got 3"});
}

TEST_F(BadInput, FluidOutsideDomain) {
  geom("fluid_outside_domain.toml", {at("fluid_outside_domain.toml", "min = [0.5"), "[fluid] min",
                                     "is not inside the domain [0, 0] - [1, 1]"});
}

TEST_F(BadInput, FluidInsideSolidBox) {
  geom("fluid_inside_box.toml", {at("fluid_inside_box.toml", "min = [0.2"), "[fluid] min", "holds no particle"});
}

TEST_F(BadInput, TooManyParticlesRefusedBeforeAllocating) {
  // h = 1e-5 m in a 10 m box: 1e12 particles. Refused before anything is allocated: the run
  // gets 2 GB of address space (sphgeom with its libraries needs well under that), and a build
  // that started on the lattice would fail with an internal error (bad_alloc) instead.
  geom("too_many_particles.toml", {at("too_many_particles.toml", "min = [0, 0.001]"), "[fluid] min",
                                   "too many particles", "1e+12", "GB", "allowed: at most",
                                   "increase [resolution] h"}, 2L << 20);
}

TEST_F(BadInput, FuzzFoundCases) {
  // inputs found by fuzz/case_parser_fuzz.cpp (see tests/bad_input/README.md)
  for (const auto& e : fs::directory_iterator(kBad)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("fuzz_", 0) != 0 || e.path().extension() != ".toml") continue;
    geom(name, {});
  }
}

// --- meshes ------------------------------------------------------------------------------

TEST_F(BadInput, MeshEmptyFile) {
  geom("mesh_empty.toml", {at("mesh_empty.toml", "file ="), "[mesh] file", "empty.stl", "file is empty"});
}

TEST_F(BadInput, MeshTruncatedBinaryStl) {
  geom("mesh_truncated.toml", {at("mesh_truncated.toml", "file ="), "[mesh] file", "truncated.stl",
                               "binary STL header declares 12 triangles", "need 684 bytes", "has 184 bytes",
                               "truncated"});
}

TEST_F(BadInput, MeshNanVertex) {
  geom("mesh_nan.toml", {at("mesh_nan.toml", "file ="), "[mesh] file", "nan_vertex.obj", "NaN"});
}

// a mesh part's name (here an OBJ object "../../roof") becomes a boundary group name, so a name in
// outputs: sphgeom refuses it by the name rule, naming the mesh file's line and the prefix
TEST_F(BadInput, MeshPartNameBreaksTheNameRule) {
  geom("mesh_bad_part_name.toml", {at("mesh_bad_part_name.toml", "file ="), "[mesh] file", "bad_part_name.obj:2:",
                                   "part '../../roof'", "'house_../../roof'", "prefix = \"house_\"",
                                   "character '/' not allowed", "A-Z a-z 0-9"});
}

TEST_F(BadInput, MeshNonManifold) {
  geom("mesh_nonmanifold.toml", {at("mesh_nonmanifold.toml", "file ="), "[mesh] file", "nonmanifold.obj",
                                 "non-manifold", "exactly two triangles"});
}

TEST_F(BadInput, MeshMissingFile) {
  geom("mesh_missing.toml", {at("mesh_missing.toml", "file ="), "[mesh] file", "missing_mesh.stl", "not found"});
}

// Found by fuzz/mesh_loader_fuzz.cpp: binary PLY files with a broken header on which assimp
// read past the end of its buffer (SEGV); geometry/mesh/mesh_precheck.cpp now refuses them.
TEST_F(BadInput, FuzzPlyBadListType) {
  geom("mesh_fuzz_ply_bad_list_type.toml", {at("mesh_fuzz_ply_bad_list_type.toml", "file ="), "[mesh] file",
                                            "fuzz_ply_bad_list_type.ply", "PLY header line 9",
                                            "unknown property type", "allowed: char, uchar"});
}

TEST_F(BadInput, FuzzPlyBadElementLine) {
  geom("mesh_fuzz_ply_bad_element.toml", {at("mesh_fuzz_ply_bad_element.toml", "file ="), "[mesh] file",
                                          "fuzz_ply_bad_element.ply", "PLY header line 9",
                                          "expected 'element NAME COUNT'"});
}

// Found by fuzz/mesh_loader_fuzz.cpp: an ASCII PLY with faces of no vertex index, on which
// assimp's post-processing crashed (SIGBUS); load_mesh now checks the scene before it.
TEST_F(BadInput, FuzzPlyEmptyFace) {
  geom("mesh_fuzz_ply_empty_face.toml", {at("mesh_fuzz_ply_empty_face.toml", "file ="), "[mesh] file",
                                         "fuzz_ply_empty_face.ply", "has no vertex index",
                                         "a face needs at least 3"});
}

// Found by fuzz/mesh_loader_fuzz.cpp: an OFF cube with garbled vertex lines, on which assimp's
// OFF importer read out of bounds (SEGV); mesh_precheck.cpp now checks the OFF layout.
TEST_F(BadInput, FuzzOffGarbled) {
  geom("mesh_fuzz_off_garbled.toml", {at("mesh_fuzz_off_garbled.toml", "file ="), "[mesh] file",
                                      "fuzz_off_garbled.off", "OFF line 5", "expected vertex 2 as 'x y z'"});
}

TEST_F(BadInput, MeshPlyWithoutEndHeader) {
  geom("mesh_ply_no_end_header.toml", {at("mesh_ply_no_end_header.toml", "file ="), "[mesh] file",
                                       "no_end_header.ply", "PLY header has no 'end_header' line"});
}

// --- command lines -----------------------------------------------------------------------

TEST_F(BadInput, SphgeomUnknownOption) {
  expect_refused(run("sphgeom", {kBad + "negative_h.toml", "--bogus", "-o", (out / "case.h5").string()}),
                 {"--bogus", "--help"});
}

TEST_F(BadInput, SphgeomMissingArgument) {
  expect_refused(run("sphgeom", {kBad + "negative_h.toml", "-o"}), {"--output", "--help"});
}

TEST_F(BadInput, SphgeomNoOutput) {
  expect_refused(run("sphgeom", {std::string(SPH_SOURCE_DIR) + "/pipelines/dambreak/dambreak2d.toml"}),
                 {"-o FILE.h5", "--dry-run"});
}

TEST_F(BadInput, SphgeomNonexistentCaseFile) {
  expect_refused(run("sphgeom", {"no_such_case.toml", "-o", (out / "case.h5").string()}),
                 {"no_such_case.toml", "cannot open"});
}

TEST_F(BadInput, SphrunNotHdf5) {
  expect_refused(run("sphrun", {kBad + "not_hdf5.h5", "-o", (out / "run").string()}),
                 {"not_hdf5.h5", "not a readable HDF5 file"});
}

TEST_F(BadInput, SphrunCaseFileIsToml) {
  expect_refused(run("sphrun", {kBad + "negative_h.toml", "-o", (out / "run").string()}),
                 {"negative_h.toml", "HDF5"});
}

TEST_F(BadInput, SphrunNonexistentCaseFile) {
  expect_refused(run("sphrun", {"no_such_case.h5", "-o", (out / "run").string()}), {"no_such_case.h5", "no such file"});
}

TEST_F(BadInput, SphrunMissingOutput) {
  expect_refused(run("sphrun", {kBad + "not_hdf5.h5"}), {"--output", "required"});
}

TEST_F(BadInput, SphrunUnknownOption) {
  expect_refused(run("sphrun", {kBad + "not_hdf5.h5", "-o", (out / "run").string(), "--frobnicate"}),
                 {"--frobnicate", "--help"});
}

TEST_F(BadInput, SphpostFrontWithoutFrames) {
  const fs::path empty = tmp / "empty_run";
  fs::create_directories(empty);
  expect_refused(run("sphpost", {"front", empty.string(), "-o", (out / "front.csv").string()}),
                 {"empty_run/frames", "sphrun output directory"});
}

TEST_F(BadInput, SphpostVtkEmptyFramesDir) {
  const fs::path run_dir = tmp / "run";
  fs::create_directories(run_dir / "frames");
  expect_refused(run("sphpost", {"vtk", run_dir.string(), "-o", (out / "vtk").string()}),
                 {"run/frames", "no frame files (frame_*.h5)"});
}

TEST_F(BadInput, SphpostCsvNotHdf5) {
  expect_refused(run("sphpost", {"csv", kBad + "not_hdf5.h5", "-o", (out / "frame.csv").string()}),
                 {"not_hdf5.h5", "not a readable HDF5 file"});
}

TEST_F(BadInput, SphpostUnknownSubcommand) {
  expect_refused(run("sphpost", {"plot", tmp.string()}), {"subcommand is required", "--help"});
}

}  // namespace

TEST_F(BadInput, SphrunUnknownParticleKind) {
  const std::string h5 = (tmp / "case.h5").string();
  ASSERT_EQ(run("sphgeom", {std::string(SPH_SOURCE_DIR) + "/pipelines/dambreak/dambreak2d.toml", "-o", h5}).code, 0);
  {  // a corrupt kind: particle 5 of kind 7
    const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t d = H5Dopen2(f, "/particles/kind", H5P_DEFAULT);
    ASSERT_GE(d, 0);
    const hid_t space = H5Dget_space(d);
    std::vector<std::uint8_t> kind(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    ASSERT_GT(kind.size(), 5u);
    ASSERT_GE(H5Dread(d, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, kind.data()), 0);
    kind[5] = 7;
    ASSERT_GE(H5Dwrite(d, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, kind.data()), 0);
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
  }
  expect_refused(run("sphrun", {h5, "-o", (out / "run").string()}),
                 {"case.h5", "/particles/kind[5] = 7", "allowed 0 (fluid), 1 (boundary), 2 (body)"});
}

// --- issue 20: inputs that are not case files --------------------------------------------

TEST_F(BadInput, SphgeomCaseFileIsDirectory) {
  const Result r = run("sphgeom", {kBad, "-o", (out / "case.h5").string()});
  expect_refused(r, {"bad_input", "is a directory"});
  EXPECT_EQ(r.err.find("missing required key"), std::string::npos) << r.err;
}

TEST_F(BadInput, SphgeomEndlessDeviceRefused) {
  // /dev/urandom never ends (a hang), /dev/zero exhausted memory (bad_alloc): both refused at once
  for (const std::string dev : {"/dev/urandom", "/dev/zero"}) {
    SCOPED_TRACE(dev);
    expect_refused(run("sphgeom", {dev, "-o", (out / "case.h5").string()}, 2L << 20), {dev, "not a regular file"});
  }
}

TEST_F(BadInput, SphgeomHugeCaseFileRefused) {
  const fs::path big = tmp / "huge.toml";
  std::ofstream(big) << "[case]\n";
  fs::resize_file(big, 80u << 20);  // sparse: 80 MiB, above the 64 MiB cap
  expect_refused(run("sphgeom", {big.string(), "-o", (out / "case.h5").string()}, 2L << 20),
                 {"huge.toml", "too large", "allowed: at most 64 MiB"});
}

// --- issue 20: nonsense refused by sphgeom --------------------------------------------------

TEST_F(BadInput, NoFluid) { geom("no_fluid.toml", {"no [[fluid]] entry", "declare a [[fluid]] box"}); }

TEST_F(BadInput, BodyOutsideDomain) {
  geom("body_outside_domain.toml", {at("body_outside_domain.toml", "min = [1.2"), "[body] min", "'block'",
                                    "is not inside the domain [0, 0] - [1, 1]"});
}

TEST_F(BadInput, BodyThroughWall) {
  geom("body_through_wall.toml", {at("body_through_wall.toml", "min = [0.5, -0.1]"), "[body] min", "'block'",
                                  "reaches 0.1 m through the wall of", at("body_through_wall.toml", "point = [0, 0]"),
                                  "[wall] point = [0, 0]"});
}

TEST_F(BadInput, BodiesOverlap) {
  geom("bodies_overlap.toml", {at("bodies_overlap.toml", "min = [0.6, 0.6]"), "[body] min", "'block_b'",
                               "overlaps the body 'block_a'", at("bodies_overlap.toml", "min = [0.5, 0.5]")});
}

TEST_F(BadInput, ProbeOutsideDomain) {
  geom("probe_outside_domain.toml", {at("probe_outside_domain.toml", "point = [2.5"), "[monitor] point",
                                     "'far_probe'", "is not inside the domain [0, 0] - [1, 1]"});
}

TEST_F(BadInput, OutflowOverWholeDomain) {
  geom("outflow_whole_domain.toml", {at("outflow_whole_domain.toml", "min = [-1, -1]"), "[outflow] min",
                                     "covers every [[fluid]] box", "would remove all the fluid"});
}

TEST_F(BadInput, InflowVelocityOffOneAxis) {
  geom("inflow_velocity_two_axes.toml", {at("inflow_velocity_two_axes.toml", "velocity = [0.2, 0.05]"),
                                         "[inflow] velocity = [0.2, 0.05]: 2 non-zero components",
                                         "allowed: a velocity along one axis"});
}

TEST_F(BadInput, DampingMinTimeAboveMaxTime) {
  geom("damping_min_above_max.toml", {at("damping_min_above_max.toml", "min_time"), "[damping] min_time = 3",
                                      "above max_time = 1", "allowed: min_time <= max_time"});
}

TEST_F(BadInput, BoxOutsideDomain) {
  geom("box_outside_domain.toml", {at("box_outside_domain.toml", "min = [1.5"), "[box] min", "'far_block'",
                                   "no particle inside the domain [0, 0] - [1, 1]"});
}

// A mesh scaled below the particle spacing, or placed outside the domain, vanished (0 particles).
TEST_F(BadInput, MeshTooSmallForSpacing) {
  geom("mesh_too_small.toml", {at("mesh_too_small.toml", "file ="), "[mesh] file", "cube.obj",
                               "yields no boundary particle"});
}

TEST_F(BadInput, MeshOutsideDomain) {
  geom("mesh_outside_domain.toml", {at("mesh_outside_domain.toml", "file ="), "[mesh] file", "cube.obj",
                                    "no particle inside the domain [0, 0, 0] - [2, 2, 2]"});
}

// --- issue 20: clearer messages -------------------------------------------------------------

TEST_F(BadInput, UnitHintConvertsToSi) {
  SCOPED_TRACE("unit_cm.toml");
  const Result r = run("sphgeom", {kBad + "unit_cm.toml", "-o", (out / "case.h5").string()});
  expect_refused(r, {at("unit_cm.toml", "h ="), "got string '2 cm'", "h = 0.02 (the unit is m)"});
  EXPECT_EQ(r.err.find("h = 2 "), std::string::npos) << r.err;
}

TEST_F(BadInput, MisspeltKeyDidYouMean) {
  geom("misspelt_key.toml", {at("misspelt_key.toml", "edn ="), "unknown key 'edn' in [time]", "did you mean 'end'?"});
}

TEST_F(BadInput, MisspeltSectionDidYouMean) {
  geom("misspelt_section.toml", {at("misspelt_section.toml", "[tiem]"), "unknown section 'tiem'",
                                 "did you mean [time]?"});
}

TEST_F(BadInput, MeshCommentOnly) {
  const Result r = run("sphgeom", {kBad + "mesh_comment_only.toml", "-o", (out / "case.h5").string()});
  expect_refused(r, {at("mesh_comment_only.toml", "file ="), "comment_only.obj", "no face"});
  EXPECT_EQ(r.err.find("mNumMeshes"), std::string::npos) << r.err;
}

TEST_F(BadInput, MeshLinesOnly) {
  const Result r = run("sphgeom", {kBad + "mesh_lines_only.toml", "-o", (out / "case.h5").string()});
  expect_refused(r, {at("mesh_lines_only.toml", "file ="), "lines_only.obj", "only lines or points"});
  EXPECT_EQ(r.err.find("No meshes remaining"), std::string::npos) << r.err;
}

TEST_F(BadInput, MeshWrongExtension) {
  const Result r = run("sphgeom", {kBad + "mesh_wrong_extension.toml", "-o", (out / "case.h5").string()});
  expect_refused(r, {at("mesh_wrong_extension.toml", "file ="), "cube_obj_text.stl", "is this an .stl file?"});
  EXPECT_EQ(r.err.find("mNumMeshes"), std::string::npos) << r.err;
}

// --set: the dimension is fixed by the case file, a value is one line
TEST_F(BadInput, SetDimensionRefused) {
  const std::string toml = std::string(SPH_SOURCE_DIR) + "/pipelines/dambreak/dambreak2d.toml";
  expect_refused(run("sphgeom", {toml, "--set", "case.dim=3", "-o", (out / "case.h5").string()}),
                 {"--set 'case.dim=3'", "case.dim cannot be changed"});
}

TEST_F(BadInput, SetValueWithNewlineRefused) {
  const std::string toml = std::string(SPH_SOURCE_DIR) + "/pipelines/dambreak/dambreak2d.toml";
  expect_refused(run("sphgeom", {toml, "--set", "time.end=0.5\nresolution.h=1", "-o", (out / "case.h5").string()}),
                 {"--set", "a newline", "one line"});
}

TEST_F(BadInput, SphrunSetDimensionRefused) {
  const std::string h5 = (tmp / "case.h5").string();
  ASSERT_EQ(run("sphgeom", {std::string(SPH_SOURCE_DIR) + "/pipelines/dambreak/dambreak2d.toml", "-o", h5}).code, 0);
  expect_refused(run("sphrun", {h5, "--set", "case.dim=3", "-o", (out / "run").string()}), {"--set 'case.dim=3'"});
}

// A fluid box 0.205 m long between walls at x = 0 and 0.205 m at dx = 0.01 m: the lattice from
// x = 0 keeps its last column at 0.19, a gap of 0.015 m at the far wall against r0 = 0.01 m at
// the near one. sphgeom builds it but says where and by how much.
TEST_F(BadInput, FluidGapAtFarWallReported) {
  const Result r = run("sphgeom", {kBad + "fluid_gap_far_wall.toml", "-o", (out / "case.h5").string()});
  EXPECT_EQ(r.code, 0) << r.err;
  for (const std::string& e : std::vector<std::string>{at("fluid_gap_far_wall.toml", "max = [0.205"), "warning", "[fluid] max",
                              "x max face", "gap of 0.015 m", "0.005 m more than r0 = 0.01 m",
                              at("fluid_gap_far_wall.toml", "point = [0.205")})
    EXPECT_NE(r.err.find(e), std::string::npos) << "expected '" << e << "' in:\n" << r.err;
}

// -o naming a directory: the message said "cannot rename ... to it: Success"
TEST_F(BadInput, SphgeomOutputIsDirectory) {
  const Result r = run("sphgeom", {std::string(SPH_SOURCE_DIR) + "/pipelines/dambreak/dambreak2d.toml", "-o",
                                   out.string()});
  expect_refused(r, {out.string(), "is a folder, not a file; give the name of an HDF5 file"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.find("Success"), std::string::npos) << r.err;
}

TEST_F(BadInput, ProbeInsideSolidBox) {
  geom("probe_inside_box.toml", {at("probe_inside_box.toml", "point = [0.6"), "[monitor] point", "'buried_probe'",
                                 "inside the solid box 'column'", "allowed: a point in the fluid or the air"});
}

// Found by fuzz/hdf5_reader_fuzz.cpp: case files (HDF5) with a corrupt dataset header, which ended
// in "internal error" (exit 3); every fuzz_*.h5 here must be refused by sphrun, naming it.
TEST_F(BadInput, FuzzFoundCaseFiles) {
  for (const auto& e : fs::directory_iterator(kBad)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("fuzz_", 0) != 0 || e.path().extension() != ".h5") continue;
    SCOPED_TRACE(name);
    expect_refused(run("sphrun", {e.path().string(), "-o", (out / "run").string()}), {name, "corrupt"});
  }
}
