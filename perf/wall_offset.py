#!/usr/bin/env python3
"""Plane Poiseuille flow with its walls at offsets to the particle lattice,
against the exact solution: the no-slip position of each wall model.

usage: wall_offset.py PORESPH [--spacings 8,16,32] [--offsets 0,0.25,0.37,0.5]
                             [--surfaces lattice,exact] [--work DIR]
                             [--max-rms PERCENT] [--min-order P]
                             [--max-us PERCENT] [--min-us-order P]

With --max-rms it exits 1 when a run's rms velocity error at the finest
spacing exceeds PERCENT, or a run fails; with --min-order, when the rms error
falls slower than spacing^P from the second-finest to the finest spacing
(the test walls.exact_offset). --max-us checks the error of U_s at the
coarsest spacing, --min-us-order its order between the two finest, as for
the rms error (the test walls.exact_flux). An offset whose errors at both
are below 1e-3 % (the steady solve's tolerance) is exact and has no order.

Per run it prints the error of U_s (superficial velocity, hence of k, as
result.json's permeability gives it: over the true fluid region for exact
walls, the particles' midpoint sum for lattice walls), the
rms error of the fluid particles' velocities against the exact profile
(relative to its maximum) and the error of the lattice's midpoint rule for
U_s on the exact profile (the quadrature part of the U_s error), with the
steady solver's iterations and the wall time. The channel is W = 1 mm
wide, both walls offset by delta spacings from a lattice half-line (first
fluid rows at (0.5 - delta) and (0.5 + delta) spacings from the walls).
"""
import argparse
import json
import os
import subprocess
import tempfile
import time

import h5py
import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("poresph")
ap.add_argument("--spacings", default="8,16,32")
ap.add_argument("--offsets", default="0,0.25,0.37,0.5")
ap.add_argument("--surfaces", default="lattice,exact")
ap.add_argument("--work", default=None)
ap.add_argument("--set", action="append", default=[], help="extra scene overrides")
ap.add_argument("--max-rms", type=float, default=None)
ap.add_argument("--min-order", type=float, default=None)
ap.add_argument("--max-us", type=float, default=None)
ap.add_argument("--min-us-order", type=float, default=None)
a = ap.parse_args()
rms_of = {}  # (spacings, offset, surface) -> rms error [%]
us_of = {}  # (spacings, offset, surface) -> U_s error [%]
failed = False
work = a.work or tempfile.mkdtemp(prefix="wall_offset_")
os.makedirs(work, exist_ok=True)

W, nu, rho, g = 1e-3, 1e-6, 1000.0, 1e-4  # m, m^2/s, kg/m^3, m/s^2
print(f"{'spacings':>8} {'offset':>6} {'surface':>8} {'U_s error':>10} {'rms u err':>10} {'midpoint':>9}"
      f" {'iters':>6} {'wall s':>7}")
for n in [int(x) for x in a.spacings.split(",")]:
    dx = W / n
    t = 4 * dx  # wall thickness: beyond the kernel support
    for delta in [float(x) for x in a.offsets.split(",")]:
        lo = t + delta * dx
        Ly = W + 2 * t
        for surface in a.surfaces.split(","):
            name = f"n{n}_d{delta}_{surface}"
            scene = os.path.join(work, name + ".toml")
            open(scene, "w").write(f"""[scene]
name = "{name}"
dimension = 2
[cell]
size = [{6 * dx!r}, {Ly!r}]
[[wall]]
axis = "y"
from = 0.0
to = {lo!r}
[[wall]]
axis = "y"
from = {lo + W!r}
to = {Ly!r}
[resolution]
spacing = {dx!r}
[fluid]
density = {rho}
viscosity = {rho * nu}
sound_speed = "auto"
[forcing]
body_force = [{g}, 0.0]
[numerics]
particles = "fixed"
wall_surface = "{surface}"
[run]
solver = "steady"
residual_tolerance = 1e-6
steady_tolerance = 1e-5
max_iterations = 20000
[output]
snapshot_interval = 1.0
""")
            out = os.path.join(work, name)
            args = [a.poresph, "run", scene, "-o", out, "--overwrite", "-q"]
            for kv in a.set:
                args += ["--set", kv]
            start = time.time()
            p = subprocess.run(args, capture_output=True, text=True)
            wall = time.time() - start
            if p.returncode != 0:
                print(f"{n:>8} {delta:>6} {surface:>8}  failed (exit {p.returncode}): {p.stderr.strip()[:200]}")
                failed = True
                continue
            r = json.load(open(os.path.join(out, "result.json")))
            us = r["permeability"]["superficial_velocity_m_per_s"]
            exact_us = g * W ** 3 / (12 * nu) / Ly
            with h5py.File(os.path.join(out, "snapshot_000000.h5")) as f:
                fluid = f["type"][...] == 0
                y = f["position"][...][fluid, 1]
                u = f["velocity"][...][fluid, 0]
            yy = y - lo
            exact = g / (2 * nu) * yy * (W - yy)
            umax = g * W ** 2 / (8 * nu)
            rms = np.sqrt(np.mean((u - exact) ** 2)) / umax
            midpoint = exact.sum() * dx * dx / (6 * dx * Ly)
            rms_of[(n, delta, surface)] = 100 * rms
            us_of[(n, delta, surface)] = 100 * (us / exact_us - 1)
            print(f"{n:>8} {delta:>6} {surface:>8} {100 * (us / exact_us - 1):>+9.3f}% {100 * rms:>9.3f}%"
                  f" {100 * (midpoint / exact_us - 1):>+8.3f}% {r['steady_solver']['iterations']:>6} {wall:>7.2f}")

import math

ns = sorted({k[0] for k in rms_of})


# Errors below this [%] are the steady solve's own (run.steady_tolerance =
# 1e-5 of U_s): the profile is exact there and has no order to measure.
FLOOR = 1e-3


def order_ok(errors, key, what, min_order):
    """Whether `what`'s error falls at min_order or more from the second-finest to the finest spacing."""
    fine, coarse = ns[-1], ns[-2]
    e_fine, e_coarse = abs(errors[(fine,) + key]), abs(errors[(coarse,) + key])
    label = f"{key[1]} walls at offset {key[0]}: {what} error"
    if max(e_fine, e_coarse) < FLOOR:
        print(f"{label} below {FLOOR} % at {coarse} and {fine} spacings")
        return True
    p = math.log(e_coarse / e_fine) / math.log(fine / coarse)
    print(f"{label} falls at order {p:.2f} from {coarse} to {fine} spacings")
    if p < min_order:
        print(f"FAIL: order {p:.2f} < {min_order}")
    return p >= min_order


for (n, delta, surface), e in sorted(rms_of.items()):
    key = (delta, surface)
    finest = n == ns[-1] and len(ns) > 1 and (ns[-2],) + key in rms_of
    if a.max_rms is not None and n == ns[-1] and e > a.max_rms:
        print(f"FAIL: {surface} walls at offset {delta}: rms error {e:.3f} % at {n} spacings > {a.max_rms} %")
        failed = True
    if a.min_order is not None and finest and not order_ok(rms_of, key, "rms", a.min_order):
        failed = True
    u = us_of[(n, delta, surface)]
    if a.max_us is not None and n == ns[0] and abs(u) > a.max_us:
        print(f"FAIL: {surface} walls at offset {delta}: U_s error {u:+.3f} % at {n} spacings beyond {a.max_us} %")
        failed = True
    if a.min_us_order is not None and finest and not order_ok(us_of, key, "U_s", a.min_us_order):
        failed = True
raise SystemExit(1 if failed else 0)
