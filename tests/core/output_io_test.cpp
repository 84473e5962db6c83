// Output that is never half-written (issue 9): frames with a subset of fields, chunked and
// compressed datasets, CSV series of complete lines that a restart cuts back to a mark, the
// check sphpost makes of a series, and checkpoint arrays of any element type.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/checkpoint.hpp"
#include "io/csv_check.hpp"
#include "io/csv_series.hpp"
#include "io/frame.hpp"
#include "io/hdf5_file.hpp"
#include "params/input_error.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("sph_output_io_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const sph::InputError& e) {
    return e.what();
  }
  return "";
}

sph::Frame frame(std::size_t n) {
  sph::Frame f;
  f.dim = 2;
  f.time = 0.5;
  for (std::size_t i = 0; i < n; ++i) {
    f.x.insert(f.x.end(), {0.01 * i, 0.02 * i});
    f.v.insert(f.v.end(), {1.0, -1.0});
    f.rho.push_back(1000 + 1e-3 * i);
    f.p.push_back(1.0 * i);
    f.m.push_back(0.1);
    f.id.push_back(static_cast<std::int64_t>(i));
    f.kind.push_back(0);
    f.tag.push_back(-1);
  }
  return f;
}

}  // namespace

TEST(FrameFields, SubsetRoundTripAndRequire) {
  const fs::path dir = scratch("subset");
  sph::Frame f = frame(100);
  f.fields = {"rho"};  // x, id and kind are written anyway
  sph::write_frame((dir / "f.h5").string(), f);
  const sph::Frame g = sph::read_frame((dir / "f.h5").string());
  EXPECT_EQ(g.fields, (std::vector<std::string>{"x", "rho", "id", "kind"}));
  EXPECT_EQ(g.x, f.x);
  EXPECT_EQ(g.rho, f.rho);
  EXPECT_EQ(g.id, f.id);
  EXPECT_TRUE(g.v.empty());
  EXPECT_TRUE(g.m.empty());
  EXPECT_EQ(g.size(), 100u);
  EXPECT_NO_THROW(g.require({"x", "rho"}, "test"));
  const std::string e = error_of([&] { g.require({"x", "rho", "mass"}, "sphpost surface"); });
  EXPECT_NE(e.find((dir / "f.h5").string() + ": the frame has no mass (it holds x, rho, id, kind); sphpost surface "
                   "needs \"x\", \"rho\", \"mass\""), std::string::npos) << e;
  EXPECT_NE(e.find("output.fields"), std::string::npos) << e;
}

TEST(FrameFields, MismatchedArrayLengthsAreRefused) {
  const fs::path dir = scratch("mismatch");
  sph::Frame f = frame(100);
  f.rho.pop_back();
  sph::write_frame((dir / "f.h5").string(), f);
  const std::string e = error_of([&] { sph::read_frame((dir / "f.h5").string()); });
  EXPECT_NE(e.find("f.h5: inconsistent frame (array lengths differ)"), std::string::npos) << e;
}

TEST(Hdf5, DatasetsAreChunkedWithShuffleAndDeflate) {
  const fs::path dir = scratch("layout");
  sph::write_frame((dir / "c.h5").string(), frame(5000), 4);
  sph::write_frame((dir / "u.h5").string(), frame(5000), 0);
  const auto c = sph::h5::File::open((dir / "c.h5").string());
  for (const char* d : {"/particles/x", "/particles/rho", "/particles/id"}) {
    const auto l = c.layout(d);
    EXPECT_TRUE(l.chunked) << d;
    EXPECT_TRUE(l.shuffle) << d;
    EXPECT_EQ(l.deflate, 4) << d;
  }
  const auto u = sph::h5::File::open((dir / "u.h5").string());
  EXPECT_FALSE(u.layout("/particles/x").chunked);
  EXPECT_EQ(u.layout("/particles/x").deflate, 0);
  EXPECT_LT(fs::file_size(dir / "c.h5"), fs::file_size(dir / "u.h5"));
  std::printf("frame of 5000 particles: %ju bytes compressed, %ju uncompressed, estimate %.0f\n",
              static_cast<std::uintmax_t>(fs::file_size(dir / "c.h5")),
              static_cast<std::uintmax_t>(fs::file_size(dir / "u.h5")), sph::frame_bytes(5000, 2, sph::frame_fields()));
  EXPECT_GE(sph::frame_bytes(5000, 2, sph::frame_fields()), static_cast<double>(fs::file_size(dir / "u.h5")));
}

