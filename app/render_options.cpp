// Parsing and validation of the render options into the renderer's models.
#include "app/render_options.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "app/channel_options.h"
#include "app/tf_argument.h"
#include "renderer/core/checked_number.h"
#include "renderer/core/error.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/formats/labels/label_io.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/tf/tf_formats.h"
#include "renderer/render/empty_space.h"
#include "renderer/render/setting_fields.h"

#include <iostream>

namespace tfs::app {

namespace {

/// One option per field of `fields` with a flag: its help, range and default from the table, its
/// text checked by the field's own parser (a bad value is a parse error, exit 2, naming the flag).
template <typename T>
void addFieldOptions(CLI::App& cmd, RenderOptions& o, std::span<const Field<T>> fields) {
  for (const auto& f : fields) {
    if (*f.flag == '\0') {
      continue;
    }
    std::string help = f.help;
    std::string kind = "TEXT";
    switch (f.type) {
      case FieldType::Number:
      case FieldType::Integer:
        help += " " + rangeText(f.range);
        kind = f.type == FieldType::Number ? "NUMBER" : "INTEGER";
        break;
      case FieldType::Numbers:
      case FieldType::Box:
        help += ", each in " + rangeText(f.range);
        kind = f.type == FieldType::Box ? "X0,X1,Y0,Y1,Z0,Z1" : "R,G,B";
        break;
      case FieldType::Switch:
      case FieldType::Choice:
        kind.clear();
        for (const auto& n : f.names) {
          kind += (kind.empty() ? "{" : ",") + n;
        }
        kind += "}";
        break;
      case FieldType::Light:
        kind = "camera:AZ,EL|world:X,Y,Z";
        break;
    }
    if (f.type == FieldType::Numbers && f.count == 2) {
      kind = "A,B";
    }
    const FieldInfo& info = f;
    cmd.add_option(f.flag, o.fieldTexts[f.flag], help)
        ->check(checkedValidator([&info](const std::string& in) { parseFieldText(info, in); }, ""))
        ->type_name(kind)
        ->default_str(fieldText(f, f.get(T{})));
  }
}

/// The fields whose flags were given, from their text, over `out`.
template <typename T>
void applyGiven(const RenderOptions& o, std::span<const Field<T>> fields, T& out) {
  for (const auto& f : fields) {
    if (*f.flag != '\0' && o.given(f.flag)) {
      f.set(out, parseFieldText(f, o.fieldTexts.at(f.flag)));
    }
  }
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
          // CLI11 puts the option's name in front; the parser's message names it too.
          std::string message = e.what();
          if (const auto colon = message.find(": "); message.starts_with("--") &&
                                                     colon != std::string::npos &&
                                                     message.find(' ') > colon) {
            message.erase(0, colon + 2);
          }
          return message;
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

void addVolumeReadOptions(CLI::App& cmd, RenderOptions& o) {
  cmd.add_option("--raw-dims", o.rawDims, "Raw volume dimensions X,Y,Z");
  cmd.add_option("--raw-type", o.rawType, "Raw voxel type")
      ->check(CLI::IsMember({"uint8", "int16", "uint16", "float32"}));
  cmd.add_option("--raw-spacing", o.rawSpacing, "Raw voxel spacing x,y,z")->capture_default_str();
  cmd.add_flag("--raw-big-endian", o.rawBigEndian, "Raw data is big-endian");
  cmd.add_option("--spacing", o.spacing,
                 "Voxel spacing X,Y,Z in mm over the file's own, for volumes that say none "
                 "(image stacks, NumPy, raw) or say it wrong; the info line notes it");
  cmd.add_flag("--allow-outside-data", o.allowOutsideData,
               "Let a header (detached NRRD, MetaImage, InVesalius) read a data file outside its "
               "own folder (refused by default)");
  addNumber(cmd, "--time", o.time, ranges::kTime,
            "Time step of a series (4D NRRD or NIfTI, a folder or glob of volumes, an OME-Zarr "
            "time axis), from 0; a fraction lies between two steps (docs/contract.md §13)");
  cmd.add_option("--time-interpolation", o.timeInterpolation,
                 "Between two steps: nearest (the nearer step, default) or linear (the two "
                 "blended voxel by voxel before classification)")
      ->check(CLI::IsMember({"nearest", "linear"}));
}

TimeChoice resolveTime(const RenderOptions& o, const SceneVolume* scene,
                       const std::string& sceneFile) {
  TimeChoice c;
  if (scene != nullptr) {
    c.time = scene->time.value_or(0.0);
    c.mode = scene->timeInterpolation.value_or(TimeInterpolation::Nearest);
    c.where = sceneFile + ": volume.time";
  }
  if (o.given("--time")) {
    c.time = o.time;
    c.where = "--time";
  }
  if (!o.timeInterpolation.empty()) {
    c.mode = *parseTimeInterpolation(o.timeInterpolation);
  }
  return c;
}

Volume loadVolumeAtTime(const std::string& spec, const std::optional<RawSpec>& raw,
                        const LoadOptions& options, const TimeChoice& time) {
  return loadVolumeAt(spec, raw, options, time.time, time.mode, time.where);
}

void addLabelOptions(CLI::App& cmd, RenderOptions& o) {
  cmd.add_option("--labels", o.labelsPath,
                 "Label map: an integer volume on VOLUME's grid (any format VOLUME may be); each "
                 "label gets its own colour and opacity factor (docs/contract.md §9)");
  cmd.add_option(
      "--label-table", o.labelTablePath,
      "Label table: 3D Slicer's colour table (.ctbl/.txt: id name R G B A) or ITK-SNAP's "
      "label description file (default: a distinct colour per label)");
  cmd.add_option("--label-mode", o.labelMode,
                 "mask: the TF's opacity times the label's factor, in the label's colour; off: "
                 "the TF alone (default mask)")
      ->check(CLI::IsMember({"mask", "off"}));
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
      "Transfer function: a preset's name or file stem (tfstudio presets lists them), or a file: "
      "tfstudio preset, ParaView JSON, Slicer .vp/presets.xml, Inviwo .itf, Voreen .tfi, "
      "ImageVis3D .1dt/.2dt; FILE#NAME picks one map of many");
  addTfRangeOption(cmd, o);
  cmd.add_option("--size", o.size, "Image size WxH")->capture_default_str();
  addFieldOptions(cmd, o, renderFields());
  addFieldOptions(cmd, o, cameraFields());
  std::vector<std::string> views;
  views.reserve(kNamedViews.size());
  for (const auto& v : kNamedViews) {
    views.emplace_back(v.name);
  }
  cmd.add_option("--view", o.view, "A named view (overrides --azimuth/--elevation)")
      ->check(CLI::IsMember(views));
  addInteger(cmd, "--max-brick", o.maxBrick, 1, 65536,
             "Split the volume into bricks of at most N voxels per edge (the image does not "
             "change; default: only when it exceeds what one GL texture holds)");
  addVolumeReadOptions(cmd, o);
  addLabelOptions(cmd, o);
  addChannelOptions(cmd, o);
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
  applyGiven(o, renderFields(), s);
  return s;
}

Camera cameraFromOptions(const RenderOptions& o) {
  Camera c;
  applyGiven(o, cameraFields(), c);
  for (const auto& v : kNamedViews) {
    if (o.view == v.name) {
      // --roll still turns the named view's picture; pan stays as given.
      const double roll = c.roll;
      const glm::dvec2 pan = c.pan;
      lookFrom(c, v);
      c.roll = std::remainder(v.roll + roll, 360.0);
      c.pan = pan;
    }
  }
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
  const auto sp = parseNumberList(o.rawSpacing, "--raw-spacing", 3, ranges::kRawSpacing.range);
  r.spacing = {sp[0], sp[1], sp[2]};
  r.bigEndian = o.rawBigEndian;
  return r;
}

void addTfRangeOption(CLI::App& cmd, RenderOptions& o) {
  cmd.add_option("--tf-range", o.tfRange,
                 "A ParaView map's points: data (stretched over the volume's values, ParaView's "
                 "default) or preset (at the values its file gives, ParaView's \"use preset "
                 "range\")")
      ->check(CLI::IsMember({"data", "preset"}))
      ->capture_default_str();
}

glm::dvec3 parseSpacing(const std::string& text, const std::string& flag) {
  const auto s = parseNumberList(text, flag, 3, ranges::kRawSpacing.range);
  return {s[0], s[1], s[2]};
}

LoadOptions resolveLoadOptions(const RenderOptions& o,
                               const std::optional<glm::dvec3>& sceneSpacing) {
  LoadOptions l;
  l.allowDataOutsideHeaderFolder = o.allowOutsideData;
  l.spacing = o.spacing.empty() ? sceneSpacing : parseSpacing(o.spacing, "--spacing");
  return l;
}

TransferFunction resolveTransferFunction(const RenderOptions& o, const Volume& volume) {
  if (o.tfPath.empty() && o.command != nullptr && o.command->count("--tf") > 0) {
    throw InputError("--tf: an empty path (leave --tf out for the default ramp)");
  }
  if (o.tfPath.empty()) {
    return TransferFunction::defaultRamp(volume.range[0], volume.range[1]);
  }
  std::vector<std::string> warnings;
  const double gradientMax =
      needsVolumeGradientMax(o.tfPath) ? computeBlockRanges(volume).gradientMax : 0.0;
  TransferFunction tf = loadTfArgument(o.tfPath, &warnings, volume.dims, gradientMax);
  for (const auto& w : warnings) {
    std::cerr << "note: " << o.tfPath << ": " << w << "\n";
  }
  if (o.tfRange == "preset" && !usePresetRange(tf)) {
    std::cerr << "note: --tf-range preset: " << o.tfPath
              << " is not a ParaView map stretched to the data; its points stay as they are\n";
  }
  return tf;
}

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

namespace {

/// Where the command line leaves shading open, the preset's holds (docs/contract.md §4).
void takePresetShading(const RenderOptions& o, const Shading& preset, Shading& s) {
  RenderSettings given;
  given.shading = s;
  RenderSettings fromPreset;
  fromPreset.shading = preset;
  for (const auto& f : renderFields()) {
    if (std::string_view(f.name).starts_with("render.shading.") && !o.given(f.flag)) {
      f.set(given, f.get(fromPreset));
    }
  }
  s = given.shading;
}

ResolvedRender resolveSceneRender(const RenderOptions& o) {
  const Scene scene = loadScene(o.scenePath);
  ResolvedRender r;
  r.settings = scene.settings;
  r.camera = scene.camera;
  r.width = scene.width;
  r.height = scene.height;
  applyGivenFlags(o, r.settings, r.camera, r.width, r.height);
  const TimeChoice time = resolveTime(o, &scene.volume, o.scenePath);
  r.time = time;
  if (!o.volume.empty()) {
    r.volume = loadVolumeAtTime(o.volume, resolveRaw(o), resolveLoadOptions(o), time);
  } else if (!scene.volume.path.empty()) {
    const auto raw = (o.rawDims.empty() && o.rawType.empty()) ? scene.volume.raw : resolveRaw(o);
    r.volume = loadVolumeAtTime(resolveSceneVolume(scene.volume.path, o.scenePath), raw,
                                resolveLoadOptions(o, scene.volume.spacing), time);
  } else {
    throw InputError(o.scenePath + ": volume.path: missing, and no VOLUME on the command line");
  }
  checkCrop(r.settings, r.volume, o.given("--crop") ? "--crop" : o.scenePath + ": render.crop");
  if (!o.tfPath.empty() || !scene.tf) {
    r.tf = resolveTransferFunction(o, r.volume);
  } else {
    r.tf = *scene.tf;
  }
  resolveLabels(o, scene.volume.labels, o.scenePath, r);
  r.sceneChannels = scene.volume.channels;
  return r;
}

}  // namespace

void applyGivenFlags(const RenderOptions& o, RenderSettings& settings, Camera& camera, int& width,
                     int& height) {
  // Only the flags given override (each was checked when it was parsed).
  const Camera flagCamera = cameraFromOptions(o);
  applyGiven(o, renderFields(), settings);
  applyGiven(o, cameraFields(), camera);
  if (o.given("--view")) {
    camera.azimuth = flagCamera.azimuth;
    camera.elevation = flagCamera.elevation;
  }
  if (o.given("--size")) {
    parseSize(o.size, width, height);
  }
}

std::optional<SceneLabels> labelsWithFlags(const RenderOptions& o, std::optional<SceneLabels> l) {
  if (!o.labelsPath.empty()) {
    l = SceneLabels{};
    l->path = o.labelsPath;
  }
  if (!l) {
    return l;
  }
  if (!o.labelTablePath.empty()) {
    l->tablePath = o.labelTablePath;
    l->table.reset();
  }
  if (!o.labelMode.empty()) {
    l->mode = *parseLabelMode(o.labelMode);
  }
  return l;
}

void resolveLabels(const RenderOptions& o, const std::optional<SceneLabels>& scene,
                   const std::string& scenePath, ResolvedRender& r) {
  std::optional<SceneLabels> l = scene;
  if (o.labelsPath.empty()) {
    resolveSceneLabels(l, scenePath);
  }
  l = labelsWithFlags(o, std::move(l));
  if (!l) {
    if (!o.labelTablePath.empty() || !o.labelMode.empty()) {
      throw InputError(std::string(o.labelTablePath.empty() ? "--label-mode" : "--label-table") +
                       ": needs a label map (--labels FILE)");
    }
    return;
  }
  r.labels = loadLabelMap(l->path, r.volume);
  LabelTable table;
  if (l->table) {
    table = *l->table;
  } else if (!l->tablePath.empty()) {
    table = loadLabelTable(l->tablePath);
  }
  r.labelTable = completeLabelTable(table, *r.labels);
  r.labelMode = l->mode;
  r.labelsScene = l;
}

ResolvedRender resolveRender(const RenderOptions& o) {
  if (!o.scenePath.empty()) {
    ResolvedRender r = resolveSceneRender(o);
    resolveChannels(o, r);
    return r;
  }
  if (o.volume.empty()) {
    throw InputError("VOLUME is required (a file, folder, glob or synthetic:...), or --scene FILE");
  }
  ResolvedRender r;
  parseSize(o.size, r.width, r.height);
  r.settings = resolveSettings(o);
  r.camera = cameraFromOptions(o);
  r.time = resolveTime(o);
  r.volume = loadVolumeAtTime(o.volume, resolveRaw(o), resolveLoadOptions(o), r.time);
  checkCrop(r.settings, r.volume, "--crop");
  r.tf = resolveTransferFunction(o, r.volume);
  if (r.tf.shading) {
    takePresetShading(o, *r.tf.shading, r.settings.shading);
  }
  resolveLabels(o, std::nullopt, "", r);
  resolveChannels(o, r);
  return r;
}

}  // namespace tfs::app
