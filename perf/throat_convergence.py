#!/usr/bin/env python3
"""Periodic arrays with narrow throats against their exact permeability: the
2D square array of cylinders (Sangani & Acrivos 1982) and the 3D simple
cubic array of spheres (Zick & Homsy 1982), at several resolutions, with
each wall surface model, by the steady solver.

usage: throat_convergence.py PORESPH [--dim 2] [--fractions 0.6,0.7]
                                    [--per-diameter 32,48,64,96,128]
                                    [--surfaces lattice,exact] [--work DIR]
                                    [--max-error PERCENT] [--shifts N]

The cell side is fixed by the solid fraction (D = 4 mm) and the spacing is
the cell side over a whole number of spacings, so every run has exactly
the nominal solid fraction; D/dx is the nearest to each --per-diameter.
Prints the error of k against the exact value, the throat width in
spacings, the steady solver's iterations and the wall time. With
--max-error it exits 1 when a run fails or misses by more than PERCENT.
With --shifts N each row is run at N lattice shifts (resolution.lattice_shift,
the sequence of `poresph convergence --shifts`) and followed by their mean
error, its standard error and the spread (sample standard deviation).
"""
import argparse
import json
import math
import os
import subprocess
import tempfile
import time

ap = argparse.ArgumentParser()
ap.add_argument("poresph")
ap.add_argument("--dim", type=int, default=2)
ap.add_argument("--fractions", default="0.6,0.7")
ap.add_argument("--per-diameter", default="32,48,64,96,128")
ap.add_argument("--surfaces", default="lattice,exact")
ap.add_argument("--work", default=None)
ap.add_argument("--set", action="append", default=[], help="extra scene overrides")
ap.add_argument("--max-error", type=float, default=None)
ap.add_argument("--shifts", type=int, default=1)
a = ap.parse_args()


def lattice_shift(j):
    """poresph's lattice_shift_sample: Roberts' R_d sequence, 0 first."""
    g = 1.324717957244746 if a.dim == 2 else 1.220744084605760
    return [(j / g ** (d + 1)) % 1.0 for d in range(a.dim)]


failed = False
work = a.work or tempfile.mkdtemp(prefix="throats_")
os.makedirs(work, exist_ok=True)
D = 0.004
print(f"{'fraction':>8} {'D/dx':>7} {'throat':>7} {'surface':>8} {'k error':>9} {'iters':>6} {'wall s':>7}")
for phi in [float(x) for x in a.fractions.split(",")]:
    L = D * ((math.pi / (4 * phi)) ** 0.5 if a.dim == 2 else (math.pi / (6 * phi)) ** (1 / 3))
    if abs(L / D - 1) < 1e-6:
        L = D  # touching grains (0.785 in 2D, 0.5236 in 3D): the cell is the diameter
    for k in [int(x) for x in a.per_diameter.split(",")]:
        n = round(k * L / D)
        dx = L / n
        for surface in a.surfaces.split(","):
            errors = []
            for j in range(a.shifts):
                shift = lattice_shift(j)
                name = f"f{phi}_n{n}_{surface}" + (f"_s{j}" if a.shifts > 1 else "")
                scene = os.path.join(work, name + ".toml")
                open(scene, "w").write(f"""[scene]
name = "{name}"
dimension = {a.dim}
[cell]
size = [{", ".join([repr(L)] * a.dim)}]
[[grain]]
diameter = {D}
[resolution]
spacing = {dx!r}
lattice_shift = [{", ".join(repr(x) for x in shift)}]
[fluid]
density = 1000.0
viscosity = 1.0
sound_speed = "auto"
[forcing]
body_force = [{", ".join(["0.0"] * (a.dim - 1))}, -9.8]
[numerics]
particles = "fixed"
wall_surface = "{surface}"
{'grain_volume = "inside"' if surface == "exact" else ""}
[run]
solver = "steady"
steady_tolerance = 0.0002
max_iterations = 50000
""")
                out = os.path.join(work, name)
                args = [a.poresph, "run", scene, "-o", out, "--overwrite", "-q"]
                for kv in a.set:
                    args += ["--set", kv]
                start = time.time()
                p = subprocess.run(args, capture_output=True, text=True)
                wall = time.time() - start
                shift_text = f"  shift ({', '.join(f'{x:.3f}' for x in shift)})" if a.shifts > 1 else ""
                if p.returncode != 0:
                    print(f"{phi:>8} {D / dx:>7.1f} {'':>7} {surface:>8}  failed (exit {p.returncode}): "
                          f"{p.stderr.strip()[:200]}{shift_text}")
                    failed = True
                    continue
                r = json.load(open(os.path.join(out, "result.json")))
                gap = (L - D) / dx
                error = 100 * r["permeability"]["relative_error"]
                errors.append(error)
                if a.max_error is not None and abs(error) > a.max_error:
                    failed = True
                print(f"{phi:>8} {D / dx:>7.1f} {gap:>7.2f} {surface:>8} {error:>+8.3f}%"
                      f" {r['steady_solver']['iterations']:>6} {wall:>7.2f}{shift_text}", flush=True)
            if len(errors) > 1:
                m = sum(errors) / len(errors)
                sd = (sum((e - m) ** 2 for e in errors) / (len(errors) - 1)) ** 0.5
                print(f"{phi:>8} {D / dx:>7.1f} {'':>7} {surface:>8} {m:>+8.3f}% mean of {len(errors)} shifts,"
                      f" standard error {sd / len(errors) ** 0.5:.3f}, spread {sd:.3f}"
                      f" (range {min(errors):+.3f} to {max(errors):+.3f})", flush=True)
if a.max_error is not None:
    print("FAIL: an error beyond --max-error" if failed else f"all within {a.max_error} %")
    raise SystemExit(1 if failed else 0)
