#!/usr/bin/env bash
# The cost of one permeability estimate, poresph against PySPH, on PySPH's
# lattice_cylinders example (Morris et al. 1997; square array of cylinders,
# solid fraction 0.1257, 100 x 100 particles): PySPH runs its own example to
# its own end time (tf = 1000 s, transport-velocity scheme, moving
# particles); poresph runs cases/lattice-cylinders-pysph.toml on fixed
# particles until the superficial velocity is steady to 0.2 % (at this sound
# speed, 10 U_max, the pressure that drives the flow round the cylinder
# varies the density by about 6 %, so its density bound is raised to 0.2). Both
# permeabilities, k = nu U_s / fx with U_s the superficial velocity, are
# compared with the exact value (Sangani & Acrivos 1982, as poresph reports
# it). Both codes use this machine's cores with OpenMP.
#   usage: perf/pysph_permeability.sh   (from the repository root; about 3 minutes)
set -euo pipefail
source "$(dirname "$0")/pysph-setup.sh"

OMP_PROC_BIND=spread OMP_PLACES=threads $build/src/poresph run cases/lattice-cylinders-pysph.toml \
  --set numerics.particles=fixed --set run.end_time=5000 --set run.steady_tolerance=0.002 \
  --set run.steady_window=100 --set numerics.density_bound=0.2 -o "$work/poresph" --quiet >/dev/null

# PySPH: compile once (a few steps), then the full run with one output at the end.
warm_pysph
OMP_NUM_THREADS=$threads /usr/bin/python3 "$example" --openmp --pfreq 1000000 -d "$work/pysph" >"$work/pysph.log" 2>&1

/usr/bin/python3 - "$work" "$threads" <<'PY'
import glob, json, re, sys
from pysph.solver.utils import load
work, threads = sys.argv[1], sys.argv[2]
r = json.load(open(f"{work}/poresph/result.json"))
exact = r["permeability"]["reference_m2"]
nu, fx, L = 1e-6, 1.5e-7, 0.1
last = sorted(glob.glob(f"{work}/pysph/lattice_cylinders_*.hdf5") + glob.glob(f"{work}/pysph/lattice_cylinders_*.npz"),
              key=lambda f: int(re.findall(r"_(\d+)\.", f)[-1]))[-1]
data = load(last)
fluid = data["arrays"]["fluid"]
us = (fluid.m / fluid.rho * fluid.u).sum() / (L * L)
k_pysph = nu * us / fx
t_pysph = float(re.search(r"Run took: ([0-9.e+-]+) secs", open(f"{work}/pysph.log").read()).group(1))
print(f"lattice_cylinders permeability, solid fraction 0.1257, exact k = {exact:.4g} m^2 ({r['permeability']['reference_source']})")
print(f"  PySPH 1.0b1 (TVF, moving, to t = {data['solver_data']['t']:.0f} s): k = {k_pysph:.4g} m^2, "
      f"error {100 * (k_pysph / exact - 1):+.2f} %, {t_pysph:.1f} s ({threads} threads)")
print(f"  poresph (fixed particles, {r['status']} at t = {r['simulated_time_s']:.0f} s): k = {r['permeability']['k_m2']:.4g} m^2, "
      f"error {100 * r['permeability']['relative_error']:+.2f} %, {r['wall_time_s']:.1f} s ({threads} threads)")
print(f"  run-time ratio PySPH / poresph: {t_pysph / r['wall_time_s']:.1f}")
PY
