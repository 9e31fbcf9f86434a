#pragma once
// Units of permeability, and the flow regime of an answer: whether Darcy's
// law (creeping flow, Re) and the weakly compressible model (Ma) hold.
#include <cmath>
#include <string>

namespace poresph {

constexpr double darcy_m2 = 9.869233e-13;  // 1 darcy [m^2]
constexpr double millidarcy_m2 = 1e-3 * darcy_m2;

// Past these an answer is flagged: inertia is no longer negligible (Re), or
// compressibility errors of order Ma^2 reach a percent (Ma).
constexpr double reynolds_limit = 1.0;
constexpr double mach_limit = 0.1;

struct Regime {
  double reynolds = 0.0;
  std::string reynolds_definition;
  double mach = 0.0;  // max |u| / c over the fluid
};

// Grain media: Re = rho0 U_i d / mu with the interstitial mean velocity U_i
// along the forcing and the grains' Sauter diameter d. Other media (images,
// channels): Re = rho0 U_s sqrt(k) / mu with the superficial velocity.
inline Regime flow_regime(double rho0, double mu, double sound_speed, double sauter_diameter, double interstitial,
                          double superficial, double k, double max_speed) {
  Regime r;
  if (sauter_diameter > 0) {
    r.reynolds = rho0 * std::abs(interstitial) * sauter_diameter / mu;
    r.reynolds_definition = "rho U_i d / mu, interstitial velocity U_i, grain (Sauter) diameter d";
  } else {
    r.reynolds = rho0 * std::abs(superficial) * std::sqrt(std::abs(k)) / mu;
    r.reynolds_definition = "rho U_s sqrt(k) / mu, superficial (Darcy) velocity U_s";
  }
  r.mach = max_speed / sound_speed;
  return r;
}

}  // namespace poresph
