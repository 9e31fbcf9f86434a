#pragma once
// The per-particle kernels of the integrator and the guards, as functors (so
// that no device lambda lives in a class's private or constructor scope,
// which CUDA's extended lambdas forbid).
#include "core/box.hpp"
#include "core/particles.hpp"
#include "geometry/shapes.hpp"
#include "physics/fluid.hpp"
#include "solver/step_control.hpp"

namespace poresph {

// Fills the fields derived from rho and p (the initial state).
template <int D, class Mem>
struct DeriveState {
  Particles<D, Mem> p;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const { p.set_state(i, p.rho(i), p.p(i)); }
};

// First half step: x += dt/2 v (moving particles), v += dt/2 a, rho += dt/2 drho.
template <int D, class Mem>
struct PredictHalfStep {
  Particles<D, Mem> p;
  PeriodicBox<D> box;
  TaitEOS eos;
  Kokkos::View<StepState, Mem> state;
  bool moving;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    if (state().status != Running || p.type(i) != Fluid) return;
    const double dt = state().dt;
    const Vec<D> v = load<D>(p.v, i);
    store<D>(p.v_start, i, v);
    if (moving) store<D>(p.x, i, box.wrap(load<D>(p.x, i) + (0.5 * dt) * v));
    store<D>(p.v, i, v + (0.5 * dt) * load<D>(p.a, i));
    p.rho_start(i) = p.rho(i);
    const double rho = p.rho(i) + 0.5 * dt * p.drho(i);
    p.set_state(i, rho, eos.pressure(rho));
  }
};

// Second half: v = v_n + dt a, rho = rho_n + dt drho, x += dt/2 v; reduces
// max |v|^2, max |a|^2, max |rho/rho0 - 1| and whether a value is non-finite.
template <int D, class Mem>
struct FinishStep {
  Particles<D, Mem> p;
  PeriodicBox<D> box;
  TaitEOS eos;
  Kokkos::View<StepState, Mem> state;
  bool moving;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, StepStats& r) const {
    if (state().status != Running || p.type(i) != Fluid) return;
    const double dt = state().dt;
    const Vec<D> a = load<D>(p.a, i);
    const Vec<D> v = load<D>(p.v_start, i) + dt * a;
    store<D>(p.v, i, v);
    if (moving) store<D>(p.x, i, box.wrap(load<D>(p.x, i) + (0.5 * dt) * v));
    const double rho = p.rho_start(i) + dt * p.drho(i);
    p.set_state(i, rho, eos.pressure(rho));
    const double v2 = norm2(v), a2 = norm2(a);
    if (!compat::isfinite(v2) || !compat::isfinite(a2) || !compat::isfinite(rho)) r.non_finite = 1.0;
    r.v2 = compat::max(r.v2, v2);
    r.a2 = compat::max(r.a2, a2);
    r.density_deviation = compat::max(r.density_deviation, compat::fabs(rho * eos.inv_rho0 - 1.0));
  }
};

// Max |v|^2 and |a|^2 over the fluid (the first time step).
template <int D, class Mem>
struct SpeedAndAcceleration {
  Particles<D, Mem> p;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, double& vm, double& am) const {
    if (p.type(i) != Fluid) return;
    vm = compat::max(vm, norm2(load<D>(p.v, i)));
    am = compat::max(am, norm2(load<D>(p.a, i)));
  }
};

// Counts fluid particles deeper than `limit` (negative) inside any solid.
template <int D, class Mem>
struct PenetrationCount {
  Particles<D, Mem> p;
  Kokkos::View<Shape<D>*, Mem> shapes;
  PeriodicBox<D> box;
  double limit;
  StepGate<Mem> gate;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, int& count) const {
    if (!gate.open() || p.type(i) != Fluid) return;
    const Vec<D> x = load<D>(p.x, i);
    for (int s = 0; s < static_cast<int>(shapes.extent(0)); ++s)
      if (shapes(s).signed_distance(x, box) < limit) {
        ++count;
        return;
      }
  }
};

}  // namespace poresph
