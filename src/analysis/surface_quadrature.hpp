#pragma once
// The superficial velocity U_s = (1/V) int_fluid u dV over the true fluid
// region of exact walls (numerics.wall_surface = "exact", particles on the
// lattice), instead of the particles' midpoint sum (1/V) sum_i V_i u_i, and
// (1/V) int_fluid |u| dV by the same rule:
//  - a lattice cell the true surface cuts contributes the integral over its
//    fluid part of the profile that vanishes at the wall and is quadratic in
//    the distance d to it, u = v_wall + a d + b d^2, through a reference
//    point at depth d_r: the cell's own fluid particle where d_r >= a
//    quarter spacing, else the fluid points of its 3^D stencil nearest the
//    surface at that depth; b is half the reference's second derivative
//    along the surface normal (central differences on its 3^D stencil, the
//    solid points holding the wall's continued profile), a follows from
//    u_r. The part is sampled at 8^D sub-points with the owner shape's
//    signed distance;
//  - a whole fluid cell contributes dx^D (u_i + dx^2 / 24 lap u_i), the
//    midpoint rule with its Euler-Maclaurin term (the 2D + 1 point finite
//    difference Laplacian, the solid points holding the wall's continued
//    profile).
// The midpoint sum's error is O(dx^2) with a coefficient that changes with
// where the surface cuts the lattice (up to 1.7 % at 8 spacings across a
// channel), and a linear cut-cell profile's is up to 4 % at 3 spacings;
// this rule integrates a plane Poiseuille profile to 0.14 % at 3 spacings
// across, at any offset (test SurfaceQuadrature, docs/walls.md).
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

struct TrueRegionFlow {
  std::array<double, 3> superficial{0, 0, 0};  // U_s = (1/V) int u dV [m/s]
  double speed = 0.0;                          // (1/V) int |u| dV [m/s]
};

