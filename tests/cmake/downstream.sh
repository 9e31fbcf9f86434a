#!/usr/bin/env bash
# Installs this build of poresph into a temporary prefix, builds a small
# project against it with find_package(poresph) and runs it on a scene.
#   usage: downstream.sh BUILD_DIR SOURCE_DIR KOKKOS_DIR CXX SCENE
set -euo pipefail
build=$1 src=$2 kokkos=$3 cxx=$4 scene=$5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
test -f "$work/prefix/include/poresph/core/config.hpp"
test -f "$work/prefix/lib/cmake/poresph/poresphConfig.cmake"
cmake -S "$src/tests/cmake/downstream" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DKokkos_DIR="$kokkos" >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log" >&2; exit 1; }
cmake --build "$work/build" >"$work/build.log" 2>&1 || { tail -40 "$work/build.log" >&2; exit 1; }
OMP_PROC_BIND=false "$work/build/downstream" "$scene"
