#!/usr/bin/python3
"""Checks a store that `tfstudio convert` (zarr_write.h) wrote, through Debian's python3-zarr, an
implementation that is not ours: the NGFF metadata, level 0 equal to the source, and each level
k+1 the 2x2x2 mean of level k (half up for integers; the most frequent id, smallest on a tie,
for label maps). Exits 0 and prints "ok" when every check holds.

Usage: check_zarr_pyramid.py STORE SOURCE.raw DTYPE NX,NY,NZ[,C] SX,SY,SZ [labels]
"""
import sys

import numpy as np
import zarr

store, raw, dtype, dims, spacing = sys.argv[1:6]
labels = len(sys.argv) > 6 and sys.argv[6] == "labels"
d = [int(v) for v in dims.split(",")]
sp = [float(v) for v in spacing.split(",")]
channels = d[3] if len(d) > 3 else 1
source = np.fromfile(raw, dtype=dtype).reshape((channels, d[2], d[1], d[0]))

g = zarr.open_group(store, mode="r")
ms = g.attrs["multiscales"][0]
assert ms["version"] == "0.4", ms["version"]
names = [a["name"] for a in ms["axes"]]
assert names == (["c"] if channels > 1 else []) + ["z", "y", "x"], names
assert all(a["unit"] == "millimeter" for a in ms["axes"] if a["type"] == "space")
if labels:
    assert "image-label" in g.attrs


def reduce(block):
    if labels:
        ids, counts = np.unique(block, return_counts=True)
        return ids[np.argmax(counts)]  # np.unique sorts: the first of the most frequent is smallest
    if block.dtype.kind == "f":
        return np.float32(block.astype(np.float64).mean())
    s = int(block.astype(np.int64).sum())
    n = block.size
    return (2 * s + n) // (2 * n)  # floor division: half up, negatives too


def next_level(a):
    out = np.zeros(tuple((s + 1) // 2 for s in a.shape), dtype=a.dtype)
    for z in range(out.shape[0]):
        for y in range(out.shape[1]):
            for x in range(out.shape[2]):
                out[z, y, x] = reduce(a[2 * z:2 * z + 2, 2 * y:2 * y + 2, 2 * x:2 * x + 2])
    return out


expected = [source[c] for c in range(channels)]
for k, ds in enumerate(ms["datasets"]):
    level = g[ds["path"]][:]
    if channels == 1:
        level = level[np.newaxis]
    scale = ds["coordinateTransformations"][0]["scale"][-3:]
    want = [sp[2] * 2 ** k, sp[1] * 2 ** k, sp[0] * 2 ** k]
    assert np.allclose(scale, want), (k, scale, want)
    for c in range(channels):
        if level.dtype.kind == "f" and k > 0:
            # numpy sums eight values in another order than a loop: a float32 may round apart.
            same = np.allclose(level[c], expected[c], rtol=1e-6, atol=1e-6)
        else:
            same = np.array_equal(level[c], expected[c])
        if not same:
            diff = np.argwhere(level[c] != expected[c])
            sys.exit("level %d channel %d differs at %s: %s, expected %s" % (
                k, c, diff[0], level[c][tuple(diff[0])], expected[c][tuple(diff[0])]))
    expected = [next_level(e) for e in expected]
assert len(ms["datasets"]) >= 2, "a pyramid of one level"
print("ok", len(ms["datasets"]), "levels")
