#!/usr/bin/env bash
# Installs the Debian packages poresph needs, only those that are missing.
# Safe to run repeatedly: with everything present it does nothing.
set -euo pipefail

packages=(cmake g++ make libeigen3-dev libhdf5-dev libtomlplusplus-dev
  libcli11-dev libgtest-dev libbenchmark-dev
  libtiff-dev nlohmann-json3-dev
  python3-h5py python3-matplotlib python3-numpy python3-tifffile python3-paraview)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
echo "poresph: installing ${missing[*]}" >&2
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
