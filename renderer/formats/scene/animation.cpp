#include "renderer/formats/scene/animation.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <variant>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "renderer/core/error.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/render/setting_fields.h"
#include "renderer/tf/tf_blend.h"

namespace tfs {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

double lerp(double a, double b, double u) { return a + (b - a) * u; }

/// From a toward b along the shorter way round (degrees): a exactly at u = 0 and, where a and b
/// are equal, everywhere.
double arc(double a, double b, double u) { return a + std::remainder(b - a, 360.0) * u; }

Light blendLight(const Light& a, const Light& b, double u) {
  if (a.frame != b.frame) {
    return a;
  }
  Light out = a;
  if (a.frame == LightFrame::Camera) {
    out.value = {arc(a.value.x, b.value.x, u), lerp(a.value.y, b.value.y, u), 0.0};
    return out;
  }
  if (a.value == b.value) {
    return a;
  }
  // A world direction: along the great circle, as a normalised blend (a's where they oppose).
  const glm::dvec3 mix = glm::mix(glm::normalize(a.value), glm::normalize(b.value), u);
  if (glm::length(mix) > 1e-9) {
    out.value = glm::normalize(mix);
  }
  return out;
}

FieldValue blendValue(const FieldInfo& f, const FieldValue& a, const FieldValue& b, double u) {
  if (a.index() != b.index()) {
    return a;  // an optional number set in one keyframe only
  }
  if (f.type == FieldType::Number && std::holds_alternative<double>(a)) {
    return lerp(std::get<double>(a), std::get<double>(b), u);
  }
  if ((f.type == FieldType::Numbers || f.type == FieldType::Box) &&
      std::holds_alternative<std::vector<double>>(a)) {
    const auto& va = std::get<std::vector<double>>(a);
    const auto& vb = std::get<std::vector<double>>(b);
    if (va.size() != vb.size()) {
      return a;
    }
    std::vector<double> out(va.size());
    for (std::size_t i = 0; i < va.size(); ++i) {
      out[i] = lerp(va[i], vb[i], u);
    }
    return out;
  }
  return a;  // switches, choices, integers (table sizes) and the light (below) hold
}

/// A path that names the same file however it was written ("a/../b.nrrd", a symlink).
std::string sameFileKey(const std::string& path) {
  if (path.rfind("synthetic:", 0) == 0) {
    return path;
  }
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  return ec ? path : canonical.string();
}

bool sameRaw(const std::optional<RawSpec>& a, const std::optional<RawSpec>& b) {
  if (a.has_value() != b.has_value()) {
    return false;
  }
  return !a || (a->dims == b->dims && a->type == b->type && a->spacing == b->spacing &&
                a->bigEndian == b->bigEndian && a->headerBytes == b->headerBytes);
}

[[noreturn]] void fail(const std::string& file, const std::string& path, const std::string& what) {
  throw InputError(file + ": " + path + ": " + what);
}

double number(const json& j, const std::string& file, const std::string& path) {
  if (!j.is_number() || !std::isfinite(j.get<double>())) {
    fail(file, path, "expected a number, got " + describeJson(j));
  }
  return j.get<double>();
}

Keyframe keyframeFromJson(const json& k, const std::string& file, std::size_t i) {
  const std::string at = "keyframes[" + std::to_string(i) + "]";
  if (!k.is_object()) {
    fail(file, at, "expected an object with \"time\" and \"scene\", got " + describeJson(k));
  }
  Keyframe key;
  if (!k.contains("time")) {
    fail(file, at + ".time", "missing");
  }
  key.time = number(k["time"], file, at + ".time");
  if (!k.contains("scene")) {
    fail(file, at + ".scene", "missing (a scene object or a scene file's path)");
  }
  const json& s = k["scene"];
  if (s.is_string()) {
    const std::string given = s.get<std::string>();
    fs::path path(given);
    if (path.is_relative()) {
      path = fs::path(file).parent_path() / path;
    }
    key.source = path.string();
    key.scene = loadScene(key.source);
  } else if (s.is_object()) {
    key.scene = sceneFromJson(s, file + ": " + at + ".scene");
  } else {
    fail(file, at + ".scene", "expected a scene object or a path, got " + describeJson(s));
  }
  const std::string& base = key.source.empty() ? file : key.source;
  if (!key.scene.volume.path.empty()) {
    key.scene.volume.path = resolveSceneVolume(key.scene.volume.path, base);
  }
  resolveSceneLabels(key.scene.volume.labels, base);
  return key;
}

}  // namespace

Camera blendCameras(const Camera& a, const Camera& b, double u) {
  if (u <= 0.0) {
    return a;
  }
  if (u >= 1.0) {
    return b;
  }
  Camera c = a;
  c.azimuth = std::remainder(arc(a.azimuth, b.azimuth, u), 360.0);
  c.elevation = lerp(a.elevation, b.elevation, u);
  c.roll = lerp(a.roll, b.roll, u);
  c.pan = glm::dvec2(lerp(a.pan.x, b.pan.x, u), lerp(a.pan.y, b.pan.y, u));
  // Linear in log(zoom), written so that equal zooms stay exactly equal.
  c.zoom = a.zoom * std::pow(b.zoom / a.zoom, u);
  return c;
}

