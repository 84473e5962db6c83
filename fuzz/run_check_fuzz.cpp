// libFuzzer target: bytes -> a run folder -> sph::check_run_dir, the checker of `sphpost check
// RUN`. The input is split into RUN/run.log, RUN/energy.csv and RUN/frames/frame_000000.h5:
//   bytes 0-1: length of run.log (little endian, cut to what is there), bytes 2-3: length of
//   energy.csv, then run.log, energy.csv, and the rest is the frame (none when empty).
// Every input must end in a RunCheck (problems are fine) or sph::InputError; a crash, another
// exception or a sanitizer report is a bug.
// Seeds: SPH_FUZZ_WRITE_SEED=PATH run_check_fuzz writes one input (a frame written by
// sph::write_frame, a run.log and an energy.csv as sphrun writes them) to PATH and exits.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "io/frame.hpp"
#include "io/run_check.hpp"
#include "params/input_error.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path& run_dir() {
  static const fs::path d = fs::path(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") /
                            ("sph_run_check_fuzz_" + std::to_string(::getpid()));
  return d;
}

void put(const fs::path& p, const std::uint8_t* data, std::size_t n) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(n));
}

void write_seed(const std::string& path) {
  sph::Frame f;
  f.dim = 2;
  f.time = 0;
  f.step = 0;
  f.h = 0.02;
  f.dx = 0.01;
  f.x = {0.0, 0.0, 0.01, 0.0, 0.0, 0.01};
  f.v = {0, 0, 0, 0, 0, 0};
  f.rho = {1000, 1000, 1000};
  f.p = {0, 0, 0};
  f.m = {0.1, 0.1, 0.1};
  f.id = {0, 1, 2};
  f.kind = {0, 0, 1};
  f.tag = {-1, -1, 0};
  f.tag_names = {"wall"};
  const std::string frame = (run_dir() / "seed_frame.h5").string();
  sph::write_frame(frame, f, 0);
  std::ifstream in(frame, std::ios::binary);
  const std::string fb((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string log =
      "sphrun 1.0 case.h5 -o run\nseries: energy.csv\n"
      "done: 10 steps to t = 0.0100 s, 1 frames, wall 0.1 s, 1e+05 particle-steps/s\n";
  const std::string csv = "time_s,kinetic_J,potential_J,total_J\n0,0,1,1\n";
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  const auto len = [&](std::size_t n) { out.put(static_cast<char>(n & 0xff)).put(static_cast<char>(n >> 8)); };
  len(log.size());
  len(csv.size());
  out << log << csv << fb;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fs::create_directories(run_dir() / "frames");
  if (const char* seed = std::getenv("SPH_FUZZ_WRITE_SEED")) {
    write_seed(seed);
    fs::remove_all(run_dir());
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  std::size_t n_log = data[0] | (std::size_t{data[1]} << 8), n_csv = data[2] | (std::size_t{data[3]} << 8);
  data += 4;
  size -= 4;
  n_log = std::min(n_log, size);
  n_csv = std::min(n_csv, size - n_log);
  const fs::path& dir = run_dir();
  put(dir / "run.log", data, n_log);
  put(dir / "energy.csv", data + n_log, n_csv);
  const std::size_t n_frame = size - n_log - n_csv;
  const fs::path frame = dir / "frames" / "frame_000000.h5";
  if (n_frame > 0)
    put(frame, data + n_log + n_csv, n_frame);
  else
    fs::remove(frame);
  try {
    const sph::RunCheck rc = sph::check_run_dir(dir.string());
    if (std::getenv("SPH_FUZZ_VERBOSE"))
      for (const auto& l : rc.ok() ? rc.summary : rc.problems) std::fprintf(stderr, "%s\n", l.c_str());
  } catch (const sph::InputError& e) {
    if (std::getenv("SPH_FUZZ_VERBOSE")) std::fprintf(stderr, "InputError: %s\n", e.what());
  }
  return 0;
}
