#!/usr/bin/python3
"""Writes the small seed inputs of tests/fuzz/seeds (committed; rerun only to change them).

Each seed is a valid file of its format, a few hundred bytes, so the fuzzer starts from inputs
that reach deep into the parser. scripts/fuzz adds the shared fixtures and the sample scans'
headers when they are present. Needs numpy, pydicom and pyopenvdb (Debian python3-*)."""
import gzip
import io
import json
import os
import shutil
import struct
import subprocess
import sys
import zlib

import numpy as np

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "seeds")


def put(target, name, data):
    d = os.path.join(root, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


ramp = np.arange(4 * 3 * 2, dtype=np.uint8).reshape(2, 3, 4)

# NRRD: raw, gzip, with orientation, big-endian shorts.
hdr = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4 3 2\n"
put("nrrd", "raw.nrrd", hdr.encode() + b"encoding: raw\n\n" + ramp.tobytes())
put("nrrd", "gzip.nrrd", hdr.encode() + b"encoding: gzip\n\n" + gzip.compress(ramp.tobytes()))
put("nrrd", "oriented.nrrd",
    ("NRRD0005\ntype: short\ndimension: 3\nsizes: 4 3 2\nendian: big\nencoding: raw\n"
     "space: left-posterior-superior\nspace directions: (1,0,0) (0,1.5,0) (0,0,2)\n"
     "space origin: (10,20,30)\n\n").encode() + ramp.astype(">i2").tobytes())

# NIfTI-1: a 348-byte header, the 4-byte extension flag, then the data (vox_offset 352).
def nifti(datatype, bitpix, data, slope=0.0):
    h = bytearray(348)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, 3, 4, 3, 2, 1, 1, 1, 1)
    struct.pack_into("<hh", h, 70, datatype, bitpix)
    struct.pack_into("<8f", h, 76, 1, 1.0, 1.5, 2.0, 1, 1, 1, 1)
    struct.pack_into("<f", h, 108, 352.0)
    struct.pack_into("<ff", h, 112, slope, 0.0)
    struct.pack_into("<hh", h, 252, 1, 1)  # qform, sform codes
    struct.pack_into("<4f", h, 280, 1, 0, 0, 0)
    struct.pack_into("<4f", h, 296, 0, 1, 0, 0)
    struct.pack_into("<4f", h, 312, 0, 0, 1, 0)
    h[344:348] = b"n+1\0"
    return bytes(h) + b"\0\0\0\0" + data


put("nifti", "uint8.nii", nifti(2, 8, ramp.tobytes()))
put("nifti", "float.nii", nifti(16, 32, ramp.astype("<f4").tobytes(), slope=2.0))
put("nifti-gz", "uint8.nii.gz", gzip.compress(nifti(2, 8, ramp.tobytes())))

# MetaImage: raw and zlib-compressed, attached.
mh = "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementSpacing = 1 1 2\nElementType = MET_UCHAR\n"
put("metaimage", "raw.mha", (mh + "ElementDataFile = LOCAL\n").encode() + ramp.tobytes())
put("metaimage", "zlib.mha",
    (mh + "CompressedData = True\nElementDataFile = LOCAL\n").encode() + zlib.compress(ramp.tobytes()))

# NumPy: C and Fortran order, float32; an archive, stored and deflated.
for name, arr in (("c.npy", ramp), ("f.npy", np.asfortranarray(ramp.astype("<f4")))):
    b = io.BytesIO()
    np.save(b, arr)
    put("npy", name, b.getvalue())
for name, save in (("stored.npz", np.savez), ("deflated.npz", np.savez_compressed)):
    b = io.BytesIO()
    save(b, volume=ramp)
    put("npz", name, b.getvalue())

# InVesalius main.plist (its matrix.dat is provided by the fuzz target).
put("invesalius", "main.plist", """<?xml version="1.0" encoding="UTF-8"?>
<plist version="1.0"><dict>
<key>matrix</key><dict><key>dtype</key><string>int16</string>
<key>filename</key><string>matrix.dat</string>
<key>shape</key><array><integer>2</integer><integer>3</integer><integer>4</integer></array></dict>
<key>spacing</key><array><real>1.0</real><real>1.0</real><real>2.0</real></array>
<key>modality</key><string>CT</string>
</dict></plist>
""")

# DICOM: one 4x4 uint16 slice, explicit VR little endian.
import pydicom
from pydicom.dataset import FileDataset, FileMetaDataset
from pydicom.uid import ExplicitVRLittleEndian, generate_uid

