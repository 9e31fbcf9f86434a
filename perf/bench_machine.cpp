// The machine's limits on this backend: a STREAM-like triad (memory bandwidth)
// and a dense FMA loop (peak double-precision flop rate), fenced like the solver.
#include <benchmark/benchmark.h>

#include <chrono>

#include "core/config.hpp"

using namespace poresph;

static void BM_Triad(benchmark::State& state) {
  const int n = state.range(0);
  Kokkos::View<double*, MemorySpace> a("a", n), b("b", n), c("c", n);
  Kokkos::deep_copy(b, 1.0);
  Kokkos::deep_copy(c, 2.0);
  ExecutionSpace space;
  for (auto _ : state) {
    space.fence();
    const auto t0 = std::chrono::steady_clock::now();
    Kokkos::parallel_for(
        "bench::triad", Kokkos::RangePolicy<ExecutionSpace>(space, 0, n),
        KOKKOS_LAMBDA(const int i) { a(i) = b(i) + 3.0 * c(i); });
    space.fence();
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["bytes_per_s"] = benchmark::Counter(24.0 * n, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Triad)->Arg(1 << 25)->UseManualTime()->Unit(benchmark::kMillisecond);

static void BM_FMA(benchmark::State& state) {
  const int n = ExecutionSpace().concurrency() * 1024, iters = 4096;
  Kokkos::View<double*, MemorySpace> out("out", n);
  ExecutionSpace space;
  for (auto _ : state) {
    space.fence();
    const auto t0 = std::chrono::steady_clock::now();
    Kokkos::parallel_for(
        "bench::fma", Kokkos::RangePolicy<ExecutionSpace>(space, 0, n), KOKKOS_LAMBDA(const int i) {
          // Eight independent chains keep the FMA pipelines full.
          double x[8];
          for (int k = 0; k < 8; ++k) x[k] = i + k;
          for (int t = 0; t < iters; ++t)
            for (int k = 0; k < 8; ++k) x[k] = x[k] * 0.999999 + 1e-7;
          double s = 0;
          for (int k = 0; k < 8; ++k) s += x[k];
          out(i) = s;
        });
    space.fence();
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["flops_per_s"] =
      benchmark::Counter(2.0 * 8 * iters * n, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_FMA)->UseManualTime()->Unit(benchmark::kMillisecond);
