#pragma once
// What the steady solver (solver/steady_solver.hpp) measures of one iterate:
// a plain record, for the reports that need no Kokkos.

namespace poresph {

struct SteadyIteration {
  long iteration = 0;
  long evaluations = 0;              // force evaluations so far
  double relative_residual = 0.0;    // rms |R(x_k)| over the fluid / |body force|
  double momentum_residual = 0.0;    // rms |a| / |body force|
  double continuity_residual = 0.0;  // rms c' |drho| / rho0 / |body force| = rms c' |div v| / |body force|
  double superficial = 0.0;          // U_s of x_k along the forcing [m/s]
  double error_estimate = 0.0;       // estimated |U_s(x_k) - U_s(exact)| [m/s]
  bool finite = true;
};

}  // namespace poresph
