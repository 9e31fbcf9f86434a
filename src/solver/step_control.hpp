#pragma once
// Step control on the device: the time step, the clock, the neighbour-skin
// budget and the stability guards live in one device struct, so that a batch
// of steps runs without any host-device transfer. The host reads the struct
// back once per batch (Solver::advance), never per step.
//
// A step that must not be taken (its end time reached, the skin spent, a
// guard tripped) is not taken: every kernel of the step checks the status and
// returns, so a batch longer than needed costs only empty launches.
#include "core/compat.hpp"

namespace poresph {

enum class DtLimiter { Acoustic, Viscous, Force, Damping, Skin };
const char* to_string(DtLimiter l);

// Running steps; Paused (t_stop reached) and NeedsRebuild wait for the host;
// the others are failures, which freeze the state at the failing step.
enum StepStatus : int { Running = 0, Paused, NeedsRebuild, NonFinite, DensityBound, Penetration };

struct StepState {
  double time;               // [s]
  double dt;                 // the last step taken [s]
  double v2, a2;             // max |v|^2 [m^2/s^2] and |a|^2 [m^2/s^4] over the fluid after it
  double density_deviation;  // max |rho / rho0 - 1| over the fluid after it
  double drift;              // bound on any particle's displacement since the last build [m]
  long steps;
  int limiter;  // a DtLimiter
  int status;   // a StepStatus
};

// The per-step reductions of the integrator, all maxima of non-negative
// values (non_finite is 0 or 1).
struct StepStats {
  double v2, a2, density_deviation, non_finite;
};

// A reducer (in the sense of Kokkos::Max) for StepStats, writing into a
// device View so that the reduction does not block the host.
template <class Space>
struct StepStatsMax {
  using reducer = StepStatsMax<Space>;
  using value_type = StepStats;
  using result_view_type = Kokkos::View<value_type, Space>;

  result_view_type value;

  template <class T, class U>
  KOKKOS_INLINE_FUNCTION static void fold(T& dest, const U& src) {
    if (src.v2 > dest.v2) dest.v2 = src.v2;
    if (src.a2 > dest.a2) dest.a2 = src.a2;
    if (src.density_deviation > dest.density_deviation) dest.density_deviation = src.density_deviation;
    if (src.non_finite > dest.non_finite) dest.non_finite = src.non_finite;
  }
  KOKKOS_INLINE_FUNCTION void join(value_type& dest, const value_type& src) const { fold(dest, src); }
#if PORESPH_KOKKOS_VOLATILE_JOIN
  KOKKOS_INLINE_FUNCTION void join(volatile value_type& dest, const volatile value_type& src) const { fold(dest, src); }
#endif
  KOKKOS_INLINE_FUNCTION void init(value_type& v) const { v.v2 = v.a2 = v.density_deviation = v.non_finite = 0.0; }
  KOKKOS_INLINE_FUNCTION value_type& reference() const { return *value.data(); }
  KOKKOS_INLINE_FUNCTION result_view_type view() const { return value; }
  KOKKOS_INLINE_FUNCTION bool references_scalar() const { return false; }
};

// The adaptive time step: the smallest of the acoustic (CFL), viscous,
// body-force and acoustic-damping limits, from the fastest speed and the
// largest acceleration.
//
// The acoustic-damping limit: the integrator (one force evaluation per step,
// the predictor with the last step's rates) amplifies an undamped acoustic
// mode of frequency w by about (w dt)^4 / 4 per step, and viscosity damps a
// mode of wavenumber k by nu k^2 dt. For the shortest modes, k ~ 1/h and
// w ~ c / h, the run stays stable while (c dt / h)^3 < 4 nu / (c h), so at
// low viscosity it needs a smaller step than the CFL condition gives.
struct TimeStepRule {
  double h, c, cfl, force_number;
  double viscous_dt;  // viscous_number h^2 / nu [s]
  double damping_dt;  // damping_number (nu h^2 / c^4)^(1/3) [s]
  KOKKOS_INLINE_FUNCTION double operator()(double v_max, double a_max, int& limiter) const {
    const double acoustic = cfl * h / (c + v_max);
    const double force = a_max > 0.0 ? force_number * compat::sqrt(h / a_max) : 1e300;
    limiter = static_cast<int>(DtLimiter::Acoustic);
    double dt = acoustic;
    if (viscous_dt < dt) dt = viscous_dt, limiter = static_cast<int>(DtLimiter::Viscous);
    if (damping_dt < dt) dt = damping_dt, limiter = static_cast<int>(DtLimiter::Damping);
    if (force < dt) dt = force, limiter = static_cast<int>(DtLimiter::Force);
    return dt;
  }
};

// Whether the kernels of a step run; a null state (a pass outside stepping,
// such as the constructor's or a benchmark's) always runs.
template <class Mem>
struct StepGate {
  Kokkos::View<StepState, Mem> state;
  KOKKOS_INLINE_FUNCTION bool open() const { return state.data() == nullptr || state().status == Running; }
};

// A body(i, cell) of a pair kernel that runs only while the gate is open.
template <class Mem, class Body>
struct Gated {
  StepGate<Mem> gate;
  Body body;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, const int cell) const {
    if (gate.open()) body(i, cell);
  }
};

