// pvpython script export: the volume through ParaView's reader, the TF with opacity per
// ScalarOpacityUnitDistance, the camera in the data's frame, shading, background and size.
#include "renderer/formats/scene/paraview_export.h"

#include "renderer/formats/volume/zarr.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <nlohmann/json.hpp>

#include "renderer/core/error.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/scene/python_literal.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/tf/tf_formats.h"
#include "renderer/render/camera.h"
#include "renderer/render/light.h"

namespace tfs {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Whether an NRRD header says "encoding: raw" (ParaView's NRRD reader reads raw and ascii only).
bool nrrdIsRaw(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (int i = 0; i < 200 && std::getline(in, line) && !line.empty() && line != "\r"; ++i) {
    const std::string l = detail::lower(line);
    if (l.rfind("encoding:", 0) == 0) {
      return l.find("raw") != std::string::npos;
    }
  }
  return false;
}

const char* pvScalarType(VoxelType t) {
  switch (t) {
    case VoxelType::UInt8:
      return "unsigned char";
    case VoxelType::UInt16:
      return "unsigned short";
    case VoxelType::Int16:
      return "short";
    case VoxelType::Float32:
      return "float";
  }
  return "unsigned char";
}

std::string vec(const glm::dvec3& v, const std::string& what) {
  return pyList({v.x, v.y, v.z}, what);
}

/// The numbers of one of paraViewPoints' arrays, each checked finite.
std::string points(const json& m, const char* key) {
  std::vector<double> out;
  for (const json& x : m[key]) {
    out.push_back(x.get<double>());
  }
  return pyList(out, std::string("the transfer function's ") + key);
}

// The TF as ParaView points over the values ParaView reads (stored values: its readers do not
// apply a rescale slope): x_stored = (x_data - intercept) / slope.
json paraViewPoints(const ParaViewView& v) {
  const Volume& vol = *v.volume;
  json m = json::parse(exportParaViewJson(v.tf, vol.range[0], vol.range[1]))[0];
  for (const char* key : {"RGBPoints", "Points"}) {
    json& pts = m[key];
    const std::size_t stride = 4;  // x, r, g, b and x, alpha, midpoint, sharpness
    std::vector<json> groups;
    for (std::size_t i = 0; i + stride <= pts.size(); i += stride) {
      json g = json::array();
      for (std::size_t k = 0; k < stride; ++k) {
        g.push_back(pts[i + k]);
      }
      g[0] = (g[0].get<double>() - vol.intercept) / vol.slope;
      groups.push_back(g);
    }
    if (vol.slope < 0.0) {
      std::reverse(groups.begin(), groups.end());
    }
    json flat = json::array();
    for (const json& g : groups) {
      for (const json& x : g) {
        flat.push_back(x);
      }
    }
    pts = flat;
  }
  return m;
}

// A left-handed voxel frame: in it our camera's axes are left-handed too, and ParaView's (always
// right-handed) camera sees the picture mirrored left to right; the script flips it back.
void writeMirrorFlip(std::ostringstream& o) {
  o << "\n# The volume's voxel axes are left-handed (its orientation is a reflection): "
       "ParaView's\n"
    << "# right-handed camera sees the view mirrored, so the image is flipped back.\n"
    << "from paraview import servermanager\n"
    << "if servermanager.vtkProcessModule.GetProcessModule().GetPartitionId() == 0:\n"
    << "    from vtkmodules.vtkIOImage import (vtkBMPWriter, vtkImageReader2Factory,\n"
    << "                                       vtkJPEGWriter, vtkPNGWriter, vtkTIFFWriter)\n"
    << "    from vtkmodules.vtkImagingCore import vtkImageFlip\n"
    << "    image = vtkImageReader2Factory.CreateImageReader2(OUT)\n"
    << "    image.SetFileName(OUT)\n"
    << "    flip = vtkImageFlip()\n"
    << "    flip.SetFilteredAxis(0)\n"
    << "    flip.SetInputConnection(image.GetOutputPort())\n"
    << "    flip.Update()\n"
    << "    kind = os.path.splitext(OUT)[1].lower()\n"
    << "    writer = {'.jpg': vtkJPEGWriter, '.jpeg': vtkJPEGWriter, '.tif': vtkTIFFWriter,\n"
    << "              '.tiff': vtkTIFFWriter, '.bmp': vtkBMPWriter}.get(kind, vtkPNGWriter)()\n"
    << "    writer.SetFileName(OUT)\n"
    << "    writer.SetInputData(flip.GetOutput())\n"
    << "    writer.Write()\n";
}

}  // namespace

ParaViewSource paraViewSource(const ParaViewView& view, const std::string& scriptPath) {
  const Volume& vol = *view.volume;
  ParaViewSource s;
  const std::string name = detail::lower(vol.source);
  std::error_code ec;
  const bool isFile = fs::is_regular_file(vol.source, ec);
  if (isFile && view.raw && view.raw->headerBytes == 0) {
    // (ParaView's image reader has no header size: a raw file with a header is copied.)
    s.kind = ParaViewSource::Kind::Raw;
    s.bigEndian = view.raw->bigEndian;
  } else if (isFile &&
             (name.ends_with(".nii") || name.ends_with(".nii.gz") || name.ends_with(".mha") ||
              name.ends_with(".mhd") ||
              ((name.ends_with(".nrrd") || name.ends_with(".nhdr")) && nrrdIsRaw(vol.source)))) {
    s.kind = ParaViewSource::Kind::File;
  } else {
    s.copy = true;
    s.reason = isFile ? "ParaView has no reader that reads this file as TF Studio does"
               : vol.source.ends_with(")") && vol.source.find(" (channel ") != std::string::npos
                   ? "one channel of a multi-channel file"
               : vol.source.find(" step ") != std::string::npos
                   ? "the step of a time series TF Studio shows (--time; a blend of two with "
                     "linear interpolation): the script renders that step, not the series' time "
                     "steps"
               : zarr::isZarr(vol.source)
                   ? "ParaView 5.11 reads no OME-Zarr: the level TF Studio loaded whole (the "
                     "finest that fits a quarter of the memory)"
                   : "a built-in volume, not a file";
  }
  if (s.copy) {
    fs::path p(scriptPath);
    p.replace_extension(".raw");
    s.path = fs::absolute(p, ec).string();
  } else {
    s.path = fs::absolute(vol.source, ec).string();
  }
  return s;
}

/// VTK's gradient axis for this volume: its GPU mapper differences the stored values one voxel
/// either side and divides by 2·s_i / s̄ (s̄ the mean spacing), so its magnitude is s̄ times the
/// per-millimetre gradient of the stored values; it looks tables up over 0 … a quarter of the
/// stored value range, clamping above.
struct GradientAxis {
  double perMm = 1.0;  ///< VTK's gradient per (data units per mm)
  double top = 1.0;    ///< the end of VTK's gradient axis
  double lo = 0.0;     ///< the stored value range
  double hi = 1.0;
};

GradientAxis gradientAxis(const Volume& vol) {
  GradientAxis a;
  const double meanSpacing = (vol.spacing.x + vol.spacing.y + vol.spacing.z) / 3.0;
  a.perMm = meanSpacing / std::abs(vol.slope);
  const double s0 = (vol.range[0] - vol.intercept) / vol.slope;
  const double s1 = (vol.range[1] - vol.intercept) / vol.slope;
  a.lo = std::min(s0, s1);
  a.hi = std::max(s0, s1);
  a.top = 0.25 * (a.hi > a.lo ? a.hi - a.lo : 1.0);
  return a;
}

/// Whether a flat ParaView Points list (x, alpha, midpoint, sharpness) has any alpha above 0.
bool anyVisible(const json& points) {
  for (std::size_t i = 1; i < points.size(); i += 4) {
    if (points[i].get<double>() > 0.0) {
      return true;
    }
  }
  return false;
}

/// γ on VTK's gradient axis, set on the VTK volume property (ParaView 5.11 has no property for
/// it).
void writeGradientOpacity(std::ostream& o, const TransferFunction& tf, const GradientAxis& axis) {
  std::vector<double> flat;
  bool beyond = false;
  for (const GradientOpacityPoint& p : tf.gradientOpacity) {
    flat.push_back(p.g * axis.perMm);
    flat.push_back(p.factor);
    beyond = beyond || p.g * axis.perMm > axis.top;
  }
  o << "# The gradient-opacity curve (g per mm times " << pyNum(axis.perMm, "the gradient scale")
    << " on VTK's gradient axis: the mean spacing over\n"
    << "# the stored values' scale). ParaView 5.11 has no property for it: it goes onto this\n"
    << "# process's VTK volume property (under mpiexec, `pvbatch --symmetric` sets it on every "
       "rank).\n";
  if (beyond) {
    o << "# VTK clamps gradients at a quarter of the value range ("
      << pyNum(axis.top, "the gradient axis") << "): the points beyond act as that one.\n";
  }
  o << "from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction\n"
    << "GAMMA = " << pyList(flat, "the gradient-opacity points") << "\n"
    << "gamma = vtkPiecewiseFunction()\n"
    << "for i in range(0, len(GAMMA), 2):\n"
    << "    gamma.AddPoint(GAMMA[i], GAMMA[i + 1])\n"
    << "volumeProperty = "
       "display.GetClientSideObject().GetActiveRepresentation().GetActor().GetProperty()\n"
    << "volumeProperty.SetGradientOpacity(gamma)\n"
    << "volumeProperty.DisableGradientOpacityOff()\n\n";
}

/// The widgets as ParaView's 2D transfer function boxes over (stored value, VTK gradient). A box
/// is a Gaussian of σ 0.3 of its sides, cut at its edges: a Gaussian widget is exact inside its
/// box (±1.67σ), a rectangle or triangle becomes a box over its extent.
void writeTransfer2D(std::ostream& o, const ParaViewView& v, const GradientAxis& axis, bool use) {
  const Volume& vol = *v.volume;
  auto stored = [&](double x) {
    return (v.tf.toDataX(x, vol.range[0], vol.range[1]) - vol.intercept) / vol.slope;
  };
  std::vector<double> boxes;
  int reshaped = 0;
  for (const TfWidget& w : v.tf.widgets) {
    double x0 = 0.0;
    double x1 = 0.0;
    double g0 = 0.0;
    double g1 = 0.0;
    if (w.shape == WidgetShape::Gaussian) {
      const double k = 1.0 / (2.0 * 0.3);  // half a side, in σ
      x0 = stored(w.cv - k * w.sv);
      x1 = stored(w.cv + k * w.sv);
      g0 = w.cg - k * w.sg;
      g1 = w.cg + k * w.sg;
    } else {
      const std::array<double, 4> b = w.bounds();
      x0 = stored(b[0]);
      x1 = stored(b[1]);
      g0 = b[2];
      g1 = b[3];
      ++reshaped;
    }
    boxes.insert(boxes.end(), {std::min(x0, x1), g0 * axis.perMm, std::abs(x1 - x0),
                               (g1 - g0) * axis.perMm, w.rgb.r, w.rgb.g, w.rgb.b, w.alpha});
  }
  o << "\n# The 2D widgets as ParaView's 2D transfer function: boxes (x, y, width, height, r, g, "
       "b, a)\n"
    << "# over the stored values and VTK's gradient axis (g per mm times "
    << pyNum(axis.perMm, "the gradient scale") << ", up to a quarter of the\n"
    << "# value range). Each box is a Gaussian of sigma 0.3 of its sides, cut at its edges";
  if (reshaped > 0) {
    o << ":\n# " << reshaped
      << " rectangle or triangle widget(s) become boxes over their extent, their opacity falling "
         "off\n# toward the edges";
  }
  o << ".\n";
  if (!use) {
    o << "# Left off: with a 2D transfer function VTK ignores the 1D curves and the gradient "
         "opacity,\n# which this TF also has; set UseTransfer2D = 1 to see the widgets "
         "alone.\n";
  }
  o << "tf2 = GetTransferFunction2D(array)\n"
    << "tf2.AutomaticRescaleRangeMode = 'Never'\n"
    << "tf2.OutputDimensions = [512, 256]\n"
    << "tf2.Range = " << pyList({axis.lo, axis.hi, 0.0, axis.top}, "the 2D range") << "\n"
    << "tf2.Boxes = " << pyList(boxes, "the 2D boxes") << "\n"
    << "display.TransferFunction2D = tf2\n"
    << "display.UseGradientForTransfer2D = 1\n"
    << "display.UseTransfer2D = " << (use ? 1 : 0) << "\n";
}

/// The reader of the volume: ParaView's ImageReader for raw voxels, else its own reader.
void writeReader(std::ostream& o, const Volume& vol, const ParaViewSource& src) {
  if (src.copy) {
    o << "# A raw copy of the voxels TF Studio loaded (" << src.reason << ").\n";
  }
  if (src.kind == ParaViewSource::Kind::Raw) {
    o << "reader = ImageReader(FileNames=[VOLUME])\n"
      << "reader.DataScalarType = " << pyStr(pvScalarType(vol.type)) << "\n"
      << "reader.DataByteOrder = " << pyStr(src.bigEndian ? "BigEndian" : "LittleEndian") << "\n"
      << "reader.FileDimensionality = 3\n"
      << "reader.NumberOfScalarComponents = 1\n"
      << "reader.DataExtent = [0, DIMS[0] - 1, 0, DIMS[1] - 1, 0, DIMS[2] - 1]\n"
      << "reader.DataSpacing = " << vec(vol.spacing, "the spacing") << "\n"
      << "reader.ScalarArrayName = 'values'\n"
      << "reader.FileLowerLeft = 1  # rows in file order (the default flips y)\n";
  } else {
    o << "reader = OpenDataFile(VOLUME)\n";
  }
}

namespace {
/// Shadows (docs/contract.md §7) as VTK's volumetric scattering, the nearest ParaView 5.11 has, and
/// a comment on what differs. ℓ: toward the light, in the box frame (ParaView's data frame).
void writeScattering(std::ostream& o, const RenderSettings& s, const glm::dvec3& l) {
  const bool shaded = s.shading.enabled;
  o << "# TF Studio's shadows as VTK's volumetric scattering (ParaView 5.11). What differs:\n"
    << "# - VTK marches each shadow ray on its own coarser steps (it does not say how many), not\n"
    << "#   TF Studio's midpoint rule; GlobalIlluminationReach = 1 lets it run to the box's face\n"
    << "#   as ours does (VTK clips it at the volume's bounds, not at TF Studio's crop planes).\n"
    << "# - The shadow ambient k_a is VTK's Ambient and k_d its Diffuse: VTK scales the lit\n"
    << "#   part by its own diffuse term and adds ambient light unshadowed, as TF Studio does.\n";
  if (shaded) {
    o << "# - With gradient shading, VolumetricScatteringBlending = 1 mixes VTK's gradient and\n"
      << "#   volumetric terms by the gradient's magnitude; TF Studio keeps Phong and multiplies "
         "its\n"
      << "#   diffuse and specular terms by T_L. They agree on strong surfaces, not in between.\n";
  } else {
    o << "# - VolumetricScatteringBlending = 2: volumetric only, as TF Studio without shading.\n";
  }
  o << "# - VolumeAnisotropy is the Henyey-Greenstein G of both.\n"
    << "display.Shade = 1\n"
    << "display.VolumetricScatteringBlending = " << (shaded ? "1.0" : "2.0") << "\n"
    << "display.GlobalIlluminationReach = 1.0\n"
    << "display.VolumeAnisotropy = " << pyNum(s.shadows.anisotropy, "the anisotropy") << "\n";
  if (shaded) {
    o << "display.Ambient = " << pyNum(s.shading.ambient, "the ambient term") << "\n"
      << "display.Diffuse = " << pyNum(s.shading.diffuse, "the diffuse term") << "\n"
      << "display.Specular = " << pyNum(s.shading.specular, "the specular term") << "\n"
      << "display.SpecularPower = " << pyNum(s.shading.shininess, "the shininess") << "\n";
  } else {
    o << "display.Ambient = " << pyNum(s.shadows.ambient, "the shadow ambient") << "\n"
      << "display.Diffuse = " << pyNum(1.0 - s.shadows.ambient, "the shadow diffuse") << "\n"
      << "display.Specular = 0.0\n";
  }
  o << "# One directional light from TF Studio's direction (" << pyStr(lightText(s.shadows.light))
    << "), fixed on the data.\n"
    << "view.UseLight = 0\n"
    << "light = AddLight(view=view)\n"
    << "light.Coords = 'Scene'\n"
    << "light.Type = 'Directional'\n"
    << "light.Intensity = 1.0\n"
    << "TOWARD_LIGHT = " << vec(l, "the light's direction") << "\n"
    << "light.FocalPoint = centre\n"
    << "light.Position = [centre[i] + TOWARD_LIGHT[i] for i in range(3)]\n\n";
}

/// The shading and the light: TF Studio's headlight, or with shadows VTK's scattering.
void writeLighting(std::ostream& o, const RenderSettings& s, const glm::dvec3& towardLight) {
  if (s.shadows.enabled && s.mode == RenderMode::Composite) {
    writeScattering(o, s, towardLight);
    return;
  }
  o << "display.Shade = " << (s.shading.enabled ? 1 : 0) << "\n"
    << "display.Ambient = " << pyNum(s.shading.ambient, "the ambient term") << "\n"
    << "display.Diffuse = " << pyNum(s.shading.diffuse, "the diffuse term") << "\n"
    << "display.Specular = " << pyNum(s.shading.specular, "the specular term") << "\n"
    << "display.SpecularPower = " << pyNum(s.shading.shininess, "the shininess") << "\n"
    << "# A headlight only, as TF Studio shades.\n"
    << "view.UseLight = 0\n"
    << "light = AddLight(view=view)\n"
    << "light.Coords = 'Headlight'\n"
    << "light.Intensity = 1.0\n\n";
}
}  // namespace

std::string paraViewScript(const ParaViewView& v, const ParaViewSource& src) {
  const Volume& vol = *v.volume;
  const CameraFrame frame =
      inBoxFrame(resolveCamera(v.camera, vol.extent(), v.width, v.height), vol.boxToDisplay());
  // The focal point: where the line of sight passes closest to the box centre.
  const double focus = std::max(glm::dot(-frame.eye, frame.forward), 1e-6);
  const glm::dvec3 focal = frame.eye + frame.forward * focus;
  const RenderSettings& s = v.settings;
  const double refStep = s.referenceStep.value_or(v.tf.referenceStep);
  std::ostringstream o;
  // Every value from the input goes in through pyStr or pyNum (python_literal.h): strings as
  // literals, never into a comment; numbers only when finite.
  o << "# TF Studio view for ParaView, written by `tfstudio export-paraview` "
       "(docs/contract.md, section 4).\n"
    << "#   pvbatch THIS.py IMAGE.png             one process\n"
    << "#   mpiexec -n N pvbatch THIS.py IMAGE.png  N ranks; ParaView splits the image data and\n"
    << "#                                           composites the ranks' images with IceT\n"
    << "import os\nimport sys\n\nfrom paraview.simple import *\n\n"
    << "OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.splitext(os.path.abspath(__file__))[0] "
       "+ '.png'\n"
    << "WIDTH, HEIGHT = " << v.width << ", " << v.height << "\n"
    << "SOURCE = " << pyStr(vol.source) << "  # the volume TF Studio loaded\n"
    << "DIMS = [" << vol.dims[0] << ", " << vol.dims[1] << ", " << vol.dims[2] << "]\n"
    << "VOLUME = " << pyStr(src.path) << "\n\n";
  if (!v.labelsNotCarried.empty()) {
    o << "# The label map is not carried: ParaView 5.11's volume representation classifies one "
         "array\n# through one TF, so the labels' colours and opacity factors (TF Studio's mask "
         "mode,\n# docs/contract.md, section 9) are left out and this image is the TF alone.\n"
      << "LABELS_NOT_CARRIED = " << pyStr(v.labelsNotCarried) << "\n\n";
  }
  writeReader(o, vol, src);
  const json tfPoints = paraViewPoints(v);
  o << "reader.UpdatePipeline()\n"
    << "info = reader.GetDataInformation()\n"
    << "b = info.GetBounds()\n"
    << "# TF Studio's box is centred on the origin; ParaView's data sits where its reader puts "
       "it.\n"
    << "centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]\n"
    << "array = reader.PointData.keys()[0]\n\n"
    << "view = CreateView('RenderView')\n"
    << "view.ViewSize = [WIDTH, HEIGHT]\n"
    << "view.OrientationAxesVisibility = 0\n"
    << "try:\n    view.UseColorPaletteForBackground = 0\nexcept AttributeError:\n    pass\n"
    << "view.Background = " << vec(s.background, "the background") << "\n"
    << "display = Show(reader, view)\n"
    << "display.SetRepresentationType('Volume')\n"
    << "ColorBy(display, ('POINTS', array))\n\n"
    << "# The transfer function over the values the reader gives (stored values). Alpha is the\n"
    << "# opacity of one sample REFERENCE_STEP voxels long; ScalarOpacityUnitDistance says so in\n"
    << "# world units.\n"
    << "REFERENCE_STEP = " << pyNum(refStep, "the reference step") << "\n"
    << "lut = GetColorTransferFunction(array)\n"
    << "lut.AutomaticRescaleRangeMode = 'Never'\n"
    << "lut.ColorSpace = 'RGB'\n"
    << "lut.RGBPoints = " << points(tfPoints, "RGBPoints") << "\n"
    << "pwf = GetOpacityTransferFunction(array)\n"
    << "pwf.Points = " << points(tfPoints, "Points") << "\n"
    << "lut.ScalarOpacityFunction = pwf\n"
    << "display.ScalarOpacityFunction = pwf\n"
    << "display.ScalarOpacityUnitDistance = "
    << pyNum(refStep * vol.voxelLength(), "the opacity unit distance") << "\n";
  const GradientAxis axis = gradientAxis(vol);
  const bool oneDSeen = anyVisible(tfPoints["Points"]);
  if (!v.tf.widgets.empty()) {
    writeTransfer2D(o, v, axis, !oneDSeen);
  }
  if (s.mode == RenderMode::MaximumIntensity) {
    o << "display.BlendMode = 'Maximum Intensity'\n";
  }
  writeLighting(
      o, s,
      lightDirection(s.shadows.light, frame.forward, frame.right, frame.up, vol.boxToDisplay()));
  o << "# The first render resets a new view's camera to fit the data: render once, then set "
       "ours.\n"
    << "Render(view)\n\n";
  if (!v.tf.gradientOpacity.empty() && (v.tf.widgets.empty() || oneDSeen)) {
    writeGradientOpacity(o, v.tf, axis);
  }
  o << "# The camera, in the box's frame, moved onto ParaView's data.\n"
    << "eye = " << vec(frame.eye, "the camera position") << "\n"
    << "focal = " << vec(focal, "the focal point") << "\n"
    << "view.CameraPosition = [centre[i] + eye[i] for i in range(3)]\n"
    << "view.CameraFocalPoint = [centre[i] + focal[i] for i in range(3)]\n"
    << "view.CameraViewUp = " << vec(frame.up, "the view up") << "\n";
  if (frame.orthographic) {
    o << "view.CameraParallelProjection = 1\n"
      << "view.CameraParallelScale = " << pyNum(frame.halfHeight, "the parallel scale") << "\n";
  } else {
    o << "view.CameraParallelProjection = 0\n"
      << "view.CameraViewAngle = "
      << pyNum(2.0 * std::atan(frame.halfHeight) * 180.0 / M_PI, "the view angle") << "\n";
  }
  o << "\nRender(view)\n"
    << "SaveScreenshot(OUT, view, ImageResolution=[WIDTH, HEIGHT])\n";
  if (glm::determinant(vol.boxToDisplay()) < 0.0) {
    writeMirrorFlip(o);
  }
  return o.str();
}

std::vector<std::string> exportParaView(const ParaViewView& view, const std::string& scriptPath) {
  const ParaViewSource src = paraViewSource(view, scriptPath);
  std::vector<std::string> written;
  if (src.copy) {
    const Volume& vol = *view.volume;
    writeBytesAtomically(src.path, vol.data.data(), vol.byteSize());
    written.push_back(src.path);
  }
  writeFileAtomically(scriptPath, paraViewScript(view, src));
  written.push_back(scriptPath);
  return written;
}

}  // namespace tfs
