#!/usr/bin/env bash
# The stress suite: stiff and extreme cases, each with what it stresses and
# what counts as a pass, run through the real executable; prints a table.
#   usage: cases/stress/run.sh [--reduced] [PORESPH_EXE]   (from the repository root)
# Pass means a stable, bounded result within the stated bounds, or, where the
# case is meant to fail, an early stop (exit 3) or rejection (exit 2) with a
# one-line diagnosis. --reduced runs the cases that take seconds (CI).
set -uo pipefail
reduced=0
[ "${1:-}" = "--reduced" ] && { reduced=1; shift; }
exe=${1:-build/openmp/src/poresph}
dir=cases/stress
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export OMP_PROC_BIND=${OMP_PROC_BIND:-false}
failures=0

# json FILE EXPR: evaluates a Python expression on the result as r, with the
# run's time series as ts (a list of rows, float values, the limiter dropped)
# and drift(column) = relative change of a column's mean from the third to
# the last quarter of the rows (window means, so that acoustic ripple cancels).
json() {
  /usr/bin/python3 -c "
import csv, json, os, sys
r = json.load(open(sys.argv[1]))
ts = [{k: float(v) for k, v in row.items() if k != 'dt_limiter'}
      for row in csv.DictReader(open(os.path.join(os.path.dirname(sys.argv[1]), 'timeseries.csv')))]
def drift(col):
    q = len(ts) // 4
    a = sum(r[col] for r in ts[2 * q:3 * q]) / max(q, 1)
    b = sum(r[col] for r in ts[3 * q:]) / max(len(ts) - 3 * q, 1)
    return abs(b / a - 1) if a else abs(b)
print($2)" "$1"
}

# case NAME WANT CHECK BASE ARGS...: WANT is the expected exit status, or
# "0|3" where a stable bounded run and an early stop with a diagnosis both
# pass; CHECK is a Python condition on r (result.json) for a run that exits 0.
case_() {
  local name=$1 want=$2 check=$3 base=$4
  shift 4
  local start=$(date +%s.%N)
  # A hang is a failure too (exit 124 after 10 minutes).
  timeout 600 "$exe" run "$dir/$base" -o "$out/$name" --quiet "$@" >"$out/$name.log" 2>"$out/$name.err"
  local status=$? verdict=pass measured=""
  local secs=$(/usr/bin/python3 -c "print(f'{$(date +%s.%N) - $start:.1f}')")
  case "|$want|" in *"|$status|"*) ;; *) verdict=FAIL ;; esac
  if [ "$status" -ne 0 ]; then
    [ "$(grep -c . "$out/$name.err")" -eq 1 ] || verdict=FAIL
    measured=$(cut -c1-90 "$out/$name.err")
  elif [ -f "$out/$name/result.json" ]; then
    measured=$(json "$out/$name/result.json" "'steps %d, max drho/rho %.1e, k error %+.2f %%, Re %.2g, KE drift %.1e' % (r['steps'], r['final']['max_density_deviation'], 100*r.get('permeability',{}).get('relative_error',0), r.get('regime',{}).get('reynolds',0), drift('kinetic_energy_J'))")
    if [ -n "$check" ] && [ "$(json "$out/$name/result.json" "bool($check)")" != "True" ]; then verdict=FAIL; fi
  fi
  [ "$verdict" = pass ] || failures=$((failures + 1))
  printf '%-28s %-5s exit %d  %6ss  %s\n' "$name" "$verdict" "$status" "$secs" "$measured"
}

