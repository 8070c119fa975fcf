// Scene JSON load/save (docs/contract.md §5). Strict where a value is given (a bad one is an error
// naming the file and the JSON path), lenient where it is missing (the CLI's default), and faithful
// to what it does not know (unknown keys are written back).
#include "renderer/formats/scene/scene_io.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <type_traits>
#include <variant>

#include "renderer/core/error.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/labels/label_io.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/render/setting_fields.h"

namespace tfs {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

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
      fail(path, "expected an object, got " + describeJson(*j));
    }
    return j;
  }
  void boolean(const json& obj, const char* key, const std::string& at, bool& out) const {
    const json* j = find(obj, key);
    if (j == nullptr) {
      return;
    }
    if (!j->is_boolean()) {
      fail(at + "." + key, "expected true or false, got " + describeJson(*j));
    }
    out = j->get<bool>();
  }
  std::vector<double> numbers(const json& j, const std::string& path, std::size_t count,
                              const NumberRange& range = {-1e300, 1e300}) const {
    if (!j.is_array() || j.size() != count) {
      fail(path,
           "expected an array of " + std::to_string(count) + " numbers, got " + describeJson(j));
    }
    std::vector<double> out;
    out.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
      if (!j[i].is_number() || !range.contains(j[i].get<double>())) {
        fail(path + "[" + std::to_string(i) + "]",
             "expected a number in " + rangeText(range) + ", got " + describeJson(j[i]));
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
                               std::to_string(hi) + "], got " + describeJson(*j));
    }
    return static_cast<int>(j->get<long long>());
  }
};

/// A field's JSON value as the field table carries it, or a failure naming the JSON path.
FieldValue jsonValue(const Reader& r, const FieldInfo& f, const json& j, const std::string& path) {
  if (j.is_null() && f.optional) {
    return {};
  }
  switch (f.type) {
    case FieldType::Number:
      if (!j.is_number()) {
        r.fail(path, "expected a number, got " + describeJson(j));
      }
      return j.get<double>();
    case FieldType::Integer:
      if (!j.is_number_integer()) {
        r.fail(path, "expected an integer in " + rangeText(f.range) + ", got " + describeJson(j));
      }
      return j.get<long long>();
    case FieldType::Switch:
      if (!j.is_boolean()) {
        r.fail(path, "expected true or false, got " + describeJson(j));
      }
      return j.get<bool>();
    case FieldType::Choice:
    case FieldType::Light:
      return j.is_string() ? FieldValue{j.get<std::string>()} : FieldValue{};
    case FieldType::Numbers:
    case FieldType::Box:
      return r.numbers(j, path, f.count, f.range);
  }
  return {};
}

/// Reads each field of `fields` that `obj` holds (keys relative to the object, "shading.ambient"
/// inside "render"). Strict: a bad value fails naming FILE and the JSON path. Lenient (remembered
/// settings): a bad value keeps what `out` had and the other fields are still read.
template <typename T>
void readFields(const Reader& r, const json& obj, const std::string& at,
                std::span<const Field<T>> fields, T& out, bool lenient) {
  for (const auto& f : fields) {
    try {
      // "shading.ambient": through the "shading" object, which must be one.
      const std::string key = f.key();
      const json* j = &obj;
      std::string path = at;
      std::size_t from = 0;
      for (auto dot = key.find('.'); j != nullptr && dot != std::string::npos;
           dot = key.find('.', from)) {
        path += "." + key.substr(from, dot - from);
        j = r.object(*j, key.substr(from, dot - from).c_str(), path);
        from = dot + 1;
      }
      j = j == nullptr ? nullptr : r.find(*j, key.substr(from).c_str());
      if (j == nullptr) {
        continue;
      }
      path += "." + key.substr(from);
      const FieldValue v = jsonValue(r, f, *j, path);
      if (auto problem = fieldProblem(f, v)) {
        r.fail(path, *problem + ", got " + describeJson(*j));
      }
      f.set(out, v);
    } catch (const InputError&) {
      if (!lenient) {
        throw;
      }
    }
  }
}

