"""resolution.lattice_shift and `poresph convergence --shifts`, with the real
executable on the default case (2D cylinder, solid fraction 0.064).

usage: lattice_shift.py PORESPH CASE OUT

- A shift by whole spacings is a translation of the discrete problem: the
  particle counts and, marched for 0.02 s (3200 steps, deterministic where
  the steady solver's stopping point is not), U_s equal the unshifted run's
  to round-off.
- A shift by part of a spacing moves the grain against the lattice: result.json
  echoes the centre as placed, and U_s changes (the lattice phase).
- `convergence --shifts 3` runs the sequence lattice_shift_sample gives (0,
  then Roberts' R_2) and its convergence_shifts.csv holds the mean of the
  three k, their spread and the mean's standard error.
"""
import csv
import json
import math
import subprocess
import sys

exe, case, out = sys.argv[1:4]
dx = 0.00025  # 16 per diameter
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(name, shift):
    cmd = [exe, "run", case, "-o", f"{out}/{name}", "--overwrite", "--quiet", "--set", f"resolution.spacing={dx}",
           "--set", f"resolution.lattice_shift=[{shift[0]}, {shift[1]}]", "--set", "run.solver=march",
           "--set", "run.end_time=0.02", "--set", "run.steady_tolerance=0"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit {done.returncode}\n{done.stdout}{done.stderr}")
    return json.load(open(f"{out}/{name}/result.json"))


plain, whole, part = run("plain", (0, 0)), run("whole", (1, -2)), run("part", (0.5, 0.25))
k0, k1, k2 = (r["permeability"]["k_m2"] for r in (plain, whole, part))
check(abs(k1 / k0 - 1) < 1e-12, f"shift (1, -2): k at 0.02 s {k1:.9g} against {k0:.9g} m^2 unshifted ({k1 / k0 - 1:+.1e})")
check(whole["particles"] == plain["particles"], f"shift (1, -2): the same particle counts {whole['particles']}")
centre = part["scene"]["grain"][0]["centre"]
check(all(abs(c - e) < 1e-12 for c, e in zip(centre, (0.007 + 0.5 * dx, 0.007 + 0.25 * dx))),
      f"shift (0.5, 0.25): centre echoed as placed {centre}")
check(part["scene"]["resolution"]["lattice_shift"] == [0.5, 0.25], "shift (0.5, 0.25) echoed")
check(abs(k2 / k0 - 1) > 1e-4, f"shift (0.5, 0.25): k at 0.02 s {k2:.6g} m^2, {k2 / k0 - 1:+.2e} from the unshifted")

study = f"{out}/study"
cmd = [exe, "convergence", case, "--per-diameter", "8", "--shifts", "3", "-o", study, "--overwrite", "-q"]
done = subprocess.run(cmd, capture_output=True, text=True)
if done.returncode != 0:
    sys.exit(f"{' '.join(cmd)}: exit {done.returncode}\n{done.stdout}{done.stderr}")
rows = list(csv.DictReader(open(f"{study}/convergence.csv")))
g = 1.324717957244746  # x^3 = x + 1
expected = [((j / g) % 1, (j / g**2) % 1) for j in range(3)]
got = [(float(r["lattice_shift_x"]), float(r["lattice_shift_y"])) for r in rows]
check(len(rows) == 3 and all(abs(a - b) < 1e-9 for e, s in zip(expected, got) for a, b in zip(e, s)),
      f"convergence --shifts 3: shifts {got}")
ks = [float(r["k_m2"]) for r in rows]
mean = sum(ks) / 3
spread = math.sqrt(sum((k - mean) ** 2 for k in ks) / 2)
means = list(csv.DictReader(open(f"{study}/convergence_shifts.csv")))
check(len(means) == 1 and abs(float(means[0]["k_mean_m2"]) / mean - 1) < 1e-9, f"mean k {mean:.6g} m^2")
check(abs(float(means[0]["k_spread_m2"]) / spread - 1) < 1e-6
      and abs(float(means[0]["k_standard_error_m2"]) / (spread / math.sqrt(3)) - 1) < 1e-6,
      f"spread {spread:.3g} m^2 and standard error {spread / math.sqrt(3):.3g} m^2")
check("mean of 3 shifts" in done.stdout, "the summary prints the mean")
sys.exit(1 if failures else 0)
