"""Opens a run's XDMF output in ParaView (pvpython, headless) the way a user
does, with OpenDataFile and its default reader, and checks what ParaView
sees against the HDF5 files read by h5py: usage
  pvpython paraview_check.py RUN_DIR"""
import json
import sys

import h5py
import numpy as np
from paraview import servermanager as sm
from paraview.simple import OpenDataFile, Slice, Threshold
from vtk.numpy_interface import dataset_adapter as dsa

run = sys.argv[1]
result = json.load(open(f"{run}/result.json"))
dim = result["scene"]["scene"]["dimension"]


def last_file(reader):
    times = list(reader.TimestepValues) if hasattr(reader.TimestepValues, "__len__") else [reader.TimestepValues]
    reader.UpdatePipeline(times[-1])
    return times[-1], dsa.WrapDataObject(sm.Fetch(reader))


def threshold(source, array, value):
    t = Threshold(Input=source)
    t.Scalars = ["POINTS", array]
    if hasattr(t, "LowerThreshold"):  # ParaView 5.10 and later
        t.LowerThreshold, t.UpperThreshold = value, value
    else:
        t.ThresholdRange = [value, value]
    t.UpdatePipeline()
    return t.GetDataInformation().GetNumberOfCells()


# Particles: one vertex cell each, every array, values as in the HDF5 file.
particles = OpenDataFile(f"{run}/snapshots.xmf")
assert "Xdmf3" in particles.GetXMLName(), particles.GetXMLName()
time, data = last_file(particles)
files = sorted(__import__("glob").glob(f"{run}/snapshot_*.h5"))
h5 = h5py.File(files[-1], "r")
assert abs(h5.attrs["time"] - time) <= 1e-9 * max(time, 1e-30), (h5.attrs["time"], time)
n = h5["position"].shape[0]
assert data.GetNumberOfPoints() == n and data.GetNumberOfCells() == n, (data.GetNumberOfPoints(), data.GetNumberOfCells())
names = {"velocity_m_per_s": "velocity", "density_kg_per_m3": "density", "pressure_Pa": "pressure", "type": "type",
         "id": "id"}
assert set(data.PointData.keys()) == set(names), data.PointData.keys()
for name, dataset in names.items():
    assert np.array_equal(np.asarray(data.PointData[name]), h5[dataset][...]), name
assert np.array_equal(np.asarray(data.Points), h5["position"][...])
for constant in ["spacing_m", "smoothing_length_m", "kernel_support_m"]:
    assert np.asarray(data.FieldData[constant])[0] == h5.attrs[constant], constant
fluid = int((h5["type"][...] == 0).sum())
assert fluid == result["particles"]["fluid"]
assert threshold(particles, "type", 0) == fluid

# The fields on the lattice: an image of the cell, values as in the file.
fields = OpenDataFile(f"{run}/fields.xmf")
assert "Xdmf3" in fields.GetXMLName(), fields.GetXMLName()
_, grid = last_file(fields)
image = sm.Fetch(fields)
shape = h5["grid/fluid"].shape[::-1]  # x fastest
assert image.GetDimensions()[:dim] == shape and (dim == 3 or image.GetDimensions()[2] == 1), (image.GetDimensions(), shape)
dx = h5["grid"].attrs["spacing_m"]
assert np.allclose(image.GetSpacing(), dx) and np.allclose(image.GetOrigin()[:dim], 0.5 * dx)
for name, dataset in {"velocity_m_per_s": "grid/velocity", "pressure_Pa": "grid/pressure", "fluid": "grid/fluid"}.items():
    got = np.asarray(grid.PointData[name])
    want = h5[dataset][...].reshape(got.shape)
    assert np.array_equal(got, want, equal_nan=True), name
fluid_points = int(h5["grid/fluid"][...].sum())
assert threshold(fields, "fluid", 1) > 0
# A slice across the forcing through the cell's middle holds flowing fluid.
force = result["scene"]["forcing"]["body_force"]
axis = int(np.argmax(np.abs(force)))
s = Slice(Input=fields)
s.SliceType.Normal = [1.0 if d == axis else 0.0 for d in range(3)]
s.SliceType.Origin = [0.5 * c for c in result["scene"]["cell"]["size"]] + [0.0] * (3 - dim)
s.UpdatePipeline(time)
cut = dsa.WrapDataObject(sm.Fetch(s))
u = np.asarray(cut.PointData["velocity_m_per_s"])[:, axis]
assert cut.GetNumberOfPoints() > 0 and np.nanmax(np.abs(u)) > 0, (cut.GetNumberOfPoints(), u)
print(f"ParaView ({particles.GetXMLName()}): {n} particle cells, {fluid} fluid by Threshold; grid "
      f"{'x'.join(map(str, shape))} with {fluid_points} fluid points; a slice normal to axis {axis} has "
      f"{cut.GetNumberOfPoints()} points, max |u| {np.nanmax(np.abs(u)):.4g} m/s")
