#include "app/report.hpp"

#include <cmath>
#include <cstdio>

#include "core/config.hpp"
#include "scene/scene_file.hpp"

namespace poresph {

using json = nlohmann::ordered_json;  // keys in the order written

json to_json(const RunReport& r) {
  const Scene& s = *r.scene;
  const RunResult& result = r.result;
  const GeometryReport& geo = r.geometry;
  const DarcyAnalysis& darcy = r.darcy;
  const PermeabilityComparison& k = darcy.comparison;
  auto vec = [](const std::array<double, 3>& v) { return std::vector<double>(v.begin(), v.end()); };
  // Non-finite numbers (a run stopped for them) are written as null.
  json j = {{"status", result.status}};
  if (!r.diagnosis.empty()) j["diagnosis"] = r.diagnosis;
  if (!r.warning.empty()) j["warning"] = r.warning;
  j.update({{"poresph_version", version()},
            {"kokkos_version", compat::version_string()},
            {"backend", backend_description()},
            {"scene_file", r.options->scene_file},
            {"sound_speed_auto", s.sound_speed_auto},
            {"scene", r.echo},
            {"scene_units", scene_units()},
            {"particles",
             {{"fluid", r.fluid}, {"solid", r.solid}, {"solid_points_left_out", geo.solid - geo.solid_particles}}},
            {"geometry",
             {{"lattice_points", geo.points},
              {"porosity", geo.porosity},
              {"porosity_given", geo.porosity_given >= 0 ? json(geo.porosity_given) : json(nullptr)},
              {"sealed_points", geo.sealed},
              {"narrowest_throat_spacings", geo.throat},
              {"specific_surface_per_m", geo.specific_surface},
              {"grains", geo.grains},
              {"mean_diameter_m", geo.mean_diameter},
              {"sauter_diameter_m", geo.sauter_diameter},
              {"narrowest_gap_m", geo.narrowest_gap},
              {"build_time_s", geo.seconds}}},
            {"steps", result.steps},
            {"simulated_time_s", result.simulated_time},
            {"wall_time_s", result.wall_time},
            {"loop_time_s", result.loop_time},
            {"particle_steps_per_s", r.throughput},
            {"neighbour_rebuilds", r.rebuilds},
            {"state_readbacks", r.readbacks},
            {"final",
             {{"kinetic_energy_J", r.final_state.kinetic_energy},
              {"max_density_deviation", r.extremes.max_density_deviation},
              {"max_fluid_speed_m_per_s", r.extremes.max_speed},
              {"mean_velocity_m_per_s", vec(r.final_state.mean)},
              {"superficial_velocity_m_per_s", vec(r.final_state.superficial)}}}});
  if (r.steady) {
    const SteadyReport& st = *r.steady;
    j["steady_solver"] = {{"converged", st.converged},
                          {"iterations", st.last.iteration},
                          {"force_evaluations", st.last.evaluations},
                          {"relative_residual", st.last.relative_residual},
                          {"superficial_velocity_m_per_s", st.last.superficial},
                          {"error_estimate_m_per_s", st.last.error_estimate},
                          {"residual_tolerance", s.residual_tolerance},
                          {"pseudo_dt_s", st.pseudo_dt},
                          {"pseudo_sound_speed_m_per_s", st.pseudo_sound_speed},
                          {"pseudo_steps", s.pseudo_steps},
                          {"anderson_depth", s.anderson_depth},
                          {"side_by_side", st.side_by_side},
                          {"force_passes", st.passes},
                          {"krylov_bytes_per_particle", st.bytes_per_particle}};
  }
  if (r.fit)
    j["steady_fit"] = {{"u_inf_m_per_s", r.fit->u_inf}, {"sigma_m_per_s", r.fit->sigma}, {"tau_s", r.fit->tau}};
  if (darcy.measured) {
    json perm = {{"k_m2", darcy.k},
                 {"k_darcy", darcy.k / darcy_m2},
                 {"k_millidarcy", darcy.k / millidarcy_m2},
                 {"k_interstitial_m2", darcy.k_interstitial},
                 {"superficial_velocity_m_per_s", darcy.superficial},
                 {"quadrature", r.quadrature},
                 {"tortuosity", darcy.tortuosity},
                 {"kozeny_carman_m2", darcy.kozeny_carman}};
    if (k.available)
      perm.update({{"solid_fraction", k.solid_fraction},
                   {"porosity_nominal", k.porosity_nominal},
                   {"porosity_discrete", k.porosity_discrete}});
    if (geo.sauter_diameter > 0) perm["k_over_d2"] = darcy.k / (geo.sauter_diameter * geo.sauter_diameter);
    if (k.reference.k > 0)
      perm.update({{"reference_m2", k.reference.k},
                   {"reference_source", k.reference.source},
                   {"relative_error", darcy.k / k.reference.k - 1},
                   {"discrete_solid_fraction", k.discrete_solid_fraction}});
    else
      perm["reference"] = "none: no exact solution for this medium";
    if (k.reference_discrete > 0)
      perm.update({{"reference_discrete_m2", k.reference_discrete},
                   {"relative_error_discrete", darcy.k / k.reference_discrete - 1}});
    j["permeability"] = perm;
  }
  if (darcy.measured)
    j["regime"] = {{"reynolds", darcy.regime.reynolds},
                   {"reynolds_definition", darcy.regime.reynolds_definition},
                   {"mach", darcy.regime.mach},
                   {"mach_definition", "max |u| / c over the fluid, c = fluid.sound_speed"}};
  return j;
}

void print_summary(const RunReport& r) {
  const Scene& s = *r.scene;
  const RunResult& result = r.result;
  const GeometryReport& geo = r.geometry;
  const DarcyAnalysis& darcy = r.darcy;
  const PermeabilityComparison& k = darcy.comparison;
  std::printf("poresph %s: %s on %s\n", s.name.c_str(), result.status.c_str(), backend_description().c_str());
  if (r.steady) {
    const SteadyIteration& last = r.steady->last;
    std::printf(
        "  particles: %d fluid, %d solid; steady solver: %ld iterations, %ld force evaluations in %.2f s wall\n",
        r.fluid, r.solid, last.iteration, last.evaluations, result.wall_time);
    std::printf("  relative residual %.2e (tolerance %.1e), estimated error of U_s %.2e m/s (%.2e of U_s)\n",
                last.relative_residual, s.residual_tolerance, last.error_estimate,
                last.error_estimate / std::abs(last.superficial));
  } else {
    std::printf("  particles: %d fluid, %d solid; %ld steps to t = %.4g s in %.2f s wall (%.3g particle-steps/s)\n",
                r.fluid, r.solid, result.steps, result.simulated_time, result.wall_time, r.throughput);
  }
  if (s.sound_speed_auto)
    std::printf("  sound speed auto: c = %.4g m/s (Morris et al. 1997 for density variations near %.0e)\n", s.c,
                auto_density_variation);
  std::printf("  final: kinetic energy %.4g %s, max density deviation %.2e\n", r.final_state.kinetic_energy,
              s.dim == 2 ? "J per metre of depth" : "J", r.extremes.max_density_deviation);
  if (darcy.measured) {
    std::printf(
        "  permeability (Darcy's law, superficial velocity U_s = %.4g m/s): k = %.4g m^2 = %.4g darcy = %.4g mD\n",
        darcy.superficial, darcy.k, darcy.k / darcy_m2, darcy.k / millidarcy_m2);
    if (geo.sauter_diameter > 0)
      std::printf("  k / d^2 = %.4g with the grain (Sauter) diameter d = %.4g m; interstitial variant %.4g m^2\n",
                  darcy.k / (geo.sauter_diameter * geo.sauter_diameter), geo.sauter_diameter, darcy.k_interstitial);
    std::printf("  tortuosity <|u|>/<u.e_F> %.4g; Kozeny-Carman (k = porosity^3 / (5 S^2)) %.4g m^2, k / k_KC %.3g\n",
                darcy.tortuosity, darcy.kozeny_carman, darcy.kozeny_carman > 0 ? darcy.k / darcy.kozeny_carman : 0.0);
    if (k.reference.k > 0)
      std::printf("  reference at solid fraction %.4f: %.4g m^2 (%s): error %+.2f %% at %.2f s run time\n",
                  k.solid_fraction, k.reference.k, k.reference.source.c_str(), 100 * (darcy.k / k.reference.k - 1),
                  result.wall_time);
    else
      std::printf("  no exact reference for this medium (%.2f s run time)\n", result.wall_time);
    if (k.reference_discrete > 0)
      std::printf("  against the grain as discretised (solid fraction %.4f): %.4g m^2, error %+.2f %%\n",
                  k.discrete_solid_fraction, k.reference_discrete, 100 * (darcy.k / k.reference_discrete - 1));
  }
  if (darcy.measured) {
    const Regime& regime = darcy.regime;
    std::printf("  regime: Re = %.3g (%s); Ma = %.3g (max |u| / c)\n", regime.reynolds,
                regime.reynolds_definition.c_str(), regime.mach);
    if (regime.reynolds > reynolds_limit)
      std::printf("  warning: Re = %.3g above %g: inertia is not negligible, the flow has left the Darcy regime%s\n",
                  regime.reynolds, reynolds_limit,
                  s.particles == ParticleMotion::Fixed ? " (and fixed particles drop the convective term)" : "");
    if (regime.mach > mach_limit)
      std::printf("  warning: Ma = %.3g above %g: compressibility errors of order Ma^2; raise fluid.sound_speed\n",
                  regime.mach, mach_limit);
  }
  if (!r.warning.empty()) std::printf("  warning: %s\n", r.warning.c_str());
  if (!r.diagnosis.empty()) std::fprintf(stderr, "poresph: %s\n", r.diagnosis.c_str());
  std::printf("  output: %s\n", r.output.c_str());
}

}  // namespace poresph
