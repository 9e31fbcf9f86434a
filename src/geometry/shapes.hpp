#pragma once
// Solid shapes on the device: the signed distance the guard against fluid
// inside solids measures.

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

  // The distance from the surface (positive outside) of the point x_b - r,
  // for a point x_b of this shape and r (in the box's minimum image) within
  // the kernel support: a slab's face is the one on that point's side.
  KOKKOS_INLINE_FUNCTION double distance_of(const Vec<D>& xb, const Vec<D>& r, const PeriodicBox<D>& box) const {
    if (kind == SolidSpec::Sphere) return compat::sqrt(norm2(box.separation(xb, centre) - r)) - radius;
    return r[axis] < 0 ? xb[axis] - r[axis] - hi : lo - xb[axis] + r[axis];
  }

  // The unit normal out of the solid at the surface point nearest x.
  KOKKOS_INLINE_FUNCTION Vec<D> normal(const Vec<D>& x, const PeriodicBox<D>& box) const {
    Vec<D> n = Vec<D>::zero();
    if (kind == SolidSpec::Sphere) {
      n = box.separation(x, centre);
      return (1.0 / compat::sqrt(norm2(n))) * n;
    }
    n[axis] = x[axis] - lo < hi - x[axis] ? -1.0 : 1.0;
    return n;
  }

  // The surface's summed principal curvatures [1/m]: (D - 1) / radius for
  // a sphere (circle), 0 for a slab.
  KOKKOS_INLINE_FUNCTION double curvature() const { return kind == SolidSpec::Sphere ? (D - 1) / radius : 0.0; }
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

}  // namespace poresph
