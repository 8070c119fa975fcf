// Scene JSON load/save (DESIGN.md §5). Strict where a value is given (a bad one is an error naming
// the file and the JSON path), lenient where it is missing (the CLI's default), and faithful to
// what it does not know (unknown keys are written back).
#include "renderer/formats/scene/scene_io.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "renderer/core/error.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/tf/preset_io.h"

namespace tfs {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string describe(const json& j) {
  std::string text = j.dump();
  return text.size() > 40 ? text.substr(0, 37) + "..." : text;
}

/// Reads typed values, failing with "FILE: PATH: expected ..., got ...".
struct Reader {
  const std::string& file;

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(file + ": " + path + ": " + what);
  }
  const json* find(const json& obj, const char* key) const {
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }
  const json* object(const json& parent, const char* key, const std::string& path) const {
    const json* j = find(parent, key);
    if (j != nullptr && !j->is_object()) {
      fail(path, "expected an object, got " + describe(*j));
    }
    return j;
  }
  /// A number checked against its setting's range (setting_ranges.h): the CLI's rule too.
  void number(const json& obj, const char* key, const std::string& at, double& out,
              const SettingRange& range) const {
    const json* j = find(obj, key);
    if (j == nullptr) {
      return;
    }
    const std::string path = at + "." + key;
    if (!j->is_number()) {
      fail(path, "expected a number, got " + describe(*j));
    }
    const double v = j->get<double>();
    if (!range.range.contains(v)) {
      fail(path, "expected a number in " + rangeText(range.range) + ", got " + describe(*j));
    }
    out = v;
  }
  void boolean(const json& obj, const char* key, const std::string& at, bool& out) const {
    const json* j = find(obj, key);
    if (j == nullptr) {
      return;
    }
    if (!j->is_boolean()) {
      fail(at + "." + key, "expected true or false, got " + describe(*j));
    }
    out = j->get<bool>();
  }
  template <typename E, std::size_t N>
  void name(const json& obj, const char* key, const std::string& at,
            const std::array<EnumName<E>, N>& table, E& out) const {
    const json* j = find(obj, key);
    if (j == nullptr) {
      return;
    }
    std::string choices;
    for (const auto& e : table) {
      choices += std::string(choices.empty() ? "" : " or ") + "\"" + e.name + "\"";
    }
    const auto v = j->is_string() ? valueOf(table, j->get<std::string>()) : std::nullopt;
    if (!v) {
      fail(at + "." + key, "expected " + choices + ", got " + describe(*j));
    }
    out = *v;
  }
  std::vector<double> numbers(const json& j, const std::string& path, std::size_t count,
                              const NumberRange& range = {-1e300, 1e300}) const {
    if (!j.is_array() || j.size() != count) {
      fail(path, "expected an array of " + std::to_string(count) + " numbers, got " + describe(j));
    }
    std::vector<double> out;
    out.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
      if (!j[i].is_number() || !range.contains(j[i].get<double>())) {
        fail(path + "[" + std::to_string(i) + "]",
             "expected a number in " + rangeText(range) + ", got " + describe(j[i]));
      }
      out.push_back(j[i].get<double>());
    }
    return out;
  }
  int integer(const json& obj, const char* key, const std::string& at, int lo, int hi,
              int fallback) const {
    const json* j = find(obj, key);
    if (j == nullptr) {
      return fallback;
    }
    if (!j->is_number_integer() || j->get<long long>() < lo || j->get<long long>() > hi) {
      fail(at + "." + key, "expected an integer in [" + std::to_string(lo) + ", " +
                               std::to_string(hi) + "], got " + describe(*j));
    }
    return static_cast<int>(j->get<long long>());
  }
};

void readShading(const Reader& r, const json& sh, Shading& s) {
  const std::string at = "render.shading";
  r.boolean(sh, "enabled", at, s.enabled);
  r.number(sh, "ambient", at, s.ambient, ranges::kAmbient);
  r.number(sh, "diffuse", at, s.diffuse, ranges::kDiffuse);
  r.number(sh, "specular", at, s.specular, ranges::kSpecular);
  r.number(sh, "shininess", at, s.shininess, ranges::kShininess);
}

