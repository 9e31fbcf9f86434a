// The stability guards on states a lattice never produces: a fluid particle
// placed inside a grain stops the run with a diagnosis naming it.
#include <gtest/gtest.h>

#include <string>

#include "flows.hpp"
#include "solver/solver_impl.hpp"

using namespace poresph;

TEST(Guards, FluidParticleInsideGrainStopsWithDiagnosis) {
  Scene s = poresph::testing::fixed_grain_2d();
  s.particles = ParticleMotion::Moving;  // the guard watches moving particles only
  s.guard_interval = 1;
  Solver<2, WendlandC2<2>> solver(s);
  solver.step();  // a clean state passes the guard

  // Move one fluid particle to 0.1 mm from the grain centre.
  const auto p = solver.particles();
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.x);
  auto type = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.type);
  auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.id);
  int moved = -1;
  for (int i = 0; i < p.n && moved < 0; ++i)
    if (type(i) == Fluid) moved = i;
  ASSERT_GE(moved, 0);
  x(moved, 0) = 0.0071;
  x(moved, 1) = 0.007;
  Kokkos::deep_copy(p.x, x);
  try {
    solver.step();
    FAIL() << "a fluid particle inside the grain went unnoticed";
  } catch (const InstabilityError& e) {
    const std::string what = e.what();
    std::printf("[guard] %s\n", what.c_str());
    EXPECT_NE(what.find("1 fluid particle(s) inside a solid"), std::string::npos);
    EXPECT_NE(what.find("particle " + std::to_string(id(moved)) + " (fluid) at (0.0071, 0.007) m"), std::string::npos);
    EXPECT_NE(what.find("nearest solid #0 at signed distance -0.0019"), std::string::npos);
  }
}
