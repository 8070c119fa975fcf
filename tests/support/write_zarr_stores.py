#!/usr/bin/python3
"""Writes the OME-Zarr and zarr stores the reader's tests open, with Debian's python3-zarr and
python3-numcodecs (test-only dependencies), each beside NAME.expected.npy: its values as float64,
z, y, x (NAME.K.expected.npy: channel or time step K, where the store has such an axis).

Usage: write_zarr_stores.py FOLDER
"""
import json
import os
import sys

import numpy as np
import zarr
from numcodecs import GZip, Blosc, Zlib, Zstd

out = sys.argv[1]
os.makedirs(out, exist_ok=True)
SHAPE = (9, 10, 11)  # z, y, x: no side a multiple of the chunk
CHUNKS = (4, 4, 4)


def values(dtype, shape=SHAPE, salt=0):
    z, y, x = np.indices(shape)
    v = (x * 7 + y * 13 + z * 29 + salt * 5) % 251
    if dtype.kind == "i":
        v = v - 120  # negatives too
    if dtype.kind == "f":
        v = v * 0.25 - 11.5
    if dtype.itemsize >= 4 and dtype.kind != "f":
        v = v * 40000  # beyond 16 bits, within a float32's exact integers
    return v.astype(dtype)


def bare(name, dtype, compressor, order="C", separator=".", fill=0):
    dt = np.dtype(dtype)
    a = zarr.open_array(os.path.join(out, name), mode="w", shape=SHAPE, chunks=CHUNKS, dtype=dt,
                        compressor=compressor, order=order, fill_value=fill,
                        dimension_separator=separator)
    v = values(dt)
    a[:] = v
    np.save(os.path.join(out, name + ".expected.npy"), v.astype(np.float64))


# Every compressor, on uint16 little-endian.
for cname in ["lz4", "lz4hc", "blosclz", "zstd", "zlib"]:
    bare("blosc-" + cname, "<u2", Blosc(cname=cname, clevel=5, shuffle=Blosc.SHUFFLE))
bare("blosc-bitshuffle", "<u2", Blosc(cname="lz4", shuffle=Blosc.BITSHUFFLE))
bare("zlib", "<u2", Zlib(level=6))
bare("gzip", "<u2", GZip(level=6))
bare("zstd", "<u2", Zstd(level=3))
bare("none", "<u2", None)
# Every dtype, both byte orders.
for dt in ["|u1", "|i1", "<u2", ">u2", "<i2", ">i2", "<u4", ">u4", "<i4", ">i4", "<f4", ">f4",
           "<f8", ">f8"]:
    name = "dtype-" + dt.replace("<", "le-").replace(">", "be-").replace("|", "")
    bare(name, dt, Blosc(cname="zstd"))
bare("order-f", "<i2", Zlib(), order="F")
bare("nested", "<u2", Blosc(), separator="/")

# Missing chunks read as the fill value: only the first chunk is written.
a = zarr.open_array(os.path.join(out, "missing"), mode="w", shape=SHAPE, chunks=CHUNKS,
                    dtype="<u2", compressor=Blosc(), fill_value=7, write_empty_chunks=False)
v = np.full(SHAPE, 7, dtype="<u2")
v[:4, :4, :4] = 1000
a[:4, :4, :4] = 1000
np.save(os.path.join(out, "missing.expected.npy"), v.astype(np.float64))

# An NGFF 0.4 image: c, z, y, x, two channels, two levels, micrometres.
root = zarr.open_group(os.path.join(out, "ngff.ome.zarr"), mode="w")
v = np.stack([values(np.dtype("<u2"), salt=s) for s in (0, 3)])
root.create_dataset("0", data=v, chunks=(1,) + CHUNKS, compressor=Blosc(cname="zstd"),
                    dimension_separator="/")
coarse = v[:, ::2, ::2, ::2]
root.create_dataset("1", data=coarse, chunks=(1,) + CHUNKS, compressor=Blosc(cname="zstd"),
                    dimension_separator="/")
root.attrs["multiscales"] = [{
    "version": "0.4",
    "axes": [{"name": "c", "type": "channel"}] +
            [{"name": n, "type": "space", "unit": "micrometer"} for n in "zyx"],
    "datasets": [
        {"path": "0", "coordinateTransformations": [{"type": "scale",
                                                      "scale": [1, 2.0, 0.5, 0.25]}]},
        {"path": "1", "coordinateTransformations": [{"type": "scale",
                                                      "scale": [1, 4.0, 1.0, 0.5]}]}],
}]
root.attrs["omero"] = {"channels": [{"label": "DAPI"}, {"label": "GFP"}]}
for c in range(2):
    np.save(os.path.join(out, "ngff.ome.zarr.%d.expected.npy" % c), v[c].astype(np.float64))

# An NGFF image with a time axis: t, z, y, x, three steps.
root = zarr.open_group(os.path.join(out, "time.ome.zarr"), mode="w")
v = np.stack([values(np.dtype("|u1"), salt=s) for s in (0, 1, 2)])
root.create_dataset("0", data=v, chunks=(1,) + CHUNKS, compressor=Zlib())
root.attrs["multiscales"] = [{
    "version": "0.4",
    "axes": [{"name": "t", "type": "time", "unit": "second"}] +
            [{"name": n, "type": "space", "unit": "millimeter"} for n in "zyx"],
    "datasets": [{"path": "0", "coordinateTransformations": [{"type": "scale",
                                                               "scale": [1, 1, 1, 1]}]}],
}]
np.save(os.path.join(out, "time.ome.zarr.0.expected.npy"), v[0].astype(np.float64))
print("stores written under", out)
