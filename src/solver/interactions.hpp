#pragma once
// The pair kernels, as functors called once per particle with its cell;
// Neighbors is a CellListView or a VerletListView.
#include "core/box.hpp"
#include "core/particles.hpp"
#include "geometry/shapes.hpp"
#include "neighbors/cell_list.hpp"
#include "physics/sph_model.hpp"
#include "scene/scene.hpp"

namespace poresph {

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

// K flow fields on one set of particles, each driven by its own body force:
// one for the marching, one per forcing direction in the steady solver's
// shared pass (the neighbour search and pair geometry are the fields').
template <int D, class Mem, int K>
struct FieldSet {
  FlowField<D, Mem> u[K];
  Vec<D> g[K];  // body force per unit mass [m/s^2]
};

// Continuity (eq 4) and momentum (eq 6) for every fluid particle, fused in one
// pass over the neighbours, for each of K fields. WithSolids = false compiles
// out every wall branch.
// On fixed particles with model.convection, the Eulerian convective terms in
// skew-symmetric form, with c_ij = V_j (u_i + u_j) / 2 . grad_i W_ij:
//   -(u.grad) u_i = -sum_j c_ij u_j,   -(u.grad) rho_i = -sum_j c_ij (rho_j - rho0).
// V_i c_ij = -V_j c_ji, so on equal volumes they neither make nor destroy
// kinetic or acoustic energy (test Conservation.EulerianConvectionIsSkew); the
// form -sum_j V_j (u_i . grad_i W_ij) (u_j - u_i) did, and at Re ~ 100 that
// ran away (docs/method.md). Both tend to -(u.grad) f as h -> 0
// when div u = 0.
template <int D, class Kernel, class Mem, class Neighbors, bool WithSolids, int K = 1>
struct DensityMomentum {
  SphModel<D, Kernel> model;
  Neighbors nbrs;
  Particles<D, Mem> p;  // positions, types, wall velocities
  FieldSet<D, Mem, K> fields;