/// Writes each field into `obj` (kept: the keys it does not know), removing unset ones.
template <typename T>
void writeFields(const T& s, std::span<const Field<T>> fields, json& obj) {
  for (const auto& f : fields) {
    const std::string key = f.key();
    json* parent = &obj;
    std::size_t from = 0;
    for (auto dot = key.find('.'); dot != std::string::npos; dot = key.find('.', from)) {
      json& child = (*parent)[key.substr(from, dot - from)];
      if (!child.is_object()) {
        child = json::object();
      }
      parent = &child;
      from = dot + 1;
    }
    const std::string leaf = key.substr(from);
    const FieldValue v = f.get(s);
    std::visit(
        [&](const auto& x) {
          if constexpr (std::is_same_v<std::decay_t<decltype(x)>, std::monostate>) {
            parent->erase(leaf);
          } else {
            (*parent)[leaf] = x;
          }
        },
        v);
  }
}

void readRender(const Reader& r, const json& doc, Scene& scene, bool lenient = false) {
  RenderSettings& s = scene.settings;
  // Without render.shading the TF's shading holds, as on the command line.
  if (scene.tf && scene.tf->shading) {
    s.shading = *scene.tf->shading;
  }
  if (const json* render = r.object(doc, "render", "render"); render != nullptr) {
    readFields(r, *render, "render", renderFields(), s, lenient);
  }
}

void readCamera(const Reader& r, const json& doc, Camera& c, bool lenient = false) {
  if (const json* cam = r.object(doc, "camera", "camera"); cam != nullptr) {
    readFields(r, *cam, "camera", cameraFields(), c, lenient);
  }
}

void readLabels(const Reader& r, const json& vol, SceneVolume& v) {
  const json* labels = r.object(vol, "labels", "volume.labels");
  if (labels == nullptr) {
    return;
  }
  SceneLabels l;
  const json* path = r.find(*labels, "path");
  if (path == nullptr || !path->is_string() || path->get<std::string>().empty()) {
    r.fail("volume.labels.path", path == nullptr
                                     ? "missing (the label map's file)"
                                     : "expected a non-empty string, got " + describeJson(*path));
  }
  l.path = detail::fromJsonSafe(path->get<std::string>());
  if (const json* table = r.find(*labels, "table"); table != nullptr) {
    if (table->is_string() && !table->get<std::string>().empty()) {
      l.tablePath = detail::fromJsonSafe(table->get<std::string>());
    } else if (table->is_object()) {
      l.table = labelTableFromJson(*table, r.file + ": volume.labels.table");
    } else {
      r.fail("volume.labels.table",
             "expected a label table's path or an object {\"labels\": [...]}, got " +
                 describeJson(*table));
    }
  }
  if (const json* mode = r.find(*labels, "mode"); mode != nullptr) {
    const auto m = mode->is_string() ? parseLabelMode(mode->get<std::string>()) : std::nullopt;
    if (!m) {
      r.fail("volume.labels.mode", "expected \"mask\" or \"off\", got " + describeJson(*mode));
    }
    l.mode = *m;
  }
  v.labels = l;
}

/// A preset embedded in a scene, which may leave out the file header the preset format starts with.
TransferFunction embeddedPreset(const json& tf, const std::string& file, const std::string& where) {
  json preset = tf;
  preset.emplace("format", kPresetFormat);
  preset.emplace("version", preset.contains("gradientOpacity") || preset.contains("widgets")
                                ? kPresetVersionGradient
                                : kPresetVersion);
  return presetFromJson(preset, file, where);
}

