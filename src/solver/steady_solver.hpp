#pragma once
// The steady state of a fixed-particle run, solved directly (docs/steady-solver.md).
//
// The steady equations are R(x) = (a, drho)(x) = 0 for the marching's own SPH
// operators, x = (v, q) the StateVector, q = (c^2/c') (rho/rho0 - 1). They are
// solved by Anderson acceleration (Walker & Ni 2011, SIAM J. Numer. Anal. 49,
// 1715) of the fixed-point map
//
//   Phi(x) = x after `map_steps` explicit pseudo-time steps x += tau P R(x),
//   P = diag(1, alpha),  alpha = (c' / c)^2,
//
// whose fixed points are exactly R(x) = 0: the marching's answer without its
// physical transient. P only slows the pseudo-time sound speed to c', which
// changes no steady equation. A pressure-velocity mode of wavenumber k is
// damped at nu k^2 by viscosity and, in a porous medium of permeability K, at
// about nu / K by the grains' drag: with c' below half the damping over k,
//   c' = nu (k_min / 2 + 1 / (2 K k_min)),  k_min = 2 pi / the longest side,
// every mode is overdamped, so the pseudo-time spectrum is real and negative,
// and a Krylov method needs O(L / h) iterations where the marching needs
// O((L / h)^2) steps. K is the Kozeny-Carman estimate (below the true K for
// open arrays, so the drag term there stays small); c' is capped where the
// acoustic pseudo step would fall below the viscous one. Without the drag
// term a dense packing converges its pressure by Darcy diffusion at
// c'^2 K / nu, some 2000 times slower (docs/steady-solver.md). With f_k = Phi(x_k) - x_k and the last
// m differences dX, dF,
//   gamma = argmin |f_k - dF gamma|,   x_{k+1} = x_k + f_k - (dX + dF) gamma,
// which for a linear map is GMRES on (Phi - I); the Tait equation's weak
// nonlinearity needs no outer Newton loop.
//
// Several forcing directions (the permeability tensor) are solved side by
// side, one flow field and one Anderson history each, their force
// evaluations in one shared pass over the neighbours while more than one is
// unconverged (Solver::evaluate_forces over a FieldSet; the pass over 3
// fields costs about 2.3 single passes, docs/geometry.md).
//
// Every vector operation and reduction runs on the device; only the m x m
// least-squares problems are solved on the host.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/reductions.hpp"
#include "solver/solver.hpp"
#include "solver/state_vector.hpp"
#include "solver/steady_iteration.hpp"

namespace poresph {

// The largest Anderson depth (history length m).
constexpr int max_anderson_depth = 32;

struct AndersonCoefficients {
  double gamma[max_anderson_depth];
};

// x <- x + f - sum_j gamma_j (dX_j + dF_j)
template <class Mem>
struct AndersonUpdate {
  StateVector<Mem> x, f;
  Kokkos::View<double**, Kokkos::LayoutRight, Mem> dx, df;
  AndersonCoefficients c;
  int m;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    double s = x(i) + f(i);
    for (int j = 0; j < m; ++j) s -= c.gamma[j] * (dx(j, i) + df(j, i));
    x(i) = s;
  }
};

struct SteadySettings {
  int depth = 10;                 // Anderson history m
  int map_steps = 1;              // pseudo-time steps per map
  double pseudo_sound_speed = 0;  // c' [m/s]; 0: from the cell and permeability_scale
  double permeability_scale = 0;  // Kozeny-Carman estimate of K [m^2]; 0: none
};

template <int D, class Kernel, class ExecSpace = ExecutionSpace>
class SteadySolver {
 public:
  using memory_space = typename ExecSpace::memory_space;
  using History = Kokkos::View<double**, Kokkos::LayoutRight, memory_space>;

