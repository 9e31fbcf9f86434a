#!/usr/bin/env bash
# poresph tensor with its forcings side by side (one force pass for all
# fields, the default) against one after another (numerics.side_by_side =
# false), on the 2D rectangular array (its axes converge at very different
# rates), the BCC case and the 300-sphere packing at porosity 0.4. Wall
# times of the whole command, each pair in one invocation. Run alone on the
# machine (timings).
#   usage: perf/tensor_side_by_side.sh [PORESPH] [OUT]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/openmp/src/poresph} out=${2:-runs/tensor-side-by-side}
export OMP_PROC_BIND=${OMP_PROC_BIND:-spread} OMP_PLACES=${OMP_PLACES:-threads}
mkdir -p "$out"
row() {  # scene
  local name t0 t1 t2
  name=$(basename "$1" .toml)
  t0=$(date +%s.%N)
  "$exe" tensor "$1" -o "$out/$name-side" --overwrite --quiet >/dev/null
  t1=$(date +%s.%N)
  "$exe" tensor "$1" -o "$out/$name-one" --overwrite --quiet --set numerics.side_by_side=false >/dev/null
  t2=$(date +%s.%N)
  python3 - "$out/$name-side" "$out/$name-one" "$name" "$t0" "$t1" "$t2" <<'PY'
import json, sys
side, one = (json.load(open(d + "/tensor.json")) for d in sys.argv[1:3])
t0, t1, t2 = map(float, sys.argv[4:7])
r = json.load(open(side["runs"][0]["output"] + "/result.json"))
evals = " / ".join(str(x["force_evaluations"]) for x in side["runs"] if x["percolates"])
passes = r["steady_solver"]["force_passes"]
k1 = [v for row in side["k_m2"] for v in row]
k2 = [v for row in one["k_m2"] for v in row]
diff = max(abs(a - b) for a, b in zip(k1, k2)) / max(abs(a) for a in k1)
print(f"| {sys.argv[3]} | {r['particles']['fluid'] + r['particles']['solid']} | {evals} | {passes} | "
      f"{t1 - t0:.1f} | {t2 - t1:.1f} | {(t1 - t0) / (t2 - t1):.2f} | {diff:.0e} |")
PY
}
echo "| case | particles | evaluations per axis | shared passes | side by side [s] | one after another [s] | ratio | max dk / max k |"
echo "|---|---|---|---|---|---|---|---|"
row cases/rectangle-2d.toml
row cases/bcc-3d-0.3.toml
row cases/pack-3d-0.4.toml