void readChannels(const Reader& r, const json& vol, SceneVolume& v) {
  const json* list = r.find(vol, "channels");
  if (list == nullptr) {
    return;
  }
  if (!list->is_array() || list->empty() || list->size() > static_cast<std::size_t>(kMaxChannels)) {
    r.fail("volume.channels", "expected a list of 1 to " + std::to_string(kMaxChannels) +
                                  " channels, got " + describeJson(*list));
  }
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string where = "volume.channels[" + std::to_string(i) + "]";
    const json& c = (*list)[i];
    if (!c.is_object()) {
      r.fail(where, "expected an object {\"source\": K, ...}, got " + describeJson(c));
    }
    SceneChannel ch;
    const json* source = r.find(c, "source");
    if (source != nullptr && source->is_string()) {
      ch.path = detail::fromJsonSafe(source->get<std::string>());
      if (ch.path.empty()) {
        r.fail(where + ".source", "expected a channel number or a volume's path, got \"\"");
      }
    } else {
      ch.source = r.integer(c, "source", where, 0, kMaxChannels - 1, 0);
    }
    if (const json* tf = r.object(c, "transferFunction", where + ".transferFunction");
        tf != nullptr) {
      ch.tf = embeddedPreset(*tf, r.file, where + ".transferFunction");
    }
    r.boolean(c, "visible", where, ch.visible);
    if (const json* name = r.find(c, "name"); name != nullptr) {
      if (!name->is_string()) {
        r.fail(where + ".name", "expected a string, got " + describeJson(*name));
      }
      ch.name = detail::fromJsonSafe(name->get<std::string>());
    }
    v.channels.push_back(std::move(ch));
  }
}

void readVolume(const Reader& r, const json& doc, SceneVolume& v) {
  const json* vol = r.object(doc, "volume", "volume");
  if (vol == nullptr) {
    return;  // the command line names it
  }
  const json* path = r.find(*vol, "path");
  if (path == nullptr || !path->is_string() || path->get<std::string>().empty()) {
    r.fail("volume.path", path == nullptr
                              ? "missing (a file, folder or synthetic:...)"
                              : "expected a non-empty string, got " + describeJson(*path));
  }
  v.path = detail::fromJsonSafe(path->get<std::string>());
  readLabels(r, *vol, v);
  readChannels(r, *vol, v);
  if (const json* sp = r.find(*vol, "spacing"); sp != nullptr) {
    const auto s = r.numbers(*sp, "volume.spacing", 3, ranges::kRawSpacing.range);
    v.spacing = glm::dvec3(s[0], s[1], s[2]);
  }
  if (const json* t = r.find(*vol, "time"); t != nullptr) {
    if (!t->is_number() || !(t->get<double>() >= 0.0) || !(t->get<double>() <= kMaxTimeSteps)) {
      r.fail("volume.time", "expected a number in [0, " + std::to_string(kMaxTimeSteps) +
                                "] (a step of the series, from 0), got " + describeJson(*t));
    }
    v.time = t->get<double>();
  }
  if (const json* m = r.find(*vol, "timeInterpolation"); m != nullptr) {
    const auto mode = m->is_string() ? parseTimeInterpolation(m->get<std::string>()) : std::nullopt;
    if (!mode) {
      r.fail("volume.timeInterpolation",
             "expected \"nearest\" or \"linear\", got " + describeJson(*m));
    }
    v.timeInterpolation = mode;
  }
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
                                  (type == nullptr ? std::string("nothing") : describeJson(*type)));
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
                                      const RenderSettings& base, bool lenient) {
  Scene scene;
  scene.settings = base;
  readRender(Reader{file}, json{{"render", render}}, scene, lenient);
  return scene.settings;
}

Camera cameraFromJson(const json& camera, const std::string& file, const Camera& base,
                      bool lenient) {
  Camera c = base;
  readCamera(Reader{file}, json{{"camera", camera}}, c, lenient);
  return c;
}

std::string describeJson(const json& j) {
  std::string text = j.dump();
  return text.size() > 40 ? text.substr(0, 37) + "..." : text;
}

