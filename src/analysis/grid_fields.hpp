#pragma once
// Velocity and pressure on the particle lattice's points (i + 1/2) dx, for
// ParaView's slices and streamlines and for voxel-image users
// (sample_grid_fields in analysis/grid_sampling.hpp).
#include <array>
#include <vector>

namespace poresph {

struct GridFields {
  int dimension = 3;
  std::array<int, 3> n{1, 1, 1};  // points along x, y, z
  double dx = 0.0;                // [m]
  std::vector<double> velocity;   // points x 3, x fastest [m/s]
  std::vector<double> pressure;   // points [Pa]; NaN where solid or unreached
  std::vector<int> fluid;         // points: 1 fluid, 0 solid
};

}  // namespace poresph
