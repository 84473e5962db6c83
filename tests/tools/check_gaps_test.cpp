// `sphpost check` finds every gap in a run's output (issue 20), each named, with exit 1: a frame
// missing from the middle or the end of the numbered sequence, a series that run.log names
// (energy.csv, monitors/NAME.csv) missing, energy.csv rows missing, a frame flagged incomplete,
// a NaN in a frame; and all of them at once, not only the first.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tiny_tank.hpp"
#include "tool_runner.hpp"

namespace fs = std::filesystem;
using sph::test::run_tool;
using sph::test::slurp;
using sph::test::ToolResult;

namespace {

const std::string& kTank = sph::test::kTinyTank;

// Overwrites the integer attribute `name` of the root group of an HDF5 file.
void set_int_attr(const fs::path& file, const char* name, long long value) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t a = H5Aopen(f, name, H5P_DEFAULT);
  ASSERT_GE(a, 0);
  EXPECT_GE(H5Awrite(a, H5T_NATIVE_LLONG, &value), 0);
  H5Aclose(a);
  H5Fclose(f);
}

// Sets element k of the double dataset `name` of an HDF5 file to `value`.
void set_double(const fs::path& file, const char* name, std::size_t k, double value) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  ASSERT_GE(d, 0);
  const hid_t s = H5Dget_space(d);
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  H5Sclose(s);
  EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
  ASSERT_LT(k, v.size());
  v[k] = value;
  EXPECT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
  H5Dclose(d);
  H5Fclose(f);
}

class CheckGaps : public ::testing::Test {
 protected:
  fs::path tmp, run;
  void SetUp() override {
    tmp = fs::temp_directory_path() / ("sph_check_gaps_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    std::ofstream(tmp / "tiny.toml") << kTank;
    ASSERT_EQ(run_tool("sphgeom", {(tmp / "tiny.toml").string(), "-o", (tmp / "tiny.h5").string()}, tmp).code, 0);
    run = tmp / "run";
    const auto r = run_tool("sphrun", {(tmp / "tiny.h5").string(), "-o", run.string(), "-q"}, tmp);
    ASSERT_EQ(r.code, 0) << r.err;
    ASSERT_EQ(check().code, 0) << check().err;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(tmp, ec);
  }
  ToolResult check() { return run_tool("sphpost", {"check", run.string()}, tmp); }
  // check refuses the run: exit 1, each of `parts` in the message, never "complete and consistent"
  void expect_gap(const std::vector<std::string>& parts) {
    const auto r = check();
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    for (const auto& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << "expected '" << p << "' in:\n" << r.err;
    EXPECT_EQ(r.out.find("complete and consistent"), std::string::npos) << r.out;
  }
  fs::path frame(int k) const {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.h5", k);
    return run / "frames" / name;
  }
};

TEST_F(CheckGaps, FrameMissingFromTheMiddle) {
  fs::remove(frame(2));
  expect_gap({"frame_000002.h5: missing"});
}

TEST_F(CheckGaps, LastFrameMissing) {
  fs::remove(frame(4));
  expect_gap({"5 frames", "frame_000004.h5"});
}

TEST_F(CheckGaps, SeriesNamedInRunLogMissing) {
  fs::remove(run / "energy.csv");
  expect_gap({"energy.csv: missing"});
}

TEST_F(CheckGaps, MonitorSeriesMissing) {
  fs::remove(run / "monitors" / "gauge.csv");
  expect_gap({"monitors/gauge.csv: missing"});
}

TEST_F(CheckGaps, EnergyRowsMissing) {
  const std::string e = slurp(run / "energy.csv");
  std::ofstream(run / "energy.csv", std::ios::trunc) << e.substr(0, e.find('\n', e.find('\n') + 1) + 1);  // one row
  expect_gap({"energy.csv: 1 rows, but 5 frames"});
}

TEST_F(CheckGaps, FrameFlaggedIncomplete) {
  set_int_attr(frame(3), "complete", 0);
  expect_gap({"frame_000003.h5: incomplete frame"});
}

TEST_F(CheckGaps, NanInAFrame) {
  set_double(frame(1), "/particles/rho", 7, std::nan(""));
  expect_gap({"frame_000001.h5: not a finite number: rho = nan"});
  set_double(frame(3), "/particles/x", 0, INFINITY);
  expect_gap({"frame_000003.h5: not a finite number: x = inf"});
}

TEST_F(CheckGaps, EveryGapIsReportedNotOnlyTheFirst) {
  fs::remove(frame(1));
  set_int_attr(frame(3), "complete", 0);
  fs::remove(run / "monitors" / "gauge.csv");
  expect_gap({"frame_000001.h5: missing", "frame_000003.h5: incomplete", "gauge.csv: missing", "3 problems"});
}

}  // namespace
