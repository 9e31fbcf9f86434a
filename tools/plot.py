#!/usr/bin/python3
"""Plots of poresph output (PNG, matplotlib), restylable from the CSV/JSON:

  plot.py timeseries RUN_DIR [OUT.png]   velocities and kinetic energy against time (paper Fig. 3b)
  plot.py darcy DIR [OUT.png]            steady U_s against body force with the fit (paper Fig. 4)
  plot.py convergence DIR [OUT.png]      error against run time, log-log
  plot.py kinetic DIR [OUT.png]          steady kinetic energy against particle size (paper Fig. 2b)
  plot.py fractions OUT.png RUN_DIR...   k against solid fraction, SPH and exact (paper Fig. 6)
  plot.py slice RUN_DIR [OUT.png]        velocity on the plane through the grain centre (paper Figs. 3a, 5)

RUN_DIR is a `poresph run` output, DIR a `poresph permeability` or
`poresph convergence` output. Run with Debian's /usr/bin/python3.
"""
import glob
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
    fig, ax = plt.subplots(figsize=(5.5, 4))
    solvers = sorted({r.get("solver", "march") for r in data})
    for solver, colour in zip(solvers, ("C0", "C1")):
        mine = [r for r in data if r.get("solver", "march") == solver]
        wall = [float(r["wall_time_s"]) for r in mine]
        for key, style, grain in (("relative_error", "o-", "nominal grain"),
                                  ("relative_error_discrete", "s--", "discretised grain")):
            ax.loglog(wall, [max(abs(float(r[key])), 1e-5) for r in mine], style, color=colour,
                      label=f"{solver}, {grain}")
        for r, w in zip(mine, wall):
            ax.annotate(f"D/dx={r['per_diameter']}", (w, max(abs(float(r["relative_error"])), 1e-5)), fontsize=7)
    ax.set_xlabel("run time [s]")
    ax.set_ylabel("|relative error of k|")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=150)


def kinetic(run, out):
    data = rows(f"{run}/convergence.csv")
    dx = [1e3 * float(r["spacing_m"]) for r in data]
    ke = [float(r["kinetic_energy_J"]) for r in data]
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot(dx, ke, "o-")
    ax.set_xlabel("particle spacing dx [mm]")
    ax.set_ylabel("kinetic energy at the end [J] (2D: per m of depth)")
    ax.set_xlim(left=0)
    fig.tight_layout()
    fig.savefig(out, dpi=150)


# The paper's own SPH permeabilities (Pereira et al., Fig. 6), for comparison.
PAPER_SPH = [(0.012, 3.4e-5), (0.5236, 1.3e-7)]


def fractions(out, runs):
    res = sorted((json.load(open(f"{r}/result.json")) for r in runs), key=lambda r: r["permeability"]["solid_fraction"])
    c = [r["permeability"]["solid_fraction"] for r in res]
    dim = res[0]["scene"]["dimension"]
    exact = "exact: Zick & Homsy, Sangani & Acrivos" if dim == 3 else "exact: Sangani & Acrivos, Drummond & Tahir"
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.semilogy(c, [r["permeability"]["reference_m2"] for r in res], "s-", mfc="none", label=exact)
    ax.semilogy(c, [r["permeability"]["k_m2"] for r in res], "o", label="poresph")
    if dim == 3:
        ax.semilogy(*zip(*PAPER_SPH), "x", ms=9, label="Pereira et al. SPH")
    ax.set_xlabel("solid fraction")
    ax.set_ylabel("permeability k [m$^2$]")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=150)


def slice(run, out):
    import h5py
    import numpy as np

    info = json.load(open(f"{run}/result.json"))
    scene = info["scene"]
    snaps = sorted(glob.glob(f"{run}/snapshot_*.h5"))
    if not snaps:
        sys.exit(f"{run}: no snapshot_*.h5 (set output.snapshot_interval)")
    f = h5py.File(snaps[-1], "r")
    x, v, fluid = f["position"][:], f["velocity"][:], f["type"][:].ravel() == 0
    dim, dx = scene["dimension"], scene["spacing_m"]
    force = np.array(scene["body_force_m_per_s2"][:3] + [0.0] * (3 - len(scene["body_force_m_per_s2"])))
    axis = int(np.argmax(abs(force)))
    centre = scene["solids"][0]["centre_m"] if scene["solids"] else [0.5 * L for L in scene["cell_size_m"]]
    # In 3D, the plane normal to the first axis other than the flow's, through the grain centre.
    keep = fluid.copy()
    shown = [d for d in range(dim) if d != axis][:1] + [axis]
    if dim == 3:
        normal = [d for d in range(3) if d != axis][1]
        keep &= abs(x[:, normal] - centre[normal]) < 0.5 * dx
    u = v[keep, axis] * np.sign(force[axis])
    fig, ax = plt.subplots(figsize=(5, 4.5))
    sc = ax.scatter(1e3 * x[keep, shown[0]], 1e3 * x[keep, shown[1]], c=u, s=max(4.0, 4e4 / max(keep.sum(), 1)),
                    marker="s", cmap="viridis")
    fig.colorbar(sc, label="velocity along the body force [m/s]")
    ax.set_aspect("equal")
    axes = "xyz"
    ax.set_xlabel(f"{axes[shown[0]]} [mm]")
    ax.set_ylabel(f"{axes[shown[1]]} [mm]")
    ax.set_title(f"t = {f.attrs['time']:.3g} s", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=150)


if __name__ == "__main__":
    kinds = ("timeseries", "darcy", "convergence", "kinetic", "fractions", "slice")
    if len(sys.argv) < 3 or sys.argv[1] not in kinds:
        sys.exit(__doc__)
    if sys.argv[1] == "fractions":
        fractions(sys.argv[2], sys.argv[3:])
        print(sys.argv[2])
        sys.exit(0)
    kind, run = sys.argv[1], sys.argv[2]
    out = sys.argv[3] if len(sys.argv) > 3 else f"{run}/{kind}.png"
    globals()[kind](run, out)
    print(out)
