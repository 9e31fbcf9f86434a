// The true-region quadrature of exact walls (analysis/surface_quadrature.hpp)
// on an exact field: plane Poiseuille flow between slabs at any offset to the
// lattice, the solid points holding the profile continued into the walls.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/surface_quadrature.hpp"

using namespace poresph;

namespace {

// U_s over the exact U_s for a channel `width` spacings wide whose lower wall
// sits `offset` spacings above a lattice half-line; lattice points nearer a
// wall than `margin` spacings are solid, as exact walls make them.
double channel_ratio(int width, double offset, double margin) {
  const double dx = 1e-4, G = 2.0;  // u = (G / 2) y (W - y) [m/s]
  const int nx = 3, ny = width + 8;
  const double lo = (4 + offset) * dx, W = width * dx, Ly = ny * dx;
  Scene scene;
  scene.dim = 2;
  scene.box = {nx * dx, Ly, 0.0};
  scene.dx = dx;
  SolidSpec lower, upper;
  lower.kind = upper.kind = SolidSpec::Slab;
  lower.lo = 0.0, lower.hi = lo;
  upper.lo = lo + W, upper.hi = Ly;
  scene.solids = {lower, upper};
  LatticeVelocities L;
  L.n = {nx, ny, 1};
  L.dx = dx;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double y = (j + 0.5) * dx - lo;
      L.v.insert(L.v.end(), {0.5 * G * y * (W - y), 0.0, 0.0});
      const bool fluid = y > margin * dx && W - y > margin * dx;
      L.fluid.push_back(fluid);
      L.owner.push_back(fluid ? -1 : (y < 0.5 * W ? 0 : 1));
    }
  const TrueRegionFlow t = true_region_flow<2>(scene, L);
  return t.superficial[0] / (G * W * W * W / 12.0 / Ly);
}

}  // namespace

TEST(SurfaceQuadrature, ChannelProfileAtAnyOffset) {
  // The cut cells take the profile's curvature along the normal: a parabola
  // is integrated to the sub-points' resolution (1/8 spacing) at 3 spacings
  // across. A linear profile through the reference point was off by up to
  // 4 % there, with a sign that changed with the offset.
  for (double margin : {0.05, 0.25})
    for (int width : {3, 4, 8})
      for (double offset : {0.0, 0.15, 0.25, 0.37, 0.45, 0.5})
        EXPECT_NEAR(channel_ratio(width, offset, margin), 1.0, 2e-3 * 3.0 / width)
            << width << " spacings, offset " << offset << ", margin " << margin;
}