void readRender(const Reader& r, const json& doc, Scene& scene) {
  RenderSettings& s = scene.settings;
  // Without render.shading the TF's shading holds, as on the command line.
  if (scene.tf && scene.tf->shading) {
    s.shading = *scene.tf->shading;
  }
  const json* render = r.object(doc, "render", "render");
  if (render == nullptr) {
    return;
  }
  const std::string at = "render";
  r.name(*render, "mode", at, kRenderModeNames, s.mode);
  r.number(*render, "step", at, s.step, ranges::kStep);
  if (const json* ref = r.find(*render, "referenceStep"); ref != nullptr && !ref->is_null()) {
    double v = 1.0;
    r.number(*render, "referenceStep", at, v, ranges::kReferenceStep);
    s.referenceStep = v;
  }
  r.name(*render, "compositing", at, kCompositingNames, s.compositing);
  r.name(*render, "classification", at, kClassificationNames, s.classification);
  r.boolean(*render, "earlyTermination", at, s.earlyTermination);
  r.number(*render, "ertThreshold", at, s.ertThreshold, ranges::kErtThreshold);
  r.boolean(*render, "opacityCorrection", at, s.opacityCorrection);
  r.boolean(*render, "associated", at, s.associated);
  r.boolean(*render, "jitter", at, s.jitter);
  r.boolean(*render, "exactFiltering", at, s.exactFiltering);
  r.boolean(*render, "emptySpaceSkipping", at, s.emptySpaceSkipping);
  if (const json* bg = r.find(*render, "background"); bg != nullptr) {
    const auto v = r.numbers(*bg, "render.background", 3, ranges::kBackground.range);
    s.background = {v[0], v[1], v[2]};
  }
  if (const json* sh = r.object(*render, "shading", "render.shading"); sh != nullptr) {
    readShading(r, *sh, s.shading);
  }
  if (const json* crop = r.find(*render, "crop"); crop != nullptr && !crop->is_null()) {
    const auto v = r.numbers(*crop, "render.crop", 6, ranges::kCrop.range);
    for (std::size_t a = 0; a < 3; ++a) {
      if (!(v[2 * a + 1] > v[2 * a])) {
        r.fail("render.crop",
               "expected [x0, x1, y0, y1, z0, z1] in voxels with 0 <= low < high, got " +
                   describe(*crop));
      }
    }
    s.crop = std::array<double, 6>{v[0], v[1], v[2], v[3], v[4], v[5]};
  }
}

void readCamera(const Reader& r, const json& doc, Camera& c) {
  const json* cam = r.object(doc, "camera", "camera");
  if (cam == nullptr) {
    return;
  }
  const std::string at = "camera";
  r.name(*cam, "projection", at, kProjectionNames, c.projection);
  r.number(*cam, "azimuth", at, c.azimuth, ranges::kAzimuth);
  r.number(*cam, "elevation", at, c.elevation, ranges::kElevation);
  r.number(*cam, "zoom", at, c.zoom, ranges::kZoom);
  r.number(*cam, "roll", at, c.roll, ranges::kRoll);
  if (const json* pan = r.find(*cam, "pan"); pan != nullptr) {
    const auto v = r.numbers(*pan, "camera.pan", 2, ranges::kPan.range);
    c.pan = {v[0], v[1]};
  }
}