template <int D>
TrueRegionFlow true_region_flow(const Scene& scene, const LatticeVelocities& L) {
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
  auto stencil_point = [&](std::array<int, 3> c, int o) {  // the o-th point of c's 3^D stencil
    for (int d = 0; d < D; ++d, o /= 3) c[d] += o % 3 - 1;
    return c;
  };
  constexpr int sub = 8;                    // sub-points per axis of a cut cell
  constexpr double reference_depth = 0.25;  // [spacings] the least depth of a cut cell's reference point
  int subs = 1;
  for (int d = 0; d < D; ++d) subs *= sub;
  const double half_diagonal = 0.5 * dx * std::sqrt(double(D));
  auto speed = [&](long k) {
    return std::sqrt(L.v[3 * k] * L.v[3 * k] + L.v[3 * k + 1] * L.v[3 * k + 1] + L.v[3 * k + 2] * L.v[3 * k + 2]);
  };
  TrueRegionFlow total;
  std::vector<double> fluid_d;  // a cut cell's fluid sub-points' distances to the surface
  for (long k = 0; k < points; ++k) {
    const std::array<int, 3> c = coords(k);
    const Vec<D> x = position(c);
    // The surface nearest the point among the owners of its stencil's solids.
    int shape = -1;
    double s = 0.0;
    for (int o = 0; o < stencil; ++o) {
      const int owner = L.owner[index(stencil_point(c, o))];
      if (owner < 0) continue;
      const double sd = shapes[owner].signed_distance(x, box);
      if (shape < 0 || std::abs(sd) < std::abs(s)) shape = owner, s = sd;
    }
    // The cell's fluid sub-points: their count and distances to the surface.
    int fluid_subs = subs;
    fluid_d.clear();
    if (shape >= 0 && std::abs(s) < half_diagonal) {
      fluid_subs = 0;
      for (int q = 0; q < subs; ++q) {
        Vec<D> y = x;
        for (int d = 0, code = q; d < D; ++d, code /= sub) y[d] += ((code % sub) + 0.5) / sub * dx - 0.5 * dx;
        const double dy = shapes[shape].signed_distance(y, box);
        if (dy > 0) fluid_d.push_back(dy), ++fluid_subs;
      }
    } else if (shape >= 0 && s <= -half_diagonal) {
      fluid_subs = 0;
    }
    if (L.fluid[k] && fluid_subs == subs) {
      // A whole fluid cell: midpoint and Euler-Maclaurin terms (of u and of |u|).
      double lap_speed = 0.0;
      for (int d = 0; d < D; ++d) {
        std::array<int, 3> lo = c, hi = c;
        --lo[d], ++hi[d];
        const long l = index(lo), h = index(hi);
        for (int a = 0; a < D; ++a) {
          const double lap = L.v[3 * l + a] + L.v[3 * h + a] - 2 * L.v[3 * k + a];
          total.superficial[a] += cell * lap / 24.0;
        }
        lap_speed += speed(l) + speed(h) - 2 * speed(k);
      }
      for (int a = 0; a < D; ++a) total.superficial[a] += cell * L.v[3 * k + a];
      total.speed += cell * (speed(k) + lap_speed / 24.0);
      continue;
    }
    if (fluid_subs == 0 || shape < 0) continue;  // a solid cell the surface does not reach
    // A cut cell: the reference point of its profile, the cell's own
    // fluid particle where it lies at least reference_depth from the
    // surface, else the stencil's fluid points nearest the surface among
    // those that do (their mean where several are equally near, so that the
    // rule keeps the lattice's symmetries), else (a throat too narrow for
    // that) its fluid points nearest the surface. A reference nearer the
    // surface would scale its velocity's error by the cell's fluid depth
    // over its own.
    std::array<double, 3> u_ref{0, 0, 0}, b_ref{0, 0, 0};
    double d_ref = 0.0;
    int refs = 0;
    // Adds to b_ref half the second derivative along the surface normal at
    // lattice point cj (central differences on its 3^D stencil).
    auto add_curvature = [&](const std::array<int, 3>& cj) {
      const Vec<D> n = shapes[shape].normal(position(cj), box);
      const long j = index(cj);
      for (int a = 0; a < D; ++a)
        for (int e = 0; e < D; ++e) {
          double h[3] = {0, 0, 0};
          if (a == e) {
            std::array<int, 3> lo = cj, hi = cj;
            --lo[a], ++hi[a];
            for (int m = 0; m < D; ++m) h[m] = L.v[3 * index(lo) + m] + L.v[3 * index(hi) + m] - 2 * L.v[3 * j + m];
          } else {
            std::array<int, 3> pp = cj, pm = cj, mp = cj, mm = cj;
            ++pp[a], ++pp[e], ++pm[a], --pm[e], --mp[a], ++mp[e], --mm[a], --mm[e];
            for (int m = 0; m < D; ++m)
              h[m] = 0.25 * (L.v[3 * index(pp) + m] - L.v[3 * index(pm) + m] - L.v[3 * index(mp) + m] +
                             L.v[3 * index(mm) + m]);
          }
          for (int m = 0; m < D; ++m) b_ref[m] += 0.5 * n[a] * n[e] * h[m] / (dx * dx);
        }
    };
    auto nearest_fluid = [&](double least) {
      for (int o = 0; o < stencil; ++o) {
        const std::array<int, 3> cj = stencil_point(c, o);
        const long j = index(cj);
        if (!L.fluid[j]) continue;
        const double dj = shapes[shape].signed_distance(position(cj), box);
        if (dj <= 0 || dj < least || (refs > 0 && dj > d_ref + 1e-9 * dx)) continue;
        if (refs == 0 || dj < d_ref - 1e-9 * dx) u_ref = b_ref = {0, 0, 0}, refs = 0, d_ref = dj;
        for (int a = 0; a < D; ++a) u_ref[a] += L.v[3 * j + a];
        add_curvature(cj);
        ++refs;
      }
    };
    if (L.fluid[k] && s >= reference_depth * dx) {
      for (int a = 0; a < D; ++a) u_ref[a] = L.v[3 * k + a];
      add_curvature(c);
      d_ref = s, refs = 1;
    }
    if (refs == 0) nearest_fluid(reference_depth * dx);
    if (refs == 0) nearest_fluid(0.0);
    if (refs == 0) continue;  // no fluid beside it: a cell sealed off
    for (int a = 0; a < D; ++a) u_ref[a] /= refs, b_ref[a] /= refs;
    const SolidSpec& solid = scene.solids[shape];
    // The profile u = v_wall + a d + b d^2 through the reference (a: slope, b: b_ref).
    std::array<double, 3> slope{0, 0, 0};
    for (int a = 0; a < D; ++a) slope[a] = (u_ref[a] - solid.velocity[a] - b_ref[a] * d_ref * d_ref) / d_ref;
    for (double d : fluid_d) {
      double u2 = 0.0;
      for (int a = 0; a < D; ++a) {
        const double u = solid.velocity[a] + slope[a] * d + b_ref[a] * d * d;
        total.superficial[a] += cell / subs * u;
        u2 += u * u;
      }
      total.speed += cell / subs * std::sqrt(u2);
    }
  }
  double volume = 1.0;
  for (int d = 0; d < D; ++d) volume *= box.length[d];
  for (int a = 0; a < D; ++a) total.superficial[a] /= volume;
  total.speed /= volume;
  return total;
}

}  // namespace poresph