// The solver writes its structure-of-arrays state through a FrameView (no copy into a Frame):
// columns written block by block must read back as the N x dim array, past one chunk of rows
// (65536) and with or without compression.
TEST(FrameView, StructureOfArraysColumnsRoundTripAcrossChunks) {
  const fs::path dir = scratch("view");
  const std::size_t n = 150001;
  std::array<std::vector<double>, 3> x, v;
  std::vector<double> rho(n), p(n), m(n, 0.5);
  std::vector<std::int64_t> id(n);
  std::vector<std::uint8_t> kind(n, 0);
  std::vector<std::int32_t> tag(n, -1);
  for (int d = 0; d < 3; ++d) {
    x[d].resize(n);
    v[d].resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[d][i] = 1e-3 * static_cast<double>(i) + d;
      v[d][i] = std::sin(0.001 * static_cast<double>(i * (d + 1)));
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    rho[i] = 1000.0 + 1e-4 * static_cast<double>(i);
    id[i] = static_cast<std::int64_t>(n - i);
  }
  const std::vector<std::string> tags = {"wall"};
  sph::FrameView w;
  w.dim = 3;
  w.time = 0.25;
  w.step = 7;
  w.n = n;
  for (int d = 0; d < 3; ++d) {
    w.x[d] = {x[d].data(), 1};
    w.v[d] = {v[d].data(), 1};
  }
  w.rho = &rho;
  w.p = &p;
  w.m = &m;
  w.id = &id;
  w.kind = &kind;
  w.tag = &tag;
  w.tag_names = &tags;
  w.fields = sph::frame_fields();
  for (int level : {4, 0}) {
    const std::string path = (dir / ("f" + std::to_string(level) + ".h5")).string();
    sph::write_frame(path, w, level);
    const sph::Frame f = sph::read_frame(path);
    ASSERT_EQ(f.size(), n);
    ASSERT_EQ(f.x.size(), 3 * n);
    bool same = true;
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) same = same && f.x[3 * i + d] == x[d][i] && f.v[3 * i + d] == v[d][i];
    EXPECT_TRUE(same) << "level " << level;
    EXPECT_EQ(f.rho, rho);
    EXPECT_EQ(f.id, id);
    EXPECT_EQ(f.time, 0.25);
    EXPECT_EQ(f.tag_names, tags);
  }
  // the same frame through a Frame (row-major x) gives the same file contents
  const sph::Frame f = sph::read_frame((dir / "f4.h5").string());
  sph::write_frame((dir / "g.h5").string(), f, 4);
  const sph::Frame g = sph::read_frame((dir / "g.h5").string());
  EXPECT_EQ(g.x, f.x);
  EXPECT_EQ(g.v, f.v);
}

TEST(CsvSeries, CompleteLinesMarksAndRestore) {
  const fs::path dir = scratch("series");
  const std::string path = (dir / "m.csv").string();
  sph::SeriesMark mark;
  {
    sph::CsvSeries s(path, "time_s,a");
    s.row("0.0,1");
    s.row("0.1,2");
    mark = s.mark(dir.string());
    s.row("0.2,3");
  }
  EXPECT_EQ(mark.file, "m.csv");
  EXPECT_EQ(mark.lines, 3u);
  EXPECT_EQ(mark.bytes, std::string("time_s,a\n0.0,1\n0.1,2\n").size());
  std::ofstream(path, std::ios::app) << "0.3,";  // a cut-off row, as a kill could leave
  sph::restore_series(dir.string(), {mark});
  EXPECT_EQ(slurp(path), "time_s,a\n0.0,1\n0.1,2\n");
  {
    sph::CsvSeries s(path, "time_s,a", true);  // append after the mark
    EXPECT_EQ(s.lines(), 3u);
    s.row("0.2,3");
  }
  EXPECT_EQ(slurp(path), "time_s,a\n0.0,1\n0.1,2\n0.2,3\n");
  // a file shorter than its mark, or with other lines, is refused and left alone
  sph::SeriesMark bad = mark;
  bad.bytes = 1000;
  EXPECT_NE(error_of([&] { sph::restore_series(dir.string(), {bad}); }).find("shorter than the 1000 bytes"),
            std::string::npos);
  bad = mark;
  bad.lines = 2;
  EXPECT_NE(error_of([&] { sph::restore_series(dir.string(), {bad}); }).find("hold 3 lines, the checkpoint says 2"),
            std::string::npos);
  bad.file = "gone.csv";
  EXPECT_NE(error_of([&] { sph::restore_series(dir.string(), {mark, bad}); }).find("gone.csv: missing"),
            std::string::npos);
  EXPECT_EQ(slurp(path), "time_s,a\n0.0,1\n0.1,2\n0.2,3\n");  // checked all before cutting any
}