RenderSettings blendRenderSettings(const RenderSettings& a, const RenderSettings& b, double u) {
  if (u <= 0.0) {
    return a;
  }
  if (u >= 1.0) {
    return b;
  }
  RenderSettings out = a;
  for (const auto& f : renderFields()) {
    f.set(out, blendValue(f, f.get(a), f.get(b), u));
  }
  out.shadows.light = blendLight(a.shadows.light, b.shadows.light, u);
  return out;
}

Scene blendScenes(const Scene& a, const Scene& b, double u, double rangeLo, double rangeHi) {
  if (u <= 0.0) {
    return a;
  }
  if (u >= 1.0) {
    return b;
  }
  Scene out = a;
  out.settings = blendRenderSettings(a.settings, b.settings, u);
  out.camera = blendCameras(a.camera, b.camera, u);
  if (a.volume.time || b.volume.time) {  // a render number: linear (docs/contract.md §13)
    out.volume.time = (1.0 - u) * a.volume.time.value_or(0.0) + u * b.volume.time.value_or(0.0);
  }
  if (a.tf && b.tf) {
    out.tf = blendTransferFunctions(*a.tf, *b.tf, u, rangeLo, rangeHi);
  }
  return out;
}

double animationDuration(const Animation& animation) {
  if (animation.duration) {
    return *animation.duration;
  }
  if (animation.keyframes.size() < 2) {
    return kSecondsPerSegment;
  }
  return animation.keyframes.back().time;
}

int frameCount(const Animation& animation) {
  return static_cast<int>(std::lround(animationDuration(animation) * animation.fps)) + 1;
}

Scene sceneAt(const Animation& animation, double time, double rangeLo, double rangeHi) {
  const auto& keys = animation.keyframes;
  std::size_t i = 0;
  while (i + 1 < keys.size() && keys[i + 1].time <= time) {
    ++i;
  }
  Scene scene = keys[i].scene;
  if (i + 1 < keys.size() && time > keys[i].time) {
    const double u = (time - keys[i].time) / (keys[i + 1].time - keys[i].time);
    scene = blendScenes(keys[i].scene, keys[i + 1].scene, u, rangeLo, rangeHi);
  }
  const double duration = animationDuration(animation);
  if (animation.orbit != 0.0 && duration > 0.0) {
    scene.camera.azimuth = std::remainder(
        scene.camera.azimuth + animation.orbit * std::min(time / duration, 1.0), 360.0);
  }
  if (animation.size) {
    scene.width = (*animation.size)[0];
    scene.height = (*animation.size)[1];
  }
  return scene;
}

Scene frameScene(const Animation& animation, int k, double rangeLo, double rangeHi) {
  return sceneAt(animation, static_cast<double>(k) / animation.fps, rangeLo, rangeHi);
}

std::size_t insertKeyframe(Animation& animation, Keyframe key) {
  auto& keys = animation.keyframes;
  key.time = std::max(key.time, 0.0);
  std::size_t i = 0;
  while (i < keys.size() && keys[i].time < key.time - kMinKeyframeGap) {
    ++i;
  }
  if (i < keys.size() && std::abs(keys[i].time - key.time) < kMinKeyframeGap) {
    key.time = keys[i].time;
    keys[i] = std::move(key);
    return i;
  }
  keys.insert(keys.begin() + static_cast<std::ptrdiff_t>(i), std::move(key));
  return i;
}

void retimeKeyframe(Animation& animation, std::size_t i, double time) {
  auto& keys = animation.keyframes;
  if (i >= keys.size() || !std::isfinite(time)) {
    return;
  }
  const double lo = i > 0 ? keys[i - 1].time + kMinKeyframeGap : 0.0;
  const double hi = i + 1 < keys.size() ? keys[i + 1].time - kMinKeyframeGap : 1e6;
  keys[i].time = std::clamp(time, lo, std::max(lo, hi));
}

void swapKeyframes(Animation& animation, std::size_t i, std::size_t j) {
  auto& keys = animation.keyframes;
  if (i >= keys.size() || j >= keys.size() || i == j) {
    return;
  }
  std::swap(keys[i].scene, keys[j].scene);
  std::swap(keys[i].source, keys[j].source);
}

const std::string* animationLabelMap(const Animation& animation) {
  for (const Keyframe& k : animation.keyframes) {
    if (k.scene.volume.labels) {
      return &k.scene.volume.labels->path;
    }
  }
  return nullptr;
}