void readVolume(const Reader& r, const json& doc, SceneVolume& v) {
  const json* vol = r.object(doc, "volume", "volume");
  if (vol == nullptr) {
    return;  // the command line names it
  }
  const json* path = r.find(*vol, "path");
  if (path == nullptr || !path->is_string() || path->get<std::string>().empty()) {
    r.fail("volume.path", path == nullptr ? "missing (a file, folder or synthetic:...)"
                                          : "expected a non-empty string, got " + describe(*path));
  }
  v.path = detail::fromJsonSafe(path->get<std::string>());
  const json* raw = r.object(*vol, "raw", "volume.raw");
  if (raw == nullptr) {
    return;
  }
  RawSpec spec;
  const json* dims = r.find(*raw, "dims");
  if (dims == nullptr) {
    r.fail("volume.raw.dims", "missing (the raw volume's [X, Y, Z])");
  }
  const auto d = r.numbers(*dims, "volume.raw.dims", 3);
  for (std::size_t a = 0; a < 3; ++a) {
    if (d[a] < 1 || d[a] > 1e9 || d[a] != std::floor(d[a])) {
      r.fail("volume.raw.dims[" + std::to_string(a) + "]", "expected a positive integer");
    }
    spec.dims[a] = static_cast<int>(d[a]);
  }
  const json* type = r.find(*raw, "type");
  if (type == nullptr || !type->is_string() ||
      !parseVoxelType(type->get<std::string>(), spec.type)) {
    r.fail("volume.raw.type", "expected \"uint8\", \"int16\", \"uint16\" or \"float32\", got " +
                                  (type == nullptr ? std::string("nothing") : describe(*type)));
  }
  if (const json* sp = r.find(*raw, "spacing"); sp != nullptr) {
    const auto s = r.numbers(*sp, "volume.raw.spacing", 3, ranges::kRawSpacing.range);
    spec.spacing = {s[0], s[1], s[2]};
  }
  r.boolean(*raw, "bigEndian", "volume.raw", spec.bigEndian);
  v.raw = spec;
}

json vec3(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

}  // namespace

RenderSettings renderSettingsFromJson(const json& render, const std::string& file,
                                      const RenderSettings& base) {
  Scene scene;
  scene.settings = base;
  readRender(Reader{file}, json{{"render", render}}, scene);
  return scene.settings;
}

Camera cameraFromJson(const json& camera, const std::string& file, const Camera& base) {
  Camera c = base;
  readCamera(Reader{file}, json{{"camera", camera}}, c);
  return c;
}

Scene sceneFromJson(const json& doc, const std::string& file) {
  const Reader r{file};
  if (!doc.is_object()) {
    r.fail("(document)", "expected a JSON object, got " + describe(doc));
  }
  const json* format = r.find(doc, "format");
  if (format == nullptr || !format->is_string() || *format != kSceneFormat) {
    r.fail("format", std::string("expected \"") + kSceneFormat + "\", got " +
                         (format == nullptr ? std::string("nothing") : describe(*format)));
  }
  const json* version = r.find(doc, "version");
  if (version == nullptr || !version->is_number_integer() ||
      version->get<long long>() != kSceneVersion) {
    r.fail("version", "expected " + std::to_string(kSceneVersion) +
                          " (this TF Studio reads version " + std::to_string(kSceneVersion) +
                          "), got " +
                          (version == nullptr ? std::string("nothing") : describe(*version)));
  }
  Scene scene;
  scene.document = doc;
  readVolume(r, doc, scene.volume);
  if (const json* tf = r.object(doc, "transferFunction", "transferFunction"); tf != nullptr) {
    // An embedded preset may leave out the file header the preset format starts with.
    json preset = *tf;
    preset.emplace("format", kPresetFormat);
    preset.emplace("version", kPresetVersion);
    scene.tf = presetFromJson(preset, file, "transferFunction");
  }
  readRender(r, doc, scene);
  readCamera(r, doc, scene.camera);
  if (const json* image = r.object(doc, "image", "image"); image != nullptr) {
    scene.width = r.integer(*image, "width", "image", 1, 16384, scene.width);
    scene.height = r.integer(*image, "height", "image", 1, 16384, scene.height);
  }
  return scene;
}

json renderSettingsToJson(const RenderSettings& s) {
  json render = {{"mode", nameOf(kRenderModeNames, s.mode)},
                 {"step", s.step},
                 {"compositing", nameOf(kCompositingNames, s.compositing)},
                 {"classification", nameOf(kClassificationNames, s.classification)},
                 {"earlyTermination", s.earlyTermination},
                 {"ertThreshold", s.ertThreshold},
                 {"opacityCorrection", s.opacityCorrection},
                 {"associated", s.associated},
                 {"jitter", s.jitter},
                 {"exactFiltering", s.exactFiltering},
                 {"emptySpaceSkipping", s.emptySpaceSkipping},
                 {"shading",
                  {{"enabled", s.shading.enabled},
                   {"ambient", s.shading.ambient},
                   {"diffuse", s.shading.diffuse},
                   {"specular", s.shading.specular},
                   {"shininess", s.shading.shininess}}},
                 {"background", vec3(s.background)}};
  if (s.referenceStep) {
    render["referenceStep"] = *s.referenceStep;
  }
  if (s.crop) {
    render["crop"] = *s.crop;
  }
  return render;
}

