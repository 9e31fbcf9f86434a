#!/usr/bin/python3
"""Plots of poresph output (PNG, matplotlib), restylable from the CSV/JSON:

  plot.py timeseries RUN_DIR [OUT.png]   velocities and kinetic energy against time (paper Fig. 3b); the
                                         steady solver's U_s and residual against iteration
  plot.py darcy DIR [OUT.png]            steady U_s against body force with the fit (paper Fig. 4)
  plot.py convergence DIR [OUT.png]      error against resolution (with order guides) and run time;
                                         with --shifts, each run and the mean with its standard error
  plot.py kinetic DIR [OUT.png]          steady kinetic energy against particle size (paper Fig. 2b)
  plot.py fractions OUT.png RUN_DIR...   k against solid fraction, SPH and exact (paper Fig. 6)
  plot.py slice RUN_DIR [OUT.png]        |u| and streamlines on the plane through the grain centre, from
                                         the last snapshot's grid fields (paper Figs. 3a, 5)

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
from matplotlib.ticker import MaxNLocator, NullFormatter  # noqa: E402


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def along_force(scene):
    """The forcing axis (largest component) and its sign."""
    force = scene["forcing"]["body_force"]
    axis = max(range(len(force)), key=lambda d: abs(force[d]))
    return axis, (1.0 if force[axis] >= 0 else -1.0)


def timeseries(run, out):
    data = rows(f"{run}/timeseries.csv")
    info = json.load(open(f"{run}/result.json"))
    scene = info["scene"]
    axis, sign = along_force(scene)
    c = "xyz"[axis]
    if "iteration" in data[0]:  # the steady solver: its convergence
        it = [int(r["iteration"]) for r in data]
        fig, (a, b) = plt.subplots(2, 1, sharex=True, figsize=(6, 6))
        # The steady solver's columns are along the body force already.
        a.plot(it, [float(r["superficial_velocity_m_per_s"]) for r in data])
        a.set_ylabel(f"superficial velocity $U_s$ [m/s]")
        b.semilogy(it, [float(r["relative_residual"]) for r in data], label="relative residual")
        b.semilogy(it, [float(r["error_estimate_m_per_s"]) / max(abs(float(r["superficial_velocity_m_per_s"])), 1e-300)
                        for r in data], "--", label="estimated relative error of $U_s$")
        # The stop: residual below its tolerance and the error below half the steady tolerance.
        b.axhline(info["steady_solver"]["residual_tolerance"], color="C0", lw=0.8, ls=":", label="residual tolerance")
        tolerance = scene["run"]["steady_tolerance"] if scene["run"]["steady_tolerance"] > 0 else 1e-3
        b.axhline(0.5 * tolerance, color="C1", lw=0.8, ls=":", label="error target")
        b.set_xlabel("iteration")
        b.legend(fontsize=8)
        a.set_title(f"{scene['scene']['name']}: steady solver, {info['status']}", fontsize=9)
    else:
        t = [float(r["time_s"]) for r in data]
        names = {f"superficial_u{c}_m_per_s": "superficial $U_s$ (Darcy)", f"mean_u{c}_m_per_s": "interstitial mean",
                 f"plane_centre_u{c}_m_per_s": "plane through the grain centre",
                 f"plane_below_u{c}_m_per_s": "plane one spacing below the grain"}
        fig, (a, b) = plt.subplots(2, 1, sharex=True, figsize=(6, 6))
        for (key, label), style in zip(names.items(), ("-", "-", "--", ":")):
            if key in data[0] and any(float(r[key]) != 0 for r in data):
                a.plot(t, [sign * float(r[key]) for r in data], style, label=label)
        fit = info.get("steady_fit")
        if fit:
            # The fit is of U_s along the body force.
            converged = "" if info["status"] == "steady" else " (not converged)"
            a.axhline(fit["u_inf_m_per_s"], color="k", ls="-.", lw=0.8,
                      label=f"extrapolated $U_\\infty$ = {fit['u_inf_m_per_s']:.4g} m/s{converged}")
        if info["status"] == "steady":
            for ax in (a, b):
                ax.axvline(t[-1], color="gray", ls=":", lw=1)
            a.annotate("steady-state stop", (t[-1], a.get_ylim()[0]), rotation=90, fontsize=7, ha="right", va="bottom")
        a.set_ylabel(f"velocity along the body force [m/s]")
        a.legend(fontsize=8)
        b.plot(t, [float(r["kinetic_energy_J"]) for r in data], color="C3")
        b.set_ylabel("kinetic energy [J/m]" if scene["scene"]["dimension"] == 2 else "kinetic energy [J]")
        b.set_xlabel("time [s]")
        b.ticklabel_format(axis="x", style="sci", scilimits=(-2, 3))
        b.xaxis.set_major_locator(MaxNLocator(6))
        a.set_title(f"{scene['scene']['name']}: {info['status']} at t = {t[-1]:.4g} s", fontsize=9)
    for ax in (a, b):
        ax.grid(alpha=0.3)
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


def resolution_axis(ax, data):
    """The resolutions studied as the x ticks, labelled as D/dx."""
    ticks = sorted({float(r["per_diameter"]) for r in data})
    ax.set_xticks(ticks)
    ax.set_xticklabels([f"{t:g}" for t in ticks])
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("particles per grain diameter D/dx")


def convergence_shifts(run, out):
    """A study with lattice shifts: each run's signed error as a dot, the
    mean's with its standard error as a bar (k itself without a reference)."""
    import math

    data, means = rows(f"{run}/convergence.csv"), rows(f"{run}/convergence_shifts.csv")
    exact = not math.isnan(float(means[0]["relative_error"]))
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for solver, colour in zip(sorted({r["solver"] for r in means}), ("C0", "C1")):
        mine = [r for r in means if r["solver"] == solver]
        each = [r for r in data if r["solver"] == solver]
        if exact:
            y = [100 * float(r["relative_error"]) for r in mine]
            bar = [100 * float(r["k_standard_error_m2"]) / float(r["reference_m2"]) for r in mine]
            dots = [100 * float(r["relative_error"]) for r in each]
        else:
            y = [float(r["k_mean_m2"]) for r in mine]
            bar = [float(r["k_standard_error_m2"]) for r in mine]
            dots = [float(r["k_m2"]) for r in each]
        n = [float(r["per_diameter"]) for r in mine]
        wall = [float(r["wall_time_s"]) for r in mine]
        a.plot([float(r["per_diameter"]) for r in each], dots, ".", color=colour, alpha=0.35,
               label=f"{solver}, each shift")
        for ax, x in ((a, n), (b, wall)):
            ax.errorbar(x, y, yerr=bar, fmt="o-", color=colour, capsize=3,
                        label=f"{solver}, mean of {mine[0]['shifts']} shifts (standard error)")
    label = "relative error of k [%]" if exact else "k [m$^2$] (no exact reference)"
    for ax in (a, b):
        ax.set_xscale("log")
        ax.set_ylabel(label)
        if exact:
            ax.axhline(0, color="gray", lw=0.8)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    resolution_axis(a, means)
    b.set_xlabel("run time of all shifts [s]")
    fig.tight_layout()
    fig.savefig(out, dpi=150)


