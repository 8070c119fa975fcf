// Parsing and validation of the render options into the renderer's models.
#include "app/render_options.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "renderer/core/checked_number.h"
#include "renderer/core/error.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/tf/tf_formats.h"

#include <iostream>

namespace tfs::app {

namespace {

/// `count` comma-separated numbers, each in `range` (the one checked parser: no junk, finite).
std::vector<double> parseList(const std::string& option, const std::string& text, std::size_t count,
                              const NumberRange& range = {-1e300, 1e300}) {
  std::vector<double> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    out.push_back(parseNumber(item, option + ": '" + text + "'", range));
  }
  if (out.size() != count || (!text.empty() && text.back() == ',')) {
    throw InputError(option + ": '" + text + "': expected " + std::to_string(count) +
                     " comma-separated numbers");
  }
  return out;
}

/// A flag's value against its setting's range (named by the flag).
double checked(double v, const SettingRange& s) {
  checkSetting(v, s, s.flag);
  return v;
}

bool onOff(const std::string& option, const std::string& value) {
  if (value == "on") {
    return true;
  }
  if (value == "off") {
    return false;
  }
  throw InputError(option + ": expected on or off, got '" + value + "'");
}

/// --mode and the shading model's options (DESIGN.md §4).
void addShadingOptions(CLI::App& cmd, RenderOptions& o) {
  cmd.add_option("--mode", o.mode, "composite (emission-absorption) or mip")
      ->check(CLI::IsMember(namesOf(kRenderModeNames)))
      ->capture_default_str();
  cmd.add_option("--shading", o.shading,
                 "Blinn-Phong gradient shading on|off (on the TF colour, before association); "
                 "default: the preset's, else off")
      ->check(CLI::IsMember({"on", "off"}));
  o.shadingTermOpts = {
      addNumber(cmd, "--ambient", o.ambient, ranges::kAmbient,
                "Ambient term (default: the preset's)"),
      addNumber(cmd, "--diffuse", o.diffuse, ranges::kDiffuse, "Diffuse (Lambert) term"),
      addNumber(cmd, "--specular", o.specular, ranges::kSpecular, "Specular (Blinn-Phong) term"),
      addNumber(cmd, "--shininess", o.shininess, ranges::kShininess, "Specular exponent")};
}

}  // namespace

CLI::Validator checkedValidator(std::function<void(const std::string&)> check,
                                const std::string& kind) {
  return CLI::Validator(
      [check = std::move(check)](std::string& in) -> std::string {
        try {
          check(in);
          return "";
        } catch (const std::exception& e) {
          return e.what();
        }
      },
      kind);
}

CLI::Option* addInteger(CLI::App& cmd, const std::string& flag, int& value, long long lo,
                        long long hi, const std::string& help) {
  return cmd
      .add_option(flag, value, help + " [" + std::to_string(lo) + ", " + std::to_string(hi) + "]")
      ->check(checkedValidator(
          [flag, lo, hi](const std::string& in) { parseInteger(in, flag, lo, hi); }, "INTEGER"))
      ->capture_default_str();
}

