#!/usr/bin/env bash
# Packs what perf/gpu-check.sh needs on a GPU machine that has none of this
# machine's libraries: the CUDA and OpenMP executables (stripped) and every
# shared library they load except glibc's own, into build/gpu-bundle/
# (bin-cuda/, bin-openmp/, lib/), and that folder as build/gpu-bundle.tar.xz
# (about 11 MB against 56). Carry the archive to the GPU machine (`run`'s
# carry: ["build/gpu-bundle.tar.xz"]) and run perf/gpu-check.sh there, which
# unpacks it.
# Expects build/cuda and build/openmp built (bash cmake/bootstrap.sh
# cuda-build / test).
set -euo pipefail
cd "$(dirname "$0")/.."
out=build/gpu-bundle
rm -rf "$out"
mkdir -p "$out/lib"
for b in cuda openmp; do
  mkdir -p "$out/bin-$b"
  for exe in src/poresph tests/poresph_tests perf/poresph_bench; do
    [ -x "build/$b/$exe" ] || { echo "gpu-bundle.sh: build/$b/$exe missing (build it first)" >&2; exit 1; }
    strip -o "$out/bin-$b/$(basename "$exe")" "build/$b/$exe"
    # glibc (and its loader) stays the GPU machine's own: it must match that kernel's libc.
    ldd "build/$b/$exe" | awk '/=> \// {print $3}' |
      grep -vE '/(libc|libm|libdl|libpthread|librt|libresolv|libutil|ld-linux[^/]*)\.so' |
      xargs -r cp -L -t "$out/lib"
  done
done
tar -C build -cJf "$out.tar.xz" gpu-bundle
du -sh "$out" "$out.tar.xz"
