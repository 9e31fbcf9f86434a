#include "analysis/permeability.hpp"

#include <cmath>

#include "geometry/pore_grid.hpp"
#include "scene/scene.hpp"

namespace poresph {

DarcyAnalysis analyse_darcy(const Scene& s, const GeometryReport& geo, long fluid_particles, const FlowAlongForce& flow,
                            bool completed) {
  DarcyAnalysis a;
  const double g = body_force_magnitude(s);
  if (completed) a.comparison = compare_permeability(s, fluid_particles, geo.solid);
  a.measured = completed && g > 0;
  if (a.measured) {
    a.body_force = g;
    a.superficial = flow.superficial;
    a.interstitial = flow.interstitial;
    a.k = s.mu * a.superficial / (s.rho0 * g);
    a.k_interstitial = flow.final_superficial != 0.0 ? a.k * flow.interstitial / flow.final_superficial : 0.0;
    a.tortuosity = flow.interstitial != 0.0 ? flow.mean_speed / flow.interstitial : 0.0;
  }
  a.kozeny_carman = kozeny_carman(medium_porosity(geo, s), geo.specific_surface);
  a.regime = flow_regime(s.rho0, s.mu, s.c, geo.sauter_diameter, a.interstitial, a.superficial, a.k, flow.max_speed);
  return a;
}

}  // namespace poresph
