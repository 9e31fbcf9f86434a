#pragma once
// Velocity and pressure on the particle lattice's points (i + 1/2) dx, for
// ParaView's slices and streamlines and for voxel-image users. With fixed
// particles each fluid point holds its own particle's values. With moving
// particles they are the Shepard-normalised SPH interpolant over the fluid,
//   f(x) = sum_j V_j f_j W(|x - x_j|) / sum_j V_j W(|x - x_j|),  V_j = m / rho_j,
// which reproduces a constant field exactly. Solid points carry the solid's
// velocity and no pressure (NaN); fluid points no fluid particle reaches, NaN.
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "analysis/grid_fields.hpp"
#include "core/particles.hpp"
#include "geometry/lattice.hpp"
#include "geometry/pore_grid.hpp"

namespace poresph {

template <int D, class SolverT>
GridFields sample_grid_fields(const SolverT& solver, const PoreGrid& grid, const Scene& scene) {
  using Mem = typename SolverT::memory_space;
  using Policy = Kokkos::RangePolicy<std::decay_t<decltype(solver.space())>>;
  const auto& p = solver.particles();
  const long points = grid.size();
  Kokkos::View<double* [4], Mem> sum(Kokkos::view_alloc(solver.space(), "poresph::grid_sums"), points);
  Kokkos::View<double*, Mem> weight(Kokkos::view_alloc(solver.space(), "poresph::grid_weights"), points);
  const Kokkos::Array<int, 3> n{grid.n[0], grid.n[1], grid.n[2]};
  const double dx = grid.dx;
  if (scene.particles != ParticleMotion::Moving) {
    Kokkos::parallel_for(
        "poresph::grid_fields_fixed", Policy(solver.space(), 0, p.n), KOKKOS_LAMBDA(const int i) {
          if (p.type(i) != Fluid) return;
          long k = 0, stride = 1;
          for (int d = 0; d < D; ++d) {
            k += stride * static_cast<long>(compat::floor(p.x(i, d) / dx));
            stride *= n[d];
          }
          for (int d = 0; d < D; ++d) sum(k, d) = p.v(i, d);
          sum(k, 3) = p.p(i);
          weight(k) = 1.0;
        });
  } else {
    const auto kernel = solver.model().kernel;
    const double mass = solver.model().mass, support = solver.support();
    const int reach = static_cast<int>(std::ceil(support / dx));
    const int width = 2 * reach + 2;  // points along an axis that the support of a position can reach
    int offsets = 1;
    for (int d = 0; d < D; ++d) offsets *= width;
    Kokkos::parallel_for(
        "poresph::grid_fields_sph", Policy(solver.space(), 0, p.n), KOKKOS_LAMBDA(const int i) {
          if (p.type(i) != Fluid) return;
          const double volume = mass / p.rho(i);
          for (int o = 0; o < offsets; ++o) {
            long k = 0, stride = 1;
            double r2 = 0.0;
            int code = o;
            for (int d = 0; d < D; ++d) {
              // The point's index along d, unwrapped, and its offset from x.
              const int j = static_cast<int>(compat::floor(p.x(i, d) / dx - 0.5)) - reach + code % width;
              code /= width;
              const double s = (j + 0.5) * dx - p.x(i, d);
              r2 += s * s;
              k += stride * (((j % n[d]) + n[d]) % n[d]);
              stride *= n[d];
            }
            const double r = compat::sqrt(r2);
            if (r >= support) continue;
            const double w = volume * kernel.value(r);
            for (int d = 0; d < D; ++d) Kokkos::atomic_add(&sum(k, d), w * p.v(i, d));
            Kokkos::atomic_add(&sum(k, 3), w * p.p(i));
            Kokkos::atomic_add(&weight(k), w);
          }
        });
  }
  auto s = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sum);
  auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), weight);
  GridFields g;
  g.dimension = D;
  g.n = grid.n;
  g.dx = dx;
  g.velocity.assign(3 * points, 0.0);
  g.pressure.assign(points, std::numeric_limits<double>::quiet_NaN());
  g.fluid.assign(points, 0);
  for (long k = 0; k < points; ++k) {
    if (grid.point[k] != GridPoint::Fluid) {
      const Vec<D> v = solid_velocity<D>(scene, lattice_position<D>(grid, k));
      for (int d = 0; d < D; ++d) g.velocity[3 * k + d] = v[d];
      continue;
    }
    g.fluid[k] = 1;
    if (w(k) <= 0.0) {
      for (int d = 0; d < D; ++d) g.velocity[3 * k + d] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    for (int d = 0; d < D; ++d) g.velocity[3 * k + d] = s(k, d) / w(k);
    g.pressure[k] = s(k, 3) / w(k);
  }
  return g;
}

}  // namespace poresph
