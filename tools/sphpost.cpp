// sphpost: analyses and ParaView output from sphrun's frames.
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "io/frame.hpp"
#include "params/input_error.hpp"

namespace {

int frame_csv(const std::string& in, const std::string& out) {
  const sph::Frame f = sph::read_frame(in);
  std::ofstream o(out);
  const int D = f.dim;
  o << (D == 2 ? "id,kind,tag,x,y,vx,vy,rho,p\n" : "id,kind,tag,x,y,z,vx,vy,vz,rho,p\n");
  for (std::size_t i = 0; i < f.size(); ++i) {
    o << f.id[i] << ',' << int(f.kind[i]) << ',' << f.tag[i];
    for (int d = 0; d < D; ++d) o << ',' << f.x[i * D + d];
    for (int d = 0; d < D; ++d) o << ',' << f.v[i * D + d];
    o << ',' << f.rho[i] << ',' << f.p[i] << '\n';
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sphpost: analyses and ParaView output from sphrun's frames.", "sphpost"};
  app.require_subcommand(1);
  std::string in, out;
  auto* csv = app.add_subcommand("csv", "write one frame as CSV (one row per particle)");
  csv->add_option("frame", in, "frame file (HDF5) from sphrun")->required();
  csv->add_option("-o,--output", out, "CSV file to write")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*csv) return frame_csv(in, out);
  } catch (const sph::InputError& e) {
    std::cerr << "sphpost: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "sphpost: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
