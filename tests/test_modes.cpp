// Linear stability of the semi-discrete system, free of any time step: the
// Jacobian of (a, drho/dt) with respect to (v, rho) on fixed particles at
// rest, by finite differences of the pair kernels, and its eigenvalues. An
// eigenvalue with a positive real part is a mode that grows whatever dt is.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>
#include <cstdio>
#include <utility>
#include <vector>

#include "flows.hpp"
#include "solver/solver_impl.hpp"

using namespace poresph;

namespace {

// The eigenvalues [1/s] of a 2D scene on fixed particles at rest.
Eigen::VectorXcd eigenvalues(const Scene& s) {
  Solver<2, WendlandC2<2>> solver(s);
  const auto& p = solver.particles();
  auto type = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.type);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.v);
  auto rho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.rho);
  auto pressure = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.p);
  std::vector<int> fluid;
  for (int i = 0; i < p.n; ++i)
    if (type(i) == Fluid) fluid.push_back(i);
  const int n = static_cast<int>(fluid.size());
  const TaitEOS eos = solver.model().eos;
  // Density in velocity units (rho c / rho0), so that the matrix is balanced.
  const double scale = s.c / s.rho0;
  auto rates = [&](Eigen::VectorXd& out) {
    poresph::testing::set_state(p, v, rho, pressure);
    solver.evaluate_forces();
    auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.a);
    auto drho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.drho);
    for (int k = 0; k < n; ++k) {
      out[3 * k] = a(fluid[k], 0);
      out[3 * k + 1] = a(fluid[k], 1);
      out[3 * k + 2] = drho(fluid[k]) * scale;
    }
  };
  Eigen::MatrixXd jacobian(3 * n, 3 * n);
  Eigen::VectorXd base(3 * n), perturbed(3 * n);
  rates(base);
  const double dv = 1e-6;  // [m/s]; the system is linear about rest
  for (int col = 0; col < 3 * n; ++col) {
    const int i = fluid[col / 3], comp = col % 3;
    auto shift = [&](double sign) {
      if (comp < 2) {
        v(i, comp) += sign * dv;
      } else {
        rho(i) += sign * dv / scale;
        pressure(i) = eos.pressure(rho(i));
      }
    };
    shift(1.0);
    rates(perturbed);
    jacobian.col(col) = (perturbed - base) / dv;
    shift(-1.0);
  }
  return Eigen::EigenSolver<Eigen::MatrixXd>(jacobian, false).eigenvalues();
}

// The largest real part of the eigenvalues [1/s].
double largest_growth_rate(const Scene& s) {
  const Eigen::VectorXcd lambda = eigenvalues(s);
  double growth = -1e300;
  for (int k = 0; k < lambda.size(); ++k) growth = std::max(growth, lambda[k].real());
  return growth;
}

// The eigenvalue whose frequency is closest to omega [rad/s].
std::complex<double> mode_near(const Eigen::VectorXcd& lambda, double omega) {
  int best = 0;
  for (int k = 1; k < lambda.size(); ++k)
    if (std::abs(lambda[k].imag() - omega) < std::abs(lambda[best].imag() - omega)) best = k;
  return lambda[best];
}

}  // namespace

TEST(LinearModes, FixedParticlesAtUnitViscosityAreDamped) {
  // The 2D permeability set-up (D = 4 mm in a 14 mm cell, mu = 1 Pa s,
  // c = 10 m/s) at rest, at 6 per diameter, where the volume-matched grain
  // has single-particle spikes: every mode decays or is neutral (the uniform
  // density shift has a zero eigenvalue).
  Scene s = poresph::testing::fixed_grain_2d();
  s.dx = 0.004 / 6;
  s.body_force = {0, 0, 0};
  const double growth = largest_growth_rate(s);
  std::printf("[modes] mu = 1 Pa s, 6 per diameter: largest growth rate %.3g /s\n", growth);
  EXPECT_LT(growth, 1e-2);
}

TEST(LinearModes, DummyWallsDoNotFeedAcousticModesAtLowViscosity) {
  // mu = 0.01 Pa s, c = 50 m/s: viscosity barely damps the cell's acoustic
  // modes, so any energy the walls feed in shows. Before the dummy particles
  // handed their compression back to the fluid (DummyWallState), a 2.8 kHz
  // mode grew at 177 /s here (97 /s with the "inside" grain, 25.5 /s at 8
  // per diameter). Exact walls under the marching keep the wall's own
  // velocity in the continuity equation: with the continued profile there
  // (the steady solver's form) a mode grows at 123 /s (docs/walls.md).
  const std::pair<WallSurface, GrainVolume> walls[] = {{WallSurface::Lattice, GrainVolume::Matched},
                                                       {WallSurface::Lattice, GrainVolume::Inside},
                                                       {WallSurface::Exact, GrainVolume::Inside}};
  for (const auto& [surface, volume] : walls) {
    Scene s = poresph::testing::fixed_grain_2d();
    s.dx = 0.004 / 6;
    s.mu = 0.01;
    s.c = 50.0;
    s.wall_surface = surface;
    s.grain_volume = volume;
    s.body_force = {0, 0, 0};
    const double growth = largest_growth_rate(s);
    std::printf("[modes] mu = 0.01 Pa s, c = 50 m/s, 6 per diameter, %s walls, %s grain: largest growth rate %.3g /s\n",
                to_string(surface), to_string(volume), growth);
    EXPECT_LT(growth, 1e-2);
  }
}

TEST(LinearModes, DummyWallsReflectSoundWithoutLossOrGain) {
  // The lowest acoustic mode across a channel between dummy walls, 20
  // particles across, at low viscosity (nu = 1e-5 m^2/s): a standing wave
  // with velocity nodes at the walls, k = pi / L. Exact: frequency c_eff k
  // and amplitude decay nu k^2 / 2, where c_eff is the lattice's sound
  // speed, measured on a wall-free periodic box of side 2 L at the same k.
  // A wall that absorbs or feeds energy shows in the decay: the original
  // dummy particles (wall velocity in the continuity equation, nothing handed
  // back) damped it 1.33 times too fast, at a frequency 4.8 % low. Lattice
  // and exact walls (under the marching).
  const int across = 20;
  const double nu = 1e-5, c = 1.0;
  Scene channel = poresph::testing::channel(2, across, WallModel::Dummy, KernelType::WendlandC2, 1.3, nu, 0.0);
  channel.c = c;
  channel.particles = ParticleMotion::Fixed;
  const double L = across * channel.dx, k = M_PI / L;
  Scene periodic = channel;
  periodic.solids.clear();
  periodic.box[1] = 2 * L;
  const std::complex<double> free = mode_near(eigenvalues(periodic), c * k);
  const double decay = nu * k * k / 2;
  for (const WallSurface surface : {WallSurface::Lattice, WallSurface::Exact}) {
    channel.wall_surface = surface;
    const std::complex<double> walled = mode_near(eigenvalues(channel), free.imag());
    std::printf(
        "[modes] channel, 20 across, %s walls: lattice sound speed %.4f c; between the walls frequency / periodic "
        "%.4f, decay / (nu k^2 / 2) %.4f (periodic %.4f)\n",
        to_string(surface), free.imag() / (c * k), walled.imag() / free.imag(), -walled.real() / decay,
        -free.real() / decay);
    EXPECT_NEAR(walled.imag() / free.imag(), 1.0, 0.01);
    EXPECT_NEAR(-walled.real() / decay, 1.0, 0.05);
  }
}
