// The competitor: Palabos (Debian libplb-dev 1.5), D3Q19 BGK with Guo forcing,
// halfway bounce-back on a staircase sphere, a fully periodic simple cubic
// cell, tau = 1. Prints one line per 200 iterations: wall time [s] and
// k / D^2 (lattice units, k = nu U_s / F with U_s the cell-averaged velocity).
//   usage: sc_array N FRACTION   (N lattice nodes per sphere diameter)
// Built only by perf/palabos_compare.sh, where Palabos is installed.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

// palabos3D.hh without the multi-grid, off-lattice and particle templates,
// which do not compile with g++ 12 (and this case needs none of them), in
// palabos3D.hh's order, which they depend on.
// clang-format off
#include "palabos3D.h"
#include <parallelism/headers3D.hh>
#include <latticeBoltzmann/headers3D.hh>
#include <core/headers3D.hh>
#include <basicDynamics/headers3D.hh>
#include <boundaryCondition/headers3D.hh>
#include <complexDynamics/headers3D.hh>
#include <io/headers3D.hh>
#include <atomicBlock/headers3D.hh>
#include <multiBlock/headers3D.hh>
#include <algorithm/headers3D.hh>
#include <dataProcessors/headers3D.hh>
#include <coProcessors/headers3D.hh>
// clang-format on

using namespace plb;
using T = double;
#define DESCRIPTOR descriptors::ForcedD3Q19Descriptor

// Lattice nodes inside the sphere of diameter N centred in the cell.
class InsideSphere : public DomainFunctional3D {
 public:
  InsideSphere(T centre, T radius) : c_(centre), r2_(radius * radius) {}
  bool operator()(plint x, plint y, plint z) const override {
    return (x - c_) * (x - c_) + (y - c_) * (y - c_) + (z - c_) * (z - c_) < r2_;
  }
  InsideSphere* clone() const override { return new InsideSphere(*this); }

 private:
  T c_, r2_;
};

int main(int argc, char* argv[]) {
  plbInit(&argc, &argv);
  if (argc != 3) {
    pcout << "usage: sc_array N FRACTION\n";
    return 2;
  }
  const plint n = std::atol(argv[1]);
  const T fraction = std::atof(argv[2]);
  const plint side = static_cast<plint>(std::lround(n * std::cbrt(M_PI / (6 * fraction))));
  const T tau = 1.0, nu = (tau - 0.5) / 3.0, force = 1e-6;
  const auto start = std::chrono::steady_clock::now();
  MultiBlockLattice3D<T, DESCRIPTOR> lattice(side, side, side,
                                             new GuoExternalForceBGKdynamics<T, DESCRIPTOR>(1.0 / tau));
  lattice.periodicity().toggleAll(true);
  defineDynamics(lattice, lattice.getBoundingBox(), new InsideSphere(0.5 * (side - 1), 0.5 * n),
                 new BounceBack<T, DESCRIPTOR>(1.0));
  setExternalVector(lattice, lattice.getBoundingBox(), DESCRIPTOR<T>::ExternalField::forceBeginsAt,
                    Array<T, 3>(0.0, 0.0, force));
  initializeAtEquilibrium(lattice, lattice.getBoundingBox(), 1.0, Array<T, 3>(0.0, 0.0, 0.0));
  lattice.initialize();
  pcout << "side " << side << " nodes, solid fraction of the sphere " << fraction << "\n";
  T previous = 0.0;
  for (plint it = 1; it <= 2000000; ++it) {
    lattice.collideAndStream();
    if (it % 200 != 0) continue;
    // Bounce-back nodes report zero velocity: the box average is U_s.
    const T u = computeAverage(*computeVelocityComponent(lattice, lattice.getBoundingBox(), 2));
    const T k_over_d2 = nu * u / force / (n * n);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    pcout << "iteration " << it << " wall " << wall << " k_over_D2 " << k_over_d2 << "\n";
    if (std::abs(u - previous) < 1e-9 * std::abs(u)) break;
    previous = u;
  }
  return 0;
}
