#!/usr/bin/env bash
# One-command set-up for a fresh Debian 12 machine: installs the missing
# Debian packages, provides Kokkos (built once per machine), builds, and then
#   run [CASE.toml]  builds the OpenMP configuration and runs a case
#   test             builds Serial and OpenMP and runs the whole suite on each
#   throughput       a few seconds of the performance harness (OpenMP): per-step throughput
#   cuda-build       compiles the CUDA configuration (CUDA 11.8 + Kokkos 3.4, sm_80 and sm_90), no GPU needed
# Safe to repeat: nothing is downloaded or rebuilt that is already there.
set -euo pipefail
cd "$(dirname "$0")/.."
bash cmake/install-deps.sh
bash cmake/provide-kokkos.sh >/dev/null

mode=${1:-run}
case "$mode" in
  run)
    cmake --preset openmp >/dev/null
    cmake --build --preset openmp
    export OMP_PROC_BIND=${OMP_PROC_BIND:-spread} OMP_PLACES=${OMP_PLACES:-threads}
    ./build/openmp/src/poresph run "${2:-cases/cylinder-2d-0.064.toml}" --overwrite
    ;;
  test)
    for preset in serial openmp; do
      cmake --preset "$preset" >/dev/null
      cmake --build --preset "$preset"
      ctest --preset "$preset"
    done
    ;;
  throughput)
    cmake --preset openmp >/dev/null
    cmake --build --preset openmp
    export OMP_PROC_BIND=${OMP_PROC_BIND:-spread} OMP_PLACES=${OMP_PLACES:-threads}
    ./build/openmp/perf/poresph_bench --benchmark_min_time=0.2 \
      --benchmark_filter='BM_Step<3>/22/0/1/0|BM_Step<2>/316/0/1/0|BM_ForceKernel<3>/46/0/1/0|BM_ForceKernel<2>/316/0/1/0'
    ;;
  cuda-build)
    Kokkos_ROOT=$(bash cmake/provide-kokkos-cuda.sh)
    export Kokkos_ROOT
    source cmake/cuda-env.sh
    cmake --preset cuda >/dev/null
    cmake --build --preset cuda
    ;;
  *)
    echo "usage: bash cmake/bootstrap.sh run [CASE.toml] | test | throughput | cuda-build" >&2
    exit 2
    ;;
esac
