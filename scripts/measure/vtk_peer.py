#!/usr/bin/python3
"""VTK's GPU ray caster on the volumes and TFs TF Studio renders: the peer of bench-vs-vtk,
compare-vtk-peer and make-figures.

It renders one scalar volume with vtkOpenGLGPUVolumeRayCastMapper (composite blending,
trilinear interpolation, a fixed sample distance: automatic adjustment off, so the step is the
one asked for), turns the camera a little every frame so that no frame repeats the last, and
prints the median, spread and CPU time of the timed frames; --png keeps the last frame and
--json writes the figures. The vtk-*-peer scripts beside it wrap make_property and make_mapper
to add gradient opacity, label maps or volumetric scattering.

Volumes: --raw FILE --dims X Y Z --type uint8|uint16 (x fastest), or the Marschner-Lobb signal
(--n N, uint8 0..255 as tfstudio's synthetic:marschner-lobb:N). TFs: a TF Studio preset
(version 1, space "data"; x in data units) or {"points": [{"x" 0..1, "r", "g", "b", "a"}]}, the
form tools/peer_export writes, x spanning --tf-range. Default: the Marschner-Lobb band preset.
VTK's opacity is per --opacity-unit-distance of ray length (world units), corrected by VTK for
the step as 1 - (1 - a)^(step / unit); with unit spacing that is TF Studio's alpha per voxel.

Needs /usr/bin/python3 with VTK's modules (python3-vtk9, or those python3-paraview brings) and
numpy. Debian's VTK draws through X only: without DISPLAY the script runs itself again under
xvfb-run."""

import argparse
import json
import math
import os
import shutil
import statistics
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BAND_PRESET = os.path.join(ROOT, "resources", "presets", "marschner-lobb-band.json")


