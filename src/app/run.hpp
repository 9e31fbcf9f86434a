#pragma once
#include <array>
#include <string>
#include <vector>

#include "scene/scene_file.hpp"

namespace poresph {

struct RunOptions {
  std::string scene_file;
  std::string output;  // directory
  bool overwrite = false;
  bool quiet = false;
  // Seconds between plain progress lines when stderr is not a terminal (0: none).
  double progress_interval = 30.0;
  bool summary = true;  // print the run's summary on stdout
  // poresph run: write checkpoints (run.checkpoint_interval,
  // run.checkpoint_wall_interval, and at SIGINT / SIGTERM).
  bool checkpoints = false;
  // A run's output directory to continue from its newest checkpoint (the
  // output goes on in it).
  std::string restart;
};

// What a finished run measured (along the body force where one is set).
struct RunResult {
  int exit_code = 0;   // 0 completed, 3 stopped unstable, 5 steady solver not converged, 128 + signal interrupted
  std::string status;  // completed, steady, unstable, not converged, interrupted, no percolation
  long steps = 0;
  long force_evaluations = 0;   // one per marching step; the steady solver's count
  int side_by_side = 1;         // forcings the steady solver solved together with this one
  long force_passes = 0;        // the steady solver's force passes over all of them
  double simulated_time = 0.0;  // [s]
  double wall_time = 0.0;       // [s], set-up included
  double loop_time = 0.0;       // [s], the time-stepping loop alone
  int particles = 0, fluid = 0;
  double body_force = 0.0;   // |F_b| [m/s^2]
  double superficial = 0.0;  // U_s along F_b [m/s] (steady estimate when stopped at steady state)
  std::array<double, 3> superficial_vector{0, 0, 0};  // U_s at the end [m/s]
  double interstitial = 0.0;                          // mean fluid velocity along F_b [m/s]
  double kinetic_energy = 0.0;                        // of the fluid at the end [J]
  double reynolds = 0.0;                              // flow_regime's (analysis/regime.hpp)
  double mach = 0.0;                                  // max |u| / c over the fluid
  double k = 0.0;                                     // mu U_s / (rho0 |F_b|) [m^2]
  double reference = 0.0;                             // exact k at this solid fraction [m^2] (0: none)
  double reference_discrete = 0.0;                    // exact k for a grain of the particles' volume [m^2] (0: none)
  std::string reference_source;
  double porosity = 0.0;          // fluid points / lattice points
  double specific_surface = 0.0;  // [1/m]
  double sauter_diameter = 0.0;   // grains [m] (0: none)
  double tortuosity = 0.0;        // <|u|> / <u . e_F> over the fluid
};

struct Geometry;

// A scene whose pore space does not percolate along its forcing (k = 0 there).
struct NoPercolation : SceneError {
  using SceneError::SceneError;
};

// The scene's geometry, its checks printed when `print`; throws SceneError
// when no fluid path percolates along the forcing or the run would not fit
// the machine's memory.
Geometry checked_geometry(const Scene& scene, bool print);

// poresph check: prints the geometry, the reference and the run's plan
// (regime estimates; dt, steps and wall time from a short measured sample).
// Kokkos must be initialised.
void check_scene(const Scene& scene);

// Runs a scene to its end time or steady state, writing output; throws
// SceneError/OutputError on bad input.
RunResult run_scene(const Scene& scene, const RunOptions& options);

// SIGINT and SIGTERM ask a run to stop: it finishes its current batch of
// steps or iteration (moving particles: up to the next neighbour rebuild),
// writes a checkpoint (poresph run), its time series and result.json with
// status "interrupted", and returns exit code 128 + the signal (130, 143). A
// second signal kills at once.
void install_stop_handlers();

// One body force of a run and where its output goes.
struct Forcing {
  std::array<double, 3> body_force;  // [m/s^2]
  RunOptions options;
};

// Runs a scene under each forcing on one geometry, which percolates along
// any axis a forcing pushes. The steady solver solves the forcings side by
// side, sharing each force pass, as many as the machine's memory holds; the
// marching runs them one by one. A forcing with no fluid path along its
// axes gets no run: exit code 2, status "no percolation" (k = 0 there).
std::vector<RunResult> run_forcings(const Scene& scene, const std::vector<Forcing>& forcings);

}  // namespace poresph
