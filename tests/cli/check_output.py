"""Reads a run's output back with real clients (h5py, an XML parser, csv,
json) and checks it against itself: usage check_output.py RUN_DIR."""
import csv
import json
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

run = sys.argv[1]
result = json.load(open(f"{run}/result.json"))
n = result["particles"]["fluid"] + result["particles"]["solid"]
xdmf = ET.parse(f"{run}/snapshots.xmf").getroot()
grids = xdmf.findall(".//Grid[@GridType='Uniform']")
assert len(grids) >= 2, f"expected at least two snapshots, got {len(grids)}"
last = grids[-1]
geometry = last.find("Geometry/DataItem").text.strip()
file, dataset = geometry.split(":")
assert last.find("Topology").get("NumberOfElements") == str(n)
with h5py.File(f"{run}/{file}", "r") as h5:
    x = h5[dataset.lstrip("/")][...]
    v = h5["velocity"][...]
    rho = h5["density"][...]
    kind = h5["type"][...]
    t = h5.attrs["time"]
    step = h5.attrs["step"]
assert x.shape == (n, 3), x.shape
assert abs(float(last.find("Time").get("Value")) - t) < 1e-9
assert step == result["steps"], (step, result["steps"])
assert abs(t - result["simulated_time_s"]) < 1e-12
size = result["scene"]["cell"]["size"]
assert np.all(x[:, 0] >= 0) and np.all(x[:, 0] < size[0]) and np.all(x[:, 1] < size[1])
fluid = kind == 0
assert fluid.sum() == result["particles"]["fluid"]
mass = result["scene"]["fluid"]["density"] * result["scene"]["resolution"]["spacing"] ** result["scene"]["scene"]["dimension"]
ke = 0.5 * mass * (v[fluid] ** 2).sum()
assert abs(ke / result["final"]["kinetic_energy_J"] - 1) < 1e-9, (ke, result["final"]["kinetic_energy_J"])
dev = np.abs(rho[fluid] / result["scene"]["fluid"]["density"] - 1).max()
assert abs(dev - result["final"]["max_density_deviation"]) < 1e-12
mean_u = v[fluid, 1].mean()
# result.json prints 10 significant digits
assert abs(mean_u - result["final"]["mean_velocity_m_per_s"][1]) <= 1e-9 * abs(mean_u), (mean_u, result["final"])
rows = list(csv.DictReader(open(f"{run}/timeseries.csv")))
assert abs(float(rows[-1]["kinetic_energy_J"]) / ke - 1) < 1e-8
# Steps run in device-side batches: the step state is read back about once per
# output time (sample or snapshot), twice around a rebuild, never per step.
outputs = len(rows) + len(grids)
bound = outputs + 2 * result["neighbour_rebuilds"] + 2
assert result["state_readbacks"] <= bound < result["steps"], (result["state_readbacks"], bound, result["steps"])
# The paper's plane averages: one lattice row each, not empty, and the
# final row's value is the mean of that row's fluid in the final snapshot.
planes = [c for c in rows[0] if c.startswith("plane_")]
if planes:
    dx = result["scene"]["resolution"]["spacing"]
    force = result["scene"]["forcing"]["body_force"]
    axis = int(np.argmax(np.abs(force)))
    down = 1.0 if force[axis] > 0 else -1.0
    grain = result["scene"]["grain"][0]
    centre, diameter = grain["centre"][axis], grain["diameter"]
    for column, position in zip(planes, [centre, centre + down * (0.5 * diameter + dx)]):
        # The lattice row nearest the plane, downstream on a tie.
        k = position / dx - 0.5
        row_centre = ((np.floor(k + 0.5 + 1e-9) if down > 0 else np.ceil(k - 0.5 - 1e-9)) + 0.5) * dx
        d = x[:, axis] - row_centre
        d -= size[axis] * np.floor(d / size[axis] + 0.5)
        slab = fluid & (np.abs(d) < 0.5 * dx)
        value = float(rows[-1][column])
        assert slab.sum() > 0 and value != 0.0, f"{column}: {slab.sum()} particles, value {value}"
        assert abs(v[slab, axis].mean() - value) <= 1e-8 * abs(value), (column, v[slab, axis].mean(), value)
# Solid particles carry their solid's velocity (a grain's: 0), not the dummy
# velocity of the wall model.
assert np.all(v[~fluid] == 0), np.abs(v[~fluid]).max()
# Fields on the lattice's points: each fluid particle's own values with fixed
# particles; with moving ones the interpolant's mean is the particles'.
with h5py.File(f"{run}/{file}", "r") as h5:
    grid_v = h5["grid/velocity"][...].reshape(-1, 3)
    grid_fluid = h5["grid/fluid"][...].ravel() == 1
    dx = h5["grid"].attrs["spacing_m"]
    shape = h5["grid/fluid"].shape[::-1]
assert grid_fluid.sum() >= result["particles"]["fluid"] * (1 if result["scene"]["numerics"]["particles"] != "moving" else 0.9)
assert not np.isnan(grid_v[grid_fluid]).any()
if result["scene"]["numerics"]["particles"] != "moving":
    index = np.floor(x[fluid, :2] / dx).astype(int)
    k = index[:, 0] + shape[0] * index[:, 1]
    assert np.array_equal(grid_v[k], v[fluid]), "grid fields differ from the fixed particles' values"
else:
    ratio = grid_v[grid_fluid, 1].mean() / v[fluid, 1].mean()
    assert abs(ratio - 1) < 0.01, f"interpolated mean velocity {ratio:.4f} of the particles'"
print(f"grid fields {'x'.join(map(str, shape))}: mean u_y {grid_v[grid_fluid, 1].mean():.4g} m/s")
print(f"plane averages {', '.join(f'{c} {float(rows[-1][c]):.4g}' for c in planes) or 'not sampled'}")
print(f"read back {len(grids)} snapshots of {n} particles: kinetic energy {ke:.6g} J, mean u_y {mean_u:.4g} m/s; "
      f"{result['state_readbacks']} step-state read-backs in {result['steps']} steps")