  KOKKOS_INLINE_FUNCTION void operator()(const int i, const int cell) const {
    if (WithSolids && p.type(i) != Fluid) return;
    const Vec<D> xi = load<D>(p.x, i);
    Vec<D> vi[K], acc[K];
    double inv_rhoi[K], pi_rho2[K], drho[K];
    for (int k = 0; k < K; ++k) {
      vi[k] = load<D>(fields.u[k].v, i);
      inv_rhoi[k] = fields.u[k].inv_rho(i);
      pi_rho2[k] = fields.u[k].p_over_rho2(i);
      acc[k] = Vec<D>::zero();
      drho[k] = 0.0;
    }
    nbrs.for_each_neighbor_of(i, cell, [&](const int j) PORESPH_INLINE_LAMBDA {
      if (j == i) return;
      const Vec<D> r = model.box.separation(xi, load<D>(p.x, j));
      const double r2 = norm2(r);
      if (r2 >= model.support2) return;
      const double rij = compat::sqrt(r2);
      const double f = model.kernel.grad_factor(rij);
      const bool fluid_j = !WithSolids || p.type(j) == Fluid;
      // The solid neighbour's terms that do not depend on the field, once per pair.
      const bool dummy_j = !fluid_j && model.wall == WallModel::Dummy;
      const bool continued_j = dummy_j && model.continued_continuity && p.owner(j) >= 0;
      const Vec<D> wall_j = dummy_j ? load<D>(p.v_start, j) : Vec<D>::zero();
      const double w_j = dummy_j ? model.kernel.value(rij) : 0.0;
      const Vec<D> repulsion_j = !fluid_j && !dummy_j ? model.repulsion.accel(r, r2) : Vec<D>::zero();
      for (int k = 0; k < K; ++k) {
        const FlowField<D, Mem>& u = fields.u[k];
        const double inv_rhoj = u.inv_rho(j);
        const Vec<D> vj = load<D>(u.v, j);
        const Vec<D> vij = vi[k] - vj;
        if (model.convection) {
          const double c = 0.5 * model.mass * inv_rhoj * dot(vi[k] + vj, r) * f;
          acc[k] -= c * vj;
          drho[k] -= c * (u.rho(j) - model.eos.rho0);
        }
        if (fluid_j || dummy_j) {
          if (fluid_j) {
            drho[k] += model.mass * dot(vij, r) * f;
          } else {
            // Dummy particles: extrapolated pressure and mirrored velocity in
            // the momentum equation, the wall's own velocity in the continuity
            // equation, plus this particle's share of the dummy's compression
            // (DummyWallState). That pairing conserves energy, which the
            // marching needs at low viscosity. The steady solver with exact
            // walls can put the continued profile in the continuity equation
            // too (numerics.wall_continuity), the divergence of the field the
            // momentum equation sees: with the wall's own velocity, a flow
            // across the fluid-dummy separations (a throat, not a channel)
            // meets a source next to the surface, and k swung with the
            // lattice in ordered arrays; in random packings and 3D arrays
            // whose grains nearly touch it does not converge (docs/walls.md;
            // the steady solver removes its mean source,
            // SteadySolver::remove_mean_source).
            drho[k] += model.mass * dot(vi[k] - (continued_j ? vj : wall_j), r) * f;
            drho[k] += w_j * u.drho(j);
          }
          acc[k] -= (model.mass * (pi_rho2[k] + u.p_over_rho2(j)) * f) * r;
          acc[k] += model.viscosity.accel(model.mass, inv_rhoi[k], inv_rhoj, vij, r, r2, f);
        } else {
          // Paper walls: no pressure term and no density coupling, repulsion
          // plus no-slip shear.
          acc[k] += model.viscosity.accel(model.mass, inv_rhoi[k], inv_rhoj, vij, r, r2, f);
          acc[k] += repulsion_j;
        }
      }
    });
    for (int k = 0; k < K; ++k) {
      store<D>(fields.u[k].a, i, acc[k] + fields.g[k]);
      fields.u[k].drho(i) = drho[k];
    }
  }
};

// Adami, Hu & Adams (2012) dummy particles: pressure extrapolated from the
// fluid neighbours with the body-force term, density from the inverse equation
// of state, and the velocity mirrored, 2 v_wall - v_fluid, for no-slip.
// The extrapolated pressure p_w = sum_k W_wk p_k / sum_k W_wk does work on the
// fluid's discrete flux into the dummy, Q_w = sum_k m (v_k - v_wall) . grad_k
// W_kw, and no density stored that energy: at low viscosity this drove an
// acoustic mode (177 /s, docs/stability.md). Handing Q_w back, with the
// pressure's weights, to the fluid that sets p_w, drho_k += W_wk Q_w / sum_k
// W_wk, makes the linearised fluid-dummy coupling conserve energy. Q_w -> 0
// in the continuum limit (no flux through a wall). drho(w) keeps Q_w / sum W.
// For each of K fields.
//
// Exact walls (a solid particle with an owner shape, numerics.wall_surface =
// "exact"): the velocity is instead the wall's true-surface profile
// continued to the particle's depth d_w. The fluid neighbours' velocities
// relative to the wall, at distances d_k from the owner's surface, are
// fitted by weighted least squares (weights W_wk) with u(d) = a d + b d^2,
// which vanishes at the surface; the particle gets v_wall + a (-d_w) + b d_w^2
// (with numerics.wall_continuity = "continued" in the steady solver's
// continuity equation too, DensityMomentum).
// For particles deeper than one spacing (their fitted b made the steady solver
// stagnate on dilute arrays: residual 1e-4 after 5e4 iterations at solid
// fraction 0.064) and where the distances are too alike for the quadratic
// term (the fit's Gram determinant below 1e-3 of its diagonal product), the
// tangential b comes from the momentum balance at the wall instead,
// nu (2 b + kappa a) = -g_t (kappa: the surface's curvature), a is fitted
// with it, and the normal part is linear. The balance leaves out the
// tangential pressure gradient: taken from the fluid neighbours' pressures,
// it coupled the dummies' velocities to the pressure and a mode grew
// (docs/walls.md). A plane Poiseuille profile is continued exactly at any
// wall offset and to every depth.
template <int D, class Kernel, class Mem, class Neighbors, int K = 1>
struct DummyWallState {
  SphModel<D, Kernel> model;
  Neighbors nbrs;
  Particles<D, Mem> p;
  FieldSet<D, Mem, K> fields;
  Kokkos::View<Shape<D>*, Mem> solids;  // the owners' shapes