echo "poresph stress suite ($([ $reduced = 1 ] && echo reduced || echo full)), $exe"
# Viscosity 10 and 100 Pa s: the viscous dt limit dominates; Darcy says k does not depend on mu.
case_ viscosity-1 0 "abs(r['permeability']['relative_error']) < 0.03" base-2d.toml
case_ viscosity-10 0 "abs(r['permeability']['relative_error']) < 0.03" base-2d.toml --set fluid.viscosity=10 --set run.steady_window=0.002
case_ viscosity-100 0 "abs(r['permeability']['relative_error']) < 0.03" base-2d.toml --set fluid.viscosity=100 --set run.steady_window=0.0002 --set run.end_time=0.003
# Low sound speed, c = 5 and 3.5 V_max: density varies by several per cent:
# bounded and reported, or stopped at the density bound with a diagnosis.
case_ low-sound-speed-5 "0|3" "r['final']['max_density_deviation'] < 0.2" base-2d.toml --set fluid.sound_speed=0.5 --set numerics.density_bound=0.2
case_ low-sound-speed-3.5 "0|3" "r['final']['max_density_deviation'] < 0.2" base-2d.toml --set fluid.sound_speed=0.35 --set numerics.density_bound=0.2
# Coarse resolution: 4 particles per diameter still runs and reports its error.
case_ coarse-4-per-diameter 0 "abs(r['permeability']['relative_error']) < 0.15" base-2d.toml --set resolution.per_diameter=4
# A grain centred on the cell corner: it straddles every periodic seam.
case_ grain-on-seam 0 "abs(r['permeability']['relative_error']) < 0.03" grain-on-seam.toml
# A grain touching the cell boundary (and its periodic image from the other side).
case_ grain-touching-boundary 0 "abs(r['permeability']['relative_error']) < 0.03" grain-touching-boundary.toml
# Near-touching circles (solid fraction 0.766) whose 0.05 mm gap is below one spacing: rejected.
case_ unresolved-gap 2 "" base-2d.toml --set resolution.spacing=0.00045 --set "cell.size=[0.00405,0.00405]"
# All four time-step factors far above their limits: the run must stop with a diagnosis.
case_ dt-too-large 3 "" base-2d.toml --set numerics.cfl=4 --set numerics.viscous_number=1 --set numerics.force_number=1 --set numerics.damping_number=20 --set numerics.particles=moving
# A time step that moves particles farther than the neighbour skin allows
# (moving particles, cfl 1.7, paper walls): dt is capped at the skin and the
# run stops with a diagnosis (before the cap it rebuilt the lists forever).
case_ step-past-skin 3 "" base-2d.toml --set numerics.particles=moving --set numerics.wall_model=paper --set numerics.cfl=1.7 --set fluid.viscosity=0.01 --set numerics.force_number=1000 --set numerics.damping_number=1000 --set run.max_steps=300
# Low viscosity (0.01 Pa s, c = 50 m/s) at the default cfl: viscosity no longer
# damps the acoustic modes the integrator amplifies, so the acoustic-damping
# limit must set dt (without it the run stops at t = 0.072 s).
case_ low-viscosity 0 "r['final']['max_density_deviation'] < 1e-3" base-2d.toml --set fluid.viscosity=0.01 --set fluid.sound_speed=50 --set run.end_time=0.08 --set run.steady_tolerance=0
# The same at 6 per diameter, where the dummy walls fed an acoustic mode
# growing at 177 /s whatever dt was (stopped at t = 0.055 s) until the dummy
# particles handed their compression back to the fluid (test LinearModes).
case_ low-viscosity-6-per-diameter 0 "r['final']['max_density_deviation'] < 1e-3" base-2d.toml --set fluid.viscosity=0.01 --set fluid.sound_speed=50 --set resolution.per_diameter=6 --set run.end_time=0.1 --set run.steady_tolerance=0
# Exact walls marched at low viscosity in 3-spacing throats: bounded to the end.
case_ low-viscosity-exact-walls 0 "r['steps'] > 40000 and r['final']['max_density_deviation'] < 1e-3" dense-exact-walls.toml
# Touching spheres (0.5236): fluid trapped at the contacts; stable and bounded.
case_ touching-spheres 0 "r['final']['max_density_deviation'] < 0.05 and r['permeability']['k_m2'] > 0" base-3d.toml
if [ $reduced = 0 ]; then
  # Re ~ 100: moving particles stay bounded (since the acoustic-damping
  # limit), and so does Eulerian (fixed with convection) since its convective
  # terms are skew-symmetric (before, it stopped at t = 0.16 s).
  case_ high-reynolds 0 "r['regime']['reynolds'] > 10 and r['final']['max_density_deviation'] < 0.05" base-2d.toml --set numerics.particles=moving --set fluid.viscosity=0.01 --set fluid.sound_speed=50 --set run.end_time=0.2 --set run.steady_tolerance=0
  case_ high-reynolds-eulerian 0 "r['regime']['reynolds'] > 10 and r['final']['max_density_deviation'] < 1e-2" base-2d.toml --set numerics.particles=eulerian --set fluid.viscosity=0.01 --set fluid.sound_speed=50 --set run.end_time=0.2 --set run.steady_tolerance=0
  # 10^5 steps at rest: no drift of mass, energy or mean density.
  case_ long-rest 0 "r['steps'] >= 100000 and r['final']['kinetic_energy_J'] < 1e-20 and r['final']['max_density_deviation'] < 1e-12" base-2d.toml --set "forcing.body_force=[0.0,0.0]" --set run.max_steps=100000 --set run.end_time=100 --set run.steady_tolerance=0
  # 10^5 steps in steady flow on fixed particles: the kinetic energy and the
  # density do not drift once steady (mass is carried by particles of fixed
  # mass). Bound: the acoustic ripple of the kinetic energy here, whose range
  # was 9e-5 of its mean (measured over 1 s at 5 ms samples) before the dummy
  # walls handed their compression back; the drift is now 7e-7.
  case_ long-steady-flow 0 "r['steps'] >= 100000 and drift('kinetic_energy_J') < 1e-4 and r['final']['max_density_deviation'] < 0.01" base-2d.toml --set run.max_steps=100000 --set run.end_time=100 --set run.steady_tolerance=0 --set output.sample_interval=0.005
  # The same with moving particles (the paper's method): it stays bounded, and
  # the drift that particle disorder causes is measured and printed, not hidden.
  case_ long-steady-moving 0 "r['steps'] >= 100000 and r['final']['max_density_deviation'] < 0.05" base-2d.toml --set numerics.particles=moving --set run.max_steps=100000 --set run.end_time=100 --set run.steady_tolerance=0 --set output.sample_interval=0.005
  # Fine resolution (the paper's 0.1 mm): 40 particles per diameter.
  case_ fine-40-per-diameter 0 "abs(r['permeability']['relative_error']) < 0.02" base-2d.toml --set resolution.per_diameter=40
fi
echo "$failures failed"
[ "$failures" -eq 0 ]
