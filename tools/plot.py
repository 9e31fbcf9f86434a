#!/usr/bin/python3
"""Plots of poresph output (PNG, matplotlib), restylable from the CSV/JSON:

  plot.py timeseries RUN_DIR [OUT.png]   velocities and kinetic energy against time (paper Fig. 3b)
  plot.py darcy DIR [OUT.png]            steady U_s against body force with the fit (paper Fig. 4)
  plot.py convergence DIR [OUT.png]      error against run time, log-log

RUN_DIR is a `poresph run` output, DIR a `poresph permeability` or
`poresph convergence` output. Run with Debian's /usr/bin/python3.
"""
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def timeseries(run, out):
    data = rows(f"{run}/timeseries.csv")
    t = [float(r["time_s"]) for r in data]
    fig, (a, b) = plt.subplots(2, 1, sharex=True, figsize=(6, 6))
    for key in data[0]:
        if key.startswith(("superficial_u", "plane_")):
            a.plot(t, [abs(float(r[key])) for r in data], label=key.replace("_m_per_s", "") + " [m/s]")
    a.set_ylabel("|velocity| [m/s]")
    a.legend(fontsize=8)
    b.plot(t, [float(r["kinetic_energy_J"]) for r in data])
    b.set_xlabel("time [s]")
    b.set_ylabel("kinetic energy [J]")
    fig.tight_layout()
    fig.savefig(out, dpi=150)


def darcy(run, out):
    data = rows(f"{run}/darcy.csv")
    info = json.load(open(f"{run}/permeability.json"))
    F = [float(r["body_force_m_per_s2"]) for r in data]
    U = [float(r["superficial_velocity_m_per_s"]) for r in data]
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot([0] + F, [0] + U, "o", label="poresph")
    ax.plot([0, max(F)], [0, info["slope_s"] * max(F)], "-", label=f"fit: k = {info['k_m2']:.3g} m$^2$")
    if info.get("reference_m2", 0) > 0:
        slope = info["reference_m2"] / info["k_m2"] * info["slope_s"]
        ax.plot([0, max(F)], [0, slope * max(F)], "--", label=f"exact: k = {info['reference_m2']:.3g} m$^2$")
    ax.set_xlabel("body force [m/s$^2$]")
    ax.set_ylabel("superficial velocity [m/s]")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=150)


def convergence(run, out):
    data = rows(f"{run}/convergence.csv")
    wall = [float(r["wall_time_s"]) for r in data]
    fig, ax = plt.subplots(figsize=(5, 4))
    for key, label in (("relative_error", "nominal grain"), ("relative_error_discrete", "discretised grain")):
        ax.loglog(wall, [max(abs(float(r[key])), 1e-5) for r in data], "o-", label=label)
    for r, w in zip(data, wall):
        ax.annotate(f"D/dx={r['per_diameter']}", (w, max(abs(float(r["relative_error"])), 1e-5)), fontsize=7)
    ax.set_xlabel("run time [s]")
    ax.set_ylabel("|relative error of k|")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=150)


if __name__ == "__main__":
    if len(sys.argv) < 3 or sys.argv[1] not in ("timeseries", "darcy", "convergence"):
        sys.exit(__doc__)
    kind, run = sys.argv[1], sys.argv[2]
    out = sys.argv[3] if len(sys.argv) > 3 else f"{run}/{kind}.png"
    globals()[kind](run, out)
    print(out)
