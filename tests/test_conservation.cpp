// Conservation and symmetry: mass, momentum against the body-force impulse,
// rest stays rest (with and without walls), and Serial vs OpenMP agreement.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <utility>

#include "flows.hpp"
#include "solver/solver_impl.hpp"

using namespace poresph;
using namespace poresph::testing;

namespace {

Scene periodic_fluid() {
  Scene s;
  s.dim = 2;
  const int n = 24;
  const double L = 1e-3;
  s.dx = L / n;
  s.box = {L, L, 0};
  s.mu = 1e-3;
  s.c = 0.05;
  s.initial = InitialField::TaylorGreen;
  s.initial_amplitude = 1e-3;
  s.body_force = {3e-3, -1e-3, 0};
  return s;
}

template <class SolverT>
std::array<double, 2> momentum(const SolverT& solver) {
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.particles().v);
  std::array<double, 2> m{0, 0};
  for (int i = 0; i < solver.particles().n; ++i)
    for (int d = 0; d < 2; ++d) m[d] += solver.model().mass * v(i, d);
  return m;
}

}  // namespace

TEST(Conservation, MomentumEqualsBodyForceImpulse) {
  const Scene s = periodic_fluid();
  Solver<2, WendlandC2<2>> solver(s);
  const auto m0 = momentum(solver);
  const double total_mass = solver.model().mass * solver.particles().n;
  for (int k = 0; k < 200; ++k) solver.step();
  const auto m1 = momentum(solver);
  for (int d = 0; d < 2; ++d) {
    const double impulse = total_mass * s.body_force[d] * solver.time();
    const double residual = std::abs(m1[d] - m0[d] - impulse) / std::abs(impulse);
    std::printf("[conservation] momentum %c: relative deviation from body-force impulse %.1e\n", "xy"[d], residual);
    EXPECT_LT(residual, 1e-10);
  }
  // Mass is carried by particles of fixed mass: after all the reordering,
  // every particle created is still there exactly once.
  auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.particles().id);
  std::vector<int> seen(solver.particles().n, 0);
  for (int i = 0; i < solver.particles().n; ++i) ++seen.at(id(i));
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), solver.particles().n);
  EXPECT_GT(solver.rebuilds(), 1);
}

TEST(Conservation, RestStaysAtRest) {
  for (WallModel wall : {WallModel::Dummy, WallModel::Paper}) {
    Scene s = channel(2, 20, wall, KernelType::WendlandC2, 1.3, 1e-6, 0.0);
    s.c = 0.01;
    Solver<2, WendlandC2<2>> solver(s);
    for (int k = 0; k < 300; ++k) solver.step();
    EXPECT_LT(solver.last_step().v_max, 1e-15) << "wall model " << int(wall);
    EXPECT_LT(solver.last_step().density_deviation, 1e-12);
  }
}

// The Eulerian convective terms alone (forces with convection minus forces
// without) on a random velocity and density field: in the volume-weighted
// inner product they produce no kinetic and no acoustic energy,
// sum_i V_i u_i . a_i = 0 and sum_i V_i (rho_i - rho0) drho_i = 0, up to
// round-off. The earlier form, sum_j V_j (u_i . grad W_ij) (u_i - u_j), gave
// 4.5e-2 and -1.7e-2 of the scales here and ran away at Re ~ 100.
TEST(Conservation, EulerianConvectionIsSkew) {
  Scene s = periodic_fluid();
  s.particles = ParticleMotion::Fixed;
  s.initial = InitialField::Rest;
  s.body_force = {0, 0, 0};
  Scene with = s;
  with.particles = ParticleMotion::Eulerian;
  Solver<2, WendlandC2<2>> plain(s), eulerian(with);
  const auto& p = plain.particles();
  auto v = Kokkos::create_mirror(p.v);
  auto rho = Kokkos::create_mirror(p.rho);
  auto pressure = Kokkos::create_mirror(p.p);
  const TaitEOS eos = plain.model().eos;
  std::srand(7);
  auto uniform = [] { return 2.0 * std::rand() / RAND_MAX - 1.0; };
  for (int i = 0; i < p.n; ++i) {
    v(i, 0) = 0.1 * uniform();
    v(i, 1) = 0.1 * uniform();
    rho(i) = s.rho0 * (1.0 + 1e-3 * uniform());
    pressure(i) = eos.pressure(rho(i));
  }
  auto forces = [&](Solver<2, WendlandC2<2>>& solver) {
    const auto& q = solver.particles();
    set_state(q, v, rho, pressure);
    solver.evaluate_forces();
    return std::make_pair(Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q.a),
                          Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q.drho));
  };
  const auto [a0, drho0] = forces(plain);
  const auto [a1, drho1] = forces(eulerian);
  double kinetic = 0, kinetic_scale = 0, acoustic = 0, acoustic_scale = 0;
  for (int i = 0; i < p.n; ++i) {
    const double volume = plain.model().mass / rho(i);
    for (int d = 0; d < 2; ++d) {
      kinetic += volume * v(i, d) * (a1(i, d) - a0(i, d));
      kinetic_scale += volume * std::abs(v(i, d) * (a1(i, d) - a0(i, d)));
    }
    acoustic += volume * (rho(i) - s.rho0) * (drho1(i) - drho0(i));
    acoustic_scale += volume * std::abs((rho(i) - s.rho0) * (drho1(i) - drho0(i)));
  }
  std::printf("[conservation] Eulerian convection: kinetic-energy production %.1e, acoustic %.1e of their scales\n",
              kinetic / kinetic_scale, acoustic / acoustic_scale);
  EXPECT_LT(std::abs(kinetic / kinetic_scale), 1e-12);
  EXPECT_LT(std::abs(acoustic / acoustic_scale), 1e-12);
}