TEST(CsvCheck, RefusesCutOffOrNonMonotonicSeries) {
  const fs::path dir = scratch("check");
  auto check = [&](const std::string& text) {
    std::ofstream(dir / "s.csv", std::ios::binary | std::ios::trunc) << text;
    return error_of([&] { sph::check_series_csv((dir / "s.csv").string()); });
  };
  EXPECT_EQ(check("time_s,a\n0.0,1\n0.1,2\n0.1,3\n"), "");
  const auto s = sph::check_series_csv((dir / "s.csv").string());
  EXPECT_EQ(s.rows, 3u);
  EXPECT_EQ(s.t_last, 0.1);
  EXPECT_NE(check("time_s,a\n0.0,1\n0.1,").find("s.csv:3: the last line is incomplete"), std::string::npos);
  EXPECT_NE(check("time_s,a\n0.0,1\n0.2,2\n0.1,3\n").find("s.csv:4: time goes back from 0.2 to 0.1 s"),
            std::string::npos);
  EXPECT_NE(check("time_s,a\n0.0,1\n0.1\n").find("s.csv:3: 1 columns, the header has 2"), std::string::npos);
  EXPECT_NE(check("time_s,a\nx,1\n").find("s.csv:2: time 'x' is not a number"), std::string::npos);
  EXPECT_NE(check("").find("empty file"), std::string::npos);
  EXPECT_NE(check("a,b\n").find("not a time series"), std::string::npos);
}

// Checkpoint arrays keep the solver's element type (double or float, structure or array of
// structures) and refuse a file of another one.
TEST(CheckpointArrays, AnyElementTypeRoundTripsAndOthersAreRefused) {
  const fs::path dir = scratch("ckpt");
  std::array<std::vector<float>, 2> a{std::vector<float>{1.5f, 2.5f, 3.5f}, std::vector<float>{-1.f, 0.25f, 7.f}};
  std::vector<double> b{1.0 / 3, 2.0 / 3, 1e-300};
  std::vector<Eigen::Matrix<double, 3, 1>> c{Eigen::Matrix<double, 3, 1>(1, 2, 3)};
  {
    auto f = sph::h5::File::create((dir / "c.h5").string());
    sph::ckpt::put(f, "/a", a);
    sph::ckpt::put(f, "/b", b);
    sph::ckpt::put(f, "/c", c);
  }
  const auto f = sph::h5::File::open((dir / "c.h5").string());
  std::array<std::vector<float>, 2> a2;
  std::vector<double> b2;
  std::vector<Eigen::Matrix<double, 3, 1>> c2;
  sph::ckpt::get_into(f, "/a", 3, a2);
  sph::ckpt::get_into(f, "/b", 3, b2);
  sph::ckpt::get_into(f, "/c", 1, c2);
  EXPECT_EQ(a2, a);
  EXPECT_EQ(b2, b);
  EXPECT_EQ(c2[0], c[0]);
  std::vector<float> wrong;
  EXPECT_NE(error_of([&] { sph::ckpt::get_into(f, "/b", 3, wrong); }).find("/b holds f8 values but this build"),
            std::string::npos);
  EXPECT_NE(error_of([&] { sph::ckpt::get_into(f, "/b", 4, b2); }).find("/b has 3 values, expected 4 x 1"),
            std::string::npos);
}

TEST(CheckpointMeta, ParameterChangesExceptEndAndCheckpoint) {
  const std::string a = "time.end = 1\ntime.cfl = 0.25\ncheckpoint.keep = 2\nphysics.alpha = 0.001\n";
  EXPECT_EQ(sph::parameter_changes(a, "time.end = 2\ntime.cfl = 0.25\ncheckpoint.keep = 5\nphysics.alpha = 0.001\n"), "");
  EXPECT_EQ(sph::parameter_changes(a, "time.end = 1\ntime.cfl = 0.2\ncheckpoint.keep = 2\nphysics.alpha = 0.001\n"),
            "time.cfl: 0.25 then, 0.2 now");
  EXPECT_NE(sph::case_fingerprint("a", "b"), sph::case_fingerprint("ab", ""));
}