void addRenderOptions(CLI::App& cmd, RenderOptions& o) {
  o.command = &cmd;
  // The formats come from loadVolume's own table, so the help cannot fall behind it.
  cmd.add_option(
      "VOLUME", o.volume,
      "Volume: a file, folder or glob (may be left out with --scene): " + volumeFormatSummary());
  cmd.add_option("--scene", o.scenePath,
                 "Scene file (tfstudio.scene): its volume, TF, settings, camera and size; the "
                 "flags given beside it override its values");
  cmd.add_option(
      "--tf", o.tfPath,
      "Transfer function: tfstudio preset, ParaView JSON, Slicer .vp/presets.xml, Inviwo .itf, "
      "Voreen .tfi, ImageVis3D .1dt; FILE#NAME picks one map of many");
  cmd.add_option("--size", o.size, "Image size WxH")->capture_default_str();
  addNumber(cmd, "--step", o.step, ranges::kStep, "Sample step in voxels");
  addNumber(cmd, "--reference-step", o.referenceStep, ranges::kReferenceStep,
            "Reference step in voxels (overrides the preset's)");
  cmd.add_option("--compositing", o.compositing, "front-to-back or back-to-front")
      ->check(CLI::IsMember(namesOf(kCompositingNames)))
      ->capture_default_str();
  o.earlyTerminationOpt =
      cmd.add_option("--early-termination", o.earlyTermination, "Early ray termination on|off")
          ->check(CLI::IsMember({"on", "off"}))
          ->capture_default_str();
  o.ertThresholdOpt = addNumber(cmd, "--ert-threshold", o.ertThreshold, ranges::kErtThreshold,
                                "Stop when accumulated opacity reaches T");
  cmd.add_option("--opacity-correction", o.opacityCorrection, "Opacity correction on|off")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd.add_option("--associated", o.associated, "Associated (opacity-weighted) colours on|off")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd.add_option("--jitter", o.jitter, "Jitter the sample offset per ray on|off")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd.add_option("--filtering", o.filtering,
                 "exact: trilinear in float in the shader; hardware: the texture unit's filtering")
      ->check(CLI::IsMember({"exact", "hardware"}))
      ->capture_default_str();
  cmd.add_option("--classification", o.classification,
                 "post: look the interpolated sample up in the TF; pre-integrated: integrate the "
                 "TF over each segment's front and back values (steep TFs at large steps)")
      ->check(CLI::IsMember(namesOf(kClassificationNames)))
      ->capture_default_str();
  cmd.add_option("--skipping", o.skipping,
                 "Empty-space skipping on|off (the same image; skips blocks whose samples are all "
                 "transparent)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd.add_option("--projection", o.projection, "perspective or orthographic")
      ->check(CLI::IsMember(namesOf(kProjectionNames)))
      ->capture_default_str();
  std::vector<std::string> views;
  views.reserve(kNamedViews.size());
  for (const auto& v : kNamedViews) {
    views.emplace_back(v.name);
  }
  cmd.add_option("--view", o.view, "A named view (overrides --azimuth/--elevation)")
      ->check(CLI::IsMember(views));
  addShadingOptions(cmd, o);
  addNumber(cmd, "--azimuth", o.azimuth, ranges::kAzimuth, "Degrees about +y");
  addNumber(cmd, "--elevation", o.elevation, ranges::kElevation, "Degrees about the camera x axis");
  addNumber(cmd, "--zoom", o.zoom, ranges::kZoom, "1 = bounding sphere fits the image height");
  addNumber(cmd, "--roll", o.roll, ranges::kRoll,
            "Degrees about the line of sight; positive turns the picture clockwise");
  cmd.add_option("--background", o.background, "Background R,G,B in [0,1]")->capture_default_str();
  cmd.add_option("--crop", o.crop,
                 "Keep the box between the planes X0,X1,Y0,Y1,Z0,Z1 (voxels from the low corner; "
                 "0..nx is the whole box along x)");
  addInteger(cmd, "--max-brick", o.maxBrick, 1, 65536,
             "Split the volume into bricks of at most N voxels per edge (the image does not "
             "change; default: only when it exceeds what one GL texture holds)");
  cmd.add_option("--raw-dims", o.rawDims, "Raw volume dimensions X,Y,Z");
  cmd.add_option("--raw-type", o.rawType, "Raw voxel type")
      ->check(CLI::IsMember({"uint8", "int16", "uint16", "float32"}));
  cmd.add_option("--raw-spacing", o.rawSpacing, "Raw voxel spacing x,y,z")->capture_default_str();
  cmd.add_flag("--raw-big-endian", o.rawBigEndian, "Raw data is big-endian");
  cmd.add_flag("--allow-outside-data", o.allowOutsideData,
               "Let a header (detached NRRD, MetaImage, InVesalius) read a data file outside its "
               "own folder (refused by default)");
  cmd.add_flag("--opaque", o.opaque,
               "Write alpha = 1 (the RGB already holds the background), for viewers that would "
               "composite the image over their own background");
}

void parseSize(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  const std::string expected = "--size: '" + text + "': expected WxH with 1 <= W, H <= " +
                               std::to_string(ranges::kMaxImageSide);
  if (x == std::string::npos) {
    throw InputError(expected);
  }
  try {
    width = static_cast<int>(parseInteger(text.substr(0, x), "--size", 1, ranges::kMaxImageSide));
    height = static_cast<int>(parseInteger(text.substr(x + 1), "--size", 1, ranges::kMaxImageSide));
  } catch (const InputError&) {
    throw InputError(expected);
  }
}

bool parsePixel(const std::string& text, int width, int height, int& x, int& y) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) {
    return false;
  }
  try {
    x = static_cast<int>(parseInteger(text.substr(0, comma), "pixel", 0, width - 1));
    y = static_cast<int>(parseInteger(text.substr(comma + 1), "pixel", 0, height - 1));
  } catch (const InputError&) {
    return false;
  }
  return true;
}