Scene sceneFromJson(const json& doc, const std::string& file) {
  const Reader r{file};
  if (!doc.is_object()) {
    r.fail("(document)", "expected a JSON object, got " + describeJson(doc));
  }
  const json* format = r.find(doc, "format");
  if (format == nullptr || !format->is_string() || *format != kSceneFormat) {
    r.fail("format", std::string("expected \"") + kSceneFormat + "\", got " +
                         (format == nullptr ? std::string("nothing") : describeJson(*format)));
  }
  const json* version = r.find(doc, "version");
  if (version == nullptr || !version->is_number_integer() ||
      version->get<long long>() != kSceneVersion) {
    r.fail("version", "expected " + std::to_string(kSceneVersion) +
                          " (this TF Studio reads version " + std::to_string(kSceneVersion) +
                          "), got " +
                          (version == nullptr ? std::string("nothing") : describeJson(*version)));
  }
  Scene scene;
  scene.document = doc;
  readVolume(r, doc, scene.volume);
  if (const json* tf = r.object(doc, "transferFunction", "transferFunction"); tf != nullptr) {
    scene.tf = embeddedPreset(*tf, file, "transferFunction");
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
  json render = json::object();
  writeFields(s, renderFields(), render);
  return render;
}

json cameraToJson(const Camera& c) {
  json camera = json::object();
  writeFields(c, cameraFields(), camera);
  return camera;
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
  if (scene.volume.spacing) {
    vol["spacing"] = vec3(*scene.volume.spacing);
  } else {
    vol.erase("spacing");
  }
  if (scene.volume.time) {
    vol["time"] = *scene.volume.time;
  } else {
    vol.erase("time");
  }
  if (scene.volume.timeInterpolation) {
    vol["timeInterpolation"] = timeInterpolationName(*scene.volume.timeInterpolation);
  } else {
    vol.erase("timeInterpolation");
  }
  if (scene.volume.labels) {
    const SceneLabels& l = *scene.volume.labels;
    json& labels = vol["labels"];
    if (!labels.is_object()) {
      labels = json::object();
    }
    labels["path"] = detail::jsonSafe(l.path);
    if (l.table) {
      labels["table"] = labelTableToJson(*l.table);
    } else if (!l.tablePath.empty()) {
      labels["table"] = detail::jsonSafe(l.tablePath);
    } else {
      labels.erase("table");
    }
    labels["mode"] = kLabelModeNames[static_cast<int>(l.mode)];
  } else {
    vol.erase("labels");
  }
  if (!scene.volume.channels.empty()) {
    json list = json::array();
    for (const SceneChannel& c : scene.volume.channels) {
      json one = {{"source", c.path.empty() ? json(c.source) : json(detail::jsonSafe(c.path))},
                  {"visible", c.visible}};
      if (c.tf) {
        one["transferFunction"] = presetToJson(*c.tf);
      }
      if (!c.name.empty()) {
        one["name"] = detail::jsonSafe(c.name);
      }
      list.push_back(std::move(one));
    }
    vol["channels"] = std::move(list);
  } else {
    vol.erase("channels");
  }
  if (scene.tf) {
    doc["transferFunction"] = presetToJson(*scene.tf);
  }
  // Written over what the file held, so that keys this version does not know survive.
  for (const char* key : {"render", "camera"}) {
    if (!doc.contains(key) || !doc[key].is_object()) {
      doc[key] = json::object();
    }
  }
  writeFields(scene.settings, renderFields(), doc["render"]);
  writeFields(scene.camera, cameraFields(), doc["camera"]);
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

namespace {
/// Applies `to` to each path of the scene's labels: the map's, and the table's when it has one.
template <class Path>
void mapLabelPaths(std::optional<SceneLabels>& labels, const Path& to) {
  if (labels) {
    labels->path = to(labels->path);
    if (!labels->tablePath.empty()) {
      labels->tablePath = to(labels->tablePath);
    }
  }
}
}  // namespace

void resolveSceneLabels(std::optional<SceneLabels>& labels, const std::string& base) {
  mapLabelPaths(labels, [&](const std::string& p) { return resolveSceneVolume(p, base); });
}

void relativeSceneLabels(std::optional<SceneLabels>& labels, const std::string& file) {
  mapLabelPaths(labels, [&](const std::string& p) { return sceneRelativeVolume(p, file); });
}

}  // namespace tfs
