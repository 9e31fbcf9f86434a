// Google Benchmark entry point: Kokkos initialised once, backend in the context.
#include <benchmark/benchmark.h>

#include "core/config.hpp"

int main(int argc, char* argv[]) {
  poresph::compat::initialize(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::AddCustomContext("poresph_backend", poresph::backend_description());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  Kokkos::finalize();
  return 0;
}
