#pragma once
// The physics of one SPH run as a small device struct: the periodic box, the
// kernel, the equation of state, the viscosity and wall models and the
// particle mass, which the pair kernels (solver/interactions.hpp) apply.
#include "core/box.hpp"
#include "core/options.hpp"
#include "physics/fluid.hpp"
#include "physics/smoothing_kernels.hpp"

namespace poresph {

template <int D, class Kernel>
struct SphModel {
  PeriodicBox<D> box;
  Kernel kernel;
  TaitEOS eos;
  Viscosity<D> viscosity;
  RepulsiveWall<D> repulsion;
  WallModel wall;
  double mass;      // per particle [kg]
  double support2;  // (support radius)^2 [m^2]
  bool convection;  // fixed particles: add -(u.grad) u and -u.grad rho
  // Exact walls: solid particles deeper than this [m] take the quadratic
  // term of the fluid's profile from the momentum balance at the wall,
  // shallower ones from the fit (DummyWallState).
  double fit_depth;
  // numerics.wall_continuity = "continued" (exact walls, steady solver): the
  // fluid's continuity equation takes the dummies' continued profile, not
  // the wall's own velocity (DensityMomentum).
  bool continued_continuity;
  double nu;  // kinematic viscosity mu / rho0 [m^2/s]
};

}  // namespace poresph
