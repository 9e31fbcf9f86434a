#pragma once
// The superficial velocity U_s = (1/V) int_fluid u dV over the true fluid
// region of exact walls (numerics.wall_surface = "exact", particles on the
// lattice), instead of the particles' midpoint sum (1/V) sum_i V_i u_i:
//  - a lattice cell the true surface cuts contributes the integral over its
//    fluid part of the profile that vanishes at the wall and is linear in
//    the distance d to it, u = v_wall + (u_r - v_wall) d / d_r, from the
//    cell's own fluid particle (d_r >= a quarter spacing) or, for a solid
//    point, the nearest fluid point of its 3^D stencil; the part is sampled
//    at 8^D sub-points with the owner shape's signed distance;
//  - a whole fluid cell contributes dx^D (u_i + dx^2 / 24 lap u_i), the
//    midpoint rule with its Euler-Maclaurin term (the 2D + 1 point finite
//    difference Laplacian, the solid points holding the wall's continued
//    profile).
// The midpoint sum's error is O(dx^2) with a coefficient that changes with
// where the surface cuts the lattice (up to 1.7 % at 8 spacings across a
// channel); this one's is smooth in dx (docs/walls.md).
#include <array>
#include <cmath>
#include <vector>

#include "core/particles.hpp"
#include "geometry/shapes.hpp"
#include "scene/scene.hpp"

namespace poresph {

// The particles' final velocities on the lattice, host side: every lattice
// point, solid points that are no particle holding their solid's velocity.
struct LatticeVelocities {
  std::array<int, 3> n{1, 1, 1};
  double dx = 0.0;
  std::vector<double> v;   // 3 per point [m/s]
  std::vector<int> owner;  // the solid a solid particle belongs to; -1: fluid or none
  std::vector<std::uint8_t> fluid;
};

template <int D>
std::array<double, 3> surface_superficial_velocity(const Scene& scene, const LatticeVelocities& L) {
  std::vector<Shape<D>> shapes;
  for (const auto& s : scene.solids) shapes.push_back(make_shape<D>(s));
  PeriodicBox<D> box;
  for (int d = 0; d < D; ++d) box.length[d] = L.n[d] * L.dx;
  long points = 1;
  for (int d = 0; d < D; ++d) points *= L.n[d];
  const double dx = L.dx, cell = std::pow(dx, D);
  auto index = [&](std::array<int, 3> c) {
    long k = 0, stride = 1;
    for (int d = 0; d < D; ++d) {
      k += stride * (((c[d] % L.n[d]) + L.n[d]) % L.n[d]);
      stride *= L.n[d];
    }
    return k;
  };
  auto coords = [&](long k) {
    std::array<int, 3> c{0, 0, 0};
    for (int d = 0; d < D; ++d) c[d] = static_cast<int>(k % L.n[d]), k /= L.n[d];
    return c;
  };
  auto position = [&](const std::array<int, 3>& c) {
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = (c[d] + 0.5) * dx;
    return x;
  };
  int stencil = 1;
  for (int d = 0; d < D; ++d) stencil *= 3;
  constexpr int sub = 8;  // sub-points per axis of a cut cell
  int subs = 1;
  for (int d = 0; d < D; ++d) subs *= sub;
  const double half_diagonal = 0.5 * dx * std::sqrt(double(D));
  std::array<double, 3> total{0, 0, 0};
  for (long k = 0; k < points; ++k) {
    const std::array<int, 3> c = coords(k);
    const Vec<D> x = position(c);
    // The surface nearest the point among the owners of its stencil's solids.
    int shape = -1;
    double s = 0.0;
    for (int o = 0; o < stencil; ++o) {
      std::array<int, 3> cj = c;
      for (int d = 0, code = o; d < D; ++d, code /= 3) cj[d] += code % 3 - 1;
      const int owner = L.owner[index(cj)];
      if (owner < 0) continue;
      const double sd = shapes[owner].signed_distance(x, box);
      if (shape < 0 || std::abs(sd) < std::abs(s)) shape = owner, s = sd;
    }
    // The cell's fluid sub-points: their count and summed distance to the surface.
    int fluid_subs = subs;
    double sum_d = 0.0;
    if (shape >= 0 && std::abs(s) < half_diagonal) {
      fluid_subs = 0;
      for (int q = 0; q < subs; ++q) {
        Vec<D> y = x;
        for (int d = 0, code = q; d < D; ++d, code /= sub) y[d] += ((code % sub) + 0.5) / sub * dx - 0.5 * dx;
        const double dy = shapes[shape].signed_distance(y, box);
        if (dy > 0) sum_d += dy, ++fluid_subs;
      }
    } else if (shape >= 0 && s <= -half_diagonal) {
      fluid_subs = 0;
    }
    if (L.fluid[k] && fluid_subs == subs) {
      // A whole fluid cell: midpoint and Euler-Maclaurin terms.
      for (int a = 0; a < D; ++a) {
        double lap = 0.0;
        for (int d = 0; d < D; ++d) {
          std::array<int, 3> lo = c, hi = c;
          --lo[d], ++hi[d];
          lap += L.v[3 * index(lo) + a] + L.v[3 * index(hi) + a] - 2 * L.v[3 * k + a];
        }
        total[a] += cell * (L.v[3 * k + a] + lap / 24.0);
      }
      continue;
    }
    if (fluid_subs == 0 || shape < 0) continue;  // a solid cell the surface does not reach
    // A cut cell: the reference point of its linear profile.
    long ref = L.fluid[k] ? k : -1;
    double d_ref = L.fluid[k] ? s : 0.0;
    for (int o = 0; ref < 0 && o < stencil; ++o) {
      std::array<int, 3> cj = c;
      for (int d = 0, code = o; d < D; ++d, code /= 3) cj[d] += code % 3 - 1;
      const long j = index(cj);
      if (!L.fluid[j]) continue;
      const double dj = shapes[shape].signed_distance(position(cj), box);
      if (dj > 0 && (ref < 0 || dj < d_ref)) ref = j, d_ref = dj;
    }
    if (ref < 0) continue;  // no fluid beside it: a cell sealed off
    const SolidSpec& solid = scene.solids[shape];
    const double weight = cell / subs * sum_d / d_ref;
    for (int a = 0; a < D; ++a) {
      const double wall = solid.velocity[a];
      total[a] += wall * cell * fluid_subs / subs + weight * (L.v[3 * ref + a] - wall);
    }
  }
  double volume = 1.0;
  for (int d = 0; d < D; ++d) volume *= box.length[d];
  for (int a = 0; a < D; ++a) total[a] /= volume;
  return total;
}

}  // namespace poresph
