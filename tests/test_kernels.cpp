// Kernel consistency on the particle lattice: sum_b W_ab V_b = 1 and
// sum_b grad W_ab V_b = 0, for each kernel in 2D and 3D at the default h/dx.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "physics/smoothing_kernels.hpp"

using namespace poresph;

namespace {

template <int D, class Kernel>
void lattice_sums(const char* name, double h_over_dx, double tolerance) {
  const double dx = 1.0, h = h_over_dx * dx;
  const Kernel kernel(h);
  const int reach = static_cast<int>(std::ceil(Kernel::support_ratio * h_over_dx)) + 1;
  double sum_w = 0.0, sum_grad[3] = {0, 0, 0}, moment = 0.0;
  int idx[3] = {-reach, -reach, -reach};
  while (idx[D - 1] <= reach) {
    double r[3] = {0, 0, 0}, r2 = 0.0;
    for (int d = 0; d < D; ++d) r[d] = idx[d] * dx, r2 += r[d] * r[d];
    sum_w += kernel.value(std::sqrt(r2));
    if (r2 > 0) {
      const double f = kernel.grad_factor(std::sqrt(r2));
      for (int d = 0; d < D; ++d) sum_grad[d] += r[d] * f;
      moment += r[0] * r[0] * f;  // sum x grad_x W V = -1 in the continuum
    }
    for (int d = 0; d < D; ++d) {
      if (++idx[d] <= reach || d == D - 1) break;
      idx[d] = -reach;
    }
  }
  std::printf("[kernel %s %dD h/dx=%.2f] sum W V - 1 = %+.2e, |sum grad W V| = %.1e, sum x dW/dx V + 1 = %+.2e\n", name,
              D, h_over_dx, sum_w - 1.0,
              std::sqrt(sum_grad[0] * sum_grad[0] + sum_grad[1] * sum_grad[1] + sum_grad[2] * sum_grad[2]),
              moment + 1.0);
  EXPECT_NEAR(sum_w, 1.0, tolerance);
  EXPECT_NEAR(moment, -1.0, tolerance);
  for (int d = 0; d < D; ++d) EXPECT_NEAR(sum_grad[d], 0.0, 1e-12);
}

}  // namespace

// At the default h/dx the lattice sums carry a quadrature error (measured:
// cubic 1.1 %, Wendland C2 2.6 %, quintic 0.1 % in the first moment); the
// viscous constant is calibrated on the lattice for that reason. The fine
// lattice below proves the normalisations themselves.
TEST(Kernels, CubicSpline2D) { lattice_sums<2, CubicSpline<2>>("cubic", 1.3, 0.02); }
TEST(Kernels, CubicSpline3D) { lattice_sums<3, CubicSpline<3>>("cubic", 1.3, 0.02); }
TEST(Kernels, WendlandC22D) { lattice_sums<2, WendlandC2<2>>("wendland", 1.3, 0.03); }
TEST(Kernels, WendlandC23D) { lattice_sums<3, WendlandC2<3>>("wendland", 1.3, 0.03); }
TEST(Kernels, Quintic2D) { lattice_sums<2, Quintic<2>>("quintic", 1.0, 0.02); }
TEST(Kernels, Quintic3D) { lattice_sums<3, Quintic<3>>("quintic", 1.0, 0.02); }
// Continuum normalisation, checked by a fine lattice (h = 4 dx).
TEST(Kernels, NormalisationFine3D) {
  lattice_sums<3, CubicSpline<3>>("cubic", 4.0, 2e-4);
  lattice_sums<3, WendlandC2<3>>("wendland", 4.0, 2e-4);
  lattice_sums<3, Quintic<3>>("quintic", 4.0, 2e-4);
}
TEST(Kernels, NormalisationFine2D) {
  lattice_sums<2, CubicSpline<2>>("cubic", 4.0, 2e-4);
  lattice_sums<2, WendlandC2<2>>("wendland", 4.0, 2e-4);
  lattice_sums<2, Quintic<2>>("quintic", 4.0, 2e-4);
}
