"""Checks that each PNG figure shows data, not an empty frame: enough
coloured pixels (matplotlib draws frames, ticks and text in grey, data in
colour). Usage: png_check.py [--min-pixels N] PNG..."""
import sys

import matplotlib.image as mpimg
import numpy as np

args = sys.argv[1:]
minimum = 2000
if args[:1] == ["--min-pixels"]:
    minimum, args = int(args[1]), args[2:]
assert args, __doc__
for path in args:
    rgb = mpimg.imread(path)[..., :3]
    chroma = rgb.max(axis=2) - rgb.min(axis=2)
    coloured = int((chroma > 0.15).sum())
    assert coloured >= minimum, f"{path}: {coloured} coloured pixels, expected at least {minimum}: an empty figure"
    print(f"{path}: {rgb.shape[1]}x{rgb.shape[0]} px, {coloured} coloured")
