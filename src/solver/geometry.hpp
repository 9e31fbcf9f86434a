#pragma once
// Solid shapes (device side) and the lattice that places fluid and solid
// particles on one grid (host side).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/box.hpp"
#include "core/particles.hpp"
#include "scene/scene.hpp"

namespace poresph {

template <int D>
struct Shape {
  int kind;  // SolidSpec::Kind
  Vec<D> centre;
  double radius;
  int axis;
  double lo, hi;

  // Negative inside the solid, in metres (exact for spheres and slabs).
  KOKKOS_INLINE_FUNCTION double signed_distance(const Vec<D>& x, const PeriodicBox<D>& box) const {
    if (kind == SolidSpec::Sphere) return compat::sqrt(norm2(box.separation(x, centre))) - radius;
    return compat::max(lo - x[axis], x[axis] - hi);
  }
};

template <int D>
Shape<D> make_shape(const SolidSpec& s) {
  Shape<D> shape{};
  shape.kind = s.kind;
  for (int d = 0; d < D; ++d) shape.centre[d] = s.centre[d];
  shape.radius = 0.5 * s.diameter;
  shape.axis = s.axis;
  shape.lo = s.lo;
  shape.hi = s.hi;
  return shape;
}

template <int D>
PeriodicBox<D> make_box(const Scene& scene) {
  PeriodicBox<D> box;
  for (int d = 0; d < D; ++d) box.length[d] = scene.box[d];
  return box;
}

// Particles on the lattice (i + 1/2) dx: inside a solid they are solid
// particles moving with its prescribed velocity, elsewhere fluid at rest.
template <int D>
struct Lattice {
  std::vector<Vec<D>> x;
  std::vector<Vec<D>> velocity;
  std::vector<std::uint8_t> type;
  int fluid = 0, solid = 0;
};

template <int D>
std::array<int, D> lattice_counts(const Scene& scene) {
  std::array<int, D> n{};
  for (int d = 0; d < D; ++d) {
    const double cells = scene.box[d] / scene.dx;
    n[d] = static_cast<int>(std::lround(cells));
    if (n[d] < 1 || std::abs(cells - n[d]) > 1e-6 * cells)
      throw std::invalid_argument("box side " + std::to_string(scene.box[d]) +
                                  " m is not a whole number of particle spacings dx = " + std::to_string(scene.dx) +
                                  " m");
  }
  return n;
}

template <int D>
Vec<D> lattice_point(long k, const std::array<int, D>& n, double dx) {
  Vec<D> x;
  for (int d = 0; d < D; ++d) {
    x[d] = (static_cast<double>(k % n[d]) + 0.5) * dx;
    k /= n[d];
  }
  return x;
}

// The radius whose lattice points (strictly inside) best match the volume of
// the sphere: the shells of equal distance are taken whole, so the grain keeps
// the lattice's symmetry.
template <int D>
double volume_matched_radius(const Shape<D>& sphere, const PeriodicBox<D>& box, const std::array<int, D>& n, double dx,
                             long total) {
  std::vector<double> d2;
  const double reach2 = (sphere.radius + 2 * dx) * (sphere.radius + 2 * dx);
  for (long k = 0; k < total; ++k) {
    const double r2 = norm2(box.separation(lattice_point<D>(k, n, dx), sphere.centre));
    if (r2 < reach2) d2.push_back(r2);
  }
  std::sort(d2.begin(), d2.end());
  const double target =
      (D == 3 ? 4.0 / 3.0 * compat::pi * std::pow(sphere.radius, 3) : compat::pi * sphere.radius * sphere.radius) /
      std::pow(dx, D);
  double best_cut = 0.0, best_miss = target;
  for (std::size_t i = 0; i < d2.size(); ++i) {
    const bool shell_end = i + 1 == d2.size() || d2[i + 1] > d2[i] * (1 + 1e-9) + 1e-30;
    if (!shell_end) continue;
    const double miss = std::abs(double(i + 1) - target);
    if (miss < best_miss) {
      best_miss = miss;
      best_cut = i + 1 < d2.size() ? 0.5 * (std::sqrt(d2[i]) + std::sqrt(d2[i + 1])) : std::sqrt(d2[i]) + dx;
    }
  }
  return best_cut;
}

template <int D>
Lattice<D> build_lattice(const Scene& scene) {
  const auto n = lattice_counts<D>(scene);
  const auto box = make_box<D>(scene);
  long total = 1;
  for (int d = 0; d < D; ++d) total *= n[d];
  std::vector<Shape<D>> shapes;
  for (const auto& s : scene.solids) {
    shapes.push_back(make_shape<D>(s));
    if (s.kind == SolidSpec::Sphere && scene.matched_grain_volume)
      shapes.back().radius = volume_matched_radius<D>(shapes.back(), box, n, scene.dx, total);
  }
  Lattice<D> lat;
  lat.x.reserve(total);
  for (long k = 0; k < total; ++k) {
    const Vec<D> x = lattice_point<D>(k, n, scene.dx);
    int inside = -1;
    for (std::size_t s = 0; s < shapes.size() && inside < 0; ++s)
      if (shapes[s].signed_distance(x, box) < 0.0) inside = static_cast<int>(s);
    Vec<D> v = Vec<D>::zero();
    if (inside >= 0)
      for (int d = 0; d < D; ++d) v[d] = scene.solids[inside].velocity[d];
    lat.x.push_back(x);
    lat.velocity.push_back(v);
    lat.type.push_back(inside >= 0 ? Solid : Fluid);
    (inside >= 0 ? lat.solid : lat.fluid)++;
  }
  return lat;
}

}  // namespace poresph
