#!/usr/bin/env bash
# poresph's steady solver against a lattice Boltzmann code, side by side in one
# invocation on the same machine (run alone): Palabos 1.5 from Debian
# (libplb-dev; built here only where it is installed), D3Q19 BGK, Guo forcing,
# halfway bounce-back, tau = 1, 2 MPI ranks, on the fully periodic simple
# cubic array at solid fractions 0.2 and 0.5236. Prints the time each takes
# to come and stay within 2 % and 1 % of the exact k (Sangani & Acrivos /
# Zick & Homsy, from poresph's reference tables), and its final error.
#   usage: perf/palabos_compare.sh [PORESPH] [OUT]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/openmp/src/poresph} out=${2:-runs/palabos-compare}
export OMP_PROC_BIND=${OMP_PROC_BIND:-spread} OMP_PLACES=${OMP_PLACES:-threads}
inc=/usr/include/palabos
if [ ! -d "$inc" ] || ! command -v mpicxx >/dev/null; then
  echo "palabos_compare: needs Debian's libplb-dev and mpicxx (apt-get install libplb-dev mpi-default-dev); skipped" >&2
  exit 0
fi
mkdir -p "$out"
if [ ! -x "$out/sc_array" ] || [ perf/palabos/sc_array.cpp -nt "$out/sc_array" ]; then
  mpicxx -O3 -DNDEBUG -std=c++17 -w -I"$inc" -I/usr/include/eigen3 perf/palabos/sc_array.cpp \
    -o "$out/sc_array" -lplb
fi
echo "| code | solid fraction | per diameter | time to 2 % [s] | time to 1 % [s] | final error | wall [s] |"
echo "|---|---|---|---|---|---|---|"
for spec in "0.2 16 16" "0.2 32 24" "0.5236 32 32" "0.5236 64 32"; do
  set -- $spec
  fraction=$1 lbm=$2 sph=$3
  # The exact k / D^2 at this fraction, from poresph's tables.
  "$exe" run cases/sphere-3d-c0.155.toml --set cell.solid_fraction="$fraction" --set resolution.per_diameter="$sph" \
    --set run.solver=steady -o "$out/sph-$fraction-$sph" --overwrite --quiet >/dev/null
  mpirun --allow-run-as-root --oversubscribe -np 2 "$out/sc_array" "$lbm" "$fraction" >"$out/lbm-$fraction-$lbm.txt"
  # The LBM's cell (N * (pi / 6c)^(1/3) nodes, rounded) is poresph's at N per diameter: its exact k.
  lbm_exact=$("$exe" check cases/sphere-3d-c0.155.toml --set cell.solid_fraction="$fraction" \
    --set resolution.per_diameter="$lbm" | sed -n 's/.*exact reference: k = \([0-9.e+-]*\) m^2.*/\1/p')
  python3 - "$out/sph-$fraction-$sph/result.json" "$out/lbm-$fraction-$lbm.txt" "$fraction" "$lbm" "$sph" "$lbm_exact" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
k = r["permeability"]
d = r["scene"]["grain"][0]["diameter"]
exact = float(sys.argv[6]) / d**2
def first_within(rows, tol):  # time after which |error| stays below tol
    t = None
    for time, err in rows:
        if abs(err) >= tol: t = None
        elif t is None: t = time
    return t
lbm = [(float(l.split()[3]), float(l.split()[5]) / exact - 1) for l in open(sys.argv[2]) if l.startswith("iteration")]
fmt = lambda t: "never" if t is None else f"{t:.1f}"
print(f"| Palabos D3Q19 BGK | {sys.argv[3]} | {sys.argv[4]} | {fmt(first_within(lbm, 0.02))} | "
      f"{fmt(first_within(lbm, 0.01))} | {100 * lbm[-1][1]:+.2f} % | {lbm[-1][0]:.1f} |")
e, wall = k["relative_error"], r["wall_time_s"]
print(f"| poresph steady | {sys.argv[3]} | {sys.argv[5]} | {fmt(wall if abs(e) < 0.02 else None)} | "
      f"{fmt(wall if abs(e) < 0.01 else None)} | {100 * e:+.2f} % | {wall:.1f} |")
PY
done
