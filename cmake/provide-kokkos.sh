#!/usr/bin/env bash
# Builds Kokkos 3.4.01 (Serial + OpenMP) from Debian's trilinos source package
# and installs it into a per-machine cache prefix, once.
#   usage: cmake/provide-kokkos.sh [PREFIX]   (prints PREFIX on success)
# Debian bookworm ships Kokkos only inside Trilinos; its libtrilinos-kokkos-dev
# is Serial-only, so it cannot give the OpenMP backend.
set -euo pipefail

prefix=${1:-${PORESPH_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/poresph}/kokkos-3.4.01-serial-openmp}
if [ -f "$prefix/.complete" ]; then echo "$prefix"; exit 0; fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
src=$(bash "$(dirname "$0")/kokkos-source.sh" "$work")

echo "poresph: building Kokkos into $prefix" >&2
cmake -S "$src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_CXX_STANDARD=17 \
  -DKokkos_ENABLE_SERIAL=ON -DKokkos_ENABLE_OPENMP=ON \
  -DBUILD_SHARED_LIBS=OFF -DCMAKE_POSITION_INDEPENDENT_CODE=ON >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log" >&2; exit 1; }
cmake --build "$work/build" -j"$(nproc)" >"$work/build.log" 2>&1 || { tail -50 "$work/build.log" >&2; exit 1; }
cmake --install "$work/build" >/dev/null
touch "$prefix/.complete"
echo "$prefix"
