#!/usr/bin/env bash
# Force evaluations of the steady solver against resolution (the marching's
# steps grow as (L/h)^2): the default 2D case and the 3D simple cubic array at
# 0.5236 at 16/24/32/48 particles per diameter, and at 0.393 at 10/20/30/40
# (its cell holds whole spacings only there), default tolerances. Run alone
# on the machine (timings).
#   usage: perf/steady_scaling.sh [PORESPH] [OUT]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/openmp/src/poresph} out=${2:-runs/steady-scaling}
export OMP_PROC_BIND=${OMP_PROC_BIND:-spread} OMP_PLACES=${OMP_PLACES:-threads}
row() {  # case per_diameter
  local dir="$out/$(basename "$1" .toml)-$2"
  "$exe" run "$1" --set run.solver=steady --set resolution.per_diameter="$2" -o "$dir" --overwrite --quiet >/dev/null
  python3 - "$dir/result.json" "$2" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); s = r["steady_solver"]; k = r["permeability"]
print(f"| {r['scene']['scene']['name']} | {sys.argv[2]} | {r['particles']['fluid'] + r['particles']['solid']} | "
      f"{s['force_evaluations']} | {s['relative_residual']:.1e} | {r['wall_time_s']:.2f} | {100 * k['relative_error']:+.2f} % |")
PY
}
echo "| case | per diameter | particles | force evaluations | residual | wall [s] | k error |"
echo "|---|---|---|---|---|---|---|"
for n in 16 24 32 48; do row cases/cylinder-2d-0.064.toml "$n"; done
for n in 16 24 32 48; do row cases/sphere-3d-c0.5236.toml "$n"; done
for n in 10 20 30 40; do row cases/sphere-3d-c0.393.toml "$n"; done
