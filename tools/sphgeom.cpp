// sphgeom: case file (TOML) -> particles (HDF5 case file for sphrun).
#include <cstdio>
#include <fstream>
#include <sstream>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "case_builder.hpp"
#include "cost_estimate.hpp"
#ifdef SPH_HAVE_VTK
#include "io/frame.hpp"
#include "vtu_writer.hpp"
#endif
#include "io/case_file.hpp"
#include "io/output_error.hpp"
#include "io/output_target.hpp"
#include "params/case_schema.hpp"
#include "params/case_source.hpp"
#include "params/input_error.hpp"
#ifdef SPH_HAVE_MESH
#include "mesh_solid_provider.hpp"
#endif

namespace {

template <int D>
int build(const sph::CaseInput& in, const std::string& text, const std::vector<std::string>& sets,
          const std::string& out, const std::string& preview, int threads) {
  sph::BuildSummary sum;
  sph::CaseData<D> cd = sph::build_case<D>(in, &sum);
  cd.source = text;
  cd.source_file = in.file;
  for (const auto& s : sets) cd.overrides += s + "\n";
  std::cout << fmt::format("sphgeom: {} ({}D) from {}\n", in["case"].str("name"), D, in.file) << sum.text();
  for (const auto& w : sum.warnings) std::cerr << "sphgeom: " << w << "\n";
  const sph::CostEstimate est = sph::estimate_cost<D>(in, cd.particles, threads);  // cost_estimate.hpp
  std::cout << est.text() << est.line();
  if (!out.empty()) {
    const auto parent = std::filesystem::path(out).parent_path();
    std::error_code ec;
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);
    if (ec) throw sph::OutputError(fmt::format("{}: cannot create its folder {}: {}", out, parent.string(), ec.message()));
    sph::write_case_file<D>(out, cd, in, sph::case_schema());
    std::cout << "wrote " << out << "\n";
  }
  if (!preview.empty()) {
#ifdef SPH_HAVE_VTK
    sph::Frame f;
    f.dim = D;
    const auto& P = cd.particles;
    for (std::size_t i = 0; i < P.size(); ++i)
      for (int d = 0; d < D; ++d) {
        f.x.push_back(P.x[d][i]);
        f.v.push_back(P.v[d][i]);
      }
    f.rho = P.rho;
    f.p.assign(P.size(), 0.0);
    f.m = P.m;
    f.h = in["resolution"].real("h");
    f.dx = cd.dx;
    f.id = P.id;
    f.kind = P.kind;
    f.tag = P.tag;
    f.tag_names = cd.tags;
    sph::post::write_vtu(f, preview);
    std::cout << "wrote preview " << preview << " (open in ParaView; colour by 'kind' or 'tag')\n";
#else
    throw sph::InputError("--preview: this sphgeom was built without VTK (SPH_WITH_VTK=OFF)");
#endif
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "sphgeom: turn a case file (TOML) into particles for sphrun.\n"
      "Walls, boxes, CAD meshes and fluid regions are declared in the case file; see `sphgeom --describe`\n"
      "for every parameter and pipelines/template.toml for an annotated template.",
      "sphgeom"};
  std::string case_file, out;
  std::vector<std::string> sets;
  bool describe = false, tmpl = false, dry = false;
  app.add_option("case", case_file, "case file (TOML) to build");
  app.add_option("-o,--output", out, "case file to write (HDF5), e.g. build/case.h5");
  app.add_option("--set", sets, "override a parameter, section.key=value (repeatable), e.g. resolution.h=0.02");
  app.add_flag("--describe", describe, "list every case-file section and parameter (unit, range, default, help)");
  app.add_flag("--template", tmpl, "print the annotated case-file template (as in pipelines/template.toml)");
  app.add_flag("--dry-run", dry, "build and print the summary without writing the case file");
  int threads = 1;
  app.add_option("--threads", threads, "threads sphrun will use, for the wall-time estimate")
      ->capture_default_str()->check(CLI::Range(1, 1024));
  std::string preview;
  app.add_option("--preview", preview,
                 "also write the particles (fluid and boundary) as a VTU file for ParaView, e.g. build/preview.vtu");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
#ifdef SPH_HAVE_MESH
  sph::mesh::register_mesh_loader();  // [[mesh]] entries (CAD solids)
#endif
  const auto& schema = sph::case_schema();
  if (describe) {
    std::cout << sph::describe_schema(schema);
    return 0;
  }
  if (tmpl) {
    std::cout << sph::template_toml(schema);
    return 0;
  }
  if (case_file.empty()) {
    std::cerr << "sphgeom: no case file given (see --help)\n";
    return 2;
  }
  if (out.empty() && !dry) {
    std::cerr << "sphgeom: no output given: use -o FILE.h5 or --dry-run\n";
    return 2;
  }
  try {
    const std::string text = sph::read_case_source(case_file);  // a regular file of bounded size
    sph::CaseInput in = sph::parse_case_text(text, case_file, schema);
    for (const auto& s : sets) sph::apply_override(in, schema, s);
    const std::string target = dry ? std::string() : out;
    // -o and --preview are never the case file, a device or a file of another kind (io/output_target.hpp)
    sph::check_output_file(target, sph::OutputKind::Hdf5, {case_file});
    sph::check_output_file(preview, sph::OutputKind::Vtu, {case_file, target});
    return in.dim == 2 ? build<2>(in, text, sets, target, preview, threads)
                       : build<3>(in, text, sets, target, preview, threads);
  } catch (const sph::InputError& e) {
    std::cerr << "sphgeom: error: " << e.what() << "\n";
    return 1;
  } catch (const sph::OutputError& e) {
    std::cerr << "sphgeom: error: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {  // an output path that cannot be made or written
    std::cerr << fmt::format("sphgeom: error: {}: {}\n", e.path1().string(), e.code().message());
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sphgeom: internal error: " << e.what() << "\n";
    return 3;
  }
}
