#pragma once
// The pair kernels, as functors called once per particle with its cell;
// Neighbors is a CellListView or a VerletListView.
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
  bool convection;  // fixed particles: add -(u.grad) u and -u.grad rho
};

// Which pairs the Verlet list keeps: every neighbour of a fluid particle, and
// the fluid neighbours of a solid one when the wall state needs them.
template <class Mem>
struct KeepPair {
  Kokkos::View<std::uint8_t*, Mem> type;
  bool solid_rows;
  KOKKOS_INLINE_FUNCTION bool operator()(const int i, const int j) const {
    return type(i) == Fluid || (solid_rows && type(j) == Fluid);
  }
};

// Continuity (eq 4) and momentum (eq 6) for every fluid particle, fused in one
// pass over the neighbours. WithSolids = false compiles out every wall branch.
// On fixed particles with model.convection, the Eulerian convective terms in
// skew-symmetric form, with c_ij = V_j (u_i + u_j) / 2 . grad_i W_ij:
//   -(u.grad) u_i = -sum_j c_ij u_j,   -(u.grad) rho_i = -sum_j c_ij (rho_j - rho0).
// V_i c_ij = -V_j c_ji, so on equal volumes they neither make nor destroy
// kinetic or acoustic energy (test Conservation.EulerianConvectionIsSkew); the
// form -sum_j V_j (u_i . grad_i W_ij) (u_j - u_i) did, and at Re ~ 100 that
// ran away (README "Eulerian option"). Both tend to -(u.grad) f as h -> 0
// when div u = 0.
template <int D, class Kernel, class Mem, class Neighbors, bool WithSolids>
struct DensityMomentum {
  SphModel<D, Kernel> model;
  Neighbors nbrs;
  Particles<D, Mem> p;

  KOKKOS_INLINE_FUNCTION void operator()(const int i, const int cell) const {
    if (WithSolids && p.type(i) != Fluid) return;
    const Vec<D> xi = load<D>(p.x, i);
    const Vec<D> vi = load<D>(p.v, i);
    const double inv_rhoi = p.inv_rho(i);
    const double pi_rho2 = p.p_over_rho2(i);
    Vec<D> acc = Vec<D>::zero();
    double drho = 0.0;
    nbrs.for_each_neighbor_of(i, cell, [&](const int j) POREPH_INLINE_LAMBDA {
      if (j == i) return;
      const Vec<D> r = model.box.separation(xi, load<D>(p.x, j));
      const double r2 = norm2(r);
      if (r2 >= model.support2) return;
      const double rij = compat::sqrt(r2);
      const double f = model.kernel.grad_factor(rij);
      const double inv_rhoj = p.inv_rho(j);
      const Vec<D> vj = load<D>(p.v, j);
      const Vec<D> vij = vi - vj;
      if (model.convection) {
        const double c = 0.5 * model.mass * inv_rhoj * dot(vi + vj, r) * f;
        acc -= c * vj;
        drho -= c * (p.rho(j) - model.eos.rho0);
      }
      if (!WithSolids || p.type(j) == Fluid) {
        drho += model.mass * dot(vij, r) * f;
        acc -= (model.mass * (pi_rho2 + p.p_over_rho2(j)) * f) * r;
        acc += model.viscosity.accel(model.mass, inv_rhoi, inv_rhoj, vij, r, r2, f);
      } else if (model.wall == WallModel::Paper) {
        // No pressure term and no density coupling: repulsion plus no-slip shear.
        acc += model.viscosity.accel(model.mass, inv_rhoi, inv_rhoj, vij, r, r2, f);
        acc += model.repulsion.accel(r, r2);
      } else {
        // Dummy particles: extrapolated pressure and mirrored velocity in the
        // momentum equation, the wall's own velocity in the continuity equation,
        // plus this particle's share of the dummy's compression (DummyWallState).
        drho += model.mass * dot(vi - load<D>(p.v_start, j), r) * f;
        drho += model.kernel.value(rij) * p.drho(j);
        acc -= (model.mass * (pi_rho2 + p.p_over_rho2(j)) * f) * r;
        acc += model.viscosity.accel(model.mass, inv_rhoi, inv_rhoj, vij, r, r2, f);
      }
    });
    store<D>(p.a, i, acc + model.g);
    p.drho(i) = drho;
  }
};

// Adami, Hu & Adams (2012) dummy particles: pressure extrapolated from the
// fluid neighbours with the body-force term, density from the inverse equation
// of state, and the velocity mirrored, 2 v_wall - v_fluid, for no-slip.
// The extrapolated pressure p_w = sum_k W_wk p_k / sum_k W_wk does work on the
// fluid's discrete flux into the dummy, Q_w = sum_k m (v_k - v_wall) . grad_k
// W_kw, and no density stored that energy: at low viscosity this drove an
// acoustic mode (177 /s, README "Stability"). Handing Q_w back, with the
// pressure's weights, to the fluid that sets p_w, drho_k += W_wk Q_w / sum_k
// W_wk, makes the linearised fluid-dummy coupling conserve energy. Q_w -> 0
// in the continuum limit (no flux through a wall). drho(w) keeps Q_w / sum W.
template <int D, class Kernel, class Mem, class Neighbors>
struct DummyWallState {
  SphModel<D, Kernel> model;
  Neighbors nbrs;
  Particles<D, Mem> p;

  KOKKOS_INLINE_FUNCTION void operator()(const int i, const int cell) const {
    if (p.type(i) != Solid) return;
    const Vec<D> xi = load<D>(p.x, i);
    double sum_w = 0.0, sum_pw = 0.0, flux = 0.0;
    Vec<D> sum_rho_r_w = Vec<D>::zero(), sum_v_w = Vec<D>::zero();
    const Vec<D> v_wall = load<D>(p.v_start, i);
    nbrs.for_each_neighbor_of(i, cell, [&](const int j) POREPH_INLINE_LAMBDA {
      if (p.type(j) != Fluid) return;
      const Vec<D> r = model.box.separation(xi, load<D>(p.x, j));
      const double r2 = norm2(r);
      if (r2 >= model.support2) return;
      const double rij = compat::sqrt(r2);
      const double w = model.kernel.value(rij);
      sum_w += w;
      sum_pw += p.p(j) * w;
      sum_rho_r_w += (p.rho(j) * w) * r;
      const Vec<D> vj = load<D>(p.v, j);
      sum_v_w += w * vj;
      flux -= model.mass * dot(vj - v_wall, r) * model.kernel.grad_factor(rij);  // r = x_w - x_k
    });
    if (sum_w > 0.0) {
      p.drho(i) = flux / sum_w;
      // Tension beyond -p0/2 would map to a near-zero density: clamp it.
      const double pw = compat::max((sum_pw + dot(model.g, sum_rho_r_w)) / sum_w, -0.5 * model.eos.p0);
      p.set_state(i, model.eos.density(pw), pw);
      store<D>(p.v, i, 2.0 * v_wall - (1.0 / sum_w) * sum_v_w);
    } else {
      p.drho(i) = 0.0;
      p.set_state(i, model.eos.rho0, 0.0);
      store<D>(p.v, i, v_wall);
    }
  }
};

}  // namespace poresph
