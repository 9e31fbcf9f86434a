#!/usr/bin/env python3
"""Where a step's time goes, from a Google Benchmark JSON file of poresph_bench.

Usage: harness_report.py [--dim 2|3] [--traversal team|range] BENCH.json [...]

For each size of one traversal (cell-ordered particles, Verlet list) prints the force kernel (time, pair interactions/s, particle-steps/s),
the dummy-wall kernel, a whole step (batched as a run takes it), the rest of
the step (the integrator's kernels, step control and the guards: step minus
the two pair kernels: a difference of separately measured times, which noise
can make negative when it is small), and the neighbour rebuild (cell list, reorder, Verlet
list) with its cost in steps.
"""
import argparse
import json
import re
import sys


def main():
    ap = argparse.ArgumentParser(description="Where a step's time goes, from poresph_bench JSON output.")
    ap.add_argument("--dim", choices=["2", "3"], default="3")
    ap.add_argument("--traversal", choices=["team", "range"], default="team")
    ap.add_argument("files", nargs="+")
    args = ap.parse_args()
    dim = args.dim
    benchmarks = []
    for name in args.files:
        with open(name) as f:
            benchmarks += json.load(f)["benchmarks"]
    rows = {}
    variant = "0/1/0" if args.traversal == "team" else "1/1/0"
    pattern = re.compile(r"BM_(\w+)<" + dim + r">/(\d+)/" + variant + "/manual_time$")
    for b in benchmarks:
        m = pattern.match(b["name"])
        if not m or b.get("run_type", "iteration") != "iteration":
            continue
        scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
        per_step = b["real_time"] * scale / b.get("steps_per_iteration", 1)
        rows.setdefault(int(m.group(2)), {})[m.group(1)] = dict(b, ms=per_step)
    if not rows:
        sys.exit(f"harness_report.py: no {dim}D {args.traversal}-traversal benchmarks in {', '.join(args.files)}")
    print(f"{dim}D, {args.traversal} traversal, per step (ms); rates per second")
    print("| particles | force pass | pairs/s | particle-steps/s | of which wall kernel | whole step | particle-steps/s "
          "| rest of step | rebuild (steps) |")
    print("|---|---|---|---|---|---|---|---|---|")
    dash = "-"
    for n in sorted(rows):
        r = rows[n]
        force, wall, step, binning = (r.get(k) for k in ("ForceKernel", "WallKernel", "Step", "Binning"))
        particles = next(iter(r.values()))["particles"]
        cells = [f"{particles:.3g}"]
        cells += [f"{force['ms']:.3g}", f"{force['pairs_per_s']:.3g}", f"{force['particle_steps_per_s']:.3g}"] \
            if force else [dash] * 3
        cells.append(f"{wall['ms']:.3g}" if wall else dash)
        cells += [f"{step['ms']:.3g}", f"{step['particle_steps_per_s']:.3g}"] if step else [dash] * 2
        cells.append(f"{step['ms'] - force['ms']:.3g}" if step and force else dash)
        cells.append(f"{binning['ms']:.3g} ({binning['ms'] / step['ms']:.2g})" if binning and step else dash)
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
