#pragma once
// The pair kernels, as functors called once per particle with its cell.
#include "core/box.hpp"
#include "core/particles.hpp"
#include "neighbors/cell_list.hpp"
#include "physics/fluid.hpp"
#include "physics/smoothing_kernels.hpp"
#include "scene/scene.hpp"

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
  Vec<D> g;         // body force per unit mass [m/s^2]
};

// Continuity (eq 4) and momentum (eq 6) for every fluid particle, fused in one
// pass over the neighbours. WithSolids = false compiles out every wall branch.
template <int D, class Kernel, class Mem, bool WithSolids>
struct DensityMomentum {
  SphModel<D, Kernel> model;
  CellListView<D, Mem> cells;
  Particles<D, Mem> p;

  KOKKOS_INLINE_FUNCTION void operator()(const int i, const int cell) const {
    if (WithSolids && p.type(i) != Fluid) return;
    const Vec<D> xi = load<D>(p.x, i);
    const Vec<D> vi = load<D>(p.v, i);
    const double rhoi = p.rho(i);
    const double pi_rho2 = p.p(i) / (rhoi * rhoi);
    Vec<D> acc = Vec<D>::zero();
    double drho = 0.0;
    cells.for_each_neighbor(cell, [&](const int j) {
      if (j == i) return;
      const Vec<D> r = model.box.separation(xi, load<D>(p.x, j));
      const double r2 = norm2(r);
      if (r2 >= model.support2) return;
      const double f = model.kernel.grad_factor(compat::sqrt(r2));
      const double rhoj = p.rho(j);
      const Vec<D> vij = vi - load<D>(p.v, j);
      if (!WithSolids || p.type(j) == Fluid) {
        drho += model.mass * dot(vij, r) * f;
        acc -= (model.mass * (pi_rho2 + p.p(j) / (rhoj * rhoj)) * f) * r;
        acc += model.viscosity.accel(model.mass, rhoi, rhoj, vij, r, r2, f);
      } else if (model.wall == WallModel::Paper) {
        // No pressure term and no density coupling: repulsion plus no-slip shear.
        acc += model.viscosity.accel(model.mass, rhoi, rhoj, vij, r, r2, f);
        acc += model.repulsion.accel(r, r2);
      } else {
        // Dummy particles: extrapolated pressure and mirrored velocity in the
        // momentum equation, the wall's own velocity in the continuity equation.
        drho += model.mass * dot(vi - load<D>(p.v_start, j), r) * f;
        acc -= (model.mass * (pi_rho2 + p.p(j) / (rhoj * rhoj)) * f) * r;
        acc += model.viscosity.accel(model.mass, rhoi, rhoj, vij, r, r2, f);
      }
    });
    store<D>(p.a, i, acc + model.g);
    p.drho(i) = drho;
  }
};

// Adami, Hu & Adams (2012) dummy particles: pressure extrapolated from the
// fluid neighbours with the body-force term, density from the inverse equation
// of state, and the velocity mirrored, 2 v_wall - v_fluid, for no-slip.
template <int D, class Kernel, class Mem>
struct DummyWallState {
  SphModel<D, Kernel> model;
  CellListView<D, Mem> cells;
  Particles<D, Mem> p;

  KOKKOS_INLINE_FUNCTION void operator()(const int i, const int cell) const {
    if (p.type(i) != Solid) return;
    const Vec<D> xi = load<D>(p.x, i);
    double sum_w = 0.0, sum_pw = 0.0;
    Vec<D> sum_rho_r_w = Vec<D>::zero(), sum_v_w = Vec<D>::zero();
    cells.for_each_neighbor(cell, [&](const int j) {
      if (p.type(j) != Fluid) return;
      const Vec<D> r = model.box.separation(xi, load<D>(p.x, j));
      const double r2 = norm2(r);
      if (r2 >= model.support2) return;
      const double w = model.kernel.value(compat::sqrt(r2));
      sum_w += w;
      sum_pw += p.p(j) * w;
      sum_rho_r_w += (p.rho(j) * w) * r;
      sum_v_w += w * load<D>(p.v, j);
    });
    const Vec<D> v_wall = load<D>(p.v_start, i);
    if (sum_w > 0.0) {
      // Tension beyond -p0/2 would map to a near-zero density: clamp it.
      const double pw = compat::max((sum_pw + dot(model.g, sum_rho_r_w)) / sum_w, -0.5 * model.eos.p0);
      p.p(i) = pw;
      p.rho(i) = model.eos.density(pw);
      store<D>(p.v, i, 2.0 * v_wall - (1.0 / sum_w) * sum_v_w);
    } else {
      p.p(i) = 0.0;
      p.rho(i) = model.eos.rho0;
      store<D>(p.v, i, v_wall);
    }
  }
};

}  // namespace poresph
