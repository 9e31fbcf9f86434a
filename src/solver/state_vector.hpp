#pragma once
// The fluid state of a fixed-particle run as one flat vector, for the steady
// solver: D velocity components and q = (c^2 / c') (rho / rho0 - 1) per
// particle, all in m/s: with the pseudo-time sound speed c', |x|^2 / 2 is the
// pseudo-time system's kinetic plus acoustic energy per unit mass, and its
// pressure-velocity coupling is symmetric. Solid rows are zero. Every global reduction of the steady solver goes
// through dot() (the one place a distributed build would reduce across ranks).
#include "core/particles.hpp"
#include "physics/fluid.hpp"

namespace poresph {

template <class Mem>
using StateVector = Kokkos::View<double*, Mem>;

// The kernels below read the particle types from p and the fluid state from
// the flow field u (the particles' own or one of the steady solver's).

// x <- (v, q) of the fluid.
template <int D, class Mem>
struct GatherState {
  Particles<D, Mem> p;
  FlowField<D, Mem> u;
  StateVector<Mem> x;
  double q_per_rho;  // q / (rho - rho0) [m^4/(kg s)]
  double rho0;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const bool fluid = p.type(i) == Fluid;
    for (int d = 0; d < D; ++d) x(i * (D + 1) + d) = fluid ? u.v(i, d) : 0.0;
    x(i * (D + 1) + D) = fluid ? q_per_rho * (u.rho(i) - rho0) : 0.0;
  }
};

// (v, rho, p) of the fluid particles <- x.
template <int D, class Mem>
struct ScatterState {
  Particles<D, Mem> p;
  FlowField<D, Mem> u;
  StateVector<Mem> x;
  TaitEOS eos;
  double rho_per_q;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    if (p.type(i) != Fluid) return;
    for (int d = 0; d < D; ++d) u.v(i, d) = x(i * (D + 1) + d);
    const double rho = eos.rho0 + rho_per_q * x(i * (D + 1) + D);
    u.set_state(i, rho, eos.pressure(rho));
  }
};

// Sums over fluid particles of |a|^2 and (c'/rho0 drho)^2 = (c' div v)^2: the
// momentum and continuity parts of the steady residual [m^2/s^4].
template <int D, class Mem>
struct ResidualNorm2 {
  Particles<D, Mem> p;
  FlowField<D, Mem> u;
  double rate_scale;  // c' / rho0 [m^4/(kg s)]
  KOKKOS_INLINE_FUNCTION void operator()(const int i, double& momentum, double& continuity) const {
    if (p.type(i) != Fluid) return;
    const double q = rate_scale * u.drho(i);
    momentum += norm2(load<D>(u.a, i));
    continuity += q * q;
  }
};

// x <- x + tau (a, c'/rho0 drho) over the fluid: one explicit pseudo-time
// step, in which sound travels at c' (q = (c^2/c') (rho/rho0 - 1) moves at
// (c^2/c') (c'/c)^2 drho / rho0, so rho at (c'/c)^2 drho).
template <int D, class Mem>
struct PseudoStep {
  Particles<D, Mem> p;
  FlowField<D, Mem> u;
  StateVector<Mem> x;
  double tau;
  double rate_scale;  // c' / rho0 [m^4/(kg s)]
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    if (p.type(i) != Fluid) return;
    for (int d = 0; d < D; ++d) x(i * (D + 1) + d) += tau * u.a(i, d);
    x(i * (D + 1) + D) += tau * rate_scale * u.drho(i);
  }
};

// drho <- drho - shift over the fluid (SteadySolver::remove_mean_source).
template <int D, class Mem>
struct SubtractDensityRate {
  Particles<D, Mem> p;
  FlowField<D, Mem> u;
  double shift;  // [kg/(m^3 s)]
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    if (p.type(i) == Fluid) u.drho(i) -= shift;
  }
};

template <class ExecSpace, class A, class B>
double dot(const ExecSpace& space, const A& a, const B& b) {
  double sum = 0.0;
  Kokkos::parallel_reduce(
      "poresph::dot", Kokkos::RangePolicy<ExecSpace>(space, 0, a.extent(0)),
      KOKKOS_LAMBDA(const int i, double& s) { s += a(i) * b(i); }, sum);
  return sum;
}

// y <- alpha a + beta b
template <class ExecSpace, class Mem>
void combine(const ExecSpace& space, const StateVector<Mem>& y, double alpha, const StateVector<Mem>& a, double beta,
             const StateVector<Mem>& b) {
  Kokkos::parallel_for(
      "poresph::combine", Kokkos::RangePolicy<ExecSpace>(space, 0, y.extent(0)),
      KOKKOS_LAMBDA(const int i) { y(i) = alpha * a(i) + beta * b(i); });
}

}  // namespace poresph
