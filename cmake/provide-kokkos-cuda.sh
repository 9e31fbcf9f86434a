#!/usr/bin/env bash
# Builds Kokkos 3.4.01 with CUDA (sm_80 code + compute_80 PTX, and sm_90 code
# for Hopper: cmake/cuda-env.sh) from Debian's trilinos source, with Debian's
# CUDA 11.8 (non-free nvidia-cuda-toolkit) and g++-11 as host compiler, into a
# per-machine cache prefix, once. Installs what is missing.
#   usage: cmake/provide-kokkos-cuda.sh [PREFIX]   (prints PREFIX on success)
set -euo pipefail
prefix=${1:-${PORESPH_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/poresph}/kokkos-3.4.01-cuda-sm80-sm90}
if [ -f "$prefix/.complete" ]; then echo "$prefix"; exit 0; fi
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
if ! command -v /usr/bin/nvcc >/dev/null || ! command -v g++-11 >/dev/null; then
  if ! grep -rqs 'non-free' /etc/apt/sources.list /etc/apt/sources.list.d/; then
    echo "poresph: adding the non-free component for nvidia-cuda-toolkit" >&2
    printf 'Types: deb\nURIs: http://deb.debian.org/debian\nSuites: bookworm bookworm-updates\nComponents: contrib non-free non-free-firmware\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n\nTypes: deb\nURIs: http://deb.debian.org/debian-security\nSuites: bookworm-security\nComponents: contrib non-free non-free-firmware\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' |
      $sudo tee /etc/apt/sources.list.d/poresph-nonfree.sources >/dev/null
  fi
  $sudo apt-get update -qq
  echo "poresph: installing nvidia-cuda-toolkit (CUDA 11.8) and g++-11" >&2
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends nvidia-cuda-toolkit g++-11 >/dev/null
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
src=$(bash "$(dirname "$0")/kokkos-source.sh" "$work")
# nvcc_wrapper's default arch (sm_35) is rejected by CUDA 11.8; the arch comes from Kokkos_ARCH_AMPERE80.
sed -i 's/^default_arch="sm_35"/default_arch="sm_80"/' "$src/bin/nvcc_wrapper"
source "$(dirname "$0")/cuda-env.sh"
echo "poresph: building Kokkos (CUDA) into $prefix" >&2
cmake -S "$src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DCMAKE_CXX_COMPILER="$src/bin/nvcc_wrapper" -DCMAKE_CXX_STANDARD=17 \
  -DKokkos_ENABLE_CUDA=ON -DKokkos_ENABLE_SERIAL=ON -DKokkos_ARCH_AMPERE80=ON -DKokkos_ENABLE_CUDA_LAMBDA=ON \
  >"$work/configure.log" 2>&1 || { tail -40 "$work/configure.log" >&2; exit 1; }
cmake --build "$work/build" -j"$(nproc)" >"$work/build.log" 2>&1 || { tail -40 "$work/build.log" >&2; exit 1; }
cmake --install "$work/build" >/dev/null
touch "$prefix/.complete"
echo "$prefix"
