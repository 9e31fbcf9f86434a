#!/usr/bin/python3
"""Real media: grain files, lattice presets and voxel images, and the
permeability tensor, run through the real executable.

    real_media.py PORESPH_EXE WORKDIR TEST

TEST is one of: readers, malformed, supercell, symmetry, exact, percolation,
boundaries, scale, packing.
Each prints the numbers it compares and exits non-zero on a failure.
"""
import json
import os
import subprocess
import sys

import h5py
import numpy as np
import tifffile

EXE, WORK, TEST = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
failures = []

FIXED = """
[fluid]
sound_speed = 10.0
[numerics]
particles = "fixed"
"""


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def write(name, text):
    path = os.path.join(WORK, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def run(args, expect=0):
    p = subprocess.run([EXE] + args, capture_output=True, text=True)
    if p.returncode != expect:
        print(p.stdout, p.stderr)
        raise SystemExit(f"{' '.join(args)}: exit {p.returncode}, expected {expect}")
    return p


def march(scene, name, steps=150, extra=()):
    """k and the particle counts after a fixed number of marching steps."""
    out = os.path.join(WORK, "runs", name)
    # One sample at the start: the steps are not cut to land on sample times.
    run(["run", scene, "-o", out, "--overwrite", "-q", "--set", "run.solver=march",
         "--set", f"run.max_steps={steps}", "--set", "run.end_time=100", "--set", "output.sample_interval=1000"]
        + list(extra))
    r = json.load(open(os.path.join(out, "result.json")))
    return r["permeability"]["k_m2"], r["particles"]["fluid"], r["particles"]["solid"]


def tensor(scene, name, extra=()):
    out = os.path.join(WORK, "runs", name)
    run(["tensor", scene, "-o", out, "--overwrite"] + list(extra))
    return json.load(open(os.path.join(out, "tensor.json")))


def cell_scene(name, size, solid, spacing, force="[0.0, 0.0, -9.8]", numerics=""):
    """A scene of a periodic cell `size` [m] holding `solid` (TOML tables)."""
    return write(name, f"""[scene]
dimension = {len(size)}
[cell]
size = {list(size)}
{solid}
[resolution]
spacing = {spacing}
[forcing]
body_force = {force}
{FIXED}{numerics}[run]
end_time = 1.0
""")


def sphere_image(n, diameter):
    """1 inside a sphere of `diameter` voxels centred in an n^3 cell, indexed [z, y, x]."""
    c = np.arange(n) + 0.5 - n / 2
    z, y, x = np.meshgrid(c, c, c, indexing="ij")
    return (x * x + y * y + z * z < (diameter / 2) ** 2).astype(np.uint8)


def image_scene(name, table, dim=3, force="[0.0, 0.0, -9.8]", voxel=0.0001):
    return write(name + ".toml", f"""[scene]
dimension = {dim}
[image]
{table}
voxel_size = {voxel}
[forcing]
body_force = {force}
{FIXED}[run]
end_time = 1.0
""")


def readers():
    n, diameter = 16, 10
    im = sphere_image(n, diameter)  # [z, y, x]
    im.tofile(os.path.join(WORK, "sc_xyz.raw"))  # x fastest
    (im.astype(">u2") * 7).transpose(2, 1, 0).copy().tofile(os.path.join(WORK, "sc_zyx_be.raw"))  # z fastest
    tifffile.imwrite(os.path.join(WORK, "sc.tif"), im * 255)
    with open(os.path.join(WORK, "sc.nrrd"), "wb") as f:  # attached data, as Slicer writes it
        f.write(f"NRRD0004\n# written by real_media.py\ntype: uint8\ndimension: 3\nsizes: {n} {n} {n}\n"
                "encoding: raw\n\n".encode() + im.tobytes())
    with open(os.path.join(WORK, "sc.nhdr"), "w") as f:  # detached data, big-endian uint16
        f.write(f"NRRD0004\ntype: unsigned short\ndimension: 3\nsizes: {n} {n} {n}\nendian: big\n"
                "encoding: raw\ndata file: sc_be16.raw\n\n")
    im.astype(">u2").tofile(os.path.join(WORK, "sc_be16.raw"))
    with h5py.File(os.path.join(WORK, "sc.h5"), "w") as f:
        f["image"] = im.transpose(2, 1, 0)  # indexed [x, y, z], as PoreSpy's arrays
    scenes = {
        "raw uint8 xyz": image_scene("raw8", f'file = "sc_xyz.raw"\nsize = [{n}, {n}, {n}]\nsolid_labels = [1]'),
        "raw uint16 big-endian zyx": image_scene(
            "raw16", f'file = "sc_zyx_be.raw"\nsize = [{n}, {n}, {n}]\ndata_type = "uint16"\n'
            'byte_order = "big"\naxis_order = "zyx"\npore_labels = [0]'),
        "tiff stack": image_scene("tif", 'file = "sc.tif"\nsolid_labels = [255]'),
        "nrrd attached uint8": image_scene("nrrd", 'file = "sc.nrrd"\nsolid_labels = [1]'),
        "nhdr detached uint16 big": image_scene("nhdr", 'file = "sc.nhdr"\nsolid_labels = [1]'),
        "hdf5 [x, y, z]": image_scene("h5", 'file = "sc.h5"\nsolid_labels = [1]'),
    }
    L, d = n * 0.0001, diameter * 0.0001
    inside = 'wall_surface = "lattice"\ngrain_volume = "inside"\n'
    scenes["[[grain]]"] = cell_scene("grain.toml", (L, L, L), f"[[grain]]\ndiameter = {d}", 0.0001, numerics=inside)
    scenes["geometry.lattice sc"] = write("preset.toml", f"""[scene]
dimension = 3
[geometry]
lattice = "sc"
grain_diameter = {d}
lattice_constant = {L}
[resolution]
spacing = 0.0001
[forcing]
body_force = [0.0, 0.0, -9.8]
{FIXED}wall_surface = "lattice"
grain_volume = "inside"
""")
    write("one.csv", f"x,y,z,diameter\n{L / 2},{L / 2},{L / 2},{d}\n")
    scenes["geometry.grains file"] = cell_scene("file.toml", (L, L, L), '[geometry]\ngrains = "one.csv"', 0.0001,
                                                numerics=inside)
    # The same sphere inside a larger image (cropped back), and doubled in
    # every direction (coarsened back by 2).
    big = np.full((n + 5, n + 4, n + 3), 1, np.uint8)
    big[2:2 + n, 3:3 + n, 1:1 + n] = im
    big.tofile(os.path.join(WORK, "sc_big.raw"))
    scenes["raw cropped"] = image_scene(
        "crop", f'file = "sc_big.raw"\nsize = [{n + 3}, {n + 4}, {n + 5}]\nsolid_labels = [1]\n'
        f'crop_origin = [1, 3, 2]\ncrop_size = [{n}, {n}, {n}]')
    im.repeat(2, 0).repeat(2, 1).repeat(2, 2).tofile(os.path.join(WORK, "sc_fine.raw"))
    scenes["raw coarsened by 2"] = image_scene(
        "coarse", f'file = "sc_fine.raw"\nsize = [{2 * n}, {2 * n}, {2 * n}]\nsolid_labels = [1]\ncoarsen = 2',
        voxel=0.00005)
    results = {name: march(path, name.replace(" ", "_").replace("[", "").replace("]", "")) for name, path in
               scenes.items()}
    # A random, non-cubic image catches a swapped axis or dimension.
    rand = (np.random.default_rng(1).random((8, 10, 12)) < 0.3).astype(np.uint8)  # [z, y, x]
    rand.tofile(os.path.join(WORK, "rand_xyz.raw"))
    rand.transpose(2, 1, 0).astype("<u2").copy().tofile(os.path.join(WORK, "rand_zyx.raw"))
    tifffile.imwrite(os.path.join(WORK, "rand.tif"), rand)
    with h5py.File(os.path.join(WORK, "rand.h5"), "w") as f:
        f["image"] = rand.transpose(2, 1, 0)
    with h5py.File(os.path.join(WORK, "rand_xyz.h5"), "w") as f:
        f["scan/labels"] = rand  # indexed [z, y, x]
    random_scenes = {
        "raw uint8 xyz": 'file = "rand_xyz.raw"\nsize = [12, 10, 8]',
        "raw uint16 little zyx": 'file = "rand_zyx.raw"\nsize = [12, 10, 8]\ndata_type = "uint16"\naxis_order = "zyx"',
        "tiff stack": 'file = "rand.tif"',
        "hdf5 [x, y, z]": 'file = "rand.h5"',
        "hdf5 [z, y, x] in a group": 'file = "rand_xyz.h5"\ndataset = "scan/labels"\naxis_order = "xyz"',
    }
    u = {}
    for name, table in random_scenes.items():
        scene = image_scene("rand_" + str(len(u)), table + "\nsolid_labels = [1]", force="[2.0, 3.0, -9.8]")
        out = os.path.join(WORK, "runs", "rand_" + str(len(u)))
        run(["run", scene, "-o", out, "--overwrite", "-q", "--set", "run.max_steps=100", "--set", "run.end_time=100"])
        u[name] = np.array(json.load(open(os.path.join(out, "result.json")))["final"]["superficial_velocity_m_per_s"])
        print(f"  random 12 x 10 x 8, {name:28s} U_s = {u[name]} m/s")
        check(np.abs(u[name] - u["raw uint8 xyz"]).max() <= 1e-12 * np.abs(u["raw uint8 xyz"]).max(),
              f"random image, {name}: same U_s vector as the raw file")
    k0, f0, s0 = results["raw uint8 xyz"]
    solid_voxels = int(im.sum())
    print(f"sphere of {diameter} voxels in {n}^3: {solid_voxels} solid voxels")
    for name, (k, fluid, solid) in results.items():
        print(f"  {name:28s} k = {k:.12e} m^2, {fluid} fluid, {solid} solid particles")
        check(fluid == n ** 3 - solid_voxels, f"{name}: fluid particles = pore voxels")
        check(abs(k / k0 - 1) < 1e-9, f"{name}: same k as the raw image to 1e-9 ({k / k0 - 1:+.1e})")


def malformed():
    good = sphere_image(8, 4)
    good.tofile(os.path.join(WORK, "short.raw"))
    open(os.path.join(WORK, "garbage.tif"), "wb").write(b"II*\0garbage")
    open(os.path.join(WORK, "not.h5"), "wb").write(b"not an hdf5 file")
    open(os.path.join(WORK, "gz.nrrd"), "wb").write(b"NRRD0004\ntype: uint8\ndimension: 3\nsizes: 8 8 8\n"
                                                    b"encoding: gzip\n\n")
    with h5py.File(os.path.join(WORK, "flat.h5"), "w") as f:
        f["image"] = np.zeros((8, 8), np.uint8)
    with h5py.File(os.path.join(WORK, "two.h5"), "w") as f:
        f["a"] = good
        f["b"] = good
    tifffile.imwrite(os.path.join(WORK, "rgb.tif"), np.zeros((8, 8, 3), np.uint8), photometric="rgb")
    write("bad.csv", "0.001 0.001 0.001 0.0005\n0.002 0.002 oops 0.0005\n")
    cases = [
        (image_scene("m_raw", 'file = "short.raw"\nsize = [8, 8, 9]\nsolid_labels = [1]'), "short.raw",
         "holds 512 bytes"),
        (image_scene("m_missing", 'file = "absent.raw"\nsize = [8, 8, 8]\nsolid_labels = [1]'), "absent.raw",
         "cannot open"),
        (image_scene("m_tif", 'file = "garbage.tif"\nsolid_labels = [1]'), "garbage.tif", "not a readable TIFF"),
        (image_scene("m_rgb", 'file = "rgb.tif"\nsolid_labels = [1]'), "rgb.tif", "one unsigned 8- or 16-bit sample"),
        (image_scene("m_h5", 'file = "not.h5"\nsolid_labels = [1]'), "not.h5", "not a readable HDF5"),
        (image_scene("m_nrrd", 'file = "gz.nrrd"\nsolid_labels = [1]'), "gz.nrrd", "only raw is read"),
        (image_scene("m_nrrd2", 'file = "not.h5"\nformat = "nrrd"\nsolid_labels = [1]'), "not.h5",
         "not a NRRD file"),
        (image_scene("m_rank", 'file = "flat.h5"\nsolid_labels = [1]'), "flat.h5", "2 dimensions"),
        (image_scene("m_two", 'file = "two.h5"\nsolid_labels = [1]'), "two.h5", "name one with image.dataset"),
        (image_scene("m_crop", 'file = "short.raw"\nsize = [8, 8, 8]\nsolid_labels = [1]\ncrop_size = [9, 8, 8]'),
         "image.crop_size", "leaves the image"),
        (image_scene("m_labels", 'file = "short.raw"\nsize = [8, 8, 8]'), "image.solid_labels", "give either"),
        (cell_scene("m_csv.toml", (0.004, 0.004, 0.004), '[geometry]\ngrains = "bad.csv"', 0.0001), "bad.csv:2",
         "expected 4 numbers"),
    ]
    for scene, name, reason in cases:
        p = subprocess.run([EXE, "check", scene], capture_output=True, text=True)
        msg = p.stderr.strip()
        print(f"  exit {p.returncode}: {msg}")
        check(p.returncode == 2 and name in msg and reason in msg and msg.count("\n") == 0,
              f"{os.path.basename(scene)}: exit 2, one line naming {name} and '{reason}'")


def supercell():
    for dim, lattice, cells in ((2, "square", "[2, 2]"), (3, "sc", "[2, 2, 2]")):
        force = "[0.0, -9.8]" if dim == 2 else "[0.0, 0.0, -9.8]"
        base = f"""[scene]
dimension = {dim}
[geometry]
lattice = "{lattice}"
grain_diameter = 0.001
solid_fraction = 0.2
[resolution]
per_diameter = 8
[forcing]
body_force = {force}
{FIXED}"""
        one = write(f"unit_{lattice}.toml", base)
        many = write(f"super_{lattice}.toml", base.replace("solid_fraction = 0.2", f"solid_fraction = 0.2\ncells = {cells}"))
        k1, f1, _ = march(one, f"unit_{lattice}", 300)
        k8, f8, _ = march(many, f"super_{lattice}", 300)
        grains = 4 if dim == 2 else 8
        print(f"{lattice}: unit cell k = {k1:.12e} m^2 ({f1} fluid), {grains}-grain supercell {k8:.12e} m^2 ({f8} fluid)")
        check(f8 == grains * f1, f"{lattice}: the supercell holds {grains} unit cells of fluid")
        check(abs(k8 / k1 - 1) < 1e-10, f"{lattice}: supercell k equals the unit cell's to round-off ({k8 / k1 - 1:+.1e})")


def symmetry():
    sc = write("sym_sc.toml", f"""[scene]
dimension = 3
[geometry]
lattice = "sc"
grain_diameter = 0.001
solid_fraction = 0.3
[resolution]
per_diameter = 10
[forcing]
body_force = [0.0, 0.0, -9.8]
{FIXED}[run]
solver = "steady"
steady_tolerance = 0.0001
""")
    t = tensor(sc, "tensor_sc")
    k = np.array(t["k_m2"])
    diag, off = np.diag(k), k - np.diag(np.diag(k))
    print("SC tensor [m^2]:\n", k)
    check(np.ptp(diag) / diag.mean() < 1e-3, f"SC: k_xx = k_yy = k_zz to {np.ptp(diag) / diag.mean():.1e}")
    check(np.abs(off).max() < 1e-3 * diag.mean(), f"SC: off-diagonals {np.abs(off).max() / diag.mean():.1e} of the diagonal")
    # The tensor's U_s is each axis run's (with exact walls the true fluid
    # region's, not the particles' sum).
    for j, axis in enumerate("xyz"):
        kj = json.load(open(os.path.join(WORK, "runs", "tensor_sc", f"F_{axis}", "result.json")))["permeability"]["k_m2"]
        check(abs(k[j, j] / kj - 1) < 1e-12, f"SC: k_{axis}{axis} = {k[j, j]:.6e} m^2 is F_{axis}'s k = {kj:.6e} m^2")

    # The flow along x (k 7 times below Kozeny-Carman) converges slowly with
    # the default Anderson depth 16: more than 5000 iterations with exact
    # walls (1969 at depth 32; docs/walls.md, "Exact walls as the default").
    rect = write("sym_rect.toml", f"""[scene]
dimension = 2
[cell]
size = [0.002, 0.001]
[[grain]]
diameter = 0.0006
[resolution]
spacing = 0.00005
[forcing]
body_force = [0.0, -9.8]
{FIXED}anderson_depth = 32
[run]
solver = "steady"
""")
    k = np.array(tensor(rect, "tensor_rect")["k_m2"])
    print("rectangular array tensor [m^2]:\n", k)
    check(abs(k[0, 1]) + abs(k[1, 0]) < 1e-3 * k.trace(), "rectangular: diagonal tensor")
    check(abs(k[0, 0] / k[1, 1] - 1) > 0.2, f"rectangular: anisotropic, k_xx / k_yy = {k[0, 0] / k[1, 1]:.3f}")

    # Two grains per cell, their offset (0.35, 0.4) cells: no mirror symmetry.
    write("oblique.csv", "# x y diameter [m]\n0.0005 0.0005 0.0006\n0.0012 0.0013 0.0006\n")
    oblique = write("sym_oblique.toml", f"""[scene]
dimension = 2
[cell]
size = [0.002, 0.002]
[geometry]
grains = "oblique.csv"
[resolution]
spacing = 0.00005
[forcing]
body_force = [0.0, -9.8]
{FIXED}[run]
solver = "steady"
""")
    t = tensor(oblique, "tensor_oblique")
    k = np.array(t["k_m2"])
    print("oblique array tensor [m^2]:\n", k, "\nasymmetry", t["asymmetry"])
    check(abs(k[0, 1]) > 1e-2 * k.trace() / 2, f"oblique: off-diagonal {k[0, 1] / (k.trace() / 2):.3f} of the mean diagonal")
    check(t["asymmetry"] < 1e-2, f"oblique: asymmetry {t['asymmetry']:.1e} below 1 %")
    # Side by side (one force pass for both fields, the default) against one
    # after another: the same arithmetic per field, so the same tensor.
    one = tensor(oblique, "tensor_oblique_one", ["--set", "numerics.side_by_side=false"])
    diff = np.abs(np.array(one["k_m2"]) - k).max() / np.abs(k).max()
    check(t["side_by_side"] == 2 and one["side_by_side"] == 1, "oblique: solved side by side, then one after another")
    check(diff <= 1e-12, f"oblique: side by side equals one after another ({diff:.1e} of max |k|)")


def exact():
    # 2D channels: h fluid rows between 4 solid rows, flow along x, against
    # k = h^3 / (12 H); the wall error converges at second order.
    dx, errors = 0.0001, {}
    for h in (8, 16, 32):
        H = h + 4
        im = np.zeros((H, 8), np.uint8)  # [y, x]
        im[h:, :] = 1
        im.tofile(os.path.join(WORK, f"channel{h}.raw"))
        scene = image_scene(f"channel{h}", f'file = "channel{h}.raw"\nsize = [8, {H}]\nsolid_labels = [1]', dim=2,
                            force="[9.8, 0.0]")
        out = os.path.join(WORK, "runs", f"channel{h}")
        run(["run", scene, "-o", out, "--overwrite", "-q", "--set", "run.solver=steady", "--set",
             "run.steady_tolerance=1e-4"])
        r = json.load(open(os.path.join(out, "result.json")))
        k = r["permeability"]["k_m2"]
        exact_k = (h * dx) ** 3 / (12 * H * dx)
        errors[h] = k / exact_k - 1
        if h == 8:  # an image's surface is the voxel face, where lattice walls put it
            surface = r["scene"]["numerics"]["wall_surface"]
            check(surface == "lattice", f"image: walls at the voxel faces (result.json: {surface})")
        print(f"channel of {h} rows: k = {k:.6e} m^2, exact h^3 / (12 H) = {exact_k:.6e} m^2, error {errors[h]:+.3%}")
    for a, b in ((8, 16), (16, 32)):
        order = np.log2(abs(errors[a] / errors[b]))
        check(order > 1.5, f"channel: error falls at order {order:.2f} from {a} to {b} rows")
    check(abs(errors[32]) < 5e-3, f"channel of 32 rows within 0.5 % ({errors[32]:+.3%})")

    # 3D laminate: slabs normal to z; k_xx = k_yy = h^3 / (12 H), k_zz = 0.
    h, H = 32, 36
    lam = np.zeros((H, 6, 6), np.uint8)  # [z, y, x]
    lam[h:, :, :] = 1
    lam.tofile(os.path.join(WORK, "laminate.raw"))
    scene = image_scene("laminate", f'file = "laminate.raw"\nsize = [6, 6, {H}]\nsolid_labels = [1]',
                        force="[9.8, 0.0, 0.0]")
    t = tensor(scene, "tensor_laminate", ["--set", "run.solver=steady"])
    k = np.array(t["k_m2"])
    exact_k = (h * dx) ** 3 / (12 * H * dx)
    print("laminate tensor [m^2]:\n", k, f"\nexact in-plane {exact_k:.6e} m^2")
    for i in (0, 1):
        check(abs(k[i, i] / exact_k - 1) < 5e-3, f"laminate k_{'xy'[i]}{'xy'[i]} error {k[i, i] / exact_k - 1:+.3%}")
    check(k[2, 2] == 0 and not t["runs"][2]["percolates"], "laminate: no path along z, k_zz = 0")


def percolation():
    # A 2D image: a channel along x and a closed cavity in the solid.
    im = np.zeros((24, 12), np.uint8)  # [y, x]
    im[8:, :] = 1
    im[14:18, 3:7] = 0  # 16 pore voxels cut off from the channel
    im.tofile(os.path.join(WORK, "cavity.raw"))
    scene = image_scene("cavity", 'file = "cavity.raw"\nsize = [12, 24]\nsolid_labels = [1]', dim=2,
                        force="[9.8, 0.0]")
    out = run(["check", scene]).stdout
    print(out)
    check("16 fluid points (1.6e-07 m^2) cut off" in out, "cavity: 16 sealed points reported")
    check(f"particles: {8 * 12} fluid" in out, "cavity: only the channel is fluid")
    p = run(["run", scene, "--set", "forcing.body_force=[0.0, 9.8]", "-o", os.path.join(WORK, "runs", "nopath")],
            expect=2)
    print(p.stderr.strip())
    check("no fluid path" in p.stderr and "k = 0" in p.stderr, "no path along y: exit 2 with k = 0")
    check(not os.path.exists(os.path.join(WORK, "runs", "nopath")), "no path: no output directory")
    # The throat check: two grains 0.15 mm apart at a spacing of 0.25 mm.
    gap = cell_scene("gap.toml", (0.01, 0.005), "[[grain]]\ndiameter = 0.002\ncentre = [0.0025, 0.0025]\n"
                     "[[grain]]\ndiameter = 0.002\ncentre = [0.00465, 0.0025]", 0.00025, "[0.0, -9.8]")
    out = run(["check", gap]).stdout
    print(out)
    check("warning: the gap between grains 0 and 1 is 0.6 spacings" in out, "throat of 0.15 mm at 0.25 mm warned")


def boundaries():
    # Closed sides: an all-pore 2D image becomes a channel between walls,
    # h = 32 rows of fluid and 3 wall rows (the kernel support, 2.6 spacings).
    np.zeros((32, 8), np.uint8).tofile(os.path.join(WORK, "open.raw"))
    scene = image_scene("closed", 'file = "open.raw"\nsize = [8, 32]\nsolid_labels = [1]\nside_boundary = "closed"',
                        dim=2, force="[9.8, 0.0]")
    out = run(["check", scene]).stdout
    check("lattice: 280 points (8 x 35)" in out, "closed sides: 3 solid rows added (8 x 35)")
    dirname = os.path.join(WORK, "runs", "closed")
    run(["run", scene, "-o", dirname, "--overwrite", "-q", "--set", "run.solver=steady", "--set",
         "run.steady_tolerance=1e-4"])
    k = json.load(open(os.path.join(dirname, "result.json")))["permeability"]["k_m2"]
    exact_k = (32e-4) ** 3 / (12 * 35e-4)
    print(f"closed sides: k = {k:.6e} m^2, channel h^3 / (12 H) = {exact_k:.6e} m^2, error {k / exact_k - 1:+.3%}")
    check(abs(k / exact_k - 1) < 5e-3, "closed sides: the channel's k within 0.5 %")

    # Mirror along the flow: the same as the image mirrored by hand, periodic.
    im = np.zeros((10, 12), np.uint8)  # [y, x]
    im[2:6, 3:5] = 1
    im[4:9, 8:11] = 1
    im.tofile(os.path.join(WORK, "step.raw"))
    np.concatenate([im, im[:, ::-1]], axis=1).tofile(os.path.join(WORK, "step_mirrored.raw"))
    mirrored = image_scene("mirror", 'file = "step.raw"\nsize = [12, 10]\nsolid_labels = [1]\nflow_boundary = "mirror"',
                           dim=2, force="[9.8, 0.0]")
    by_hand = image_scene("by_hand", 'file = "step_mirrored.raw"\nsize = [24, 10]\nsolid_labels = [1]', dim=2,
                          force="[9.8, 0.0]")
    k1, f1, _ = march(mirrored, "mirror")
    k2, f2, _ = march(by_hand, "by_hand")
    print(f"mirror: k = {k1:.12e} m^2 ({f1} fluid), mirrored by hand {k2:.12e} m^2 ({f2} fluid)")
    check(f1 == f2 and abs(k1 / k2 - 1) < 1e-9, "mirror: the image mirrored by hand, same particles and k")
    p = subprocess.run([EXE, "check", mirrored, "--set", "forcing.body_force=[9.8, 1.0]"], capture_output=True,
                       text=True)
    check(p.returncode == 2 and "body force along one axis" in p.stderr, "mirror with an oblique force: exit 2")


def scale():
    # 10 000 grains in a 200^3 lattice, placed at random (few enough that
    # three seldom share a point): the given porosity (pairwise overlaps
    # counted once) against the lattice walls' volume-matched grains.
    cell_scene("g10k.toml", (0.02, 0.02, 0.02), '[geometry]\ngrains = "g10k.csv"', 0.0001,
               numerics='wall_surface = "lattice"\n')
    here = os.path.dirname(os.path.abspath(__file__))
    subprocess.run(["/usr/bin/python3", os.path.join(here, "..", "..", "tools", "random_pack.py"), "--grains", "10000",
                    "--side", "0.02", "--iterations", "0", "--diameter", "0.0004", "--csv",
                    os.path.join(WORK, "g10k.csv")], check=True, capture_output=True)
    out = run(["check", os.path.join(WORK, "g10k.toml")]).stdout
    print(out)
    given = float(out.split("porosity: ")[1].split()[0])
    lattice = float(out.split("on the lattice")[0].split()[-1])
    check("grains: 10000," in out, "10 000 grains read")
    check(abs(given - lattice) < 2e-3, f"porosity as given {given} and on the lattice {lattice} agree to 2e-3")
    # A lattice that would not fit the machine is refused before it is built.
    big = cell_scene("huge.toml", (1.0, 1.0, 1.0), "[[grain]]\ndiameter = 0.5", 0.0005)
    p = subprocess.run([EXE, "check", big], capture_output=True, text=True)
    print(p.stderr.strip())
    check(p.returncode == 2 and "8000000000 points needs about 240 GB to build" in p.stderr,
          "8e9 points: refused before the build, exit 2")


# At 8 particles per mean diameter the narrowest throats hold 2-6 spacings
# and k lies above Kozeny-Carman (1.96 and 1.55 measured; converged in
# resolution about 1.0 at porosity 0.4, docs/geometry.md): the band is a
# sanity check, not an exact reference.
KC_BAND = 2.5


def packing():
    # Random packings of 300 polydisperse spheres (cases/pack-3d-*.toml), with
    # the default exact walls: Kozeny-Carman with the true porosity, and k near
    # it (0.4 at the case's 8 per mean diameter, 0.6 at 6, 45 spacings across
    # the cell, to halve its run time: k / k_KC 1.11 and 1.34 measured,
    # docs/geometry.md; their lattice counts the quarter spacing outside each
    # grain as solid). With lattice walls k / k_KC falls from 2.64 to 1.45
    # between 6 and 12 per diameter (docs/geometry.md).
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases")
    for porosity, surface, band, sets in (("0.4", "exact", (0.8, 1.5), []),
                                          ("0.6", "exact", (0.8, 1.6), ["resolution.spacing=0.000165329316444"]),
                                          ("0.4", "lattice", (0.5, KC_BAND), [])):
        out = os.path.join(WORK, "runs", f"pack{porosity}-{surface}")
        run(["run", os.path.join(here, f"pack-3d-{porosity}.toml"), "-o", out, "--overwrite", "-q", "--set",
             f"numerics.wall_surface={surface}"] + [a for kv in sets for a in ("--set", kv)])
        r = json.load(open(os.path.join(out, "result.json")))
        k, kc = r["permeability"]["k_m2"], r["permeability"]["kozeny_carman_m2"]
        g = r["geometry"]
        porosity_kc = g["porosity_given"] if surface == "exact" else g["porosity"]
        print(f"porosity {porosity}, {surface} walls: k = {k:.4e} m^2, Kozeny-Carman {kc:.4e} m^2 (porosity "
              f"{porosity_kc:.4f}; {g['porosity']:.4f} on the lattice), k / k_KC = {k / kc:.3f}, "
              f"{r['wall_time_s']:.1f} s")
        check(abs(kc / (porosity_kc ** 3 / (5 * g["specific_surface_per_m"] ** 2)) - 1) < 1e-9,
              f"porosity {porosity}, {surface} walls: Kozeny-Carman with the {'true' if surface == 'exact' else 'lattice'} porosity")
        check(band[0] < k / kc < band[1], f"porosity {porosity}, {surface} walls: k / k_KC = {k / kc:.2f} within {band}")
        if surface == "exact":  # the true fluid region's mean velocity: U_i = U_s / porosity
            ki = r["permeability"]["k_interstitial_m2"]
            check(abs(ki * porosity_kc / k - 1) < 1e-9, f"porosity {porosity}: k_interstitial {ki:.4e} m^2 is k / porosity")


{"readers": readers, "malformed": malformed, "supercell": supercell, "symmetry": symmetry, "exact": exact,
 "percolation": percolation, "boundaries": boundaries, "scale": scale, "packing": packing}[TEST]()
if failures:
    print(f"{len(failures)} failure(s)")
    sys.exit(1)
