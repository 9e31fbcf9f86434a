// The steady solver's shared pass: K flow fields under K body forces in one
// pass over the neighbours give each field what its own pass gives (the
// fluid's a and drho, the dummy particles' wall state).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "solver/solver_impl.hpp"

using namespace poresph;

namespace {

// A grain in a periodic cell on fixed particles, dummy walls.
Scene grain_cell(int dim) {
  Scene s;
  s.dim = dim;
  const double L = 1e-3;
  s.dx = L / (dim == 3 ? 12 : 24);
  s.box = {L, L, dim == 3 ? L : 0.0};
  SolidSpec g;
  g.diameter = 0.45 * L;
  g.centre = {0.5 * L, 0.5 * L, dim == 3 ? 0.5 * L : 0.0};
  s.solids = {g};
  s.particles = ParticleMotion::Fixed;
  s.mu = 1e-3;
  s.c = 0.05;
  s.body_force = {0, 0, 0};
  return s;
}

// A flow field of its own with a state that differs per field k: smooth
// velocities and densities up to 1 % off rho0.
template <int D>
FlowField<D, MemorySpace> patterned_field(const Particles<D, MemorySpace>& p, const TaitEOS& eos, int k) {
  FlowField<D, MemorySpace> u(p.n, "test" + std::to_string(k) + "_");
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.x);
  auto v = Kokkos::create_mirror_view(u.v);
  auto rho = Kokkos::create_mirror_view(u.rho);
  auto pr = Kokkos::create_mirror_view(u.p);
  auto inv_rho = Kokkos::create_mirror_view(u.inv_rho);
  auto p_over_rho2 = Kokkos::create_mirror_view(u.p_over_rho2);
  for (int i = 0; i < p.n; ++i) {
    double phase = 0.0;
    for (int d = 0; d < D; ++d) phase += (d + 1 + k) * 4e3 * x(i, d);
    for (int d = 0; d < D; ++d) v(i, d) = 1e-3 * std::sin(phase + d + 2 * k);
    rho(i) = eos.rho0 * (1.0 + 1e-2 * std::cos(phase + k));
    pr(i) = eos.pressure(rho(i));
    inv_rho(i) = 1.0 / rho(i);
    p_over_rho2(i) = pr(i) / (rho(i) * rho(i));
  }
  Kokkos::deep_copy(u.v, v);
  Kokkos::deep_copy(u.rho, rho);
  Kokkos::deep_copy(u.p, pr);
  Kokkos::deep_copy(u.inv_rho, inv_rho);
  Kokkos::deep_copy(u.p_over_rho2, p_over_rho2);
  return u;
}

// Every value a force pass writes: a, drho, and the velocity and pressure
// of every particle (the dummy particles' are the wall state).
template <int D>
std::vector<double> written(const FlowField<D, MemorySpace>& u) {
  auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u.a);
  auto drho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u.drho);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u.v);
  auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u.p);
  std::vector<double> out;
  for (std::size_t i = 0; i < drho.extent(0); ++i) {
    for (int d = 0; d < D; ++d) out.push_back(a(i, d)), out.push_back(v(i, d));
    out.push_back(drho(i));
    out.push_back(p(i));
  }
  return out;
}

template <int D, int K>
void shared_pass_matches_single_passes() {
  Solver<D, WendlandC2<D>> solver(grain_cell(D));
  ASSERT_GT(solver.solid_count(), 0);
  Vec<D> g[K];
  std::vector<std::vector<double>> alone;
  for (int k = 0; k < K; ++k) {
    g[k] = Vec<D>::zero();
    g[k][k % D] = 9.8 * (k + 1);
    const auto u = patterned_field<D>(solver.particles(), solver.model().eos, k);
    solver.evaluate_forces(FieldSet<D, MemorySpace, 1>{{u}, {g[k]}});
    alone.push_back(written<D>(u));
  }
  FieldSet<D, MemorySpace, K> set;
  for (int k = 0; k < K; ++k) set.u[k] = patterned_field<D>(solver.particles(), solver.model().eos, k), set.g[k] = g[k];
  solver.evaluate_forces(set);
  for (int k = 0; k < K; ++k) {
    const std::vector<double> shared = written<D>(set.u[k]);
    double worst = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < shared.size(); ++i) {
      worst = std::max(worst, std::abs(shared[i] - alone[k][i]) / (std::abs(alone[k][i]) + 1e-300));
      scale = std::max(scale, std::abs(alone[k][i]));
    }
    std::printf("[shared pass] %dD, %d fields: field %d largest relative difference from its own pass %.1e\n", D, K, k,
                worst);
    EXPECT_GT(scale, 0.0);
    EXPECT_LE(worst, 1e-12);
  }
}

}  // namespace

TEST(SharedPass, TwoFieldsIn2DMatchTheirOwnPasses) { shared_pass_matches_single_passes<2, 2>(); }
TEST(SharedPass, TwoFieldsIn3DMatchTheirOwnPasses) { shared_pass_matches_single_passes<3, 2>(); }
TEST(SharedPass, ThreeFieldsIn3DMatchTheirOwnPasses) { shared_pass_matches_single_passes<3, 3>(); }
