#!/usr/bin/python3
"""Random packings of polydisperse spheres (3D) or disks (2D) in a periodic
cell, for poresph's geometry.grains, and the same packing as a segmented
voxel image.

    random_pack.py --grains N (--porosity P | --side L) [--dim 3] [--diameter D] [--spread S]
                   [--seed K] [--iterations I] --csv pack.csv [--image pack.raw --voxels N]

Diameters are uniform in D (1 +- S). The cell side is L, or follows from the
porosity P the grains would give without overlap; the grains are placed at random and
pushed apart (a force-biased relaxation with the radii growing to their
targets) until the largest overlap is below 1 % of the mean diameter or the
iteration limit (--iterations 0: overlapping grains placed at random, whose
porosity is then above P). The overlap that remains is printed: poresph
counts it once.
The image (uint8, x fastest, 1 = solid, as image.solid_labels = [1]) holds
the voxels whose centre lies inside a grain.
"""
import argparse
import sys

import numpy as np


def relax(centres, radii, box, iterations=4000, tolerance=0.01):
    n = len(radii)
    mean_d = 2 * radii.mean()
    worst = np.inf
    for it in range(iterations):
        scale = min(1.0, 0.7 + 0.3 * it / (0.5 * iterations))
        r = radii * scale
        d = centres[:, None, :] - centres[None, :, :]
        d -= box * np.round(d / box)
        dist = np.sqrt((d * d).sum(-1)) + np.eye(n)
        overlap = np.maximum(0.0, r[:, None] + r[None, :] - dist)
        np.fill_diagonal(overlap, 0.0)
        worst = overlap.max()
        if scale == 1.0 and worst < tolerance * mean_d:
            return centres, worst, it
        push = (overlap / dist)[:, :, None] * d
        centres = (centres + 0.5 * push.sum(1)) % box
    return centres, worst, iterations


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--grains", type=int, required=True)
    size = ap.add_mutually_exclusive_group(required=True)
    size.add_argument("--porosity", type=float, help="porosity without overlaps: sets the cell side")
    size.add_argument("--side", type=float, help="cell side [m]")
    ap.add_argument("--dim", type=int, default=3, choices=(2, 3))
    ap.add_argument("--diameter", type=float, default=1e-3, help="mean diameter [m]")
    ap.add_argument("--spread", type=float, default=0.25, help="relative half-width of the diameters")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--iterations", type=int, default=4000, help="relaxation iterations (0: none)")
    ap.add_argument("--csv", required=True)
    ap.add_argument("--image", help="also write the packing as a raw uint8 image")
    ap.add_argument("--voxels", type=int, default=64, help="image voxels along each side")
    a = ap.parse_args()
    rng = np.random.default_rng(a.seed)
    diam = a.diameter * (1 + a.spread * (2 * rng.random(a.grains) - 1))
    measure = np.pi / 6 * diam**3 if a.dim == 3 else np.pi / 4 * diam**2
    side = a.side if a.side else (measure.sum() / (1 - a.porosity)) ** (1 / a.dim)
    box = np.full(a.dim, side)
    centres, worst, its = rng.random((a.grains, a.dim)) * box, 0.0, 0
    if a.iterations > 0:
        centres, worst, its = relax(centres, diam / 2, box, a.iterations)
    with open(a.csv, "w") as f:
        f.write("# " + ("x,y,z" if a.dim == 3 else "x,y") + ",diameter [m]; periodic cell side %.10g m\n" % side)
        for c, d in zip(centres, diam):
            f.write(",".join("%.10g" % v for v in list(c) + [d]) + "\n")
    print(f"{a.grains} grains, cell side {side:.10g} m, largest overlap {worst / a.diameter:.2%} of the mean "
          f"diameter after {its} iterations")
    if a.image:
        n = a.voxels
        dx = side / n
        solid = np.zeros((n,) * a.dim, bool)  # [z, y, x] / [y, x]
        axis = (np.arange(n) + 0.5) * dx
        for c, d in zip(centres, diam):
            idx = []
            for k in range(a.dim):
                lo, hi = int(np.floor((c[k] - d / 2) / dx)), int(np.ceil((c[k] + d / 2) / dx))
                idx.append(np.arange(lo, hi + 1))
            grids = np.meshgrid(*idx, indexing="ij")  # x, y(, z)
            r2 = sum((axis[g % n] - c[k] - side * np.round((axis[g % n] - c[k]) / side)) ** 2
                     for k, g in enumerate(grids))
            inside = r2 < (d / 2) ** 2
            sel = tuple(g[inside] % n for g in reversed(grids))
            solid[sel] = True
        solid.astype(np.uint8).tofile(a.image)
        print(f"image {a.image}: {n}^{a.dim} voxels of {dx:.6g} m, porosity {1 - solid.mean():.4f}")


if __name__ == "__main__":
    sys.exit(main())
