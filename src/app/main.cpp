// poresph command line: run a scene, list the scene keys.
//
// Exit codes: 0 done; 1 internal error; 2 bad input (scene, command line,
// output directory, memory); 3 unstable run; 4 a write failed (full disk);
// 5 steady solver not converged.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "analysis/references.hpp"
#include "app/run.hpp"
#include "app/workflows.hpp"
#include "core/archive.hpp"
#include "core/config.hpp"
#include "core/format.hpp"
#include "geometry/pore_grid.hpp"
#include "io/output.hpp"
#include "scene/scene_file.hpp"

namespace {

// " (did you mean --x?)" for an unknown option near a known one of `app`'s.
std::string suggestion(const CLI::App& app, const std::vector<std::string>& args) {
  std::vector<std::string> known;
  std::vector<const CLI::App*> apps{&app};
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) apps.push_back(sub);
  for (const CLI::App* a : apps)
    for (const CLI::Option* o : a->get_options())
      for (const auto& name : o->get_lnames()) known.push_back("--" + name);
  for (const auto& arg : args) {
    const std::string option = arg.substr(0, arg.find('='));
    if (option.rfind("--", 0) != 0 || std::find(known.begin(), known.end(), option) != known.end()) continue;
    if (const std::string best = poresph::nearest(option, known, 2); !best.empty())
      return " (did you mean " + best + "?)";
  }
  return "";
}

}  // namespace