meta = FileMetaDataset()
meta.MediaStorageSOPClassUID = "1.2.840.10008.5.1.4.1.1.2"
meta.MediaStorageSOPInstanceUID = "1.2.3.4"
meta.TransferSyntaxUID = ExplicitVRLittleEndian
ds = FileDataset(None, {}, file_meta=meta, preamble=b"\0" * 128)
ds.Modality = "CT"
ds.SOPClassUID = meta.MediaStorageSOPClassUID
ds.SeriesInstanceUID = "1.2.3"
ds.Rows, ds.Columns = 4, 4
ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 16, 12, 11, 1
ds.SamplesPerPixel = 1
ds.PhotometricInterpretation = "MONOCHROME2"
ds.PixelSpacing = [0.5, 0.5]
ds.ImagePositionPatient = [0, 0, 0]
ds.ImageOrientationPatient = [1, 0, 0, 0, 1, 0]
ds.RescaleSlope, ds.RescaleIntercept = 1, -1024
ds.PixelData = np.arange(16, dtype="<i2").tobytes()
ds.is_little_endian, ds.is_implicit_VR = True, False
b = io.BytesIO()
ds.save_as(b, write_like_original=False)
put("dicom", "ct-slice.dcm", b.getvalue())

# Images: a 4x4 8-bit PNG and a 2-page 16-bit TIFF (oiiotool).
tmp = os.path.join(root, "..", "tmp-seeds")
os.makedirs(tmp, exist_ok=True)
subprocess.run(["oiiotool", "--pattern", "fill:top=0:bottom=1", "4x4", "1", "-d", "uint8",
                "-o", os.path.join(tmp, "s.png")], check=True)
subprocess.run(["oiiotool", "--pattern", "fill:top=0:bottom=1", "4x4", "1", "--dup",
                "-d", "uint16", "--siappendall", "-o", os.path.join(tmp, "s.tif")], check=True)
for src, target, name in (("s.png", "png-stack", "slice.png"), ("s.tif", "tiff", "pages.tif")):
    with open(os.path.join(tmp, src), "rb") as f:
        put(target, name, f.read())
shutil.rmtree(tmp)

# OpenVDB: a 3x3x3 float grid.
import pyopenvdb as vdb

g = vdb.FloatGrid()
acc = g.getAccessor()
for i in range(3):
    for j in range(3):
        for k in range(3):
            acc.setValueOn((i, j, k), float(i + j + k))
g.name = "density"
path = os.path.join(root, "vdb", "grid.vdb")
os.makedirs(os.path.dirname(path), exist_ok=True)
vdb.write(path, grids=[g])

# Transfer functions: a preset and a small file of each importer's format.
here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "..", "..", "resources", "presets", "ct-bone.json"), "rb") as f:
    put("preset", "ct-bone.json", f.read())
with open(os.path.join(here, "..", "..", "docs", "scenes", "stent.scene.json"), "rb") as f:
    put("scene", "stent.scene.json", f.read())
# Label tables: 3D Slicer's colour table and ITK-SNAP's label description file.
put("label-table", "slicer.ctbl", "# id name R G B A\n0 Background 0 0 0 0\n1 bone 241 214 145 255\n"
    "7 vessel 216 101 79 128\n")
put("label-table", "itksnap.label", "# ITK-SnAP Label Description File\n"
    '    0     0    0    0        0  0  0    "Clear Label"\n'
    '    1   255    0    0        1  1  1    "Label 1"\n'
    '    2     0  255    0      0.5  1  1    "Label 2"\n')
