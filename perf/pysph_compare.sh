#!/usr/bin/env bash
# Side by side with PySPH on its lattice_cylinders example (Morris et al. 1997
# lattice of cylinders, 100 x 100 particles, transport-velocity scheme):
# the same number of steps in one invocation, both on this machine's cores.
#   usage: perf/pysph_compare.sh [STEPS]   (default 500; run from the repository root)
# PySPH's time is its own "Run took" (the integration loop: set-up and Cython
# compilation excluded); poresph's like-for-like time is its loop_time_s, and
# its whole wall time (set-up included) gives a second, conservative ratio.
set -euo pipefail
steps=${1:-500}
source "$(dirname "$0")/pysph-setup.sh"
warm_pysph
OMP_NUM_THREADS=$threads /usr/bin/python3 "$example" --openmp --max-steps "$steps" --disable-output -d "$work/pysph" >"$work/pysph.log" 2>&1
pysph_s=$(sed -n 's/^Run took: \([0-9.e+-]*\) secs.*/\1/p' "$work/pysph.log")

OMP_PROC_BIND=spread OMP_PLACES=threads $build/src/poresph run cases/lattice-cylinders-pysph.toml \
  --set run.max_steps="$steps" -o "$work/poresph" --quiet >/dev/null 2>&1
read -r poresph_s poresph_wall < <(/usr/bin/python3 -c "import json; r = json.load(open('$work/poresph/result.json')); print(r['loop_time_s'], r['wall_time_s'])")

/usr/bin/python3 - "$steps" "$pysph_s" "$poresph_s" "$threads" "$poresph_wall" <<'PY'
import sys
steps, pysph, poresph, threads, wall = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), sys.argv[4], float(sys.argv[5])
n = 10000  # 100 x 100 lattice: fluid + solid particles in both codes
print(f"lattice_cylinders, {steps} steps, {n} particles, {threads} OpenMP threads")
print(f"  PySPH 1.0b1 (TVF, --openmp): {pysph:8.3f} s  {1e3 * pysph / steps:7.2f} ms/step  {n * steps / pysph:.3g} particle-steps/s")
print(f"  poresph (OpenMP):            {poresph:8.3f} s  {1e3 * poresph / steps:7.2f} ms/step  {n * steps / poresph:.3g} particle-steps/s")
print(f"  throughput ratio poresph / PySPH: {pysph / poresph:.2f} (loops); {pysph / wall:.2f} with poresph's set-up included")
PY
