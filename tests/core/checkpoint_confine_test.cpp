// A tampered checkpoint cannot make a restart cut files outside its run (issue 20): the series
// names and byte marks read from a checkpoint are checked (io/checkpoint.cpp read_meta), and
// restore_series (io/csv_series.cpp) cuts only sphrun's own series, never through a symlink.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/checkpoint.hpp"
#include "io/csv_series.hpp"
#include "io/hdf5_file.hpp"
#include "params/input_error.hpp"

namespace fs = std::filesystem;

namespace {

struct Dirs {
  fs::path root, run, victim;
  explicit Dirs(const std::string& name) {
    root = fs::temp_directory_path() / ("sph_ck_confine_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(root);
    run = root / "run";
    fs::create_directories(run / "monitors");
    victim = root / "victim.csv";
    std::ofstream(victim) << "time_s,x\n0,1\n1,2\n";
    std::ofstream(run / "energy.csv") << "time_s,kinetic\n0,1\n";
  }
  ~Dirs() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
  std::uintmax_t victim_size() const { return fs::file_size(victim); }
};

// read_meta of a checkpoint whose meta is `m`: the message of its refusal, "" when accepted.
std::string read_back(const fs::path& path, const sph::CheckpointMeta& m) {
  {
    sph::h5::File f = sph::h5::File::create(path.string());
    sph::write_meta(f, m);
  }
  try {
    const sph::h5::File f = sph::h5::File::open(path.string());
    sph::read_meta(f);
  } catch (const sph::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CheckpointConfine, SeriesNamesAndMarksAreCheckedOnRead) {
  const Dirs d("read");
  const fs::path ck = d.root / "ck.h5";
  sph::CheckpointMeta m;
  m.series = {{"energy.csv", 16, 2}, {"monitors/gauge.csv", 0, 0}};
  EXPECT_EQ(read_back(ck, m), "");
  for (const char* bad : {"../victim.csv", "/tmp/x.csv", "monitors/../../victim.csv", "frames/frame_000000.h5",
                          "monitors/.hidden.csv", "run.log"}) {
    m.series = {{bad, 8, 1}};
    const std::string e = read_back(ck, m);
    EXPECT_NE(e.find(bad), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("ck.h5"), std::string::npos) << e;
  }
  m.series = {{"energy.csv", static_cast<std::uint64_t>(-5), 1}};  // a negative byte mark
  EXPECT_NE(read_back(ck, m).find("mark"), std::string::npos);
  m.series = {{"energy.csv", 3, 9}};  // more lines than bytes
  EXPECT_NE(read_back(ck, m).find("mark"), std::string::npos);
  m.series = {};
  m.monitor_names = {"../x"};
  m.monitor_next = {0.0};
  EXPECT_NE(read_back(ck, m).find("monitor name"), std::string::npos);
}

TEST(CheckpointConfine, RestoreCutsNothingOutsideTheRun) {
  const Dirs d("restore");
  const auto before = d.victim_size();
  EXPECT_THROW(sph::restore_series(d.run.string(), {{"../victim.csv", 9, 1}}), sph::InputError);
  EXPECT_THROW(sph::restore_series(d.run.string(), {{"energy.csv", 1000, 2}}), sph::InputError);  // past the end
  // a symlink planted as a monitor's series, and as the monitors folder
  fs::create_symlink(d.victim, d.run / "monitors" / "gauge.csv");
  EXPECT_THROW(sph::restore_series(d.run.string(), {{"monitors/gauge.csv", 9, 1}}), sph::InputError);
  fs::remove(d.run / "monitors" / "gauge.csv");
  fs::remove_all(d.run / "monitors");
  fs::create_directories(d.root / "elsewhere");
  fs::copy_file(d.victim, d.root / "elsewhere" / "gauge.csv");
  fs::create_directory_symlink(d.root / "elsewhere", d.run / "monitors");
  EXPECT_THROW(sph::restore_series(d.run.string(), {{"monitors/gauge.csv", 9, 1}}), sph::InputError);
  EXPECT_EQ(fs::file_size(d.root / "elsewhere" / "gauge.csv"), before);
  EXPECT_EQ(d.victim_size(), before);
  // and a series of its own is still cut back to its mark
  EXPECT_NO_THROW(sph::restore_series(d.run.string(), {{"energy.csv", 15, 1}}));
  EXPECT_EQ(fs::file_size(d.run / "energy.csv"), 15u);
}

TEST(CheckpointConfine, SeriesDoesNotWriteThroughAPlantedSymlink) {
  const Dirs d("nofollow");
  const auto before = d.victim_size();
  fs::create_symlink(d.victim, d.run / "bodies.csv");
  EXPECT_ANY_THROW(sph::CsvSeries((d.run / "bodies.csv").string(), "time_s,body"));
  EXPECT_EQ(d.victim_size(), before);
}