  // solver: a fixed-particle Solver; its particles hold the initial iterate
  // of every field. One field per body force [m/s^2]: the first in the
  // particles' own arrays, the others in their own.
  SteadySolver(Solver<D, Kernel, ExecSpace>& solver, const SteadySettings& settings, const std::vector<Vec<D>>& forces)
      : s_(solver), m_(std::min(settings.depth, max_anderson_depth)), map_steps_(settings.map_steps) {
    const Scene& sc = solver.scene();
    const double nu = sc.mu / sc.rho0;
    const double longest = longest_side(sc);
    const TimeStepRule rule = solver.time_step_rule();
    if (settings.pseudo_sound_speed > 0) {
      c_pseudo_ = settings.pseudo_sound_speed;
    } else {
      const double k_min = 2 * compat::pi / longest;
      const double drag = settings.permeability_scale > 0 ? 1.0 / (2 * settings.permeability_scale * k_min) : 0.0;
      c_pseudo_ = std::min(nu * (0.5 * k_min + drag), rule.cfl * rule.h / rule.viscous_dt);
    }
    c_pseudo_ = std::min(c_pseudo_, sc.c);
    q_per_rho_ = sc.c * sc.c / (c_pseudo_ * sc.rho0);
    rate_scale_ = c_pseudo_ / sc.rho0;
    // The pseudo step: the marching's viscous and acoustic limits at c'.
    tau_ = std::min(rule.viscous_dt, rule.cfl * rule.h / c_pseudo_);
    const auto& p = solver.particles();
    const std::size_t n = static_cast<std::size_t>(p.n) * (D + 1);
    for (std::size_t k = 0; k < forces.size(); ++k) {
      Field f;
      const std::string tag = "poresph::steady" + std::to_string(k) + "_";
      if (k == 0) {
        f.u = p;
      } else {
        f.u = FlowField<D, memory_space>(p.n, "steady" + std::to_string(k) + "_");
        Kokkos::deep_copy(s_.space(), f.u.v, p.v);
        Kokkos::deep_copy(s_.space(), f.u.rho, p.rho);
        Kokkos::deep_copy(s_.space(), f.u.p, p.p);
        Kokkos::deep_copy(s_.space(), f.u.inv_rho, p.inv_rho);
        Kokkos::deep_copy(s_.space(), f.u.p_over_rho2, p.p_over_rho2);
      }
      f.g = forces[k];
      for (int d = 0; d < D; ++d) f.g2 += f.g[d] * f.g[d];
      for (int d = 0; d < D; ++d) f.along[d] = f.g2 > 0 ? f.g[d] / std::sqrt(f.g2) : 0.0;
      f.x = StateVector<memory_space>(tag + "x", n);
      f.f = StateVector<memory_space>(tag + "f", n);
      f.x_prev = StateVector<memory_space>(tag + "x_prev", n);
      f.f_prev = StateVector<memory_space>(tag + "f_prev", n);
      f.dx = History(tag + "dx", m_, n);
      f.df = History(tag + "df", m_, n);
      f.gram = Eigen::MatrixXd::Zero(m_, m_);
      f.history = SteadyHistory(2 * static_cast<std::size_t>(m_));
      Kokkos::parallel_for("poresph::gather_state", Kokkos::RangePolicy<ExecSpace>(s_.space(), 0, p.n),
                           GatherState<D, memory_space>{p, f.u, f.x, q_per_rho_, sc.rho0});
      fields_.push_back(f);
    }
  }

  double pseudo_step() const { return tau_; }
  double pseudo_sound_speed() const { return c_pseudo_; }
  int fields() const { return static_cast<int>(fields_.size()); }
  // Bytes per particle of the solver's vectors, all fields: (2 m + 4) state
  // vectors each, and a flow field for each beyond the first.
  std::size_t bytes_per_particle() const {
    const std::size_t extra = (2 * D + 5) * sizeof(double);
    return fields_.size() * (2 * m_ + 4) * (D + 1) * sizeof(double) + (fields_.size() - 1) * extra;
  }
  // Shared force passes so far (one per evaluation of all active fields).
  long passes() const { return passes_; }

  // Field k takes no further part in the iterations; its last measured
  // iterate stays for finish(k).
  void retire(int k) { fields_[k].active = false; }
  bool active(int k) const { return fields_[k].active; }

  // One iteration of every active field: measures its current iterate x_k
  // (residual, U_s along its force), evaluates Phi(x_k) and moves to
  // x_{k+1}. Entry k is field k's (unchanged for a retired field).
  const std::vector<SteadyIteration>& iterate() {
    last_.resize(fields_.size());
    std::vector<int> on;
    for (int k = 0; k < fields(); ++k)
      if (fields_[k].active) on.push_back(k);
    scatter_and_evaluate(on, [](Field& f) { return f.x; });
    for (int k : on) measure(fields_[k], last_[k]);
    // f_k = Phi(x_k) - x_k, from the forces just evaluated at x_k.
    for (int k : on) Kokkos::deep_copy(s_.space(), fields_[k].f, fields_[k].x);
    for (int step = 0; step < map_steps_; ++step) {
      if (step > 0) scatter_and_evaluate(on, [](Field& f) { return f.f; });
      for (int k : on)
        Kokkos::parallel_for(
            "poresph::pseudo_step", Kokkos::RangePolicy<ExecSpace>(s_.space(), 0, s_.particles().n),
            PseudoStep<D, memory_space>{s_.particles(), fields_[k].u, fields_[k].f, tau_, rate_scale_});
    }
    for (int k : on)
      if (last_[k].finite) anderson(fields_[k]);
    return last_;
  }

