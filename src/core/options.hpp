#pragma once
// The method choices a scene makes, free of Kokkos so that host-only code
// (the scene parser) can use them.

namespace poresph {

enum class KernelType { CubicSpline, WendlandC2, Quintic };
enum class ViscosityForm { Cleary, Morris };
enum class WallModel { Paper, Dummy };
// The particle loop of the pair kernels: a team per cell, or a range over particles.
enum class Traversal { Team, Range };
// Where the pair kernels find neighbours: a Verlet list, or the cell stencil.
enum class NeighborSearch { Verlet, Cells };
// How a run reaches its answer: marching in time, or (fixed particles) the
// steady state solved directly.
enum class SolverKind { March, Steady };
// Moving particles (Lagrangian, the paper's method); particles fixed on the
// lattice, where only velocity and density evolve (the unsteady Stokes
// equations with artificial compressibility, for Re << 1, the Darcy
// regime); or fixed with the convective terms (u.grad) u and u.grad rho too
// (Eulerian SPH: the Navier-Stokes equations on the lattice, for Re >~ 1).
enum class ParticleMotion { Moving, Fixed, Eulerian };
// The initial fluid velocity: at rest, or the 2D Taylor-Green vortex.
enum class InitialField { Rest, TaylorGreen };
// The marching's steady-state test: an exponential fit extrapolated to
// U_inf, or two consecutive window means.
enum class SteadyMethod { Fit, Plain };

}  // namespace poresph
