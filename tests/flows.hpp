#pragma once
// Scenes, exact solutions and state comparisons shared by the tests.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "solver/solver.hpp"
#include "solver/update_kernels.hpp"

namespace poresph::testing {

// Plane channel: fluid in 0 < y' < L (y' = y - y0), solid walls beyond it
// with enough layers for the kernel support, periodic in x (and z).
inline Scene channel(int dim, int across, WallModel wall, KernelType kernel, double h_over_dx, double nu, double force,
                     double wall_speed = 0.0) {
  Scene s;
  s.dim = dim;
  s.dx = 1e-3 / across;
  s.kernel = kernel;
  s.h_over_dx = h_over_dx;
  s.wall_model = wall;
  s.rho0 = 1000.0;
  s.mu = nu * s.rho0;
  const double L = across * s.dx;
  const double support = (kernel == KernelType::Quintic ? 3.0 : 2.0) * s.h_over_dx * s.dx;
  const int layers = static_cast<int>(std::ceil(support / s.dx));
  const double y0 = layers * s.dx;
  const double periodic = (dim == 2 ? 8 : 6) * s.dx;  // > 2 support radii
  s.box = {periodic, L + 2 * y0, periodic};
  SolidSpec bottom;
  bottom.kind = SolidSpec::Slab;
  bottom.axis = 1;
  bottom.lo = 0.0;
  bottom.hi = y0;
  SolidSpec top = bottom;
  top.lo = y0 + L;
  top.hi = L + 2 * y0;
  top.velocity = {wall_speed, 0, 0};
  s.solids = {bottom, top};
  s.body_force = {force, 0, 0};
  const double u_max = std::max(force * L * L / (8 * nu), wall_speed);
  s.c = 10.0 * u_max;
  return s;
}

inline double channel_y0(const Scene& s) { return s.solids[0].hi; }

// Puts host copies of velocity, density and pressure into a solver's
// particles and derives the dependent fields, as a state for evaluate_forces.
template <int D, class VecHost, class ScalarHost>
void set_state(const Particles<D, MemorySpace>& p, const VecHost& v, const ScalarHost& rho,
               const ScalarHost& pressure) {
  Kokkos::deep_copy(p.v, v);
  Kokkos::deep_copy(p.rho, rho);
  Kokkos::deep_copy(p.p, pressure);
  Kokkos::parallel_for("test::derive_state", Kokkos::RangePolicy<ExecutionSpace>(0, p.n),
                       DeriveState<D, MemorySpace>{p});
}

// A 2D channel on moving particles with a small skin: frequent rebuilds.
inline Scene rebuilding_channel_2d() {
  Scene s = channel(2, 16, WallModel::Dummy, KernelType::WendlandC2, 1.3, 1e-6, 8e-3);
  s.skin = 0.02;
  return s;
}

// A 2D grain (D = 4 mm in a 14 mm cell) on fixed particles, driven from rest
// by gravity: the permeability set-up at test size.
inline Scene fixed_grain_2d() {
  Scene s;
  s.dim = 2;
  s.dx = 5e-4;
  s.box = {0.014, 0.014, 0};
  SolidSpec g;
  g.diameter = 0.004;
  g.centre = {0.007, 0.007, 0};
  s.solids = {g};
  s.body_force = {0, -9.8, 0};
  s.particles = ParticleMotion::Fixed;
  return s;
}

// Plane Poiseuille start-up from rest (body force F, walls at 0 and L).
inline double poiseuille(double y, double t, double L, double nu, double F) {
  double u = F / (2 * nu) * y * (L - y);
  for (int n = 0; n < 200; ++n) {
    const double k = 2 * n + 1;
    u -= 4 * F * L * L / (nu * std::pow(M_PI, 3) * k * k * k) * std::sin(k * M_PI * y / L) *
         std::exp(-k * k * M_PI * M_PI * nu * t / (L * L));
  }
  return u;
}

// Couette start-up: wall at y = L moves at V0 from t = 0.
inline double couette(double y, double t, double L, double nu, double V0) {
  double u = V0 * y / L;
  for (int n = 1; n < 400; ++n)
    u += 2 * V0 / (n * M_PI) * std::pow(-1.0, n) * std::sin(n * M_PI * y / L) *
         std::exp(-n * n * M_PI * M_PI * nu * t / (L * L));
  return u;
}

template <class SolverT>
void run_until(SolverT& solver, double t_end) {
  while (solver.time() < t_end * (1 - 1e-12)) solver.step(t_end - solver.time());
}

// Relative L2 error of the fluid x-velocity against exact(y') over all fluid particles.
template <class SolverT, class Exact>
double profile_error(const SolverT& solver, double y0, Exact exact) {
  const auto& p = solver.particles();
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.x);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.v);
  auto type = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.type);
  double num = 0, den = 0;
  for (int i = 0; i < p.n; ++i) {
    if (type(i) != Fluid) continue;
    const double ue = exact(x(i, 1) - y0);
    num += (v(i, 0) - ue) * (v(i, 0) - ue);
    den += ue * ue;
  }
  return std::sqrt(num / den);
}

// Two runs in the same state bit for bit: steps, clock, rebuilds, and every
// particle's position, velocity and density.
template <class SolverT>
void expect_same_state(const SolverT& a, const SolverT& b) {
  ASSERT_EQ(a.steps(), b.steps());
  ASSERT_EQ(a.time(), b.time());
  ASSERT_EQ(a.rebuilds(), b.rebuilds());
  auto xa = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a.particles().x);
  auto xb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b.particles().x);
  auto va = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a.particles().v);
  auto vb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b.particles().v);
  auto ra = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a.particles().rho);
  auto rb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b.particles().rho);
  for (int i = 0; i < a.particles().n; ++i) {
    ASSERT_EQ(ra(i), rb(i)) << "particle " << i;
    for (int d = 0; d < SolverT::dimension; ++d) {
      ASSERT_EQ(xa(i, d), xb(i, d)) << "particle " << i;
      ASSERT_EQ(va(i, d), vb(i, d)) << "particle " << i;
    }
  }
}

}  // namespace poresph::testing
