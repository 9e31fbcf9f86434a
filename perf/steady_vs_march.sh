#!/usr/bin/env bash
# Time to an answer: the steady solver against the marching (its fit stop at
# the case's 0.2 % steady tolerance), side by side in one invocation, on the
# cases of issue 16: 3D simple cubic at 0.155 (24 per diameter), 0.393 (30),
# 0.5236 (32) and the 2D square array at 0.5 (64). Run alone on the machine.
#   usage: perf/steady_vs_march.sh [PORESPH] [OUT] [--steady-only|--both] [--set KEY=VALUE ...]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/openmp/src/poresph} out=${2:-runs/steady-vs-march} only=${3:-}
shift $(($# < 3 ? $# : 3))
sets=("$@")  # scene overrides for every run
export OMP_PROC_BIND=${OMP_PROC_BIND:-spread} OMP_PLACES=${OMP_PLACES:-threads}
row() {  # label method case settings...
  local label=$1 method=$2 case=$3
  shift 3
  local dir="$out/$label-$method"
  local extra=(--set run.solver="$method" "${sets[@]}")
  "$exe" run "$case" "$@" "${extra[@]}" -o "$dir" --overwrite --quiet >/dev/null || true
  python3 - "$dir/result.json" "$label" "$method" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
k = r.get("permeability", {})
work = (f"{r['steady_solver']['force_evaluations']} evaluations" if "steady_solver" in r else f"{r['steps']} steps")
err = f"{100 * k['relative_error']:+.2f} %" if "relative_error" in k else "n/a"
print(f"| {sys.argv[2]} | {sys.argv[3]} | {r['particles']['fluid'] + r['particles']['solid']} | {work} | "
      f"{r['wall_time_s']:.1f} | {k.get('k_m2', float('nan')):.5g} | {err} | {r['status']} |")
PY
}
echo "| case | method | particles | work | wall [s] | k [m^2] | error | status |"
echo "|---|---|---|---|---|---|---|---|"
for spec in "sc-0.155-24 cases/sphere-3d-c0.155.toml 24" "sc-0.393-30 cases/sphere-3d-c0.393.toml 30" \
            "sc-0.5236-32 cases/sphere-3d-c0.5236.toml 32"; do
  set -- $spec
  for method in steady march; do
    [ "$method" = march ] && [ "$only" = --steady-only ] && continue
    row "$1" "$method" "$2" --set resolution.per_diameter="$3"
  done
done
for method in steady march; do
  [ "$method" = march ] && [ "$only" = --steady-only ] && continue
  row square-0.5-64 "$method" cases/cylinder-2d-0.064.toml --set cell.solid_fraction=0.5 --set resolution.per_diameter=64 \
    --set run.end_time=20
done
