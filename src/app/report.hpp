#pragma once
// A run's report: everything its result.json holds, gathered once from the
// solver, written as JSON and printed as the run's summary.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "analysis/permeability.hpp"
#include "analysis/steady_state.hpp"
#include "app/run.hpp"
#include "core/reductions.hpp"
#include "geometry/pore_grid.hpp"
#include "solver/steady_iteration.hpp"

namespace poresph {

// What the steady solver reached for one forcing.
struct SteadyReport {
  bool converged = false;
  SteadyIteration last;
  double pseudo_dt = 0.0;           // [s]
  double pseudo_sound_speed = 0.0;  // [m/s]
  std::size_t bytes_per_particle = 0;
  int side_by_side = 1;   // forcings solved together, sharing their force passes
  long passes = 0;        // shared force passes of their solve
  std::string diagnosis;  // why it stopped unconverged
};

struct RunReport {
  const Scene* scene = nullptr;
  const RunOptions* options = nullptr;
  std::string output;  // the output directory
  RunResult result;
  std::string diagnosis;        // why it stopped early
  std::string warning;          // a result that is not an answer
  nlohmann::ordered_json echo;  // scene_echo, with the values the run chose
  GeometryReport geometry;
  int fluid = 0, solid = 0;          // particles
  long rebuilds = 0, readbacks = 0;  // neighbour rebuilds, device-to-host state copies
  double throughput = 0.0;           // particle-steps per s of wall time
  FlowStats final_state;
  FluidExtremes extremes;  // of the final state
  std::optional<SteadyReport> steady;
  std::optional<ExponentialFit> fit;  // the marching's steady-state fit
  DarcyAnalysis darcy;
  // Where U_s is integrated over (result.json permeability.quadrature).
  std::string quadrature = "the particles' volumes (midpoint rule)";
};

nlohmann::ordered_json to_json(const RunReport& report);
void print_summary(const RunReport& report);

}  // namespace poresph