def convergence(run, out):
    import math
    import os

    if os.path.exists(f"{run}/convergence_shifts.csv"):
        return convergence_shifts(run, out)
    data = rows(f"{run}/convergence.csv")
    solvers = sorted({r.get("solver", "march") for r in data})
    exact = any(not math.isnan(float(r["relative_error"])) for r in data)
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for solver, colour in zip(solvers, ("C0", "C1")):
        mine = [r for r in data if r.get("solver", "march") == solver]
        n = [float(r["per_diameter"]) for r in mine]
        wall = [float(r["wall_time_s"]) for r in mine]
        if not exact:  # no exact reference: k itself against resolution
            a.semilogx(n, [float(r["k_m2"]) for r in mine], "o-", color=colour, label=solver)
            b.loglog(wall, [float(r["k_m2"]) for r in mine], "o-", color=colour, label=solver)
            continue
        for key, style, grain in (("relative_error", "o-", "nominal grain"),
                                  ("relative_error_discrete", "s--", "discretised grain")):
            err = [abs(float(r[key])) for r in mine]
            keep = [i for i, e in enumerate(err) if not math.isnan(e) and e > 0]
            if not keep:
                continue
            for ax, x in ((a, n), (b, wall)):
                ax.loglog([x[i] for i in keep], [err[i] for i in keep], style, color=colour, label=f"{solver}, {grain}")
    if exact:
        # Order-of-accuracy guides through the coarsest nominal point.
        first = [(float(r["per_diameter"]), abs(float(r["relative_error"]))) for r in data
                 if not math.isnan(float(r["relative_error"])) and float(r["relative_error"]) != 0]
        if first:
            n0, e0 = min(first)
            n1 = max(float(r["per_diameter"]) for r in data)
            for order, ls in ((1, ":"), (2, "-.")):
                a.loglog([n0, n1], [e0, e0 * (n0 / n1) ** order], ls, color="gray", lw=0.8,
                         label=f"order {order}")
        a.set_ylabel("|relative error of k|")
        b.set_ylabel("|relative error of k|")
    else:
        a.set_ylabel("k [m$^2$] (no exact reference)")
        b.set_ylabel("k [m$^2$] (no exact reference)")
    resolution_axis(a, data)
    b.set_xlabel("run time [s]")
    for ax in (a, b):
        ax.grid(alpha=0.3, which="both")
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
    dim = res[0]["scene"]["scene"]["dimension"]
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
    if "grid" not in f:
        sys.exit(f"{snaps[-1]}: no grid fields (set output.grid_fields = true)")
    dim, dx = scene["scene"]["dimension"], f["grid"].attrs["spacing_m"]
    v = f["grid/velocity"][...]  # (z,) y, x, 3
    fluid = f["grid/fluid"][...] == 1
    axis, sign = along_force(scene)
    grains = scene.get("grain", [])
    centre = grains[0]["centre"] if grains else [0.5 * L for L in scene["cell"]["size"]] + [0.0]
    if dim == 3:  # the plane through the grain centre containing the flow and the next axis
        normal = [d for d in range(3) if d != axis][1]
        k = min(int(centre[normal] / dx), v.shape[2 - normal] - 1)
        v, fluid = np.take(v, k, axis=2 - normal), np.take(fluid, k, axis=2 - normal)
        shown = [d for d in range(3) if d != normal]  # array axes: (shown[1], shown[0])
    else:
        shown = [0, 1]
    u, w = v[..., shown[0]], v[..., shown[1]]
    speed = np.ma.masked_where(~fluid, np.hypot(u, w))
    n1, n0 = speed.shape
    extent = [0, 1e3 * n0 * dx, 0, 1e3 * n1 * dx]
    fig, ax = plt.subplots(figsize=(5.5, 4.8))
    cmap = plt.get_cmap("viridis").copy()
    cmap.set_bad("0.75")  # solid
    im = ax.imshow(speed, origin="lower", extent=extent, cmap=cmap, interpolation="nearest")
    fig.colorbar(im, label="|u| in the plane [m/s]", shrink=0.85)
    X, Y = np.meshgrid(1e3 * (np.arange(n0) + 0.5) * dx, 1e3 * (np.arange(n1) + 0.5) * dx)
    ax.streamplot(X, Y, np.where(fluid, u, np.nan), np.where(fluid, w, np.nan), color="w", linewidth=0.6,
                  density=1.0, arrowsize=0.7)
    # The forcing direction, drawn in the corner.
    arrow = [0.0, 0.0]
    arrow[shown.index(axis)] = 0.12 * sign * extent[1 if axis == shown[0] else 3]
    x0, y0 = 0.08 * extent[1], 0.5 * extent[3] - 0.5 * arrow[1]
    ax.annotate("", (x0 + arrow[0], y0 + arrow[1]), (x0, y0), arrowprops=dict(arrowstyle="-|>", color="C3", lw=2))
    ax.annotate("body force", (x0, y0), color="C3", fontsize=8, xytext=(4, 4), textcoords="offset points")
    axes = "xyz"
    ax.set_xlabel(f"{axes[shown[0]]} [mm]")
    ax.set_ylabel(f"{axes[shown[1]]} [mm]")
    where = "" if dim == 2 else f", plane {axes[normal]} = {1e3 * (k + 0.5) * dx:.3g} mm"
    when = "steady state (steady solver)" if scene["run"]["solver"] == "steady" else f"t = {f.attrs['time']:.3g} s"
    ax.set_title(f"{scene['scene']['name']}: {when}{where}", fontsize=9)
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
