#!/usr/bin/env bash
# poresph's CMake accepts a user's Kokkos of a newer major version and rejects
# one older than 3.4. The Kokkos this build uses is copied twice with only its
# version file rewritten (keeping that file's SameMajorVersion rule, as Kokkos
# 3.x and some 4.x releases install it), and poresph is configured against each.
#   usage: kokkos_versions.sh KOKKOS_DIR SOURCE_DIR BACKEND
set -euo pipefail
kokkos_dir=$1 src=$2 backend=$3
prefix=$(cd "$kokkos_dir/../../.." && pwd)
rel=${kokkos_dir#"$prefix"/}
installed=$(sed -n -E 's/^set\(PACKAGE_VERSION "([0-9.]+)"\)/\1/p' "$kokkos_dir/KokkosConfigVersion.cmake")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

configure() {  # VERSION -> configure log in $work/VERSION.log, exit status
  local v=$1
  cp -r "$prefix" "$work/kokkos-$v"
  sed -i "s/\"$installed\"/\"$v\"/g" "$work/kokkos-$v/$rel/KokkosConfigVersion.cmake"
  cmake -S "$src" -B "$work/build-$v" -DPORESPH_BACKEND="$backend" -DKokkos_ROOT="$work/kokkos-$v" \
    -DPORESPH_PROVIDE_KOKKOS=OFF -DPORESPH_BUILD_TESTS=OFF -DPORESPH_BUILD_PERF=OFF >"$work/$v.log" 2>&1
}

if ! configure 4.6.01 || ! grep -q "poresph: Kokkos 4.6.01 at $work/kokkos-4.6.01" "$work/4.6.01.log"; then
  echo "FAIL: a Kokkos 4.6.01 given by Kokkos_ROOT was not used:" >&2
  cat "$work/4.6.01.log" >&2
  exit 1
fi
if configure 3.2.00 || ! grep -q "is 3.2.00; poresph needs Kokkos 3.4 or newer" "$work/3.2.00.log"; then
  echo "FAIL: a Kokkos 3.2.00 was not rejected with the version message:" >&2
  cat "$work/3.2.00.log" >&2
  exit 1
fi
echo "Kokkos 4.6.01 accepted, 3.2.00 rejected"
