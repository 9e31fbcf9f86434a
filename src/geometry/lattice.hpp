#pragma once
// The particles of a pore grid: fluid points and the solid points within
// the kernel support of the fluid, on the lattice (i + 1/2) dx; a solid
// particle moves with the prescribed velocity of a slab it lies in.
#include <vector>

#include "core/particles.hpp"
#include "geometry/pore_grid.hpp"

namespace poresph {

template <int D>
struct Lattice {
  std::vector<Vec<D>> x;
  std::vector<Vec<D>> velocity;
  std::vector<std::uint8_t> type;
  int fluid = 0, solid = 0;
};

// The position of grid point k [m].
template <int D>
Vec<D> lattice_position(const PoreGrid& grid, long k) {
  Vec<D> x;
  for (int d = 0; d < D; ++d) {
    x[d] = (static_cast<double>(k % grid.n[d]) + 0.5) * grid.dx;
    k /= grid.n[d];
  }
  return x;
}

// The prescribed velocity of solid at x: a moving slab's, else 0 [m/s].
template <int D>
Vec<D> solid_velocity(const Scene& scene, const Vec<D>& x) {
  Vec<D> v = Vec<D>::zero();
  for (const auto& s : scene.solids)
    if (s.kind == SolidSpec::Slab && (s.velocity[0] != 0 || s.velocity[1] != 0 || s.velocity[2] != 0) &&
        s.lo < x[s.axis] && x[s.axis] < s.hi)
      for (int d = 0; d < D; ++d) v[d] = s.velocity[d];
  return v;
}

template <int D>
Lattice<D> lattice_particles(const PoreGrid& grid, const Scene& scene) {
  Lattice<D> lat;
  for (long k = 0; k < grid.size(); ++k) {
    if (grid.point[k] == GridPoint::Buried) continue;
    const Vec<D> x = lattice_position<D>(grid, k);
    const bool solid = grid.point[k] == GridPoint::Solid;
    lat.x.push_back(x);
    lat.velocity.push_back(solid ? solid_velocity<D>(scene, x) : Vec<D>::zero());
    lat.type.push_back(solid ? Solid : Fluid);
    (solid ? lat.solid : lat.fluid)++;
  }
  return lat;
}

}  // namespace poresph