def options(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--raw", help="raw voxels, x fastest, no header")
    p.add_argument("--dims", type=int, nargs=3, metavar=("X", "Y", "Z"))
    p.add_argument("--type", choices=["uint8", "uint16"], default="uint8")
    p.add_argument("--big-endian", action="store_true")
    p.add_argument("--header-bytes", type=int, default=0, help="bytes before the voxels")
    p.add_argument("--spacing", type=float, nargs=3, default=[1.0, 1.0, 1.0])
    p.add_argument("--n", type=int, default=256, help="Marschner-Lobb edge without --raw")
    p.add_argument("--save-raw", metavar="FILE", help="also write the volume's voxels here")
    p.add_argument("--tf", default=BAND_PRESET, help="a TF Studio preset or a points file")
    p.add_argument("--tf-range", nargs="+", metavar="LO_HI",
                   help="what a points file's x = 0..1 spans: LO HI, 'data' or 'type' (default)")
    p.add_argument("--opacity-unit-distance", type=float, default=None,
                   help="world length an alpha is the opacity of (default: the TF's, else 1)")
    p.add_argument("--shade", action="store_true",
                   help="VTK's gradient shading: ambient 0.2, diffuse 0.8, specular 0.2, power 10")
    p.add_argument("--step", type=float, default=0.5, help="sample distance, world units")
    p.add_argument("--size", type=int, default=512, help="square image edge, pixels")
    p.add_argument("--view-dir", type=float, nargs=3, default=[1.0, -1.0, 0.8],
                   help="from the box centre toward the eye, voxel frame")
    p.add_argument("--view-up", type=float, nargs=3, default=[0.0, 0.0, 1.0])
    p.add_argument("--view-angle", type=float, default=30.0, help="vertical, degrees")
    p.add_argument("--zoom", type=float, default=1.0, help="1: the bounding sphere fits")
    p.add_argument("--parallel", action="store_true", help="orthographic")
    p.add_argument("--background", type=float, nargs=3, default=[0.0, 0.0, 0.0])
    p.add_argument("--warmup", type=int, default=3, help="untimed frames after the first")
    p.add_argument("--frames", type=int, default=10, help="timed frames")
    p.add_argument("--azimuth", type=float, default=1.0, help="degrees the camera turns a frame")
    p.add_argument("--lp-threads", type=int, help="llvmpipe's threads (LP_NUM_THREADS)")
    p.add_argument("--png", help="the last frame as PNG")
    p.add_argument("--json", help="the settings and figures as JSON")
    return p.parse_args(argv)


def marschner_lobb(n, np):
    """The Marschner-Lobb signal (f_M = 6, alpha = 0.25) on [-1, 1]^3 as uint8, shape (z, y, x)."""
    c = np.linspace(-1.0, 1.0, n)
    z, y, x = np.meshgrid(c, c, c, indexing="ij")
    rho = np.cos(2.0 * math.pi * 6.0 * np.cos(math.pi * np.hypot(x, y) / 2.0))
    f = (1.0 - np.sin(math.pi * z / 2.0) + 0.25 * (1.0 + rho)) / (2.0 * 1.25)
    return np.clip(np.rint(f * 255.0), 0, 255).astype(np.uint8)


def read_volume(a, np):
    """(voxels shaped (z, y, x), what they are)."""
    if not a.raw:
        return marschner_lobb(a.n, np), "Marschner-Lobb %d^3 uint8" % a.n
    if not a.dims:
        raise SystemExit("--raw needs --dims")
    nx, ny, nz = a.dims
    dtype = np.dtype("u1") if a.type == "uint8" else np.dtype(">u2" if a.big_endian else "<u2")
    voxels = np.fromfile(a.raw, dtype=dtype, count=nx * ny * nz, offset=a.header_bytes)
    if voxels.size != nx * ny * nz:
        raise SystemExit("%s: %d voxels, %d expected" % (a.raw, voxels.size, nx * ny * nz))
    return voxels.astype(dtype.newbyteorder("=")).reshape(nz, ny, nx), "%s %dx%dx%d %s" % (
        a.raw, nx, ny, nz, a.type)


def image_data(voxels, spacing, np):
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonDataModel import vtkImageData
    nz, ny, nx = voxels.shape
    img = vtkImageData()
    img.SetDimensions(nx, ny, nz)
    img.SetSpacing(*spacing)
    scalars = numpy_support.numpy_to_vtk(np.ascontiguousarray(voxels).ravel(), deep=True)
    scalars.SetName("scalars")
    img.GetPointData().SetScalars(scalars)
    return img


def read_tf(path):
    """The TF as {"points": [{"x", "r", "g", "b", "a"}], "data_units": bool, ...}: a preset's
    colour and opacity curves are sampled together at the union of their x."""
    with open(path) as f:
        doc = json.load(f)
    if "points" in doc:
        for i, q in enumerate(doc["points"]):
            missing = [k for k in ("x", "r", "g", "b", "a") if k not in q]
            if missing:
                raise SystemExit("%s: points[%d] lacks %s" % (path, i, ", ".join(missing)))
        return dict(doc, data_units=False)
    if doc.get("format") != "tfstudio.transfer-function" or doc.get("space", "data") != "data":
        raise SystemExit("%s: neither a points file nor a preset in data units" % path)

    def at(curve, key, x):
        pts = [(q["x"], q[key]) for q in curve]
        if x <= pts[0][0]:
            return pts[0][1]
        for (x0, v0), (x1, v1) in zip(pts, pts[1:]):
            if x <= x1:
                u = (x - x0) / (x1 - x0)
                return [a + u * (b - a) for a, b in zip(v0, v1)] if key == "rgb" else v0 + u * (v1 - v0)
        return pts[-1][1]

    xs = sorted({q["x"] for q in doc["color"]} | {q["x"] for q in doc["opacity"]})
    points = []
    for x in xs:
        r, g, b = at(doc["color"], "rgb", x)
        points.append({"x": x, "r": r, "g": g, "b": b, "a": at(doc["opacity"], "alpha", x)})
    return {"points": points, "data_units": True,
            "opacity_unit_distance": doc.get("referenceStep", 1.0)}


def value_span(a, tf, voxels):
    """Where a points file's x = 0 and 1 fall in data units."""
    if tf["data_units"]:
        return 0.0, 1.0
    spec = a.tf_range or tf.get("range") or ["type"]
    if spec in (["type"], ["dtype"]):
        return 0.0, 255.0 if a.type == "uint8" or not a.raw else 65535.0
    if spec == ["data"]:
        return float(voxels.min()), float(voxels.max())
    if len(spec) != 2:
        raise SystemExit("--tf-range takes LO HI, 'data' or 'type'")
    return float(spec[0]), float(spec[1])


def make_property(a, tf, lo, hi):
    """The volume property of TF `tf` over [lo, hi]; returns it and its opacity unit distance."""
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty
    colour = vtkColorTransferFunction()
    opacity = vtkPiecewiseFunction()
    for q in sorted(tf["points"], key=lambda q: q["x"]):
        v = lo + q["x"] * (hi - lo)
        colour.AddRGBPoint(v, q["r"], q["g"], q["b"])
        opacity.AddPoint(v, q["a"])
    prop = vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    if a.shade:
        prop.ShadeOn()
        prop.SetAmbient(0.2)
        prop.SetDiffuse(0.8)
        prop.SetSpecular(0.2)
        prop.SetSpecularPower(10.0)
    unit = a.opacity_unit_distance
    if unit is None:
        unit = float(tf.get("opacity_unit_distance", 1.0))
    prop.SetScalarOpacityUnitDistance(unit)
    return prop, unit


def make_mapper(a, img):
    from vtkmodules.vtkRenderingVolume import vtkGPUVolumeRayCastMapper
    m = vtkGPUVolumeRayCastMapper()
    m.SetInputData(img)
    m.SetAutoAdjustSampleDistances(0)
    m.SetLockSampleDistanceToInputSpacing(0)
    m.SetSampleDistance(a.step)
    m.SetImageSampleDistance(1.0)
    m.SetUseJittering(0)
    m.SetBlendModeToComposite()
    return m


def place_camera(a, cam, bounds):
    """The view of tools/peer_export: the eye along --view-dir, the bounding sphere fitted."""
    centre = [(bounds[2 * i] + bounds[2 * i + 1]) / 2.0 for i in range(3)]
    radius = 0.5 * math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)))
    norm = math.sqrt(sum(c * c for c in a.view_dir)) or 1.0
    distance = radius / math.sin(math.radians(a.view_angle) / 2.0) / a.zoom
    cam.SetFocalPoint(*centre)
    cam.SetPosition(*[centre[i] + distance * a.view_dir[i] / norm for i in range(3)])
    cam.SetViewUp(*a.view_up)
    cam.SetViewAngle(a.view_angle)
    if a.parallel:
        cam.ParallelProjectionOn()
        cam.SetParallelScale(radius / a.zoom)
    cam.OrthogonalizeViewUp()


