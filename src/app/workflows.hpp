#pragma once
// Multi-run workflows: the Darcy fit over body forces, and the resolution
// study of error against run time.
#include <array>
#include <string>
#include <vector>

#include "app/run.hpp"

namespace poresph {

// Runs `scene` at each body-force magnitude (along its own forcing direction),
// fits U_s = s F through the origin and reports k = mu s / rho0. Returns the exit status.
int darcy_fit(const Scene& scene, const std::vector<double>& forces, const RunOptions& options);

// The j-th lattice shift of a resolution study [spacings]: 0 for j = 0,
// then points of the R_d low-discrepancy sequence in [0, 1)^dim.
std::array<double, 3> lattice_shift_sample(int dim, int j);

// Runs `scene` at each resolution (particles per grain diameter) with each
// solver and tabulates particles, force evaluations (a marching step is one),
// wall time, k and its error against the reference. With shifts > 1 each
// resolution runs at that many lattice shifts (lattice_shift_sample, added
// to the scene's resolution.lattice_shift) and reports their mean k, its
// standard error and the spread (convergence_shifts.csv).
int resolution_study(const Scene& scene, const std::vector<int>& per_diameter, const std::vector<SolverKind>& solvers,
                     int shifts, const RunOptions& options);

// The D x D permeability tensor: the scene's body-force magnitude along each
// axis j, the D forcings solved side by side (run_forcings), k_ij = mu U_s,i
// / (rho0 F) from forcing j. Prints it in m^2, darcy and millidarcy with its
// symmetric part, principal values and directions and asymmetry, and writes
// tensor.json. An axis along which no fluid path percolates gets a zero
// column.
int permeability_tensor(const Scene& scene, const RunOptions& options);

}  // namespace poresph
