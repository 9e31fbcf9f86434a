# Sourced by the PySPH comparisons: installs Debian's python3-pysph if
# missing, builds poresph (OpenMP) if missing, and sets threads, example
# (PySPH's lattice_cylinders.py), work (a temporary folder, removed on exit)
# and build; warm_pysph compiles PySPH's kernels (a few steps, untimed).
threads=$(nproc)
if ! /usr/bin/python3 -c 'import pysph' 2>/dev/null; then
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get install -y -qq --no-install-recommends python3-pysph >/dev/null
fi
example=$(/usr/bin/python3 -c 'import pysph.examples.lattice_cylinders as m; print(m.__file__)')
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
build=build/openmp
[ -x $build/src/poresph ] || { cmake --preset openmp >/dev/null && cmake --build --preset openmp >/dev/null; }
warm_pysph() {
  OMP_NUM_THREADS=$threads /usr/bin/python3 "$example" --openmp --max-steps 5 --disable-output -d "$work/warm" >/dev/null 2>&1
}
