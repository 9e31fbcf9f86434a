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
// Every vector operation and reduction runs on the device; only the m x m
// least-squares problem is solved on the host.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "analysis/flow_stats.hpp"
#include "solver/solver.hpp"
#include "solver/state_vector.hpp"

namespace poresph {

struct SteadyIteration {
  long iteration = 0;
  long evaluations = 0;              // force evaluations so far
  double relative_residual = 0.0;    // rms |R(x_k)| over the fluid / |body force|
  double momentum_residual = 0.0;    // rms |a| / |body force|
  double continuity_residual = 0.0;  // rms c' |drho| / rho0 / |body force| = rms c' |div v| / |body force|
  double superficial = 0.0;          // U_s of x_k along the forcing [m/s]
  double error_estimate = 0.0;       // estimated |U_s(x_k) - U_s(exact)| [m/s]
  bool finite = true;
};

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

  // solver: a fixed-particle Solver; its particles hold the initial iterate.
  SteadySolver(Solver<D, Kernel, ExecSpace>& solver, const SteadySettings& settings)
      : s_(solver), m_(std::min(settings.depth, max_anderson_depth)), map_steps_(settings.map_steps) {
    const Scene& sc = solver.scene();
    const double nu = sc.mu / sc.rho0;
    double longest = 0.0;
    for (int d = 0; d < D; ++d) longest = std::max(longest, sc.box[d]);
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
    const std::size_t n = static_cast<std::size_t>(solver.particles().n) * (D + 1);
    x_ = StateVector<memory_space>("poresph::steady_x", n);
    f_ = StateVector<memory_space>("poresph::steady_f", n);
    x_prev_ = StateVector<memory_space>("poresph::steady_x_prev", n);
    f_prev_ = StateVector<memory_space>("poresph::steady_f_prev", n);
    dx_ = History("poresph::steady_dx", m_, n);
    df_ = History("poresph::steady_df", m_, n);
    gram_ = Eigen::MatrixXd::Zero(m_, m_);
    for (int d = 0; d < D; ++d) g2_ += sc.body_force[d] * sc.body_force[d];
    gather(x_);
  }

  double pseudo_step() const { return tau_; }
  double pseudo_sound_speed() const { return c_pseudo_; }
  // Bytes per particle of the solver's vectors: (2 m + 4) state vectors.
  std::size_t bytes_per_particle() const { return (2 * m_ + 4) * (D + 1) * sizeof(double); }