json cameraToJson(const Camera& c) {
  return {{"projection", nameOf(kProjectionNames, c.projection)},
          {"azimuth", c.azimuth},
          {"elevation", c.elevation},
          {"zoom", c.zoom},
          {"roll", c.roll},
          {"pan", json::array({c.pan.x, c.pan.y})}};
}

json sceneToJson(const Scene& scene) {
  json doc = scene.document.is_object() ? scene.document : json::object();
  doc["format"] = kSceneFormat;
  doc["version"] = kSceneVersion;
  json& vol = doc["volume"];
  if (!vol.is_object()) {
    vol = json::object();
  }
  vol["path"] = detail::jsonSafe(scene.volume.path);
  if (scene.volume.raw) {
    const RawSpec& r = *scene.volume.raw;
    vol["raw"] = {{"dims", json::array({r.dims[0], r.dims[1], r.dims[2]})},
                  {"type", voxelTypeName(r.type)},
                  {"spacing", vec3(r.spacing)},
                  {"bigEndian", r.bigEndian}};
  } else {
    vol.erase("raw");
  }
  if (scene.tf) {
    doc["transferFunction"] = presetToJson(*scene.tf);
  }
  json render =
      doc.contains("render") && doc["render"].is_object() ? doc["render"] : json::object();
  const json known = renderSettingsToJson(scene.settings);
  for (auto it = known.begin(); it != known.end(); ++it) {
    render[it.key()] = it.value();
  }
  if (!scene.settings.referenceStep) {
    render.erase("referenceStep");
  }
  if (!scene.settings.crop) {
    render.erase("crop");
  }
  doc["render"] = render;
  json camera =
      doc.contains("camera") && doc["camera"].is_object() ? doc["camera"] : json::object();
  const json knownCamera = cameraToJson(scene.camera);
  for (auto it = knownCamera.begin(); it != knownCamera.end(); ++it) {
    camera[it.key()] = it.value();
  }
  doc["camera"] = camera;
  json& image = doc["image"];
  if (!image.is_object()) {
    image = json::object();
  }
  image["width"] = scene.width;
  image["height"] = scene.height;
  return doc;
}

Scene loadScene(const std::string& path) {
  return sceneFromJson(loadJsonFile(path, "scene"), path);
}

void saveScene(const Scene& scene, const std::string& path) {
  writeFileAtomically(path, sceneToJson(scene).dump(2) + "\n");
}

std::string resolveSceneVolume(const std::string& volumePath, const std::string& sceneFile) {
  if (volumePath.rfind("synthetic:", 0) == 0 || fs::path(volumePath).is_absolute()) {
    return volumePath;
  }
  const fs::path beside = fs::path(sceneFile).parent_path() / volumePath;
  std::error_code ec;
  if (fs::exists(beside, ec)) {
    return beside.string();
  }
  if (const char* samples = std::getenv("TFS_SAMPLES_DIR"); samples != nullptr && *samples) {
    const fs::path there = fs::path(samples) / volumePath;
    if (fs::exists(there, ec)) {
      return there.string();
    }
  }
  return beside.string();  // the loader's error then names where it looked first
}

std::string sceneRelativeVolume(const std::string& volumePath, const std::string& sceneFile) {
  if (volumePath.rfind("synthetic:", 0) == 0 || volumePath.empty()) {
    return volumePath;
  }
  std::error_code ec;
  const fs::path volume = fs::absolute(volumePath, ec).lexically_normal();
  const fs::path folder = fs::absolute(sceneFile, ec).parent_path().lexically_normal();
  const fs::path rel = volume.lexically_relative(folder);
  if (!rel.empty() && *rel.begin() != "..") {
    return rel.string();
  }
  return volume.string();
}

}  // namespace tfs
