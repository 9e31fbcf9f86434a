#pragma once
// Darcy's law on a run's answer: the permeability, what it is compared with
// (the exact reference, Kozeny-Carman) and the flow regime it holds in.
#include "analysis/references.hpp"
#include "analysis/regime.hpp"

namespace poresph {

struct Scene;
struct GeometryReport;

// A run's velocities along the body force e_F = F_b / |F_b|.
struct FlowAlongForce {
  double superficial = 0.0;        // the answer's U_s: the steady value or estimate [m/s]
  double final_superficial = 0.0;  // U_s of the final state [m/s]
  double interstitial = 0.0;       // mean fluid velocity of the final state [m/s]
  double mean_speed = 0.0;         // <|u|> over the fluid [m/s]
  double max_speed = 0.0;          // max |u| over the fluid [m/s]
  // With exact walls interstitial and mean_speed are the true fluid
  // region's: U_s / porosity and (1/V) int |u| dV / porosity.
};

struct DarcyAnalysis {
  bool measured = false;        // a completed run with a body force
  double body_force = 0.0;      // |F_b| [m/s^2]
  double superficial = 0.0;     // U_s along e_F [m/s]
  double interstitial = 0.0;    // U_i along e_F [m/s]
  double k = 0.0;               // mu U_s / (rho0 |F_b|) [m^2]
  double k_interstitial = 0.0;  // the paper's interstitial variant, k U_i / U_s(final) [m^2]
  double tortuosity = 0.0;      // <|u|> / U_i
  double kozeny_carman = 0.0;   // porosity^3 / (5 S^2) [m^2]
  PermeabilityComparison comparison;
  Regime regime;
};

// `completed`: the run ended without instability (an unstable run measured
// nothing, so no k is reported for it).
DarcyAnalysis analyse_darcy(const Scene& scene, const GeometryReport& geometry, long fluid_particles,
                            const FlowAlongForce& flow, bool completed);

}  // namespace poresph
