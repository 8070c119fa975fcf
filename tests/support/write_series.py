#!/usr/bin/env python3
"""Writes the time-series fixtures of tests/cli/test_series.sh (Python's standard library only).

Every step is an 6x5x4 uint16 volume whose voxel 0 is 0 and voxel 1 is 1000, with every other
value between, so that each step alone, and any blend of two, spans the series' range 0 .. 1000
(the TF's domain is then the same for a step read alone as for the series).

OUT/4d.nrrd       the steps on a last axis of kind time, raw
OUT/4d-gz.nrrd    the same, gzip
OUT/4d.nii        NIfTI-1, dim[4] = steps
OUT/steps/sK.nrrd each step alone, K = 0 .. steps-1 (s10 sorts after s9 only naturally)
OUT/blend.nrrd    float32: 0.75 * step 1 + 0.25 * step 2, as --time 1.25 linear blends them
OUT/odd/          s0.nrrd and s1.nrrd on different grids
"""
import gzip
import math
import os
import struct
import sys

NX, NY, NZ = 6, 5, 4
STEPS = 12


def step(t):
    values = []
    for z in range(NZ):
        for y in range(NY):
            for x in range(NX):
                i = (z * NY + y) * NX + x
                if i == 0:
                    values.append(0)
                elif i == 1:
                    values.append(1000)
                else:
                    v = 500 + 450 * math.sin(0.7 * x + 0.5 * y + 0.9 * z + 0.6 * t)
                    values.append(int(round(v)))
    return values


def nrrd_header(kind, dims, encoding, kinds=None, extra=""):
    h = "NRRD0004\ntype: %s\ndimension: %d\nsizes: %s\nencoding: %s\nendian: little\n" % (
        kind, len(dims), " ".join(str(d) for d in dims), encoding)
    if kinds:
        h += "kinds: %s\n" % kinds
    return (h + extra + "\n").encode()


def write_nrrd(path, values, dims=(NX, NY, NZ), fmt="H", kind="ushort", kinds=None, gz=False):
    data = struct.pack("<%d%s" % (len(values), fmt), *values)
    with open(path, "wb") as f:
        f.write(nrrd_header(kind, dims, "gzip" if gz else "raw", kinds))
        f.write(gzip.compress(data) if gz else data)


def write_nifti(path, steps):
    dims = [4, NX, NY, NZ, len(steps), 1, 1, 1]
    pixdim = [1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0]
    h = struct.pack("<i", 348) + b"\0" * 36
    h += struct.pack("<8h", *dims)
    h += struct.pack("<3f", 0, 0, 0)  # intent_p1..3
    h += struct.pack("<h", 0)  # intent_code
    h += struct.pack("<h", 512)  # datatype uint16
    h += struct.pack("<h", 16)  # bitpix
    h += struct.pack("<h", 0)  # slice_start
    h += struct.pack("<8f", *pixdim)
    h += struct.pack("<f", 352.0)  # vox_offset
    h += struct.pack("<2f", 1.0, 0.0)  # scl_slope, scl_inter
    h += struct.pack("<h", 0) + struct.pack("<b", 0) + struct.pack("<b", 10)  # slice_end, code, xyzt mm+s
    h += struct.pack("<2f", 0, 0) + struct.pack("<2f", 0, 0) + struct.pack("<2i", 0, 0)
    h += b"\0" * 80 + b"\0" * 24  # descrip, aux_file
    h += struct.pack("<2h", 0, 0)  # qform_code, sform_code
    h += struct.pack("<6f", 0, 0, 0, 0, 0, 0)
    h += struct.pack("<12f", *([0.0] * 12))
    h += b"\0" * 16 + b"n+1\0"
    assert len(h) == 348, len(h)
    with open(path, "wb") as f:
        f.write(h + b"\0" * 4)
        for s in steps:
            f.write(struct.pack("<%dH" % len(s), *s))


def main(out):
    os.makedirs(os.path.join(out, "steps"), exist_ok=True)
    os.makedirs(os.path.join(out, "odd"), exist_ok=True)
    steps = [step(t) for t in range(STEPS)]
    everything = [v for s in steps for v in s]
    dims4 = (NX, NY, NZ, STEPS)
    write_nrrd(os.path.join(out, "4d.nrrd"), everything, dims4, kinds="domain domain domain time")
    write_nrrd(os.path.join(out, "4d-gz.nrrd"), everything, dims4, kinds="domain domain domain time",
               gz=True)
    write_nifti(os.path.join(out, "4d.nii"), steps)
    for t, s in enumerate(steps):
        write_nrrd(os.path.join(out, "steps", "s%d.nrrd" % t), s)
    blend = [0.75 * a + 0.25 * b for a, b in zip(steps[1], steps[2])]
    write_nrrd(os.path.join(out, "blend.nrrd"), blend, fmt="f", kind="float")
    write_nrrd(os.path.join(out, "odd", "s0.nrrd"), steps[0])
    write_nrrd(os.path.join(out, "odd", "s1.nrrd"), step(1)[: NX * NY * (NZ - 1)], (NX, NY, NZ - 1))


if __name__ == "__main__":
    main(sys.argv[1])
