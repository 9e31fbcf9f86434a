#!/usr/bin/env bash
# Images at scale: a random sphere pack written as an N^3 raw image (spheres
# of 12 +- 3 voxels, overlapping, porosity about 0.3), then `poresph check` (set-up,
# particles, memory estimate) and a short marching run (wall time per step,
# peak memory). Usage: perf/image_scale.sh PORESPH_EXE [N ...] (default 128 256).
# Run nothing else meanwhile: two jobs on two cores distort the timings.
set -euo pipefail
exe=$(realpath "$1"); shift
sizes=("${@:-128 256}")
work=${WORK:-/tmp/poresph-image-scale}
mkdir -p "$work"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2} OMP_PROC_BIND=${OMP_PROC_BIND:-false}
here=$(cd "$(dirname "$0")/.." && pwd)
printf "%6s %12s %12s %10s %10s %12s %12s %10s\n" N lattice particles "set-up s" "s/step" "peak GB" "B/voxel" porosity
for n in ${sizes[@]}; do
  voxel=0.00001  # 10 um
  side=$(python3 -c "print($n * $voxel)")
  # Overlapping spheres of 12 +- 3 voxels placed at random (a Boolean model:
  # porosity exp(-n V)); the count gives a porosity near 0.3.
  # The mean volume of the diameters 12 (1 + u), u uniform in +-1/4, is 1.0625 that of 12.
  grains=$(python3 -c "import math; print(int(-math.log(0.3) * $n**3 / (1.0625 * math.pi / 6 * 12**3)))")
  /usr/bin/python3 "$here/tools/random_pack.py" --grains "$grains" --side "$side" --iterations 0 \
    --diameter $(python3 -c "print(12 * $voxel)") --csv "$work/pack$n.csv" --image "$work/pack$n.raw" --voxels "$n" >/dev/null
  cat > "$work/image$n.toml" <<TOML
[scene]
name = "image$n"
dimension = 3
[image]
file = "pack$n.raw"
size = [$n, $n, $n]
solid_labels = [1]
voxel_size = $voxel
[fluid]
viscosity = 0.001
sound_speed = 1.0
[forcing]
body_force = [0.0, 0.0, -9.8]
[numerics]
particles = "fixed"
[run]
end_time = 100.0
max_steps = 20
TOML
  "$exe" check "$work/image$n.toml" > "$work/check$n.txt"
  /usr/bin/time -v "$exe" run "$work/image$n.toml" -o "$work/run$n" --overwrite -q > "$work/run$n.txt" 2> "$work/time$n.txt"
  python3 - "$work" "$n" <<'PY'
import json, re, sys
work, n = sys.argv[1], int(sys.argv[2])
r = json.load(open(f"{work}/run{n}/result.json"))
peak = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(f"{work}/time{n}.txt").read()).group(1)) * 1024
parts = r["particles"]["fluid"] + r["particles"]["solid"]
setup = r["wall_time_s"] - r["loop_time_s"]
print("%6d %12d %12d %10.2f %10.3f %12.2f %12.0f %10.3f" % (n, n**3, parts, setup, r["loop_time_s"] / r["steps"],
      peak / 1e9, peak / n**3, r["geometry"]["porosity"]))
PY
done
