#!/usr/bin/env bash
# Fetches Debian bookworm's trilinos source and extracts its packages/kokkos
# (Kokkos 3.4.01) into DIR; prints the Kokkos source folder. Adds a deb-src
# entry for bookworm main when there is none. Used by provide-kokkos*.sh.
#   usage: cmake/kokkos-source.sh DIR
set -euo pipefail
dir=$1
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
if ! grep -rqs '^Types:.*deb-src\|^deb-src' /etc/apt/sources.list /etc/apt/sources.list.d/; then
  echo "poresph: adding a deb-src entry for bookworm main" >&2
  printf 'Types: deb-src\nURIs: http://deb.debian.org/debian\nSuites: bookworm\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' |
    $sudo tee /etc/apt/sources.list.d/poresph-src.sources >/dev/null
  $sudo apt-get update -qq
fi
echo "poresph: fetching the trilinos source for Kokkos 3.4.01" >&2
(cd "$dir" && apt-get source --download-only -qq trilinos >/dev/null 2>&1)
tar -xf "$(ls "$dir"/trilinos_*.orig.tar.* | head -1)" -C "$dir" --wildcards '*/packages/kokkos/*'
ls -d "$dir"/*/packages/kokkos