  // The restartable state under "steady.*": every field's iterate, Anderson
  // history and error-estimate samples.
  void save(Archive& a) const {
    a.put("steady.passes", static_cast<long long>(passes_));
    a.put("steady.fields", static_cast<long long>(fields_.size()));
    for (std::size_t k = 0; k < fields_.size(); ++k) {
      const Field& f = fields_[k];
      const std::string pre = "steady." + std::to_string(k) + ".";
      put_view(a, pre + "x", f.x);
      put_view(a, pre + "x_prev", f.x_prev);
      put_view(a, pre + "f_prev", f.f_prev);
      put_view(a, pre + "dx", f.dx);
      put_view(a, pre + "df", f.df);
      a.reals[pre + "gram"] = std::vector<double>(f.gram.data(), f.gram.data() + f.gram.size());
      a.integers[pre + "counters"] = {f.k, f.evaluations, f.active};
      auto& h = a.reals[pre + "history"];
      h.clear();
      for (const SteadySample& x : f.history.samples()) h.insert(h.end(), {x.superficial, x.residual, x.estimate});
    }
  }
  // Restores a state saved by a solver of the same scene and settings.
  void restore(const Archive& a) {
    if (a.integer("steady.fields") != static_cast<long long>(fields_.size()))
      throw ArchiveError("the checkpoint holds " + std::to_string(a.integer("steady.fields")) +
                         " steady fields, this run " + std::to_string(fields_.size()));
    passes_ = a.integer("steady.passes");
    for (std::size_t k = 0; k < fields_.size(); ++k) {
      Field& f = fields_[k];
      const std::string pre = "steady." + std::to_string(k) + ".";
      get_view(a, pre + "x", f.x);
      get_view(a, pre + "x_prev", f.x_prev);
      get_view(a, pre + "f_prev", f.f_prev);
      get_view(a, pre + "dx", f.dx);
      get_view(a, pre + "df", f.df);
      const auto& gram = a.real_array(pre + "gram");
      const auto& c = a.integer_array(pre + "counters");
      const auto& h = a.real_array(pre + "history");
      if (gram.size() != static_cast<std::size_t>(f.gram.size()) || c.size() != 3 || h.size() % 3 != 0)
        throw ArchiveError("'" + pre + "*' is malformed");
      std::copy(gram.begin(), gram.end(), f.gram.data());
      f.k = c[0], f.evaluations = c[1], f.active = c[2] != 0;
      std::vector<SteadySample> samples;
      for (std::size_t j = 0; j < h.size(); j += 3) samples.push_back({h[j], h[j + 1], h[j + 2]});
      f.history.restore(samples);
    }
  }

  // Leaves field k's last measured iterate x_k in the particles' own arrays,
  // with its forces (and wall state) evaluated under its body force.
  void finish(int k) {
    const Field& f = fields_[k];
    Kokkos::parallel_for(
        "poresph::scatter_state", Kokkos::RangePolicy<ExecSpace>(s_.space(), 0, s_.particles().n),
        ScatterState<D, memory_space>{s_.particles(), s_.particles(), f.x_prev, s_.model().eos, 1.0 / q_per_rho_});
    s_.evaluate_forces(FieldSet<D, memory_space, 1>{{s_.particles()}, {f.g}});
    remove_mean_source(s_.particles());
  }

 private:
  struct Field {
    FlowField<D, memory_space> u;
    Vec<D> g = Vec<D>::zero(), along = Vec<D>::zero();  // body force [m/s^2] and its unit vector
    double g2 = 0.0;
    StateVector<memory_space> x, f, x_prev, f_prev;
    History dx, df;
    Eigen::MatrixXd gram;
    long k = 0, evaluations = 0;
    bool active = true;
    SteadyHistory history{0};  // every iterate's U_s and residual
  };

  // Scatters the vector which(field) of every field in `on` into its flow
  // field and evaluates their forces in one pass.
  template <class Which>
  void scatter_and_evaluate(const std::vector<int>& on, Which which) {
    for (int k : on) {
      Field& f = fields_[k];
      Kokkos::parallel_for(
          "poresph::scatter_state", Kokkos::RangePolicy<ExecSpace>(s_.space(), 0, s_.particles().n),
          ScatterState<D, memory_space>{s_.particles(), f.u, which(f), s_.model().eos, 1.0 / q_per_rho_});
      ++f.evaluations;
    }
    evaluate<1>(on);
    ++passes_;
  }

  // The shared pass over the fields in `on`, K of them.
  template <int K>
  void evaluate(const std::vector<int>& on) {
    if (static_cast<int>(on.size()) != K) {
      if constexpr (K < D) evaluate<K + 1>(on);
      return;
    }
    FieldSet<D, memory_space, K> set;
    for (int j = 0; j < K; ++j) set.u[j] = fields_[on[j]].u, set.g[j] = fields_[on[j]].g;
    s_.evaluate_forces(set);
    for (int j = 0; j < K; ++j) remove_mean_source(set.u[j]);
  }

