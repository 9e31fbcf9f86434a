#pragma once
// Every reduction over the particles, on the device: flow measurements and
// the extremes of the fluid's state (one place for an MPI build's allreduce).
#include <array>
#include <cmath>

#include "core/particles.hpp"

namespace poresph {

struct FlowStats {
  double kinetic_energy = 0.0;                 // sum 1/2 m |v|^2 [J] (2D: per metre of depth, J/m)
  std::array<double, 3> mean{0, 0, 0};         // interstitial mean velocity over fluid particles [m/s]
  std::array<double, 3> superficial{0, 0, 0};  // Darcy velocity (1/V_cell) sum (m/rho) v [m/s]
  double fluid_volume = 0.0;                   // sum m / rho [m^3] (2D: m^2)
  double mean_speed = 0.0;                     // mean |v| over fluid particles [m/s]
};

// Over the fluid of the particles p, in the flow field u (the particles' own
// by default).
template <int D, class ExecSpace, class Mem>
FlowStats measure_flow(const ExecSpace& space, const Particles<D, Mem>& p, const FlowField<D, Mem>& u, double mass,
                       double cell_volume) {
  double ke = 0.0, vol = 0.0, speed = 0.0;
  double sum_v[3] = {0, 0, 0}, sum_q[3] = {0, 0, 0};
  int count = 0;
  Kokkos::parallel_reduce(
      "poresph::flow_stats", Kokkos::RangePolicy<ExecSpace>(space, 0, p.n),
      KOKKOS_LAMBDA(const int i, double& e, double& vf, double& v0, double& v1, double& v2, double& q0, double& q1,
                    double& q2, double& sp, int& nf) {
        if (p.type(i) != Fluid) return;
        const Vec<D> v = load<D>(u.v, i);
        const double volume = mass / u.rho(i);
        e += 0.5 * mass * norm2(v);
        sp += compat::sqrt(norm2(v));
        vf += volume;
        v0 += v[0], q0 += volume * v[0];
        v1 += v[1], q1 += volume * v[1];
        if (D == 3) v2 += v[D - 1], q2 += volume * v[D - 1];
        ++nf;
      },
      ke, vol, sum_v[0], sum_v[1], sum_v[2], sum_q[0], sum_q[1], sum_q[2], speed, count);
  FlowStats s;
  s.kinetic_energy = ke;
  s.fluid_volume = vol;
  s.mean_speed = count ? speed / count : 0.0;
  for (int d = 0; d < D; ++d) {
    s.mean[d] = count ? sum_v[d] / count : 0.0;
    s.superficial[d] = sum_q[d] / cell_volume;
  }
  return s;
}

template <int D, class ExecSpace, class Mem>
FlowStats measure_flow(const ExecSpace& space, const Particles<D, Mem>& p, double mass, double cell_volume) {
  return measure_flow<D>(space, p, p, mass, cell_volume);
}

// Mean over the fluid particles of a per-particle value, e.g. FlowField::drho.
template <int D, class ExecSpace, class Mem, class Values>
double fluid_mean(const ExecSpace& space, const Particles<D, Mem>& p, const Values& values) {
  double sum = 0.0;
  int count = 0;
  Kokkos::parallel_reduce(
      "poresph::fluid_mean", Kokkos::RangePolicy<ExecSpace>(space, 0, p.n),
      KOKKOS_LAMBDA(const int i, double& s, int& n) {
        if (p.type(i) != Fluid) return;
        s += values(i), ++n;
      },
      sum, count);
  return count ? sum / count : 0.0;
}

// Mean velocity component `axis` of the fluid particles in the slab
// |x_axis - position| < thickness / 2 (minimum image): the paper's plane average.
template <int D, class ExecSpace, class Mem>
double plane_velocity(const ExecSpace& space, const Particles<D, Mem>& p, double box_length, int axis, double position,
                      double thickness) {
  double sum = 0.0;
  int count = 0;
  Kokkos::parallel_reduce(
      "poresph::plane_velocity", Kokkos::RangePolicy<ExecSpace>(space, 0, p.n),
      KOKKOS_LAMBDA(const int i, double& s, int& n) {
        if (p.type(i) != Fluid) return;
        double d = p.x(i, axis) - position;
        d -= box_length * compat::floor(d / box_length + 0.5);
        if (compat::fabs(d) < 0.5 * thickness) s += p.v(i, axis), ++n;
      },
      sum, count);
  return count ? sum / count : 0.0;
}

// max |v| [m/s] and max |rho / rho0 - 1| over the fluid.
struct FluidExtremes {
  double max_speed = 0.0;
  double max_density_deviation = 0.0;
};
template <int D, class ExecSpace, class Mem>
FluidExtremes fluid_extremes(const ExecSpace& space, const Particles<D, Mem>& p, double rho0) {
  const double inv_rho0 = 1.0 / rho0;
  double v2 = 0.0, dev = 0.0;
  Kokkos::parallel_reduce(
      "poresph::fluid_extremes", Kokkos::RangePolicy<ExecSpace>(space, 0, p.n),
      KOKKOS_LAMBDA(const int i, double& m, double& r) {
        if (p.type(i) != Fluid) return;
        m = compat::max(m, norm2(load<D>(p.v, i)));
        r = compat::max(r, compat::fabs(p.rho(i) * inv_rho0 - 1.0));
      },
      Kokkos::Max<double>(v2), Kokkos::Max<double>(dev));
  return {std::sqrt(v2), dev};
}

}  // namespace poresph
