// Grain geometry on the lattice: the volume-matched grain takes whole shells
// of equal distance (so it keeps the lattice's symmetry) and matches the
// grain's volume to within half a shell.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "geometry/pore_grid.hpp"

using namespace poresph;

namespace {

template <int D>
void grain_volume(int per_diameter, double fraction) {
  Scene s;
  s.dim = D;
  s.wall_surface = WallSurface::Lattice;  // exact walls take every point inside
  const double diameter = 1.0;
  s.dx = diameter / per_diameter;
  const double side =
      D == 3 ? diameter * std::cbrt(M_PI / (6 * fraction)) : diameter * std::sqrt(M_PI / (4 * fraction));
  for (int d = 0; d < D; ++d) s.box[d] = std::round(side / s.dx) * s.dx;
  SolidSpec g;
  g.diameter = diameter;
  for (int d = 0; d < D; ++d) g.centre[d] = 0.5 * s.box[d];
  s.solids = {g};
  const double volume = (D == 3 ? M_PI / 6 : M_PI / 4) * std::pow(diameter, D) / std::pow(s.dx, D);
  const Geometry geo = build_geometry(s, 2.6 * s.dx);
  const long grain_points = geo.report.solid;
  std::printf("[grain %dD, D/dx = %d] volume %.1f spacings^%d, %ld grain points\n", D, per_diameter, volume, D,
              grain_points);
  // Within half a shell: shells near the surface hold up to 16 points in 2D
  // (two 8-point orbits at one distance, 5^2 + 5^2 = 7^2 + 1^2) and 96 in 3D.
  EXPECT_LE(std::abs(grain_points - volume), D == 2 ? 8 : 48);
  // Mirror symmetry through the centre in every direction.
  std::set<std::array<long, D>> solid;
  for (long i = 0; i < geo.grid.size(); ++i)
    if (geo.grid.point[i] != GridPoint::Fluid) {
      std::array<long, D> idx;
      long rest = i;  // x fastest
      for (int d = 0; d < D; ++d) {
        idx[d] = std::lround(2 * ((rest % geo.grid.n[d] + 0.5) * s.dx - g.centre[d]) / s.dx);
        rest /= geo.grid.n[d];
      }
      solid.insert(idx);
    }
  for (auto idx : solid)
    for (int d = 0; d < D; ++d) {
      auto mirror = idx;
      mirror[d] = -mirror[d];
      EXPECT_TRUE(solid.count(mirror)) << "grain not symmetric";
    }
}

}  // namespace

TEST(Geometry, GrainVolumeMatched2D) {
  for (int n : {8, 12, 16, 24}) grain_volume<2>(n, 0.064);
}
TEST(Geometry, GrainVolumeMatched3D) {
  for (int n : {8, 12, 16}) grain_volume<3>(n, 0.1);
}