RenderSettings resolveSettings(const RenderOptions& o) {
  RenderSettings s;
  s.step = checked(o.step, ranges::kStep);
  if (o.referenceStep) {
    s.referenceStep = checked(*o.referenceStep, ranges::kReferenceStep);
  }
  s.compositing = valueOf(kCompositingNames, o.compositing).value_or(s.compositing);
  s.classification = valueOf(kClassificationNames, o.classification).value_or(s.classification);
  s.earlyTermination = onOff("--early-termination", o.earlyTermination);
  s.ertThreshold = checked(o.ertThreshold, ranges::kErtThreshold);
  s.opacityCorrection = onOff("--opacity-correction", o.opacityCorrection);
  s.associated = onOff("--associated", o.associated);
  s.jitter = onOff("--jitter", o.jitter);
  s.exactFiltering = o.filtering == "exact";
  s.emptySpaceSkipping = onOff("--skipping", o.skipping);
  const auto bg = parseList("--background", o.background, 3, ranges::kBackground.range);
  s.background = {bg[0], bg[1], bg[2]};
  s.mode = valueOf(kRenderModeNames, o.mode).value_or(s.mode);
  s.shading.enabled = !o.shading.empty() && onOff("--shading", o.shading);
  s.shading.ambient = checked(o.ambient, ranges::kAmbient);
  s.shading.diffuse = checked(o.diffuse, ranges::kDiffuse);
  s.shading.specular = checked(o.specular, ranges::kSpecular);
  s.shading.shininess = checked(o.shininess, ranges::kShininess);
  if (!o.crop.empty()) {
    const auto c = parseList("--crop", o.crop, 6, ranges::kCrop.range);
    for (std::size_t a = 0; a < 3; ++a) {
      if (!(c[2 * a + 1] > c[2 * a])) {
        throw InputError("--crop: '" + o.crop +
                         "': expected X0,X1,Y0,Y1,Z0,Z1 with 0 <= low < high");
      }
    }
    s.crop = std::array<double, 6>{c[0], c[1], c[2], c[3], c[4], c[5]};
  }
  return s;
}

Camera cameraFromOptions(const RenderOptions& o) {
  Camera c;
  c.projection = valueOf(kProjectionNames, o.projection).value_or(c.projection);
  c.azimuth = checked(o.azimuth, ranges::kAzimuth);
  c.elevation = checked(o.elevation, ranges::kElevation);
  for (const auto& v : kNamedViews) {
    if (o.view == v.name) {
      c.azimuth = v.azimuth;
      c.elevation = v.elevation;
    }
  }
  c.zoom = checked(o.zoom, ranges::kZoom);
  c.roll = checked(o.roll, ranges::kRoll);
  return c;
}

std::optional<RawSpec> resolveRaw(const RenderOptions& o) {
  if (o.rawDims.empty() && o.rawType.empty()) {
    return std::nullopt;
  }
  if (o.rawDims.empty() || o.rawType.empty()) {
    throw InputError(o.volume + ": a raw volume needs both --raw-dims and --raw-type");
  }
  RawSpec r;
  std::istringstream dims(o.rawDims);
  std::string item;
  std::size_t a = 0;
  while (std::getline(dims, item, ',')) {
    if (a == 3) {
      throw InputError("--raw-dims: '" + o.rawDims + "': expected X,Y,Z");
    }
    r.dims[a++] = static_cast<int>(parseInteger(item, "--raw-dims", 1, 1000000000));
  }
  if (a != 3 || o.rawDims.back() == ',') {
    throw InputError("--raw-dims: '" + o.rawDims + "': expected X,Y,Z");
  }
  parseVoxelType(o.rawType, r.type);
  const auto sp = parseList("--raw-spacing", o.rawSpacing, 3, ranges::kRawSpacing.range);
  r.spacing = {sp[0], sp[1], sp[2]};
  r.bigEndian = o.rawBigEndian;
  return r;
}