// Opens a step (one thread): resumes a pause whose end time moved on, stops
// at t_stop, chooses dt (capped at t_stop, and so that one step moves no
// particle farther than the skin allows: else fresh lists could not take it
// either, and the run would rebuild forever), asks for a rebuild before the
// skin could be spent, and books the first half drift.
template <class Mem>
struct BeginStep {
  Kokkos::View<StepState, Mem> state;
  TimeStepRule rule;
  double t_stop;
  double half_skin;  // the largest drift the neighbour lists allow [m]
  bool moving;
  KOKKOS_INLINE_FUNCTION void operator()(const int) const {
    StepState& s = state();
    if (s.status == Paused && s.time < t_stop * (1 - 1e-12)) s.status = Running;
    if (s.status != Running) return;
    if (s.time >= t_stop * (1 - 1e-12)) {
      s.status = Paused;
      return;
    }
    const double v_max = compat::sqrt(s.v2);
    int limiter = 0;
    double dt = rule(v_max, compat::sqrt(s.a2), limiter);
    if (moving && dt * v_max > half_skin) dt = half_skin / v_max, limiter = static_cast<int>(DtLimiter::Skin);
    // A step clipped to land on t_stop keeps its binding limit as limiter.
    if (t_stop - s.time < dt) dt = t_stop - s.time;
    if (moving && s.drift + 0.5 * dt * v_max > half_skin) {
      s.status = NeedsRebuild;
      return;
    }
    s.dt = dt;
    s.limiter = limiter;
    if (moving) s.drift += 0.5 * dt * v_max;
  }
};

// Closes a step (one thread): the clock, the reductions, the second half
// drift and the guards.
template <class Mem>
struct EndStep {
  Kokkos::View<StepState, Mem> state;
  Kokkos::View<StepStats, Mem> stats;
  Kokkos::View<int, Mem> inside;  // fluid particles inside a solid at the last guard pass
  double density_bound;
  bool moving;
  KOKKOS_INLINE_FUNCTION void operator()(const int) const {
    StepState& s = state();
    if (s.status != Running) return;
    const StepStats& r = stats();
    s.time += s.dt;
    ++s.steps;
    s.v2 = r.v2;
    s.a2 = r.a2;
    s.density_deviation = r.density_deviation;
    if (moving) s.drift += 0.5 * s.dt * compat::sqrt(r.v2);
    if (r.non_finite > 0.0)
      s.status = NonFinite;
    else if (r.density_deviation > density_bound)
      s.status = DensityBound;
    else if (inside() > 0)
      s.status = Penetration;
  }
};

// After a neighbour rebuild (one thread): the skin budget is whole again.
template <class Mem>
struct SkinRestored {
  Kokkos::View<StepState, Mem> state;
  KOKKOS_INLINE_FUNCTION void operator()(const int) const {
    StepState& s = state();
    s.drift = 0.0;
    if (s.status == NeedsRebuild) s.status = Running;
  }
};

}  // namespace poresph
