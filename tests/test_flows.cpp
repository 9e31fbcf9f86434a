// Verification against exact unsteady flows: plane Poiseuille and Couette
// start-up between walls, and the decaying Taylor-Green vortex.
#include <gtest/gtest.h>

#include "flows.hpp"

using namespace poresph;
using namespace poresph::testing;

namespace {

const char* name(WallModel w) { return w == WallModel::Dummy ? "dummy" : "paper"; }

template <int D, class Kernel>
void poiseuille_case(WallModel wall, double steady_tolerance) {
  const double nu = 1e-6, F = 8e-3;  // u_max = 1 mm/s, Re = 1
  const Scene s = channel(D, 30, wall, KernelType::WendlandC2, 1.3, nu, F);
  Solver<D, Kernel> solver(s);
  const double L = 1e-3, T = L * L / nu;
  const double y0 = channel_y0(s);
  for (double t : {0.1, 0.5, 1.5}) {
    run_until(solver, t * T);
    const double err = profile_error(solver, y0, [&](double y) { return poiseuille(y, solver.time(), L, nu, F); });
    std::printf("[poiseuille %dD %s] t = %.1f L^2/nu: relative L2 error %.3f %% (%ld steps)\n", D, name(wall), t,
                100 * err, solver.steps());
    if (t == 1.5) {
      EXPECT_LT(err, steady_tolerance);
    }
  }
}

}  // namespace

TEST(Poiseuille, Dummy2D) { poiseuille_case<2, WendlandC2<2>>(WallModel::Dummy, 0.01); }
// The paper walls (repulsion + zero-velocity shear) are one-sided: measured
// steady error 10 % at 30 particles across; the bound records that.
TEST(Poiseuille, Paper2D) { poiseuille_case<2, WendlandC2<2>>(WallModel::Paper, 0.15); }
TEST(Poiseuille, Dummy3D) { poiseuille_case<3, WendlandC2<3>>(WallModel::Dummy, 0.01); }
TEST(Poiseuille, Paper3D) { poiseuille_case<3, WendlandC2<3>>(WallModel::Paper, 0.15); }

TEST(Couette, Dummy2D) {
  const double nu = 1e-6, V0 = 1e-3, L = 1e-3, T = L * L / nu;
  const Scene s = channel(2, 30, WallModel::Dummy, KernelType::WendlandC2, 1.3, nu, 0.0, V0);
  Solver<2, WendlandC2<2>> solver(s);
  for (double t : {0.1, 0.5, 2.0}) {
    run_until(solver, t * T);
    const double err =
        profile_error(solver, channel_y0(s), [&](double y) { return couette(y, solver.time(), L, nu, V0); });
    std::printf("[couette 2D dummy] t = %.1f L^2/nu: relative L2 error %.3f %% (%ld steps)\n", t, 100 * err,
                solver.steps());
    EXPECT_LT(err, 0.01);
  }
}

namespace {

// Relative error of the measured kinetic-energy decay rate of the 2D
// Taylor-Green vortex: periodic L x L box, u = -U e^{bt} cos(2 pi x/L)
// sin(2 pi y/L), b = -8 pi^2 nu / L^2, 40 x 40 particles, Re = 1.
// A periodic square of side L = 1 mm, 40 x 40 particles, nu = 1e-6 m^2/s,
// holding the Taylor-Green vortex of amplitude U, with c = 10 U.
Scene taylor_green_scene(double U) {
  Scene s;
  s.dim = 2;
  const double L = 1e-3, nu = 1e-6;
  s.dx = L / 40;
  s.box = {L, L, 0};
  s.mu = nu * s.rho0;
  s.c = 10 * U;
  s.initial = InitialField::TaylorGreen;
  s.initial_amplitude = U;
  return s;
}

double taylor_green_error(const char* label, ViscosityForm form, double h_over_dx, double xi) {
  Scene s = taylor_green_scene(1e-3);
  const double L = s.box[0], nu = s.mu / s.rho0;
  s.viscosity = form;
  s.h_over_dx = h_over_dx;
  s.viscous_constant = xi;
  Solver<2, WendlandC2<2>> solver(s);
  auto energy = [&] {
    auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.particles().v);
    double e = 0;
    for (int i = 0; i < solver.particles().n; ++i) e += v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1);
    return e;
  };
  const double b = -8 * M_PI * M_PI * nu / (L * L);
  const double e0 = energy();
  run_until(solver, 1.0 / -b);
  const double rate = 0.5 * std::log(energy() / e0) / solver.time();
  std::printf("[taylor-green 2D %s, h/dx %.1f] decay rate %.3f 1/s, exact %.3f 1/s: error %+.2f %% (%ld steps)\n",
              label, h_over_dx, rate, b, 100 * (rate / b - 1), solver.steps());
  return rate / b - 1;
}

}  // namespace

