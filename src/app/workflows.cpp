#include "app/workflows.hpp"

#include <Eigen/Dense>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "analysis/regime.hpp"
#include "core/format.hpp"
#include "geometry/pore_grid.hpp"
#include "io/output.hpp"
#include "scene/scene_file.hpp"

namespace poresph {

namespace {

// The workflows need steady values: without a tolerance in the scene, 1 %.
Scene with_steady_stop(Scene s) {
  if (s.steady_tolerance <= 0) s.steady_tolerance = 0.01;
  return s;
}

// A sub-run that did not finish: one line naming it, and its exit code.
int sub_run_failed(const RunResult& r, const RunOptions& sub) {
  std::fprintf(stderr, "poresph: the run in %s ended %s (exit %d); see its result.json\n", sub.output.c_str(),
               r.status.c_str(), r.exit_code);
  return r.exit_code;
}

RunOptions sub_run(const RunOptions& o, const std::string& name) {
  RunOptions r = o;
  r.output = o.output + "/" + name;
  r.summary = false;
  return r;
}

}  // namespace

int darcy_fit(const Scene& base, const std::vector<double>& forces, const RunOptions& opt) {
  const double g = body_force_magnitude(base);
  if (g == 0) throw SceneError(opt.scene_file + ": key 'forcing.body_force': the Darcy fit needs a forcing direction");
  for (std::size_t i = 0; i < forces.size(); ++i) {
    if (!(forces[i] > 0) || !std::isfinite(forces[i]))
      throw SceneError("--forces: expected positive body-force magnitudes [m/s^2], got " + std::to_string(forces[i]));
    for (std::size_t j = 0; j < i; ++j)
      if (forces[j] == forces[i]) throw SceneError("--forces: " + std::to_string(forces[i]) + " is listed twice");
  }
  if (forces.size() < 2) throw SceneError("--forces: the fit needs at least two forces");
  OutputDir out(opt.output, opt.overwrite);
  std::vector<RunResult> runs;
  for (double f : forces) {
    Scene s = with_steady_stop(base);
    for (double& c : s.body_force) c *= f / g;
    char name[64];
    std::snprintf(name, sizeof name, "F_%g", f);
    runs.push_back(run_scene(s, sub_run(opt, name)));
    if (runs.back().exit_code != 0) return sub_run_failed(runs.back(), sub_run(opt, name));
  }
  // Least squares through the origin: U_s = slope * F.
  const int n = static_cast<int>(runs.size());
  Eigen::VectorXd F(n), U(n);
  for (int i = 0; i < n; ++i) F(i) = runs[i].body_force, U(i) = runs[i].superficial;
  const double slope = F.dot(U) / F.dot(F);
  const double residual = (U - slope * F).norm() / U.norm();
  const double k = base.mu * slope / base.rho0;
  bool nonlinear = false;
  CsvWriter csv(out, "darcy.csv",
                {"body_force_m_per_s2", "superficial_velocity_m_per_s", "fit_m_per_s", "reynolds", "k_single_m2",
                 "steps", "wall_time_s"});
  std::printf("\nDarcy fit of %s (%d forces):\n  %12s %14s %12s %9s %12s\n", base.name.c_str(), n, "F [m/s^2]",
              "U_s [m/s]", "deviation", "Re", "wall [s]");
  for (int i = 0; i < n; ++i) {
    const double dev = U(i) / (slope * F(i)) - 1;
    nonlinear |= std::abs(dev) > 0.02 || runs[i].reynolds > 1.0;
    std::printf("  %12.4g %14.6g %+11.2f%% %9.3g %12.2f\n", F(i), U(i), 100 * dev, runs[i].reynolds, runs[i].wall_time);
    csv.row({F(i), U(i), slope * F(i), runs[i].reynolds, runs[i].k, double(runs[i].steps), runs[i].wall_time});
  }
  csv.close();
  std::printf("  slope %.6g s, k = %.6g m^2 = %.6g darcy = %.6g mD, relative residual %.2e\n", slope, k, k / darcy_m2,
              k / millidarcy_m2, residual);
  if (runs[0].reference > 0)
    std::printf("  reference %.6g m^2 (%s): error %+.2f %%\n", runs[0].reference, runs[0].reference_source.c_str(),
                100 * (k / runs[0].reference - 1));
  else
    std::printf("  no exact reference for this medium\n");
  if (nonlinear)
    std::printf("  warning: the points leave the linear (Darcy) regime (deviation above 2 %% or Re above 1)\n");
  nlohmann::ordered_json j = {{"scene", base.name},
                              {"slope_s", slope},
                              {"k_m2", k},
                              {"k_darcy", k / darcy_m2},
                              {"k_millidarcy", k / millidarcy_m2},
                              {"relative_residual", residual},
                              {"linear", !nonlinear}};
  if (runs[0].reference > 0)
    j.update({{"reference_m2", runs[0].reference}, {"relative_error", k / runs[0].reference - 1}});
  else
    j["reference"] = "none: no exact solution for this medium";
  out.write_atomic("permeability.json", j.dump(2) + "\n");
  return 0;
}

std::array<double, 3> lattice_shift_sample(int dim, int j) {
  // Roberts' R_d sequence: the generalised golden ratio, the root of
  // x^(d+1) = x + 1, gives the most even fill of the unit square or cube.
  const double g = dim == 2 ? 1.324717957244746 : 1.220744084605760;
  std::array<double, 3> shift{0, 0, 0};
  double a = 1;
  for (int d = 0; d < dim; ++d) {
    a /= g;
    shift[d] = std::fmod(j * a, 1.0);
  }
  return shift;
}

int resolution_study(const Scene& base, const std::vector<int>& per_diameter, const std::vector<SolverKind>& solvers,
                     int shifts, const RunOptions& opt) {
  const SolidSpec* grain = nullptr;
  for (const auto& s : base.solids)
    if (s.kind == SolidSpec::Sphere && !grain) grain = &s;
  if (!grain) throw SceneError(opt.scene_file + ": key 'grain': the resolution study needs a [[grain]]");
  for (std::size_t i = 0; i < per_diameter.size(); ++i) {
    if (per_diameter[i] < 2)
      throw SceneError("--per-diameter: expected at least 2 particles per diameter, got " +
                       std::to_string(per_diameter[i]));
    for (std::size_t j = 0; j < i; ++j)
      if (per_diameter[j] == per_diameter[i])
        throw SceneError("--per-diameter: " + std::to_string(per_diameter[i]) + " is listed twice");
  }
  if (shifts < 1) throw SceneError("--shifts: expected at least 1, got " + std::to_string(shifts));
  if (shifts > 1)
    for (const auto& s : base.solids)
      if (s.kind == SolidSpec::Slab)
        throw SceneError(opt.scene_file + ": key 'wall': --shifts moves grains only, and this scene has a slab");
  OutputDir out(opt.output, opt.overwrite);
  for (SolverKind kind : solvers)
    if (kind == SolverKind::Steady && base.particles != ParticleMotion::Fixed)
      throw SceneError(opt.scene_file + ": key 'run.solver': steady needs numerics.particles = \"fixed\"");
  CsvWriter csv(out, "convergence.csv",
                {"per_diameter", "spacing_m", "particles", "force_evaluations", "wall_time_s", "k_m2", "reference_m2",
                 "relative_error", "reference_discrete_m2", "relative_error_discrete", "kinetic_energy_J",
                 "lattice_shift_x", "lattice_shift_y", "lattice_shift_z", "solver"});
  std::unique_ptr<CsvWriter> means;
  if (shifts > 1)
    means = std::make_unique<CsvWriter>(
        out, "convergence_shifts.csv",
        std::vector<std::string>{"per_diameter", "spacing_m", "shifts", "k_mean_m2", "k_standard_error_m2",
                                 "k_spread_m2", "reference_m2", "relative_error", "wall_time_s", "solver"});
  std::printf("\nResolution study of %s%s:\n  %6s %6s %10s %11s %9s %12s %12s %9s %14s\n", base.name.c_str(),
              shifts > 1 ? format(", %d lattice shifts per resolution", shifts).c_str() : "", "solver", "D/dx",
              "particles", "evaluations", "wall [s]", "k [m^2]", "reference", "error", "vs discretised");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto percent = [](double e) { return std::isnan(e) ? std::string("n/a") : format("%+.2f%%", 100 * e); };
  auto close = [&] {  // the rows finished so far
    csv.close();
    if (means) means->close();
  };
  for (SolverKind kind : solvers)
    for (int n : per_diameter) {
      const char* solver = kind == SolverKind::Steady ? "steady" : "march";
      std::vector<double> ks;
      double reference = 0, wall = 0, dx = 0;
      for (int j = 0; j < shifts; ++j) {
        Scene s = with_steady_stop(base);
        s.solver = kind;
        s.dx = grain->diameter / n;
        const std::array<double, 3> sample = lattice_shift_sample(s.dim, j);
        for (int d = 0; d < s.dim; ++d) s.lattice_shift[d] += sample[d];
        const std::string origin = opt.scene_file + " at per_diameter " + std::to_string(n);
        round_cell_to_spacing(s, origin);
        validate_scene(s, origin);
        std::string name = std::string(solver) + "_D_over_dx_" + std::to_string(n);
        if (shifts > 1) name += "_shift_" + std::to_string(j);
        const RunOptions sub = sub_run(opt, name);
        const RunResult r = run_scene(s, sub);
        if (r.exit_code != 0) {
          close();
          return sub_run_failed(r, sub);
        }
        // Without a reference (no exact solution, or none for the grain's
        // particles past touching spheres) the error is n/a and NaN in the
        // CSV, never zero.
        const double err = r.reference > 0 ? r.k / r.reference - 1 : nan;
        const double err_d = r.reference_discrete > 0 ? r.k / r.reference_discrete - 1 : nan;
        std::printf("  %6s %6d %10d %11ld %9.1f %12.5g %12s %9s %14s", solver, n, r.particles, r.force_evaluations,
                    r.wall_time, r.k, r.reference > 0 ? format("%.5g", r.reference).c_str() : "none",
                    percent(err).c_str(), percent(err_d).c_str());
        std::string shift_text;
        for (int d = 0; shifts > 1 && d < s.dim; ++d)
          shift_text += format(d ? ", %.3f" : "  shift (%.3f", s.lattice_shift[d]) + (d + 1 < s.dim ? "" : ") dx");
        std::printf("%s\n", shift_text.c_str());
        std::fflush(stdout);
        csv.row({double(n), s.dx, double(r.particles), double(r.force_evaluations), r.wall_time, r.k,
                 r.reference > 0 ? r.reference : nan, err, r.reference_discrete > 0 ? r.reference_discrete : nan, err_d,
                 r.kinetic_energy, s.lattice_shift[0], s.lattice_shift[1], s.lattice_shift[2]},
                solver);
        ks.push_back(r.k);
        reference = r.reference, wall += r.wall_time, dx = s.dx;
      }
      if (shifts == 1) continue;
      // The lattice phase's scatter: the sample standard deviation, and the
      // mean's standard error.
      double mean = 0, var = 0;
      for (double k : ks) mean += k / shifts;
      for (double k : ks) var += (k - mean) * (k - mean) / (shifts - 1);
      const double spread = std::sqrt(var), se = spread / std::sqrt(double(shifts));
      const double err = reference > 0 ? mean / reference - 1 : nan;
      std::printf(
          "  %6s %6d   mean of %d shifts: k = %.5g m^2 +- %.2g (standard error), spread %.2g (%.2f %%); "
          "error %s +- %.2f %%\n",
          solver, n, shifts, mean, se, spread, 100 * spread / mean, percent(err).c_str(),
          reference > 0 ? 100 * se / reference : nan);
      std::fflush(stdout);
      means->row({double(n), dx, double(shifts), mean, se, spread, reference > 0 ? reference : nan, err, wall}, solver);
    }
  close();
  return 0;
}

namespace {

void print_matrix(const char* title, const Eigen::MatrixXd& k, double unit) {
  std::printf("  %s\n", title);
  for (int i = 0; i < k.rows(); ++i) {
    std::printf("    %c [", "xyz"[i]);
    for (int j = 0; j < k.cols(); ++j) std::printf(" %13.6g", k(i, j) / unit);
    std::printf(" ]\n");
  }
}

nlohmann::ordered_json rows(const Eigen::MatrixXd& m) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (int i = 0; i < m.rows(); ++i) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (int j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    out.push_back(row);
  }
  return out;
}

}  // namespace

