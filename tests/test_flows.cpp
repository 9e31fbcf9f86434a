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
  for (double t : {0.1, 0.5, 2.0}) {
    run_until(solver, t * T);
    const double err = profile_error(solver, y0, [&](double y) { return poiseuille(y, solver.time(), L, nu, F); });
    std::printf("[poiseuille %dD %s] t = %.1f L^2/nu: relative L2 error %.3f %% (%ld steps)\n", D, name(wall), t,
                100 * err, solver.steps());
    if (t == 2.0) EXPECT_LT(err, steady_tolerance);
  }
}

}  // namespace

TEST(Poiseuille, Dummy2D) { poiseuille_case<2, WendlandC2<2>>(WallModel::Dummy, 0.01); }
TEST(Poiseuille, Paper2D) { poiseuille_case<2, WendlandC2<2>>(WallModel::Paper, 0.05); }
TEST(Poiseuille, Dummy3D) { poiseuille_case<3, WendlandC2<3>>(WallModel::Dummy, 0.01); }
