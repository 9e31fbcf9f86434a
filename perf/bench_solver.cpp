// Solver benchmarks on a periodic cell with one grain at solid fraction 0.2
// (h = 1.3 dx, Wendland C2, dummy walls with the no-slip where the lattice
// ends, as docs/performance.md measured), about 1e4, 1e5 and 1e6 particles.
// Arguments: particles per side, traversal (0 team, 1 range), reorder (0/1),
// neighbour search (0 Verlet list, 1 cell stencil).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "solver/solver.hpp"

using namespace poresph;

namespace {

Scene bench_scene(int dim, int n, bool range, bool reorder, bool cells, bool grain = true,
                  WallSurface surface = WallSurface::Lattice) {
  Scene s;
  s.dim = dim;
  const double L = 1e-2;
  s.dx = L / n;
  s.box = {L, L, dim == 3 ? L : 0.0};
  if (grain) {
    SolidSpec g;
    g.diameter = dim == 3 ? L * std::cbrt(6 * 0.2 / M_PI) : L * std::sqrt(4 * 0.2 / M_PI);
    g.centre = {L / 2, L / 2, dim == 3 ? L / 2 : 0.0};
    s.solids = {g};
  }
  s.body_force = {0, 0, 0};
  s.body_force[dim - 1] = -9.8;
  s.traversal = range ? Traversal::Range : Traversal::Team;
  s.reorder = reorder;
  s.neighbors = cells ? NeighborSearch::Cells : NeighborSearch::Verlet;
  s.end_time = 1.0;
  s.wall_surface = surface;
  return s;
}

template <int D>
using BenchSolver = Solver<D, WendlandC2<D>>;

// Interacting pairs (ordered, within the support) of the current state.
template <int D>
double count_pairs(const BenchSolver<D>& solver) {
  const auto view = solver.cells().view();
  const auto p = solver.particles();
  const auto box = solver.box();
  const double support2 = solver.model().support2;
  Kokkos::View<long*, MemorySpace> count("pairs", p.n);
  for_each_particle(
      solver.space(), "bench::pairs", solver.cells(), Traversal::Range, KOKKOS_LAMBDA(const int i, const int c) {
        long k = 0;
        view.for_each_neighbor(c, [&](const int j) {
          if (j != i && norm2(box.separation(load<D>(p.x, i), load<D>(p.x, j))) < support2) ++k;
        });
        count(i) = k;
      });
  long total = 0;
  Kokkos::parallel_reduce(
      "bench::sum", Kokkos::RangePolicy<ExecutionSpace>(0, p.n), KOKKOS_LAMBDA(const int i, long& t) { t += count(i); },
      total);
  return double(total);
}

template <class F>
void timed(benchmark::State& state, const ExecutionSpace& space, F&& f) {
  for (auto _ : state) {
    space.fence();
    const auto t0 = std::chrono::steady_clock::now();
    f();
    space.fence();
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
}

// steps: solver steps (or force passes) per iteration.
template <int D>
void counters(benchmark::State& state, const BenchSolver<D>& solver, double pairs, int steps = 1) {
  const double n = solver.particles().n;
  state.counters["particles"] = n;
  state.counters["particle_steps_per_s"] = benchmark::Counter(n * steps, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["pairs_per_s"] = benchmark::Counter(pairs * steps, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["neighbours_per_particle"] = pairs / n;
  state.counters["bytes_per_particle"] = double(solver.memory_bytes()) / n;
  state.counters["threads"] = ExecutionSpace().concurrency();
}

// Cost model of the fused kernel, for its fraction of the machine's limits
// (perf/machine_fraction.py). Flops per fluid-fluid pair inside the support,
// Wendland C2 and Morris viscosity, a division or square root counted as one:
//   separation D, r^2 2D-1, support test 1, sqrt 1, kernel factor 7,
//   v_ab D, continuity D+(D-1)+3, pressure 3+D+D, viscosity 7+2D
// = 40 in 2D, 50 in 3D. Bytes from memory per particle, the neighbours'
// fields being in cache (cell order): its own x, v, 1/rho, p/rho^2, type, the
// row of the Verlet list (count and entries), and a and drho written.
template <int D>
constexpr double flops_per_pair = D + (2 * D - 1) + 1 + 1 + 7 + D + (2 * D + 2) + (3 + 2 * D) + (7 + 2 * D);

template <int D>
void BM_ForceKernel(benchmark::State& state) {
  BenchSolver<D> solver(bench_scene(D, state.range(0), state.range(1), state.range(2), state.range(3)));
  const double pairs = count_pairs(solver);
  timed(state, solver.space(), [&] { solver.evaluate_forces(); });
  counters(state, solver, pairs);
  const double n = solver.particles().n;
  const double list_bytes = 4.0 * (n + solver.verlet_list().entries());
  const double bytes = n * ((2 * D + 2) * 8 + 1 + (D + 1) * 8) + list_bytes;
  state.counters["flops_per_s"] =
      benchmark::Counter(flops_per_pair<D> * pairs, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["dram_bytes_per_s"] = benchmark::Counter(bytes, benchmark::Counter::kIsIterationInvariantRate);
}

// The shared pass of the steady solver's tensor: K flow fields (each a copy
// of the particles' own) under K body forces in one pass over the
// neighbours; per_field_s against BM_ForceKernel's time is its gain.
template <int D, int K>
void BM_SharedPass(benchmark::State& state) {
  BenchSolver<D> solver(bench_scene(D, state.range(0), state.range(1), state.range(2), state.range(3)));
  using Mem = typename BenchSolver<D>::memory_space;
  FieldSet<D, Mem, K> fields;
  fields.u[0] = solver.particles();
  for (int k = 0; k < K; ++k) {
    if (k > 0) {
      fields.u[k] = FlowField<D, Mem>(solver.particles().n, "field" + std::to_string(k) + "_");
      Kokkos::deep_copy(fields.u[k].v, solver.particles().v);
      Kokkos::deep_copy(fields.u[k].rho, solver.particles().rho);
      Kokkos::deep_copy(fields.u[k].p, solver.particles().p);
      Kokkos::deep_copy(fields.u[k].inv_rho, solver.particles().inv_rho);
      Kokkos::deep_copy(fields.u[k].p_over_rho2, solver.particles().p_over_rho2);
    }
    fields.g[k] = Vec<D>::zero();
    fields.g[k][k % D] = -9.8;
  }
  const double pairs = count_pairs(solver);
  timed(state, solver.space(), [&] { solver.evaluate_forces(fields); });
  counters(state, solver, pairs, K);
  state.counters["fields"] = K;
}

// The dummy-wall pass alone: the solid particles' state from their fluid
// neighbours (pairs counted are those of the whole scene, for comparison).
template <int D>
void wall_kernel(benchmark::State& state, const Scene& scene) {
  BenchSolver<D> solver(scene);
  timed(state, solver.space(), [&] { solver.evaluate_wall_state(); });
  counters(state, solver, count_pairs(solver));
  state.counters["solid_particles"] = solver.solid_count();
}
template <int D>
void BM_WallKernel(benchmark::State& state) {
  wall_kernel<D>(state, bench_scene(D, state.range(0), state.range(1), state.range(2), state.range(3)));
}
// With exact walls (the default of grain scenes): the wall kernel's
// least-squares fit of the profile to each solid particle's depth.
template <int D>
void BM_WallKernelExact(benchmark::State& state) {
  wall_kernel<D>(
      state, bench_scene(D, state.range(0), state.range(1), state.range(2), state.range(3), true, WallSurface::Exact));
}

template <int D>
void BM_Binning(benchmark::State& state) {
  BenchSolver<D> solver(bench_scene(D, state.range(0), false, state.range(2), state.range(3)));
  timed(state, solver.space(), [&] { solver.rebuild_neighbors(); });
  counters(state, solver, count_pairs(solver));
}

// Whole steps as a run takes them: a batch of steps on the device, one
// read-back of the step state at its end.
constexpr int batch = 10;

template <int D>
void step(benchmark::State& state, const Scene& scene) {
  BenchSolver<D> solver(scene);
  const double pairs = count_pairs(solver);
  timed(state, solver.space(), [&] { solver.advance(1e300, batch); });
  counters(state, solver, pairs, batch);
  state.counters["steps_per_iteration"] = batch;
  state.counters["rebuilds"] = solver.rebuilds();
  state.counters["readbacks_per_step"] = double(solver.syncs()) / solver.steps();
}
template <int D>
void BM_Step(benchmark::State& state) {
  step<D>(state, bench_scene(D, state.range(0), state.range(1), state.range(2), state.range(3)));
}
template <int D>
void BM_StepExact(benchmark::State& state) {
  step<D>(state,
          bench_scene(D, state.range(0), state.range(1), state.range(2), state.range(3), true, WallSurface::Exact));
}

// The same scene without its grain: no wall kernel, no wall branches.
template <int D>
void BM_StepGrainFree(benchmark::State& state) {
  BenchSolver<D> solver(bench_scene(D, state.range(0), false, true, false, false));
  const double pairs = count_pairs(solver);
  timed(state, solver.space(), [&] { solver.advance(1e300, batch); });
  counters(state, solver, pairs, batch);
  state.counters["steps_per_iteration"] = batch;
}

// Sizes ~1e4, 1e5, 1e6 particles with team and with range traversal (both
// cell-ordered, Verlet list: which suits a GPU is measured, not assumed);
// sizesN adds, at 1e5, unordered particles and the cell stencil.
void default3(benchmark::internal::Benchmark* b) {
  for (int n : {22, 46, 100}) b->Args({n, 0, 1, 0})->Args({n, 1, 1, 0});
  b->UseManualTime()->Unit(benchmark::kMillisecond);
}
void default2(benchmark::internal::Benchmark* b) {
  for (int n : {100, 316, 1000}) b->Args({n, 0, 1, 0})->Args({n, 1, 1, 0});
  b->UseManualTime()->Unit(benchmark::kMillisecond);
}
void sizes3(benchmark::internal::Benchmark* b) {
  default3(b);
  b->Args({46, 0, 0, 0})->Args({46, 0, 1, 1});
}
void sizes2(benchmark::internal::Benchmark* b) {
  default2(b);
  b->Args({316, 0, 0, 0})->Args({316, 0, 1, 1});
}

}  // namespace

BENCHMARK_TEMPLATE(BM_ForceKernel, 3)->Apply(sizes3);
BENCHMARK_TEMPLATE(BM_ForceKernel, 2)->Apply(sizes2);
BENCHMARK_TEMPLATE(BM_SharedPass, 3, 1)->Apply(default3);
BENCHMARK_TEMPLATE(BM_SharedPass, 3, 2)->Apply(default3);
BENCHMARK_TEMPLATE(BM_SharedPass, 3, 3)->Apply(default3);
BENCHMARK_TEMPLATE(BM_SharedPass, 2, 1)->Apply(default2);
BENCHMARK_TEMPLATE(BM_SharedPass, 2, 2)->Apply(default2);
BENCHMARK_TEMPLATE(BM_WallKernel, 3)->Apply(default3);
BENCHMARK_TEMPLATE(BM_WallKernel, 2)->Apply(default2);
BENCHMARK_TEMPLATE(BM_WallKernelExact, 3)->Args({46, 0, 1, 0})->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_WallKernelExact, 2)->Args({316, 0, 1, 0})->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Binning, 3)->Apply(sizes3);
BENCHMARK_TEMPLATE(BM_Binning, 2)->Apply(sizes2);
BENCHMARK_TEMPLATE(BM_Step, 3)->Apply(sizes3);
BENCHMARK_TEMPLATE(BM_Step, 2)->Apply(sizes2);
BENCHMARK_TEMPLATE(BM_StepExact, 3)->Args({46, 0, 1, 0})->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_StepExact, 2)->Args({316, 0, 1, 0})->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_StepGrainFree, 3)->Args({46, 0, 1, 0})->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_StepGrainFree, 2)->Args({316, 0, 1, 0})->UseManualTime()->Unit(benchmark::kMillisecond);