int main(int argc, char* argv[]) {
  // A full disk (or a file-size limit) fails writes with an error instead of
  // killing the process, so the run can say so (exit 4).
  std::signal(SIGXFSZ, SIG_IGN);
  // Kokkos' own options go to Kokkos, the thread count under the spelling
  // this Kokkos knows; everything else is poresph's and must parse.
  std::vector<std::string> args, kokkos_args{argv[0]};
  const std::vector<std::string> kokkos_options = {"--kokkos-help",
                                                   "--kokkos-num-threads",
                                                   "--kokkos-threads",
                                                   "--kokkos-device-id",
                                                   "--kokkos-num-devices",
                                                   "--kokkos-map-device-id-by",
                                                   "--kokkos-disable-warnings",
                                                   "--kokkos-tune-internals",
                                                   "--kokkos-print-configuration",
                                                   "--kokkos-tools-library",
                                                   "--kokkos-tools-libs",
                                                   "--kokkos-tools-args",
                                                   "--kokkos-tools-help"};
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.rfind("--kokkos-", 0) != 0) {
      args.push_back(arg);
      continue;
    }
    const std::string option = arg.substr(0, arg.find('='));
    const std::string value = arg.find('=') == std::string::npos ? "" : arg.substr(arg.find('=') + 1);
    if (std::find(kokkos_options.begin(), kokkos_options.end(), option) == kokkos_options.end()) {
      const std::string best = poresph::nearest(option, kokkos_options, 3);
      std::fprintf(stderr, "poresph: unknown Kokkos option %s%s\n", option.c_str(),
                   best.empty() ? "" : (" (did you mean " + best + "?)").c_str());
      return 2;
    }
    // Integer values are checked here: Kokkos aborts or throws on a bad one.
    const bool threads = option == "--kokkos-num-threads" || option == "--kokkos-threads";
    if (threads || option == "--kokkos-device-id" || option == "--kokkos-num-devices") {
      char* end = nullptr;
      const long n = std::strtol(value.c_str(), &end, 10);
      const long lowest = option == "--kokkos-device-id" ? 0 : 1;
      if (value.empty() || (*end != '\0' && *end != ',') || n < lowest || n > 4096) {
        std::fprintf(stderr, "poresph: %s: expected %s of at least %ld, got '%s'\n", option.c_str(),
                     threads ? "a thread count" : "an integer", lowest, value.c_str());
        return 2;
      }
      if (threads) arg = std::string(poresph::compat::threads_option()) + "=" + std::to_string(n);
    }
    kokkos_args.push_back(arg);
  }
  CLI::App app{
      "poresph: permeability of porous media by SPH at the grain level (Kokkos).\n"
      "Kokkos options (--kokkos-num-threads=N, ...) are passed through to Kokkos."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "poresph " + poresph::version());

  poresph::RunOptions opt;
  std::vector<std::string> overrides;
  auto* run = app.add_subcommand("run", "Run a scene file to its end time and write its output directory");
  run->add_option("case", opt.scene_file, "Scene file (TOML)")->required();
  run->add_option("-o,--output", opt.output, "Output directory (default: runs/<scene name>)");
  run->add_option("--set", overrides, "Override a scene key, e.g. --set run.end_time=0.1 (repeatable)");
  run->add_flag("--overwrite", opt.overwrite, "Replace the files of an existing output directory");
  auto add_progress = [&](CLI::App* sub) {
    sub->add_flag("-q,--quiet", opt.quiet, "No progress line");
    sub->add_option("--progress-interval", opt.progress_interval,
                    "Seconds between progress lines when stderr is not a terminal (default 30)")
        ->check(CLI::PositiveNumber);
  };
  add_progress(run);
  run->add_option("--restart", opt.restart,
                  "Continue the run whose output directory this is from its newest checkpoint (writing on in it)");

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
  int shifts = 1;
  conv->add_option("--shifts", shifts,
                   "Lattice shifts per resolution: the grains moved against the particle lattice, k reported as "
                   "their mean with its standard error (default 1: as placed)")
      ->check(CLI::PositiveNumber);
  auto* tensor = app.add_subcommand(
      "tensor", "Permeability tensor: one forcing per axis, solved side by side, written to tensor.json");
  tensor->add_option("case", opt.scene_file, "Scene file (TOML)")->required();
  for (auto* sub : {perm, conv, tensor}) {
    sub->add_option("-o,--output", opt.output, "Output directory (default: runs/<scene name>-<command>)");
    sub->add_option("--set", overrides, "Override a scene key (repeatable)");
    sub->add_flag("--overwrite", opt.overwrite, "Replace the files of an existing output directory");
    add_progress(sub);
  }

  auto* keys = app.add_subcommand("keys", "Print the reference of every scene-file key (Markdown)");
  auto* check = app.add_subcommand("check", "Validate a scene file and exit");
  std::string check_file;
  check->add_option("case", check_file, "Scene file (TOML)")->required();
  check->add_option("--set", overrides, "Override a scene key (repeatable)");

  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "poresph: %s%s (poresph --help)\n", e.what(), suggestion(app, args).c_str());
    return 2;
  }

  if (*keys) {
    std::fputs(poresph::scene_key_reference().c_str(), stdout);
    return 0;
  }
  try {
    const std::string file = *check ? check_file : opt.scene_file;
    const poresph::Scene scene = poresph::load_scene(file, overrides);
    if (*check) std::printf("%s: valid (%dD, spacing %g m)\n", file.c_str(), scene.dim, scene.dx);
    if (!opt.restart.empty() && !*check) {
      if (!opt.output.empty() && opt.output != opt.restart) {
        std::fprintf(stderr, "poresph: --restart %s continues in that directory: leave out --output %s\n",
                     opt.restart.c_str(), opt.output.c_str());
        return 2;
      }
      if (opt.overwrite) {
        std::fprintf(stderr, "poresph: --restart and --overwrite: overwriting would remove the checkpoint\n");
        return 2;
      }
      opt.output = opt.restart;
    }
    opt.checkpoints = run->parsed();
    if (opt.output.empty())
      opt.output = "runs/" + scene.name + (*perm ? "-permeability" : *conv ? "-convergence" : *tensor ? "-tensor" : "");
    std::vector<char*> kargv;
    for (auto& a : kokkos_args) kargv.push_back(a.data());
    int kargc = static_cast<int>(kargv.size());
    poresph::compat::initialize(kargc, kargv.data());
    if (!*check) poresph::install_stop_handlers();
    int status = 0;
    try {
      if (*check)
        poresph::check_scene(scene);
      else if (*perm)
        status = poresph::darcy_fit(scene, forces, opt);
      else if (*tensor)
        status = poresph::permeability_tensor(scene, opt);
      else if (*conv) {
        std::vector<poresph::SolverKind> solvers;
        for (const auto& name : solver_names)
          solvers.push_back(name == "steady" ? poresph::SolverKind::Steady : poresph::SolverKind::March);
        if (solvers.empty()) solvers.push_back(scene.solver);
        status = poresph::resolution_study(scene, resolutions, solvers, shifts, opt);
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
  } catch (const poresph::ArchiveError& e) {
    std::fprintf(stderr, "poresph: %s: cannot restart: %s\n", opt.restart.c_str(), e.what());
  } catch (const poresph::WriteError& e) {
    std::fprintf(stderr, "poresph: %s\n", e.what());
    return 4;
  } catch (const poresph::OutputError& e) {
    std::fprintf(stderr, "poresph: %s\n", e.what());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "poresph: out of memory; coarsen the lattice (resolution.spacing or image.coarsen)\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "poresph: internal error: %s\n", e.what());
    return 1;
  }
  return 2;
}