void checkAnimation(const Animation& animation, const std::string& where) {
  const auto& keys = animation.keyframes;
  if (keys.empty()) {
    throw InputError(where + ": no keyframes");
  }
  // The movie flags' rows of the range table, whichever source the numbers came from (the
  // command line, an animation file, the GUI's keyframes and their autosave).
  checkSetting(animation.fps, ranges::kMovieFps, where + ": fps");
  checkSetting(animation.orbit, ranges::kMovieOrbit, where + ": orbit");
  if (animation.duration) {
    checkSetting(*animation.duration, ranges::kMovieDuration, where + ": duration");
  }
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string at = where + ": keyframe " + std::to_string(i) +
                           (keys[i].source.empty() ? "" : " (" + keys[i].source + ")");
    checkSetting(keys[i].time, ranges::kMovieTime, at + ": time");
    if (i > 0 && !(keys[i].time > keys[i - 1].time)) {
      throw InputError(at + ": time " + detail::numberText(keys[i].time) +
                       " does not come after keyframe " + std::to_string(i - 1) + "'s " +
                       detail::numberText(keys[i - 1].time) + " (times must increase)");
    }
    if (i > 0 &&
        (sameFileKey(keys[i].scene.volume.path) != sameFileKey(keys[0].scene.volume.path) ||
         !sameRaw(keys[i].scene.volume.raw, keys[0].scene.volume.raw))) {
      throw InputError(at + ": its volume " + keys[i].scene.volume.path + " is not keyframe 0's " +
                       keys[0].scene.volume.path + " (a movie shows one volume)");
    }
    const std::string* map = animationLabelMap(animation);
    if (map != nullptr && keys[i].scene.volume.labels &&
        sameFileKey(keys[i].scene.volume.labels->path) != sameFileKey(*map)) {
      throw InputError(at + ": its label map " + keys[i].scene.volume.labels->path +
                       " is not the other keyframes' " + *map +
                       " (a movie shows one label map; keyframes without labels show the TF "
                       "alone)");
    }
  }
  const double duration = animationDuration(animation);
  if (!(duration > 0.0) || !std::isfinite(duration) || duration * animation.fps > 1e6) {
    throw InputError(where + ": the duration " + detail::numberText(duration) +
                     " s is not positive or makes more than a million frames");
  }
}

Animation animationFromJson(const json& doc, const std::string& file) {
  if (!doc.is_object()) {
    fail(file, "(document)", "expected a JSON object, got " + describeJson(doc));
  }
  if (!doc.contains("format") || doc["format"] != kAnimationFormat) {
    fail(file, "format",
         std::string("expected \"") + kAnimationFormat + "\", got " +
             (doc.contains("format") ? describeJson(doc["format"]) : std::string("nothing")));
  }
  if (!doc.contains("version") || !doc["version"].is_number_integer() ||
      doc["version"].get<long long>() != kAnimationVersion) {
    fail(file, "version",
         "expected " + std::to_string(kAnimationVersion) + ", got " +
             (doc.contains("version") ? describeJson(doc["version"]) : std::string("nothing")));
  }
  Animation a;
  a.document = doc;
  if (doc.contains("fps")) {
    a.fps = number(doc["fps"], file, "fps");
  }
  if (doc.contains("orbit")) {
    a.orbit = number(doc["orbit"], file, "orbit");
  }
  if (doc.contains("duration")) {
    a.duration = number(doc["duration"], file, "duration");
  }
  if (doc.contains("size")) {
    const json& s = doc["size"];
    if (!s.is_array() || s.size() != 2 || !s[0].is_number_integer() || !s[1].is_number_integer() ||
        s[0].get<long long>() < 1 || s[1].get<long long>() < 1 || s[0].get<long long>() > 16384 ||
        s[1].get<long long>() > 16384) {
      fail(file, "size", "expected [W, H], two integers in [1, 16384], got " + describeJson(s));
    }
    a.size = std::array<int, 2>{s[0].get<int>(), s[1].get<int>()};
  }
  if (!doc.contains("keyframes") || !doc["keyframes"].is_array()) {
    fail(file, "keyframes",
         "expected an array of keyframes, got " +
             (doc.contains("keyframes") ? describeJson(doc["keyframes"]) : std::string("nothing")));
  }
  for (std::size_t i = 0; i < doc["keyframes"].size(); ++i) {
    a.keyframes.push_back(keyframeFromJson(doc["keyframes"][i], file, i));
  }
  checkAnimation(a, file);
  return a;
}

json animationToJson(const Animation& animation, const std::string& file) {
  json doc = animation.document.is_object() ? animation.document : json::object();
  doc["format"] = kAnimationFormat;
  doc["version"] = kAnimationVersion;
  doc["fps"] = animation.fps;
  doc["orbit"] = animation.orbit;
  if (animation.duration) {
    doc["duration"] = *animation.duration;
  } else {
    doc.erase("duration");
  }
  if (animation.size) {
    doc["size"] = {(*animation.size)[0], (*animation.size)[1]};
  } else {
    doc.erase("size");
  }
  json keys = json::array();
  for (const Keyframe& k : animation.keyframes) {
    Scene scene = k.scene;
    scene.volume.path = sceneRelativeVolume(scene.volume.path, file);
    relativeSceneLabels(scene.volume.labels, file);
    keys.push_back({{"time", k.time}, {"scene", sceneToJson(scene)}});
  }
  doc["keyframes"] = std::move(keys);
  return doc;
}

Animation loadAnimation(const std::string& path) {
  return animationFromJson(loadJsonFile(path, "animation"), path);
}

void saveAnimation(const Animation& animation, const std::string& path) {
  writeFileAtomically(path, animationToJson(animation, path).dump(2) + "\n");
}

}  // namespace tfs