  KOKKOS_INLINE_FUNCTION void operator()(const int i, const int cell) const {
    if (p.type(i) != Solid) return;
    const Vec<D> xi = load<D>(p.x, i);
    const Vec<D> v_wall = load<D>(p.v_start, i);
    const int owner = p.owner(i);
    double sum_w = 0.0, sum_pw[K], flux[K];
    Vec<D> sum_rho_r_w[K], sum_v_w[K];
    // The exact wall's fit: sums of w d^2, w d^3, w d^4 and of w u d, w u d^2.
    double s2 = 0.0, s3 = 0.0, s4 = 0.0;
    Vec<D> su1[K], su2[K];
    for (int k = 0; k < K; ++k) {
      sum_pw[k] = flux[k] = 0.0;
      sum_rho_r_w[k] = sum_v_w[k] = su1[k] = su2[k] = Vec<D>::zero();
    }
    nbrs.for_each_neighbor_of(i, cell, [&](const int j) PORESPH_INLINE_LAMBDA {
      if (p.type(j) != Fluid) return;
      const Vec<D> r = model.box.separation(xi, load<D>(p.x, j));
      const double r2 = norm2(r);
      if (r2 >= model.support2) return;
      const double rij = compat::sqrt(r2);
      const double w = model.kernel.value(rij);
      const double f = model.kernel.grad_factor(rij);
      sum_w += w;
      const double d = owner >= 0 ? solids(owner).distance_of(xi, r, model.box) : 0.0;
      const double wd = w * d, wd2 = wd * d;
      s2 += wd2, s3 += wd2 * d, s4 += wd2 * d * d;
      for (int k = 0; k < K; ++k) {
        const FlowField<D, Mem>& u = fields.u[k];
        sum_pw[k] += u.p(j) * w;
        sum_rho_r_w[k] += (u.rho(j) * w) * r;
        const Vec<D> vj = load<D>(u.v, j);
        sum_v_w[k] += w * vj;
        flux[k] -= model.mass * dot(vj - v_wall, r) * f;  // r = x_w - x_k
        if (owner >= 0) su1[k] += wd * (vj - v_wall), su2[k] += wd2 * (vj - v_wall);
      }
    });
    // The fit's coefficients of the velocity at depth d_w: v_wall - a d_w + b d_w^2.
    double ca = 0.0, cb = 0.0;  // weights of su1 and su2 (the fit's b)
    bool balance = false;       // b from the momentum balance
    const double dw = owner >= 0 ? -solids(owner).signed_distance(xi, model.box) : 0.0;
    if (owner >= 0 && s2 > 0.0) {
      const double det = s2 * s4 - s3 * s3;
      if (dw < model.fit_depth && det > 1e-3 * s2 * s4) {
        // a = (s4 su1 - s3 su2) / det, b = (s2 su2 - s3 su1) / det
        ca = (-dw * s4 - dw * dw * s3) / det;
        cb = (dw * s3 + dw * dw * s2) / det;
      } else {
        balance = true;
      }
    }
    // The balance's profile: with P = -g_t / nu, b = (P - kappa a) / 2 and the
    // least-squares a of u - b d^2 = a d, a = (su1_t - s3 P / 2) / (s2 - kappa s3 / 2).
    Vec<D> n = Vec<D>::zero();
    double kappa = 0.0;
    if (balance) {
      n = solids(owner).normal(xi, model.box);
      // Capped so that a's denominator stays above s2 / 2 on grains a few spacings across.
      kappa = compat::min(solids(owner).curvature(), s3 > 0.0 ? s2 / s3 : 0.0);
    }
    auto balanced = [&](const Vec<D>& g, const Vec<D>& su) {
      Vec<D> P = (-1.0 / model.nu) * g;
      P -= dot(P, n) * n;
      const Vec<D> a = (1.0 / (s2 - 0.5 * kappa * s3)) * (su - dot(su, n) * n - (0.5 * s3) * P);
      const Vec<D> b = 0.5 * (P - kappa * a);
      return (dw * dw) * b - dw * (a + (dot(su, n) / s2) * n);
    };
    for (int k = 0; k < K; ++k) {
      const FlowField<D, Mem>& u = fields.u[k];
      if (sum_w > 0.0) {
        u.drho(i) = flux[k] / sum_w;
        // Tension beyond -p0/2 would map to a near-zero density: clamp it.
        const double pw = compat::max((sum_pw[k] + dot(fields.g[k], sum_rho_r_w[k])) / sum_w, -0.5 * model.eos.p0);
        u.set_state(i, model.eos.density(pw), pw);
        if (balance)
          store<D>(u.v, i, v_wall + balanced(fields.g[k], su1[k]));
        else if (owner >= 0)
          store<D>(u.v, i, v_wall + ca * su1[k] + cb * su2[k]);
        else
          store<D>(u.v, i, 2.0 * v_wall - (1.0 / sum_w) * sum_v_w[k]);
      } else {
        u.drho(i) = 0.0;
        u.set_state(i, model.eos.rho0, 0.0);
        store<D>(u.v, i, v_wall);
      }
    }
  }
};

}  // namespace poresph