  // One iteration: measures the current iterate x_k (residual, U_s along the
  // unit vector `along`), evaluates Phi(x_k) and moves to x_{k+1}.
  SteadyIteration iterate(const Vec<D>& along) {
    SteadyIteration it;
    it.iteration = k_;
    scatter_and_evaluate(x_);
    double mom2 = 0.0, cont2 = 0.0;
    Kokkos::parallel_reduce("poresph::steady_residual", Kokkos::RangePolicy<ExecSpace>(s_.space(), 0, s_.particles().n),
                            ResidualNorm2<D, memory_space>{s_.particles(), rate_scale_}, mom2, cont2);
    const double scale = s_.fluid_count() * (g2_ > 0 ? g2_ : 1.0);
    it.momentum_residual = std::sqrt(mom2 / scale);
    it.continuity_residual = std::sqrt(cont2 / scale);
    it.relative_residual = std::sqrt((mom2 + cont2) / scale);
    it.finite = std::isfinite(it.relative_residual);
    const FlowStats flow = measure_flow<D>(s_.space(), s_.particles(), s_.model().mass, s_.box().volume());
    for (int d = 0; d < D; ++d) it.superficial += flow.superficial[d] * along[d];
    // The error estimate over a window of W = 2 m iterations: the change of
    // U_s across it, continued geometrically at the residual's rate across it,
    // rho = r_k / r_{k-W}, so |U_k - U_{k-W}| rho / (1 - rho), and at least
    // the largest swing of U_s within it (Krylov iterates are not monotone);
    // reported as the largest such value over the last W iterations, since
    // one window's rate can be far off.
    const std::size_t window = 2 * static_cast<std::size_t>(m_);
    double estimate = inf();
    if (history_.size() >= window) {
      const Sample& then = history_[history_.size() - window];
      const double rho = it.relative_residual / then.residual;
      if (rho < 1.0) {
        estimate = std::abs(it.superficial - then.superficial) * rho / (1.0 - rho);
        for (std::size_t j = history_.size() - window; j < history_.size(); ++j)
          estimate = std::max(estimate, std::abs(history_[j].superficial - it.superficial));
      }
    }
    history_.push_back({it.superficial, it.relative_residual, estimate});
    it.error_estimate = 0.0;
    for (std::size_t j = history_.size() - std::min(window, history_.size()); j < history_.size(); ++j)
      it.error_estimate = std::max(it.error_estimate, history_[j].estimate);
    if (history_.size() < 2 * window) it.error_estimate = inf();
    it.evaluations = evaluations_;
    if (!it.finite) return it;

    // f_k = Phi(x_k) - x_k, from the forces just evaluated at x_k.
    Kokkos::deep_copy(s_.space(), f_, x_);
    for (int step = 0; step < map_steps_; ++step) {
      if (step > 0) scatter_and_evaluate(f_);
      Kokkos::parallel_for("poresph::pseudo_step", Kokkos::RangePolicy<ExecSpace>(s_.space(), 0, s_.particles().n),
                           PseudoStep<D, memory_space>{s_.particles(), f_, tau_, rate_scale_});
    }
    combine(s_.space(), f_, 1.0, f_, -1.0, x_);

    // The newest differences replace the oldest.
    if (k_ > 0) {
      const int slot = static_cast<int>((k_ - 1) % m_);
      StateVector<memory_space> dxs = Kokkos::subview(dx_, slot, Kokkos::ALL);
      StateVector<memory_space> dfs = Kokkos::subview(df_, slot, Kokkos::ALL);
      combine(s_.space(), dxs, 1.0, x_, -1.0, x_prev_);
      combine(s_.space(), dfs, 1.0, f_, -1.0, f_prev_);
      for (int j = 0; j < active(); ++j)
        gram_(slot, j) = gram_(j, slot) = dot(s_.space(), dfs, Kokkos::subview(df_, j, Kokkos::ALL));
    }
    Kokkos::deep_copy(s_.space(), x_prev_, x_);
    Kokkos::deep_copy(s_.space(), f_prev_, f_);
    const int na = active();
    AndersonCoefficients c{};
    if (na > 0) {
      Eigen::VectorXd b(na);
      for (int j = 0; j < na; ++j) b(j) = dot(s_.space(), Kokkos::subview(df_, j, Kokkos::ALL), f_);
      // A relative ridge of 1e-12 on the normal equations: without it the
      // nearly dependent history of the 2D case at 48 per diameter
      // stagnated (residual 2.6e-3 after 5000 iterations; 1347 with it).
      Eigen::MatrixXd g = gram_.topLeftCorner(na, na);
      g.diagonal().array() += 1e-12 * g.diagonal().maxCoeff();
      const Eigen::VectorXd gamma = g.completeOrthogonalDecomposition().solve(b);
      for (int j = 0; j < na; ++j) c.gamma[j] = std::isfinite(gamma(j)) ? gamma(j) : 0.0;
    }
    Kokkos::parallel_for("poresph::anderson_update", Kokkos::RangePolicy<ExecSpace>(s_.space(), 0, x_.extent(0)),
                         AndersonUpdate<memory_space>{x_, f_, dx_, df_, c, na});
    ++k_;
    return it;
  }

  // Leaves the last measured iterate x_k in the particles, forces evaluated.
  void finish() { scatter_and_evaluate(x_prev_); }

 private:
  static double inf() { return std::numeric_limits<double>::infinity(); }
  int active() const { return static_cast<int>(std::min<long>(k_, m_)); }
  void gather(const StateVector<memory_space>& x) {
    Kokkos::parallel_for("poresph::gather_state", Kokkos::RangePolicy<ExecSpace>(s_.space(), 0, s_.particles().n),
                         GatherState<D, memory_space>{s_.particles(), x, q_per_rho_, s_.scene().rho0});
  }
  void scatter_and_evaluate(const StateVector<memory_space>& x) {
    Kokkos::parallel_for("poresph::scatter_state", Kokkos::RangePolicy<ExecSpace>(s_.space(), 0, s_.particles().n),
                         ScatterState<D, memory_space>{s_.particles(), x, s_.model().eos, 1.0 / q_per_rho_});
    s_.evaluate_forces();
    ++evaluations_;
  }

  Solver<D, Kernel, ExecSpace>& s_;
  int m_, map_steps_;
  double c_pseudo_ = 0.0, q_per_rho_ = 0.0, rate_scale_ = 0.0, tau_ = 0.0, g2_ = 0.0;
  long k_ = 0, evaluations_ = 0;
  StateVector<memory_space> x_, f_, x_prev_, f_prev_;
  History dx_, df_;
  Eigen::MatrixXd gram_;
  struct Sample {
    double superficial, residual, estimate;
  };
  std::vector<Sample> history_;  // every iterate's
};

}  // namespace poresph