TransferFunction resolveTransferFunction(const RenderOptions& o, const Volume& volume) {
  if (o.tfPath.empty() && o.command != nullptr && o.command->count("--tf") > 0) {
    throw InputError("--tf: an empty path (leave --tf out for the default ramp)");
  }
  if (o.tfPath.empty()) {
    return TransferFunction::defaultRamp(volume.range[0], volume.range[1]);
  }
  std::vector<std::string> warnings;
  TransferFunction tf = loadAnyTransferFunction(o.tfPath, &warnings, volume.dims);
  for (const auto& w : warnings) {
    std::cerr << "note: " << o.tfPath << ": " << w << "\n";
  }
  return tf;
}

namespace {

/// The crop planes must lie within the volume (checked once its size is known).
void checkCrop(const RenderSettings& s, const Volume& v, const std::string& where) {
  if (!s.crop) {
    return;
  }
  const char* axes = "xyz";
  for (std::size_t a = 0; a < 3; ++a) {
    if ((*s.crop)[2 * a + 1] > v.dims[a]) {
      char text[160];
      std::snprintf(text, sizeof text, "%c1 = %g lies beyond the volume's %d voxels along %c",
                    axes[a], (*s.crop)[2 * a + 1], v.dims[a], axes[a]);
      throw InputError(where + ": " + text);
    }
  }
}

bool given(const RenderOptions& o, const char* flag) {
  return o.command != nullptr && o.command->count(flag) > 0;
}

/// Where the command line leaves shading open, the preset's holds (DESIGN.md §4).
void takePresetShading(const RenderOptions& o, const Shading& preset, Shading& s) {
  if (o.shading.empty()) {
    s.enabled = preset.enabled;
  }
  const std::array<std::pair<double*, double>, 4> terms{{{&s.ambient, preset.ambient},
                                                         {&s.diffuse, preset.diffuse},
                                                         {&s.specular, preset.specular},
                                                         {&s.shininess, preset.shininess}}};
  for (std::size_t i = 0; i < terms.size(); ++i) {
    if (o.shadingTermOpts[i] == nullptr || o.shadingTermOpts[i]->count() == 0) {
      *terms[i].first = terms[i].second;
    }
  }
}

/// The settings a flag sets, copied from the flags' settings into the scene's where it was given.
struct SettingFlag {
  const char* flag;
  void (*apply)(RenderSettings& to, const RenderSettings& from);
};
constexpr std::array<SettingFlag, 19> kSettingFlags{{
    {"--crop", [](RenderSettings& t, const RenderSettings& f) { t.crop = f.crop; }},
    {"--step", [](RenderSettings& t, const RenderSettings& f) { t.step = f.step; }},
    {"--reference-step",
     [](RenderSettings& t, const RenderSettings& f) { t.referenceStep = f.referenceStep; }},
    {"--compositing",
     [](RenderSettings& t, const RenderSettings& f) { t.compositing = f.compositing; }},
    {"--classification",
     [](RenderSettings& t, const RenderSettings& f) { t.classification = f.classification; }},
    {"--early-termination",
     [](RenderSettings& t, const RenderSettings& f) { t.earlyTermination = f.earlyTermination; }},
    {"--ert-threshold",
     [](RenderSettings& t, const RenderSettings& f) { t.ertThreshold = f.ertThreshold; }},
    {"--opacity-correction",
     [](RenderSettings& t, const RenderSettings& f) { t.opacityCorrection = f.opacityCorrection; }},
    {"--associated",
     [](RenderSettings& t, const RenderSettings& f) { t.associated = f.associated; }},
    {"--jitter", [](RenderSettings& t, const RenderSettings& f) { t.jitter = f.jitter; }},
    {"--filtering",
     [](RenderSettings& t, const RenderSettings& f) { t.exactFiltering = f.exactFiltering; }},
    {"--skipping", [](RenderSettings& t,
                      const RenderSettings& f) { t.emptySpaceSkipping = f.emptySpaceSkipping; }},
    {"--background",
     [](RenderSettings& t, const RenderSettings& f) { t.background = f.background; }},
    {"--mode", [](RenderSettings& t, const RenderSettings& f) { t.mode = f.mode; }},
    {"--shading",
     [](RenderSettings& t, const RenderSettings& f) { t.shading.enabled = f.shading.enabled; }},
    {"--ambient",
     [](RenderSettings& t, const RenderSettings& f) { t.shading.ambient = f.shading.ambient; }},
    {"--diffuse",
     [](RenderSettings& t, const RenderSettings& f) { t.shading.diffuse = f.shading.diffuse; }},
    {"--specular",
     [](RenderSettings& t, const RenderSettings& f) { t.shading.specular = f.shading.specular; }},
    {"--shininess",
     [](RenderSettings& t, const RenderSettings& f) { t.shading.shininess = f.shading.shininess; }},
}};

ResolvedRender resolveSceneRender(const RenderOptions& o) {
  const Scene scene = loadScene(o.scenePath);
  ResolvedRender r;
  // Every flag is validated, given or not; only the given ones override the scene.
  const RenderSettings flags = resolveSettings(o);
  const Camera flagCamera = cameraFromOptions(o);
  r.settings = scene.settings;
  for (const auto& f : kSettingFlags) {
    if (given(o, f.flag)) {
      f.apply(r.settings, flags);
    }
  }
  r.camera = scene.camera;
  if (given(o, "--projection")) {
    r.camera.projection = flagCamera.projection;
  }
  if (given(o, "--azimuth") || given(o, "--view")) {
    r.camera.azimuth = flagCamera.azimuth;
  }
  if (given(o, "--elevation") || given(o, "--view")) {
    r.camera.elevation = flagCamera.elevation;
  }
  if (given(o, "--zoom")) {
    r.camera.zoom = flagCamera.zoom;
  }
  if (given(o, "--roll")) {
    r.camera.roll = flagCamera.roll;
  }
  r.width = scene.width;
  r.height = scene.height;
  if (given(o, "--size")) {
    parseSize(o.size, r.width, r.height);
  }
  if (!o.volume.empty()) {
    r.volume = loadVolume(o.volume, resolveRaw(o), nullptr, {o.allowOutsideData});
  } else if (!scene.volume.path.empty()) {
    const auto raw = (o.rawDims.empty() && o.rawType.empty()) ? scene.volume.raw : resolveRaw(o);
    r.volume = loadVolume(resolveSceneVolume(scene.volume.path, o.scenePath), raw, nullptr,
                          {o.allowOutsideData});
  } else {
    throw InputError(o.scenePath + ": volume.path: missing, and no VOLUME on the command line");
  }
  checkCrop(r.settings, r.volume, given(o, "--crop") ? "--crop" : o.scenePath + ": render.crop");
  if (!o.tfPath.empty() || !scene.tf) {
    r.tf = resolveTransferFunction(o, r.volume);
  } else {
    r.tf = *scene.tf;
  }
  return r;
}

}  // namespace

ResolvedRender resolveRender(const RenderOptions& o) {
  if (!o.scenePath.empty()) {
    return resolveSceneRender(o);
  }
  if (o.volume.empty()) {
    throw InputError("VOLUME is required (a file, folder, glob or synthetic:...), or --scene FILE");
  }
  ResolvedRender r;
  parseSize(o.size, r.width, r.height);
  r.settings = resolveSettings(o);
  r.camera = cameraFromOptions(o);
  r.volume = loadVolume(o.volume, resolveRaw(o), nullptr, {o.allowOutsideData});
  checkCrop(r.settings, r.volume, "--crop");
  r.tf = resolveTransferFunction(o, r.volume);
  if (r.tf.shading) {
    takePresetShading(o, *r.tf.shading, r.settings.shading);
  }
  return r;
}

}  // namespace tfs::app