int permeability_tensor(const Scene& base, const RunOptions& opt) {
  const std::string& file = opt.scene_file;
  const int D = base.dim;
  const double g = body_force_magnitude(base);
  if (g == 0) throw SceneError(file + ": key 'forcing.body_force': the tensor needs a body-force magnitude");
  OutputDir out(opt.output, opt.overwrite);
  // Off-diagonal entries are small differences: 0.1 % unless the scene sets a tolerance.
  Scene scene = base;
  if (scene.steady_tolerance <= 0) scene.steady_tolerance = 1e-3;
  std::vector<Forcing> forcings;
  for (int j = 0; j < D; ++j) {
    Forcing f{{0, 0, 0}, sub_run(opt, std::string("F_") + "xyz"[j])};
    f.body_force[j] = g;
    forcings.push_back(f);
  }
  std::printf("\nPermeability tensor of %s (%d forcings, |F| = %g m/s^2 along each axis):\n", base.name.c_str(), D, g);
  std::fflush(stdout);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<RunResult> results = run_forcings(scene, forcings);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(D, D);
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  RunResult last;
  for (int j = 0; j < D; ++j) {
    const RunResult& r = results[j];
    const std::string axis(1, "xyz"[j]);
    nlohmann::ordered_json run = {{"axis", axis}, {"output", forcings[j].options.output}};
    if (r.status == "no percolation") {
      std::printf("  %s: no percolating path, k_i%s = 0\n", axis.c_str(), axis.c_str());
      run["percolates"] = false;
      runs.push_back(run);
      continue;
    }
    if (r.exit_code != 0) return sub_run_failed(r, forcings[j].options);
    last = r;
    for (int i = 0; i < D; ++i) K(i, j) = base.mu * r.superficial_vector[i] / (base.rho0 * g);
    std::printf("  %s: U_s along it %.6g m/s, %ld force evaluations, tortuosity %.4g\n", axis.c_str(),
                r.superficial_vector[j], r.force_evaluations, r.tortuosity);
    run.update({{"percolates", true},
                {"superficial_velocity_m_per_s",
                 std::vector<double>(r.superficial_vector.begin(), r.superficial_vector.begin() + D)},
                {"tortuosity", r.tortuosity},
                {"force_evaluations", r.force_evaluations},
                {"wall_time_s", r.wall_time}});
    runs.push_back(run);
  }
  if (last.side_by_side > 1)
    std::printf("  side by side: %ld shared force passes, %.1f s wall in all\n", last.force_passes, wall);
  else
    std::printf("  one after another: %.1f s wall in all\n", wall);
  const Eigen::MatrixXd sym = 0.5 * (K + K.transpose());
  const double norm = K.norm();
  double asymmetry = 0;
  for (int i = 0; i < D; ++i)
    for (int j = i + 1; j < D; ++j) asymmetry = std::max(asymmetry, std::abs(K(i, j) - K(j, i)));
  asymmetry = norm > 0 ? asymmetry / norm : 0.0;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(sym);
  print_matrix("k [m^2] (column j: forcing along j)", K, 1.0);
  print_matrix("k [darcy]", K, darcy_m2);
  print_matrix("k [millidarcy]", K, millidarcy_m2);
  print_matrix("symmetric part [m^2]", sym, 1.0);
  std::printf("  principal values [m^2] and directions (columns):\n");
  for (int i = D - 1; i >= 0; --i) {
    std::printf("    %13.6g (%9.4g mD) along (", eig.eigenvalues()(i), eig.eigenvalues()(i) / millidarcy_m2);
    for (int d = 0; d < D; ++d) std::printf("%s%+.4f", d ? ", " : "", eig.eigenvectors()(d, i));
    std::printf(")\n");
  }
  std::printf("  asymmetry max |k_ij - k_ji| / |k| = %.2e (|k|: Frobenius norm)\n", asymmetry);
  const double k_mean = sym.trace() / D;
  const double k_kc = kozeny_carman(last.porosity, last.specific_surface);
  std::printf(
      "  porosity %.6g, specific surface %.6g 1/m, mean principal k %.6g m^2; Kozeny-Carman %.6g m^2 "
      "(k / k_KC %.3g)",
      last.porosity, last.specific_surface, k_mean, k_kc, k_kc > 0 ? k_mean / k_kc : 0.0);
  if (last.sauter_diameter > 0)
    std::printf("; k / d^2 %.4g with the Sauter diameter %.6g m", k_mean / std::pow(last.sauter_diameter, 2),
                last.sauter_diameter);
  std::printf("\n");

  nlohmann::ordered_json principal = nlohmann::ordered_json::array();
  for (int i = D - 1; i >= 0; --i) {
    std::vector<double> dir(D);
    for (int d = 0; d < D; ++d) dir[d] = eig.eigenvectors()(d, i);
    principal.push_back({{"k_m2", eig.eigenvalues()(i)}, {"direction", dir}});
  }
  nlohmann::ordered_json j = {{"scene", base.name},
                              {"file", file},
                              {"body_force_magnitude_m_per_s2", g},
                              {"k_m2", rows(K)},
                              {"k_darcy", rows(K / darcy_m2)},
                              {"k_millidarcy", rows(K / millidarcy_m2)},
                              {"symmetric_m2", rows(sym)},
                              {"principal", principal},
                              {"asymmetry", asymmetry},
                              {"porosity", last.porosity},
                              {"specific_surface_per_m", last.specific_surface},
                              {"kozeny_carman_m2", k_kc},
                              {"wall_time_s", wall},
                              {"side_by_side", last.side_by_side},
                              {"runs", runs}};
  if (last.sauter_diameter > 0) {
    j["sauter_diameter_m"] = last.sauter_diameter;
    j["k_over_d2"] = k_mean / std::pow(last.sauter_diameter, 2);
  }
  out.write_atomic("tensor.json", j.dump(2) + "\n");
  std::printf("  output: %s\n", out.path().c_str());
  return 0;
}

}  // namespace poresph
