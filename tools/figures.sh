#!/usr/bin/env bash
# The paper's figures, one command each (run from the repository root):
#   tools/figures.sh FIGURE [--quick]
#     fig2b  2D kinetic energy against particle size (cylinder, solid fraction 0.064)
#     fig3b  plane velocities against time (3D sphere, solid fraction 0.0122)
#     fig4   steady superficial velocity against body force, with Darcy fits, 3D fractions
#     fig6   permeability against solid fraction: poresph, Zick & Homsy, the paper's values
#     fig6-2d  the same for the 2D square array (Sangani & Acrivos), dummy and paper walls
#     slice  velocity on the plane through the grain centre (Figs. 3a and 5)
# Output: runs/figures/FIGURE/, or $FIGURES_OUT/FIGURE/ (the PNG files and the
# CSV/JSON they are made from); $PORESPH names the executable. --quick runs a reduced version (coarse, short: what CI runs); without
# it, the resolutions of docs/validation.md's tables (about 10 minutes a point on 2 cores).
set -euo pipefail
fig=${1:?usage: tools/figures.sh fig2b|fig3b|fig4|fig6|fig6-2d|slice [--quick]}
quick=${2:-}
poresph=${PORESPH:-build/openmp/src/poresph}
[ -x "$poresph" ] || { cmake --preset openmp >/dev/null && cmake --build --preset openmp >/dev/null; }
out=${FIGURES_OUT:-runs/figures}/$fig
mkdir -p "$out"
plot() { /usr/bin/python3 tools/plot.py "$@"; }
export OMP_PROC_BIND=${OMP_PROC_BIND:-spread} OMP_PLACES=${OMP_PLACES:-threads}

table() {
  /usr/bin/python3 - "$@" <<'PY'
import json, sys
print("| case | wall model | solid fraction | D/dx | particles | steps | run time [s] | k [m^2] | exact [m^2] | error |")
print("|---|---|---|---|---|---|---|---|---|---|")
for d in sys.argv[1:]:
    r = json.load(open(f"{d}/result.json"))
    k, s = r["permeability"], r["scene"]
    print(f"| {s['scene']['name']} | {s['numerics']['wall_model']} | {k['solid_fraction']:.4f} | {s['grain'][0]['diameter'] / s['resolution']['spacing']:.0f} | {sum(r['particles'].values())} "
          f"| {r['steps']} | {r['wall_time_s']:.0f} | {k['k_m2']:.4g} | {k['reference_m2']:.4g} "
          f"| {100 * k['relative_error']:+.2f} % |")
PY
}

# The 3D simple cubic cases, with the particles per diameter used for each
# (the box must hold a whole number of spacings) and, for --quick, a coarse one.
spheres=(L14mm:12:8 L12mm:12:8 L10mm:16:8 L8mm:16:8 c0.155:24:8 c0.393:30:20 c0.5236:32:16)

case $fig in
  fig2b)
    # The marching (the default case solves the steady state): Fig. 2b is its study.
    if [ "$quick" = --quick ]; then n=8,12 extra=(--set run.end_time=0.02); else n=8,16,24,32 extra=(); fi
    extra+=(--set run.solver=march)
    "$poresph" convergence cases/cylinder-2d-0.064.toml --per-diameter "$n" "${extra[@]}" -o "$out/study" --overwrite
    plot kinetic "$out/study" "$out/fig2b.png"
    plot convergence "$out/study" "$out/error-vs-time.png"
    ;;
  fig3b)
    # 12 per diameter (74 088 particles, about 6 minutes); the case file's 40
    # (the paper's 0.1 mm, 2.7 million particles) takes hours on 2 cores.
    extra=(--set resolution.per_diameter=12)
    [ "$quick" = --quick ] && extra=(--set resolution.per_diameter=8 --set run.end_time=0.002)
    "$poresph" run cases/sphere-3d-L14mm.toml "${extra[@]}" -o "$out/run" --overwrite --quiet
    plot timeseries "$out/run" "$out/fig3b.png"
    ;;
  fig4)
    for entry in "${spheres[@]}"; do
      IFS=: read -r name full coarse <<<"$entry"
      extra=(--set resolution.per_diameter="$coarse")
      [ "$quick" = --quick ] && extra+=(--set run.end_time=0.002)
      "$poresph" permeability "cases/sphere-3d-$name.toml" --forces 0.61,1.23,2.45,4.9,9.8 "${extra[@]}" \
        -o "$out/$name" --overwrite
      plot darcy "$out/$name" "$out/fig4-$name.png"
      [ "$quick" = --quick ] && break
    done
    ;;
  fig6)
    dirs=()
    for entry in "${spheres[@]}"; do
      IFS=: read -r name full coarse <<<"$entry"
      if [ "$quick" = --quick ]; then extra=(--set resolution.per_diameter="$coarse" --set run.end_time=0.002)
      else extra=(--set resolution.per_diameter="$full"); fi
      "$poresph" run "cases/sphere-3d-$name.toml" "${extra[@]}" -o "$out/$name" --overwrite --quiet
      dirs+=("$out/$name")
      [ "$quick" = --quick ] && [ ${#dirs[@]} -ge 2 ] && break
    done
    plot fractions "$out/fig6.png" "${dirs[@]}"
    table "${dirs[@]}" | tee "$out/table.md"
    ;;
  fig6-2d)
    # Square arrays of cylinders over Sangani & Acrivos' range; per fraction the
    # first resolution whose cell of whole spacings keeps the fraction to 1 %.
    dirs=()
    fractions=(0.05 0.1 0.2 0.3 0.4 0.5 0.6 0.7) resolutions=(32 30 34 28 36 26)
    [ "$quick" = --quick ] && fractions=(0.1 0.3) resolutions=(12 10 14)
    for wall in dummy paper; do
      for c in "${fractions[@]}"; do
        for n in "${resolutions[@]}"; do
          args=(--set cell.solid_fraction="$c" --set resolution.per_diameter="$n" --set numerics.wall_model="$wall"
                --set run.solver=march)
          "$poresph" check cases/cylinder-2d-0.064.toml "${args[@]}" >/dev/null 2>&1 || continue
          [ "$quick" = --quick ] && args+=(--set run.end_time=0.005)
          "$poresph" run cases/cylinder-2d-0.064.toml "${args[@]}" -o "$out/$wall-$c" --overwrite --quiet
          dirs+=("$out/$wall-$c")
          break
        done
      done
      [ "$wall" = dummy ] && plot fractions "$out/fig6-2d.png" "${dirs[@]}"
    done
    table "${dirs[@]}" | tee "$out/table.md"
    ;;
  slice)
    extra=(--set output.snapshot_interval=1.0 --set resolution.per_diameter=24)
    [ "$quick" = --quick ] && extra+=(--set resolution.per_diameter=8 --set run.end_time=0.002)
    "$poresph" run cases/sphere-3d-c0.155.toml "${extra[@]}" -o "$out/run" --overwrite --quiet
    plot slice "$out/run" "$out/slice.png"
    ;;
  *)
    echo "tools/figures.sh: unknown figure '$fig' (fig2b, fig3b, fig4, fig6, fig6-2d, slice)" >&2
    exit 2
    ;;
esac
echo "figures in $out"
