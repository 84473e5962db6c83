// HDF5 frames: written atomically, read back identical, truncated files refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/frame.hpp"
#include "params/input_error.hpp"

namespace fs = std::filesystem;

namespace {
sph::Frame sample(int dim, std::size_t n) {
  sph::Frame f;
  f.dim = dim;
  f.time = 0.125;
  f.step = 42;
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < dim; ++d) {
      f.x.push_back(0.01 * i + d);
      f.v.push_back(-0.5 * d + 1e-3 * i);
    }
    f.rho.push_back(1000 + 0.1 * i);
    f.p.push_back(40.0 * i);
    f.m.push_back(0.1);
    f.id.push_back(static_cast<std::int64_t>(n - i));
    f.kind.push_back(i % 2);
    f.tag.push_back(i % 2 ? 0 : -1);
  }
  f.tag_names = {"bottom"};
  return f;
}
}  // namespace

TEST(Frame, RoundTrip) {
  const auto dir = fs::temp_directory_path() / "sph_io_test";
  fs::create_directories(dir);
  for (int dim : {2, 3}) {
    const auto f = sample(dim, 5000);
    const auto path = (dir / ("f" + std::to_string(dim) + ".h5")).string();
    sph::write_frame(path, f);
    EXPECT_FALSE(fs::exists(path + ".tmp"));
    const auto g = sph::read_frame(path);
    EXPECT_EQ(g.dim, dim);
    EXPECT_EQ(g.time, f.time);
    EXPECT_EQ(g.step, f.step);
    EXPECT_EQ(g.x, f.x);
    EXPECT_EQ(g.v, f.v);
    EXPECT_EQ(g.rho, f.rho);
    EXPECT_EQ(g.p, f.p);
    EXPECT_EQ(g.m, f.m);
    EXPECT_EQ(g.id, f.id);
    EXPECT_EQ(g.kind, f.kind);
    EXPECT_EQ(g.tag, f.tag);
    EXPECT_EQ(g.tag_names, f.tag_names);
  }
  fs::remove_all(dir);
}

TEST(Frame, TruncatedOrMissingFileIsRefused) {
  const auto dir = fs::temp_directory_path() / "sph_io_test2";
  fs::create_directories(dir);
  const auto path = (dir / "f.h5").string();
  sph::write_frame(path, sample(3, 20000));
  fs::resize_file(path, fs::file_size(path) / 2);
  try {
    sph::read_frame(path);
    FAIL() << "a truncated frame was read";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(sph::read_frame((dir / "none.h5").string()), sph::InputError);
  fs::remove_all(dir);
}
