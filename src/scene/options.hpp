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

}  // namespace poresph
