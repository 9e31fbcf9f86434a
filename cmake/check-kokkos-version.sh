#!/usr/bin/env bash
# Builds poresph (OpenMP) against a given Kokkos install and runs its test
# suite: the check of a Kokkos version CI cannot fetch (docs/kokkos-versions.md).
#   cmake/check-kokkos-version.sh KOKKOS_PREFIX [BUILD_DIR]
#   cmake/check-kokkos-version.sh --source KOKKOS_SOURCE KOKKOS_PREFIX [BUILD_DIR]
# With --source, Kokkos (Serial + OpenMP, C++17) is first built from
# KOKKOS_SOURCE (e.g. the 4.6.01 tag of github:kokkos/kokkos) into KOKKOS_PREFIX.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = --source ]; then
  src=${2:?usage: check-kokkos-version.sh --source KOKKOS_SOURCE KOKKOS_PREFIX [BUILD_DIR]}
  prefix=${3:?usage: check-kokkos-version.sh --source KOKKOS_SOURCE KOKKOS_PREFIX [BUILD_DIR]}
  shift 3
  cmake -S "$src" -B "$prefix-build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
    -DCMAKE_CXX_STANDARD=17 -DKokkos_ENABLE_SERIAL=ON -DKokkos_ENABLE_OPENMP=ON >/dev/null
  cmake --build "$prefix-build" -j"$(nproc)" >/dev/null
  cmake --install "$prefix-build" >/dev/null
else
  prefix=${1:?usage: check-kokkos-version.sh KOKKOS_PREFIX [BUILD_DIR]}
  shift
fi
build=${1:-build/kokkos-check}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPORESPH_BACKEND=OpenMP -DKokkos_ROOT="$prefix" \
  -DPORESPH_PROVIDE_KOKKOS=OFF -DCMAKE_CXX_FLAGS="-Wall -Wextra" | grep "poresph: Kokkos"
cmake --build "$build" -j"$(nproc)" 2>&1 | { grep -E "warning|error" || true; }
cd "$build"
OMP_NUM_THREADS=2 OMP_PROC_BIND=false ctest --output-on-failure -E media.packing
