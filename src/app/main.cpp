// poresph command line: run a scene, list the scene keys.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "analysis/references.hpp"
#include "app/run.hpp"
#include "app/workflows.hpp"
#include "core/config.hpp"
#include "geometry/pore_grid.hpp"
#include "io/output.hpp"
#include "scene/scene_file.hpp"

int main(int argc, char* argv[]) {
  CLI::App app{
      "poresph: permeability of porous media by SPH at the grain level (Kokkos).\n"
      "Kokkos options (--kokkos-num-threads=N, ...) are passed through to Kokkos."};
  app.allow_extras();  // Kokkos' own arguments
  app.require_subcommand(1);
  app.set_version_flag("--version", "poresph " + poresph::version());

  poresph::RunOptions opt;
  std::vector<std::string> overrides;
  auto* run = app.add_subcommand("run", "Run a scene file to its end time and write its output directory");
  run->add_option("case", opt.scene_file, "Scene file (TOML)")->required();
  run->add_option("-o,--output", opt.output, "Output directory (default: runs/<scene name>)");
  run->add_option("--set", overrides, "Override a scene key, e.g. --set run.end_time=0.1 (repeatable)");
  run->add_flag("--overwrite", opt.overwrite, "Replace the files of an existing output directory");
  run->add_flag("-q,--quiet", opt.quiet, "No progress line");
  run->allow_extras();

  std::vector<double> forces{0.61, 1.23, 2.45, 4.9, 9.8};
  auto* perm = app.add_subcommand("permeability", "Darcy fit: run a case at several body forces, fit U_s against F");
  perm->add_option("case", opt.scene_file, "Scene file (TOML)")->required();
  perm->add_option("--forces", forces, "Body-force magnitudes [m/s^2] (default the paper's)")->delimiter(',');
  std::vector<int> resolutions{8, 12, 16, 24};
  auto* conv = app.add_subcommand("convergence", "Resolution study: error against run time");
  conv->add_option("case", opt.scene_file, "Scene file (TOML) with one [[grain]]")->required();
  conv->add_option("--per-diameter", resolutions, "Particles per grain diameter")->delimiter(',');
  std::vector<std::string> solver_names;
  conv->add_option("--solvers", solver_names, "march and/or steady (default: the scene's run.solver)")
      ->delimiter(',')
      ->check(CLI::IsMember({"march", "steady"}));
  auto* tensor = app.add_subcommand("tensor", "Permeability tensor: one run per axis, written to tensor.json");
  tensor->add_option("case", opt.scene_file, "Scene file (TOML)")->required();
  for (auto* sub : {perm, conv, tensor}) {
    sub->add_option("-o,--output", opt.output, "Output directory (default: runs/<scene name>-<command>)");
    sub->add_option("--set", overrides, "Override a scene key (repeatable)");
    sub->add_flag("--overwrite", opt.overwrite, "Replace the files of an existing output directory");
    sub->allow_extras();
  }

  auto* keys = app.add_subcommand("keys", "Print the reference of every scene-file key (Markdown)");
  auto* check = app.add_subcommand("check", "Validate a scene file and exit");
  std::string check_file;
  check->add_option("case", check_file, "Scene file (TOML)")->required();
  check->add_option("--set", overrides, "Override a scene key (repeatable)");

  CLI11_PARSE(app, argc, argv);

  if (*keys) {
    std::fputs(poresph::scene_key_reference().c_str(), stdout);
    return 0;
  }
  try {
    const std::string file = *check ? check_file : opt.scene_file;
    const poresph::Scene scene = poresph::load_scene(file, overrides);
    if (*check) {
      std::printf("%s: valid (%dD, spacing %g m)\n", file.c_str(), scene.dim, scene.dx);
      poresph::checked_geometry(scene, true);
      if (const auto ref = poresph::exact_reference(scene); ref.k > 0)
        std::printf("  exact reference: k = %.6g m^2 at solid fraction %.6g (%s)\n", ref.k,
                    poresph::nominal_solid_fraction(scene), ref.source.c_str());
      return 0;
    }
    if (opt.output.empty())
      opt.output = "runs/" + scene.name + (*perm ? "-permeability" : *conv ? "-convergence" : *tensor ? "-tensor" : "");
    poresph::compat::initialize(argc, argv);
    int status = 0;
    try {
      if (*perm)
        status = poresph::darcy_fit(scene, forces, opt);
      else if (*tensor)
        status = poresph::permeability_tensor(file, overrides, opt);
      else if (*conv) {
        std::vector<poresph::SolverKind> solvers;
        for (const auto& name : solver_names)
          solvers.push_back(name == "steady" ? poresph::SolverKind::Steady : poresph::SolverKind::March);
        if (solvers.empty()) solvers.push_back(scene.solver);
        status = poresph::resolution_study(scene, resolutions, solvers, opt);
      } else
        status = poresph::run_scene(scene, opt).exit_code;
    } catch (...) {
      Kokkos::finalize();
      throw;
    }
    Kokkos::finalize();
    return status;
  } catch (const poresph::SceneError& e) {
    std::fprintf(stderr, "poresph: %s\n", e.what());
  } catch (const poresph::OutputError& e) {
    std::fprintf(stderr, "poresph: %s\n", e.what());
  }
  return 2;
}