  // With numerics.wall_continuity = "continued" the fluid's density rates do
  // not sum to zero (the solid particles' velocities are fitted to the
  // fluid's, so the continuity is not the pressure gradient's adjoint), and
  // with the pressure defined up to a constant no iterate removes that sum:
  // the iteration stalled (docs/walls.md). Its mean over the fluid is
  // removed, so the steady state has the same small div v everywhere. With
  // "wall" the sum is zero to round-off and nothing is done.
  void remove_mean_source(const FlowField<D, memory_space>& u) {
    if (!continued_continuity(s_.scene())) return;
    const auto& p = s_.particles();
    const double mean = fluid_mean(s_.space(), p, u.drho);
    Kokkos::parallel_for("poresph::remove_mean_source", Kokkos::RangePolicy<ExecSpace>(s_.space(), 0, p.n),
                         SubtractDensityRate<D, memory_space>{p, u, mean});
  }

  // The residual and U_s of field f's current iterate, and the estimated
  // error of U_s over windows of W = 2 m iterations (SteadyHistory).
  void measure(Field& f, SteadyIteration& it) {
    it = SteadyIteration{};
    it.iteration = f.k;
    double mom2 = 0.0, cont2 = 0.0;
    Kokkos::parallel_reduce("poresph::steady_residual", Kokkos::RangePolicy<ExecSpace>(s_.space(), 0, s_.particles().n),
                            ResidualNorm2<D, memory_space>{s_.particles(), f.u, rate_scale_}, mom2, cont2);
    const double scale = s_.fluid_count() * (f.g2 > 0 ? f.g2 : 1.0);
    it.momentum_residual = std::sqrt(mom2 / scale);
    it.continuity_residual = std::sqrt(cont2 / scale);
    it.relative_residual = std::sqrt((mom2 + cont2) / scale);
    it.finite = std::isfinite(it.relative_residual);
    const FlowStats flow = measure_flow<D>(s_.space(), s_.particles(), f.u, s_.model().mass, s_.box().volume());
    for (int d = 0; d < D; ++d) it.superficial += flow.superficial[d] * f.along[d];
    it.error_estimate = f.history.push(it.superficial, it.relative_residual);
    it.evaluations = f.evaluations;
  }

  // f.f <- f.f - f.x (from Phi(x_k)), the newest differences replacing the
  // oldest, and the Anderson step to x_{k+1}.
  void anderson(Field& f) {
    const auto& space = s_.space();
    combine(space, f.f, 1.0, f.f, -1.0, f.x);
    const int na = static_cast<int>(std::min<long>(f.k, m_));
    if (f.k > 0) {
      const int slot = static_cast<int>((f.k - 1) % m_);
      StateVector<memory_space> dxs = Kokkos::subview(f.dx, slot, Kokkos::ALL);
      StateVector<memory_space> dfs = Kokkos::subview(f.df, slot, Kokkos::ALL);
      combine(space, dxs, 1.0, f.x, -1.0, f.x_prev);
      combine(space, dfs, 1.0, f.f, -1.0, f.f_prev);
      for (int j = 0; j < na; ++j)
        f.gram(slot, j) = f.gram(j, slot) = dot(space, dfs, Kokkos::subview(f.df, j, Kokkos::ALL));
    }
    Kokkos::deep_copy(space, f.x_prev, f.x);
    Kokkos::deep_copy(space, f.f_prev, f.f);
    AndersonCoefficients c{};
    if (na > 0) {
      Eigen::VectorXd b(na);
      for (int j = 0; j < na; ++j) b(j) = dot(space, Kokkos::subview(f.df, j, Kokkos::ALL), f.f);
      // A relative ridge of 1e-12 on the normal equations: without it the
      // nearly dependent history of the 2D case at 48 per diameter
      // stagnated (residual 2.6e-3 after 5000 iterations; 1347 with it).
      Eigen::MatrixXd g = f.gram.topLeftCorner(na, na);
      g.diagonal().array() += 1e-12 * g.diagonal().maxCoeff();
      const Eigen::VectorXd gamma = g.completeOrthogonalDecomposition().solve(b);
      for (int j = 0; j < na; ++j) c.gamma[j] = std::isfinite(gamma(j)) ? gamma(j) : 0.0;
    }
    Kokkos::parallel_for("poresph::anderson_update", Kokkos::RangePolicy<ExecSpace>(space, 0, f.x.extent(0)),
                         AndersonUpdate<memory_space>{f.x, f.f, f.dx, f.df, c, na});
    ++f.k;
  }

  Solver<D, Kernel, ExecSpace>& s_;
  int m_, map_steps_;
  double c_pseudo_ = 0.0, q_per_rho_ = 0.0, rate_scale_ = 0.0, tau_ = 0.0;
  long passes_ = 0;
  std::vector<Field> fields_;
  std::vector<SteadyIteration> last_;
};

}  // namespace poresph