def write_png(window, path):
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def main(argv):
    a = options(argv)
    if a.lp_threads:
        os.environ["LP_NUM_THREADS"] = str(a.lp_threads)  # Mesa reads it when the context starts
    import numpy as np
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL classes behind the factories)
    import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
    from vtkmodules.vtkCommonCore import vtkVersion
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume

    voxels, what = read_volume(a, np)
    if a.save_raw:
        voxels.tofile(a.save_raw)
    tf = read_tf(a.tf)
    lo, hi = value_span(a, tf, voxels)
    prop, unit = make_property(a, tf, lo, hi)
    mapper = make_mapper(a, image_data(voxels, a.spacing, np))
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.SetBackground(*a.background)
    renderer.AddVolume(volume)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(a.size, a.size)
    window.AddRenderer(renderer)
    cam = renderer.GetActiveCamera()
    place_camera(a, cam, volume.GetBounds())
    renderer.ResetCameraClippingRange()

    def frame():
        cam.Azimuth(a.azimuth)
        cam.OrthogonalizeViewUp()
        renderer.ResetCameraClippingRange()
        window.Render()
        window.WaitForCompletion()

    start = time.perf_counter()
    window.Render()  # the first frame compiles the shaders and uploads the volume
    window.WaitForCompletion()
    first_ms = (time.perf_counter() - start) * 1e3
    renderer_string = next((line.split(":", 1)[1].strip()
                            for line in (window.ReportCapabilities() or "").splitlines()
                            if line.strip().startswith("OpenGL renderer string:")), "?")
    for _ in range(max(0, a.warmup)):
        frame()
    wall, cpu = [], []
    for _ in range(a.frames):
        c0, t0 = time.process_time(), time.perf_counter()
        frame()
        wall.append((time.perf_counter() - t0) * 1e3)
        cpu.append((time.process_time() - c0) * 1e3)  # every llvmpipe thread is in this process
    if a.png:
        write_png(window, a.png)

    res = {"vtk_version": vtkVersion.GetVTKVersion(), "mapper_class": mapper.GetClassName(),
           "gl_renderer": renderer_string, "volume": what, "spacing": a.spacing,
           "tf": a.tf, "tf_range": [lo, hi], "opacity_unit_distance": unit, "step_world": a.step,
           "image_size": a.size, "shade": a.shade, "warmup": a.warmup, "frames": a.frames,
           "first_frame_ms": first_ms, "ms": wall, "cpu_ms": cpu}
    print("VTK %s, %s on %s" % (res["vtk_version"], res["mapper_class"], renderer_string))
    span = "in data units" if tf["data_units"] else "over [%g, %g]" % (lo, hi)
    print("%s, spacing %s; TF %s %s, unit %g; step %g, %d^2%s" % (
        what, a.spacing, a.tf, span, unit, a.step, a.size, ", shaded" if a.shade else ""))
    print("first frame %.1f ms (shaders, upload)" % first_ms)
    if wall:
        res.update({"median_ms": statistics.median(wall), "min_ms": min(wall),
                    "max_ms": max(wall), "median_cpu_ms": statistics.median(cpu)})
        print("%d frames after %d warm-up: median %.1f ms (min %.1f, max %.1f), CPU %.1f ms" % (
            len(wall), a.warmup, res["median_ms"], res["min_ms"], res["max_ms"],
            res["median_cpu_ms"]))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(res, f, indent=1)
    return 0


def under_xvfb():
    """VTK's X window needs a display: run again inside xvfb-run when there is none."""
    if os.environ.get("DISPLAY") or os.environ.get("TFS_PEER_IN_XVFB") or "-h" in sys.argv \
            or "--help" in sys.argv or not shutil.which("xvfb-run"):
        return
    env = dict(os.environ, TFS_PEER_IN_XVFB="1")
    args = ["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", sys.executable,
            os.path.abspath(__file__)] + sys.argv[1:]
    sys.stdout.flush()
    os.execvpe("xvfb-run", args, env)


if __name__ == "__main__":
    under_xvfb()
    sys.exit(main(sys.argv[1:]))