// A scene without solids carries no solid particles and launches no wall
// kernel; adding one grain brings the wall kernel in, once per force pass.
// The Verlet list holds the stencil's pairs in the stencil's order, so both
// searches give the same sums: bit-identical trajectories across rebuilds.
TEST(NeighborSearch, VerletListAndCellsAgree) {
  const Scene s = rebuilding_channel_2d();
  Scene c = s;
  c.neighbors = NeighborSearch::Cells;
  Solver<2, WendlandC2<2>> verlet(s), cells(c);
  for (int k = 0; k < 300; ++k) {
    verlet.step();
    cells.step();
  }
  std::printf("[neighbours] %ld rebuilds in 300 steps\n", verlet.rebuilds());
  ASSERT_GT(verlet.rebuilds(), 3);
  expect_same_state(verlet, cells);
}

TEST(LeaveOut, GrainFreeSceneLaunchesNoWallKernel) {
  Scene s = periodic_fluid();
  Solver<2, WendlandC2<2>> free(s);
  for (int k = 0; k < 10; ++k) free.step();
  EXPECT_EQ(free.solid_count(), 0);
  EXPECT_EQ(free.wall_kernel_launches(), 0);
  SolidSpec grain;
  grain.diameter = 4 * s.dx;
  grain.centre = {0.5 * s.box[0], 0.5 * s.box[1], 0};
  s.solids = {grain};
  Solver<2, WendlandC2<2>> with_grain(s);
  for (int k = 0; k < 10; ++k) with_grain.step();
  EXPECT_GT(with_grain.solid_count(), 0);
  EXPECT_EQ(with_grain.wall_kernel_launches(), 11);  // the initial evaluation and one per step
}

#if defined(KOKKOS_ENABLE_SERIAL) && defined(KOKKOS_ENABLE_OPENMP)
namespace poresph {
template class Solver<2, WendlandC2<2>, Kokkos::Serial>;
template class Solver<2, WendlandC2<2>, Kokkos::OpenMP>;
}  // namespace poresph

TEST(Backends, SerialAndOpenMPAgree) {
  const Scene s = channel(2, 20, WallModel::Dummy, KernelType::WendlandC2, 1.3, 1e-6, 8e-3);
  Solver<2, WendlandC2<2>, Kokkos::Serial> serial(s);
  Solver<2, WendlandC2<2>, Kokkos::OpenMP> openmp(s);
  for (int k = 0; k < 400; ++k) {
    serial.step();
    openmp.step();
  }
  auto vs = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), serial.particles().v);
  auto vo = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), openmp.particles().v);
  auto is = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), serial.particles().id);
  auto io = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), openmp.particles().id);
  double diff = 0.0;
  for (int i = 0; i < serial.particles().n; ++i) {
    ASSERT_EQ(is(i), io(i)) << "particle order differs";
    for (int d = 0; d < 2; ++d) diff = std::max(diff, std::abs(vs(i, d) - vo(i, d)));
  }
  const double rel = diff / serial.last_step().v_max;
  std::printf("[backends] Serial vs OpenMP after 400 steps: max |dv| / v_max = %.1e\n", rel);
  EXPECT_LT(rel, 1e-10);
  EXPECT_DOUBLE_EQ(serial.time(), openmp.time());
}
#endif