TEST(TaylorGreen, DecayRate2D) {
  EXPECT_LT(std::abs(taylor_green_error("morris, lattice constant", ViscosityForm::Morris, 1.3, 0.0)), 0.05);
}

// The paper's Cleary form: anisotropic on a lattice at h = 1.3 dx, whichever
// constant is used; accurate with xi = d + 2 once the kernel spans more
// particles (h = 2 dx). The printed errors are docs/validation.md's numbers.
TEST(TaylorGreen, ClearyForm2D) {
  EXPECT_GT(std::abs(taylor_green_error("cleary, xi = 4", ViscosityForm::Cleary, 1.3, 4.0)), 0.05);
  EXPECT_GT(std::abs(taylor_green_error("cleary, lattice constant", ViscosityForm::Cleary, 1.3, 0.0)), 0.05);
  EXPECT_LT(std::abs(taylor_green_error("cleary, xi = 4", ViscosityForm::Cleary, 2.0, 4.0)), 0.02);
}

// Navier-Stokes on fixed particles (numerics.particles = "eulerian") at
// Re = U L / nu = 50: the Taylor-Green vortex with its pressure
// p = -rho U^2 / 4 (cos 2kx + cos 2ky) e^{2bt} is an exact solution, whose
// convective term that pressure's gradient balances. The velocity cannot tell
// (the convective term of this flow is a gradient), the pressure can: without
// the convective term (Stokes) the pressure is unbalanced and rings away as
// sound, with it the pressure stays on the exact solution.
namespace {
double taylor_green_ns_error(bool convection) {
  const double U = 5e-2;
  Scene s = taylor_green_scene(U);
  const double L = s.box[0], nu = s.mu / s.rho0;
  s.particles = convection ? ParticleMotion::Eulerian : ParticleMotion::Fixed;
  Solver<2, WendlandC2<2>> solver(s);
  const double k = 2 * M_PI / L, b = -2 * nu * k * k;
  run_until(solver, 0.5 / -b);
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.particles().x);
  auto pr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.particles().p);
  const double scale = 0.25 * s.rho0 * U * U * std::exp(2 * b * solver.time());
  double err = 0.0, mean = 0.0;
  for (int i = 0; i < solver.particles().n; ++i) mean += pr(i) / solver.particles().n;
  for (int i = 0; i < solver.particles().n; ++i) {
    const double exact = -scale * (std::cos(2 * k * x(i, 0)) + std::cos(2 * k * x(i, 1)));
    err = std::max(err, std::abs(pr(i) - mean - exact) / (2 * scale));
  }
  std::printf("[taylor-green NS, Re 50, fixed particles, %s] max |p - exact| / amplitude = %.3f at t = %.3g s\n",
              convection ? "with convection (eulerian)" : "without convection (Stokes)", err, solver.time());
  return err;
}
}  // namespace

TEST(TaylorGreen, EulerianConvectionBalancesPressure) {
  const double with = taylor_green_ns_error(true), without = taylor_green_ns_error(false);
  EXPECT_LT(with, 0.05);
  EXPECT_GT(without, 0.3);
}
