#!/usr/bin/python3
"""Stability map: for each wall model and time-step factor, the largest factor
at which the 2D stress scene (cylinder array, 8 particles per diameter, moving
particles, the paper's forcing) stays stable for a fixed number of steps,
found by bisection, the other factors at their defaults. Each factor is
probed on a variant where its limit binds, the force factor switched off
(force_number = 1000) for the other two: the acoustic one at mu = 0.01 Pa s
(at the scene's 1 Pa s the viscous limit binds first), the viscous one at
mu = 100 Pa s, the acoustic-damping one at mu = 0.01 Pa s over 0.1 s of
flow (fixed particles, c = 50 m/s; the others probe moving particles for a
fixed number of steps, too few to see the slow growth it bounds, so the
acoustic-damping limit is switched off there). The force limit does not
bind in weakly compressible flow (it needs accelerations near c^2 / h,
1.5e5 m/s^2 here), so it is probed
with the acoustic and viscous limits switched off: the force criterion alone
must then keep the run stable. Prints a Markdown table with each default's
margin; exits non-zero if a default exceeds half of its limit.

  usage: cases/stress/stability_map.py [PORESPH_EXE] [STEPS]   (from the repository root)
"""
import os
import subprocess
import sys
import tempfile

exe = sys.argv[1] if len(sys.argv) > 1 else "build/openmp/src/poresph"
steps = int(sys.argv[2]) if len(sys.argv) > 2 else 400
scene = "cases/stress/base-2d.toml"
# factor key, its default, and what else is raised so it limits dt
off = "numerics.force_number=1000"
no_damping = "numerics.damping_number=1000"
factors = [("numerics.cfl", 0.2, ["fluid.viscosity=0.01", off, no_damping]),
           ("numerics.viscous_number", 0.0625, ["fluid.viscosity=100", off]),
           ("numerics.viscous_number", 0.0625 / 3, ["fluid.viscosity=100", "numerics.viscosity=cleary", off]),
           ("numerics.force_number", 0.03, ["numerics.cfl=1000", "numerics.viscous_number=1000", no_damping]),
           # The slow growth it guards against shows only over thousands of
           # steps: probed over 0.1 s of fixed-particle flow (about 10^5 steps
           # at the default), where it is the most sensitive.
           ("numerics.damping_number", 0.7, ["fluid.viscosity=0.01", "fluid.sound_speed=50", "numerics.cfl=1000", off,
                                             "numerics.particles=fixed", "run.end_time=0.1", "run.max_steps=100000000"])]
env = dict(os.environ, OMP_PROC_BIND=os.environ.get("OMP_PROC_BIND", "false"))


def stable(out, wall, key, value, variant):
    args = [exe, "run", scene, "-o", out, "--overwrite", "--quiet", "--set", "numerics.particles=moving",
            "--set", f"numerics.wall_model={wall}", "--set", f"run.max_steps={steps}", "--set", "run.end_time=100",
            "--set", "run.steady_tolerance=0"]
    for assignment in [f"{key}={value}"] + variant:
        args += ["--set", assignment]
    status = subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env).returncode
    if status not in (0, 3):
        sys.exit(f"{' '.join(args)}: exit {status}")
    return status == 0


print(f"Stability map: {scene}, moving particles, {steps} steps, position Verlet")
print("| wall model | factor | default | largest stable | default / limit |")
print("|---|---|---|---|---|")
worst = 0.0
with tempfile.TemporaryDirectory() as tmp:
    for wall in ("dummy", "paper"):
        for key, default, variant in factors:
            lo, hi = 0.0, 16.0 * default
            if stable(tmp, wall, key, hi, variant):
                lo = hi  # stable up to the probe's ceiling
            else:
                lo, value = 0.0, default
                if stable(tmp, wall, key, value, variant):
                    lo = value
                for _ in range(7):
                    mid = 0.5 * (lo + hi) if lo > 0 else 0.25 * hi
                    if stable(tmp, wall, key, mid, variant):
                        lo = mid
                    else:
                        hi = mid
            ratio = default / lo if lo > 0 else float("inf")
            worst = max(worst, ratio)
            limit = f">= {lo:.3g}" if lo == 16.0 * default else f"{lo:.3g}"
            where = ", ".join(variant) or "as is"
            print(f"| {wall} | `{key.split('.')[1]}` ({where}) | {default:.4g} | {limit} | {ratio:.2f} |")
print(f"largest default / limit: {worst:.2f} ({'within' if worst <= 0.5 else 'NOT within'} half of the limit)")
sys.exit(0 if worst <= 0.5 else 1)