put("animation", "turntable.json", """{"format": "tfstudio.animation", "version": 1, "fps": 10, "orbit": 90, "size": [32, 24],
 "keyframes": [
  {"time": 0, "scene": {"format": "tfstudio.scene", "version": 1,
    "volume": {"path": "synthetic:sphere:8"},
    "transferFunction": {"space": "normalized", "color": [{"x": 0, "rgb": [1, 1, 1]}],
                         "opacity": [{"x": 0, "alpha": 0}, {"x": 1, "alpha": 0.5}]},
    "camera": {"azimuth": 350, "zoom": 1}}},
  {"time": 1.5, "scene": {"format": "tfstudio.scene", "version": 1,
    "volume": {"path": "synthetic:sphere:8"}, "camera": {"azimuth": 20, "zoom": 2}}}]}
""")
put("paraview", "map.json", """[{"Name": "m", "ColorSpace": "Diverging", "NanColor": [1, 1, 0],
 "RGBPoints": [0, 0.23, 0.3, 0.75, 0.5, 0.86, 0.86, 0.86, 1, 0.7, 0.016, 0.15],
 "Points": [0, 0, 0.5, 0, 1, 1, 0.5, 0]}]
""")
put("slicer-xml", "presets.xml", """<?xml version="1.0"?>
<MRML><VolumeProperty name="CT-Test" gradientOpacity="4 0 1 255 1" specularPower="10"
 scalarOpacity="4 -1024 0 3071 1" specular="0.2" shade="1" ambient="0.1"
 colorTransfer="8 -1024 0 0 0 3071 1 1 1" diffuse="0.9" interpolation="1" effectiveRange="-1024 3071"/>
</MRML>
""")
put("slicer-vp", "test.vp", "1\n1\n0.1\n0.9\n0.2\n10\n\n4 -1024 0 3071 1\n4 0 1 255 1\n8 -1024 0 0 0 3071 1 1 1\n")
put("voreen", "test.tfi", """<?xml version="1.0" ?>
<VoreenData version="1"><TransFuncIntensity type="TransFuncIntensity"><alphaMode value="1" />
<domain x="0" y="1" /><threshold x="0" y="1" /><Keys>
<key type="TransFuncMappingKey"><intensity value="0" /><split value="false" /><colorL r="0" g="0" b="0" a="0" /></key>
<key type="TransFuncMappingKey"><intensity value="1" /><split value="false" /><colorL r="255" g="255" b="255" a="255" /></key>
</Keys></TransFuncIntensity></VoreenData>
""")
put("inviwo", "test.itf", """<?xml version="1.0" ?>
<InviwoWorkspace version="2"><maskMin content="0" /><maskMax content="1" /><type content="0" />
<Points><Point><pos content="0" /><rgba x="0" y="0" z="0" w="0" /></Point>
<Point><pos content="1" /><rgba x="1" y="1" z="1" w="1" /></Point></Points></InviwoWorkspace>
""")
put("imagevis3d", "test.1dt", "4\n0 0 0 0\n0.3 0.2 0.1 0.1\n0.9 0.8 0.2 0.5\n1 1 1 1\n")

# OME-Zarr: .zarray files of each compressor and layout; .zattrs of NGFF 0.4, 0.3 and 0.2 over
# the replay's fixed level 0 (5 x 6 x 7 <u2); chunks of its fixed 4^3 blosc-lz4 and zstd arrays
# (python3-numcodecs).
def zarray(**extra):
    a = {"zarr_format": 2, "shape": [5, 6, 7], "chunks": [4, 4, 4], "dtype": "<u2",
         "fill_value": 3, "order": "C", "filters": None, "compressor": None}
    a.update(extra)
    return json.dumps(a)


put("zarr-array", "none.zarray", zarray())
put("zarr-array", "blosc.zarray", zarray(compressor={"id": "blosc", "cname": "zstd", "clevel": 5,
                                                     "shuffle": 1, "blocksize": 0}))
put("zarr-array", "gzip-f-nested.zarray", zarray(dtype=">f4", order="F", dimension_separator="/",
                                                 compressor={"id": "gzip", "level": 5}))
put("zarr-array", "channels.zarray", zarray(shape=[2, 5, 6, 7], chunks=[1, 4, 4, 4], dtype="|u1",
                                            compressor={"id": "zlib", "level": 1}))
space = [{"name": n, "type": "space", "unit": "micrometer"} for n in "zyx"]
put("zarr-attrs", "ngff-0.4.zattrs", json.dumps({
    "multiscales": [{"version": "0.4", "axes": space, "datasets": [
        {"path": "0", "coordinateTransformations": [
            {"type": "scale", "scale": [2, 0.5, 0.5]},
            {"type": "translation", "translation": [1, 0, 0]}]}],
        "coordinateTransformations": [{"type": "scale", "scale": [1, 1, 1]}]}],
    "omero": {"channels": [{"label": "DAPI"}]},
    "tfstudio": {"slope": 2, "intercept": -1, "directions": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
                 "origin": [0, 0, 0], "modality": "CT"}}))
put("zarr-attrs", "ngff-0.3.zattrs", json.dumps({
    "multiscales": [{"version": "0.3", "axes": ["z", "y", "x"], "datasets": [{"path": "0"}]}]}))
put("zarr-attrs", "ngff-0.2-labels.zattrs", json.dumps({
    "multiscales": [{"version": "0.2", "datasets": [{"path": "0"}]}],
    "image-label": {"version": "0.4"}}))
try:
    from numcodecs import Blosc, Zstd

    chunk = (np.arange(64, dtype="<u2") * 37).tobytes()
    put("zarr-chunk-blosc", "lz4.chunk", Blosc(cname="lz4").encode(chunk))
    put("zarr-chunk-blosc", "zstd-bitshuffle.chunk",
        Blosc(cname="zstd", shuffle=Blosc.BITSHUFFLE).encode(chunk))
    put("zarr-chunk-zstd", "level3.chunk", Zstd(level=3).encode(chunk))
except ImportError:
    print("python3-numcodecs is missing: the zarr chunk seeds are left as they are")
print("seeds written under", root)
