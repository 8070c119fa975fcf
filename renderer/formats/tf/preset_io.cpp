// Preset JSON load/save (docs/contract.md §3) with errors that name the file, the JSON path and the
// problem.
#include "renderer/formats/tf/preset_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "renderer/core/error.h"
#include "renderer/core/files.h"
#include "renderer/core/output_file.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/core/text_util.h"

namespace tfs {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string typeName(const json& j) {
  if (j.is_null()) {
    return "null";
  }
  if (j.is_boolean()) {
    return "a boolean";
  }
  if (j.is_number()) {
    return "a number";
  }
  if (j.is_string()) {
    return "a string";
  }
  if (j.is_array()) {
    return "an array";
  }
  return "an object";
}

struct Ctx {
  const std::string& file;
  const std::string& prefix;  ///< where the preset sits in a larger document ("" at the top)
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    const std::string at =
        prefix.empty() ? path : (path == "(document)" ? prefix : prefix + "." + path);
    throw InputError(file + ": " + at + ": " + what);
  }
  double number(const json& j, const std::string& path) const {
    if (!j.is_number()) {
      fail(path, "expected a number, got " + typeName(j));
    }
    const double v = j.get<double>();
    if (!std::isfinite(v)) {
      fail(path, "expected a finite number");
    }
    return v;
  }
  double unit(const json& j, const std::string& path) const {
    const double v = number(j, path);
    if (v < 0.0 || v > 1.0) {
      std::ostringstream s;
      s << "expected a number in [0, 1], got " << v;
      fail(path, s.str());
    }
    return v;
  }
  const json& member(const json& obj, const std::string& key, const std::string& path) const {
    auto it = obj.find(key);
    if (it == obj.end()) {
      fail(path, "missing key \"" + key + "\"");
    }
    return *it;
  }
  const json& array(const json& j, const std::string& path) const {
    if (!j.is_array()) {
      fail(path, "expected an array, got " + typeName(j));
    }
    return j;
  }
};

template <typename Point>
void checkOrder(const Ctx& ctx, const std::vector<Point>& pts, const char* curve) {
  std::vector<double> xs;
  xs.reserve(pts.size());
  for (const auto& p : pts) {
    xs.push_back(p.x);
  }
  if (const auto problem = curveOrderProblem(xs, curve)) {
    ctx.fail(problem->path, problem->message);
  }
}

/// Where nlohmann's parser stopped: JSON has no NaN or Infinity, which other tools do write.
std::string describeParseError(const std::string& text, const json::parse_error& e) {
  std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
  std::size_t line = 1;
  std::size_t col = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  std::size_t start = at;
  while (start > 0 && std::isalpha(static_cast<unsigned char>(text[start - 1]))) {
    --start;
  }
  std::string word;
  for (std::size_t i = start; i < text.size() && std::isalpha(static_cast<unsigned char>(text[i]));
       ++i) {
    word.push_back(text[i]);
  }
  std::ostringstream s;
  s << "invalid JSON at line " << line << ", column " << col << ": ";
  if (word == "NaN" || word == "nan" || word == "Infinity" || word == "inf") {
    s << word << " is not a number JSON allows; expected a finite number";
  } else {
    s << e.what();
  }
  return s.str();
}

}  // namespace

/// The optional "shading": {"enabled", "ambient", "diffuse", "specular", "shininess"} (missing
/// members take RenderSettings' defaults; terms >= 0, shininess > 0).
void readShading(const Ctx& ctx, const json& doc, TransferFunction& tf) {
  auto it = doc.find("shading");
  if (it == doc.end()) {
    return;
  }
  if (!it->is_object()) {
    ctx.fail("shading", "expected an object {\"enabled\", \"ambient\", ...}, got " + typeName(*it));
  }
  Shading s;
  if (auto e = it->find("enabled"); e != it->end()) {
    if (!e->is_boolean()) {
      ctx.fail("shading.enabled", "expected true or false, got " + e->dump());
    }
    s.enabled = e->get<bool>();
  }
  const std::pair<const char*, double*> terms[] = {{"ambient", &s.ambient},
                                                   {"diffuse", &s.diffuse},
                                                   {"specular", &s.specular},
                                                   {"shininess", &s.shininess}};
  for (const auto& [key, out] : terms) {
    if (auto v = it->find(key); v != it->end()) {
      const std::string at = std::string("shading.") + key;
      *out = ctx.number(*v, at);
      const SettingRange& range = std::string(key) == "ambient"    ? ranges::kAmbient
                                  : std::string(key) == "diffuse"  ? ranges::kDiffuse
                                  : std::string(key) == "specular" ? ranges::kSpecular
                                                                   : ranges::kShininess;
      if (!range.range.contains(*out)) {
        ctx.fail(at, "expected a number in " + rangeText(range.range) + ", got " + v->dump());
      }
    }
  }
  tf.shading = s;
}

/// The preset's Gaussian bumps (optional): centre, width > 0, height in [0, 1].
void readGaussians(const Ctx& ctx, const json& doc, TransferFunction& tf) {
  auto it = doc.find("gaussians");
  if (it == doc.end()) {
    return;
  }
  const json& g = ctx.array(*it, "gaussians");
  for (std::size_t i = 0; i < g.size(); ++i) {
    const std::string at = "gaussians[" + std::to_string(i) + "]";
    if (!g[i].is_object()) {
      ctx.fail(at, "expected an object {\"center\", \"width\", \"height\"}, got " + typeName(g[i]));
    }
    GaussianBump b;
    b.center = ctx.number(ctx.member(g[i], "center", at), at + ".center");
    b.width = ctx.number(ctx.member(g[i], "width", at), at + ".width");
    if (!(b.width > 0.0)) {
      ctx.fail(at + ".width", "expected a positive number, got " + g[i]["width"].dump());
    }
    b.height = ctx.unit(ctx.member(g[i], "height", at), at + ".height");
    tf.gaussians.push_back(b);
  }
}

/// Version 2's "gradientOpacity": [{"g", "factor"}] and "widgets": [{"type", ...}]
/// (docs/contract.md §6). The model's validate() checks the values (order, ranges, widths); this
/// reads their shape.
void readGradientParts(const Ctx& ctx, const json& doc, TransferFunction& tf) {
  if (auto it = doc.find("gradientOpacity"); it != doc.end()) {
    const json& pts = ctx.array(*it, "gradientOpacity");
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const std::string at = "gradientOpacity[" + std::to_string(i) + "]";
      if (!pts[i].is_object()) {
        ctx.fail(at, "expected an object {\"g\", \"factor\"}, got " + typeName(pts[i]));
      }
      GradientOpacityPoint p;
      p.g = ctx.number(ctx.member(pts[i], "g", at), at + ".g");
      p.factor = ctx.unit(ctx.member(pts[i], "factor", at), at + ".factor");
      tf.gradientOpacity.push_back(p);
    }
  }
  auto it = doc.find("widgets");
  if (it == doc.end()) {
    return;
  }
  const json& list = ctx.array(*it, "widgets");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = "widgets[" + std::to_string(i) + "]";
    const json& j = list[i];
    if (!j.is_object()) {
      ctx.fail(at, "expected an object {\"type\", ...}, got " + typeName(j));
    }
    const json& type = ctx.member(j, "type", at);
    TfWidget w;
    auto num = [&](const char* key, double& out) {
      out = ctx.number(ctx.member(j, key, at), at + "." + key);
    };
    if (type == "rectangle") {
      w.shape = WidgetShape::Rectangle;
      num("v0", w.v0);
      num("v1", w.v1);
      num("g0", w.g0);
      num("g1", w.g1);
    } else if (type == "triangle") {
      w.shape = WidgetShape::Triangle;
      num("c", w.c);
      num("w", w.w);
      num("g0", w.g0);
      num("g1", w.g1);
    } else if (type == "gaussian") {
      w.shape = WidgetShape::Gaussian;
      num("cv", w.cv);
      num("cg", w.cg);
      num("sv", w.sv);
      num("sg", w.sg);
    } else {
      ctx.fail(at + ".type",
               "expected \"rectangle\", \"triangle\" or \"gaussian\", got " + type.dump());
    }
    const json& rgb = ctx.array(ctx.member(j, "rgb", at), at + ".rgb");
    if (rgb.size() != 3) {
      ctx.fail(at + ".rgb", "expected 3 numbers, got " + std::to_string(rgb.size()));
    }
    for (int c = 0; c < 3; ++c) {
      w.rgb[c] = ctx.unit(rgb[static_cast<std::size_t>(c)], at + ".rgb[" + std::to_string(c) + "]");
    }
    w.alpha = ctx.unit(ctx.member(j, "alpha", at), at + ".alpha");
    tf.widgets.push_back(w);
  }
}

json gradientPartsToJson(const TransferFunction& tf, json doc) {
  if (!tf.gradientOpacity.empty()) {
    json pts = json::array();
    for (const auto& p : tf.gradientOpacity) {
      pts.push_back({{"g", p.g}, {"factor", p.factor}});
    }
    doc["gradientOpacity"] = pts;
  }
  if (!tf.widgets.empty()) {
    json list = json::array();
    for (const TfWidget& w : tf.widgets) {
      json j = {{"type", widgetShapeName(w.shape)}};
      switch (w.shape) {
        case WidgetShape::Rectangle:
          j.update({{"v0", w.v0}, {"v1", w.v1}, {"g0", w.g0}, {"g1", w.g1}});
          break;
        case WidgetShape::Triangle:
          j.update({{"c", w.c}, {"w", w.w}, {"g0", w.g0}, {"g1", w.g1}});
          break;
        case WidgetShape::Gaussian:
          j.update({{"cv", w.cv}, {"cg", w.cg}, {"sv", w.sv}, {"sg", w.sg}});
          break;
      }
      j["rgb"] = {w.rgb.r, w.rgb.g, w.rgb.b};
      j["alpha"] = w.alpha;
      list.push_back(j);
    }
    doc["widgets"] = list;
  }
  return doc;
}

TransferFunction presetFromJson(const json& doc, const std::string& file) {
  return presetFromJson(doc, file, "");
}

TransferFunction presetFromJson(const json& doc, const std::string& file,
                                const std::string& jsonPath) {
  const Ctx ctx{file, jsonPath};
  if (!doc.is_object()) {
    ctx.fail("(document)", "expected a JSON object, got " + typeName(doc));
  }
  const json& format = ctx.member(doc, "format", "(document)");
  if (!format.is_string() || format.get<std::string>() != kPresetFormat) {
    ctx.fail("format", std::string("expected \"") + kPresetFormat + "\", got " + format.dump());
  }
  const json& version = ctx.member(doc, "version", "(document)");
  if (!version.is_number_integer()) {
    ctx.fail("version", "expected an integer, got " + typeName(version));
  }
  const long long versionNumber = version.get<long long>();
  if (versionNumber != kPresetVersion && versionNumber != kPresetVersionGradient) {
    ctx.fail("version", "unknown version " + version.dump() + "; this TF Studio reads versions " +
                            std::to_string(kPresetVersion) + " and " +
                            std::to_string(kPresetVersionGradient));
  }
  TransferFunction tf;
  if (auto it = doc.find("name"); it != doc.end()) {
    if (!it->is_string()) {
      ctx.fail("name", "expected a string, got " + typeName(*it));
    }
    tf.name = it->get<std::string>();
  } else {
    tf.name = fs::path(file).stem().string();
  }
  if (auto it = doc.find("space"); it != doc.end()) {
    if (!it->is_string() || (*it != "data" && *it != "normalized")) {
      ctx.fail("space", "expected \"data\" or \"normalized\", got " + it->dump());
    }
    tf.space = *it == "data" ? TfSpace::Data : TfSpace::Normalized;
  }
  if (auto it = doc.find("referenceStep"); it != doc.end()) {
    tf.referenceStep = ctx.number(*it, "referenceStep");
    if (!(tf.referenceStep > 0.0)) {
      ctx.fail("referenceStep", "expected a positive number of voxels, got " + it->dump());
    }
  }
  const json& color = ctx.array(ctx.member(doc, "color", "(document)"), "color");
  for (std::size_t i = 0; i < color.size(); ++i) {
    const std::string at = "color[" + std::to_string(i) + "]";
    const json& p = color[i];
    if (!p.is_object()) {
      ctx.fail(at, "expected an object {\"x\", \"rgb\"}, got " + typeName(p));
    }
    ColorPoint cp;
    cp.x = ctx.number(ctx.member(p, "x", at), at + ".x");
    const json& rgb = ctx.array(ctx.member(p, "rgb", at), at + ".rgb");
    if (rgb.size() != 3) {
      ctx.fail(at + ".rgb", "expected 3 numbers, got " + std::to_string(rgb.size()));
    }
    for (int c = 0; c < 3; ++c) {
      cp.rgb[c] =
          ctx.unit(rgb[static_cast<std::size_t>(c)], at + ".rgb[" + std::to_string(c) + "]");
    }
    tf.color.push_back(cp);
  }
  const json& opacity = ctx.array(ctx.member(doc, "opacity", "(document)"), "opacity");
  for (std::size_t i = 0; i < opacity.size(); ++i) {
    const std::string at = "opacity[" + std::to_string(i) + "]";
    const json& p = opacity[i];
    if (!p.is_object()) {
      ctx.fail(at, "expected an object {\"x\", \"alpha\"}, got " + typeName(p));
    }
    OpacityPoint op;
    op.x = ctx.number(ctx.member(p, "x", at), at + ".x");
    op.alpha = ctx.unit(ctx.member(p, "alpha", at), at + ".alpha");
    tf.opacity.push_back(op);
  }
  readGaussians(ctx, doc, tf);
  checkOrder(ctx, tf.color, "color");
  checkOrder(ctx, tf.opacity, "opacity");
  readShading(ctx, doc, tf);
  if (versionNumber >= kPresetVersionGradient) {
    readGradientParts(ctx, doc, tf);
  }
  // The model's own checks (the positions' span among them), as every importer runs them.
  tf.validate(jsonPath.empty() ? file : file + ": " + jsonPath);

  // Version 1 knows no gradient keys: a version-1 file's "widgets" is someone else's, kept.
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    if (!presetVersionDefines(versionNumber, it.key())) {
      tf.extra[it.key()] = it.value().dump();
    }
  }
  return tf;
}

bool presetVersionDefines(long long version, const std::string& key) {
  static const std::set<std::string> kKnown = {"format",  "version",       "name",
                                               "space",   "referenceStep", "color",
                                               "opacity", "gaussians",     "shading"};
  static const std::set<std::string> kKnownGradient = {"gradientOpacity", "widgets"};
  return kKnown.count(key) != 0 ||
         (version >= kPresetVersionGradient && kKnownGradient.count(key) != 0);
}

json presetToJson(const TransferFunction& tf) {
  json doc = json::object();
  doc["format"] = kPresetFormat;
  // Version 1 where it says all: every reader of version 1 then still takes our files.
  doc["version"] = tf.usesGradient() ? kPresetVersionGradient : kPresetVersion;
  doc["name"] = detail::jsonSafe(tf.name);
  doc["space"] = tf.space == TfSpace::Data ? "data" : "normalized";
  doc["referenceStep"] = tf.referenceStep;
  json color = json::array();
  for (const auto& p : tf.color) {
    color.push_back({{"x", p.x}, {"rgb", {p.rgb.r, p.rgb.g, p.rgb.b}}});
  }
  doc["color"] = color;
  json opacity = json::array();
  for (const auto& p : tf.opacity) {
    opacity.push_back({{"x", p.x}, {"alpha", p.alpha}});
  }
  doc["opacity"] = opacity;
  if (!tf.gaussians.empty()) {
    json g = json::array();
    for (const auto& b : tf.gaussians) {
      g.push_back({{"center", b.center}, {"width", b.width}, {"height", b.height}});
    }
    doc["gaussians"] = g;
  }
  if (tf.shading) {
    const Shading& s = *tf.shading;
    doc["shading"] = {{"enabled", s.enabled},
                      {"ambient", s.ambient},
                      {"diffuse", s.diffuse},
                      {"specular", s.specular},
                      {"shininess", s.shininess}};
  }
  doc = gradientPartsToJson(tf, std::move(doc));
  // Another program's keys are kept, but never one that the version written defines: a
  // version-1 file's foreign "widgets" saved as version 2 would become widgets of ours.
  const long long written = doc["version"].get<long long>();
  for (const auto& [key, text] : tf.extra) {
    if (!doc.contains(key) && !presetVersionDefines(written, key)) {
      doc[key] = json::parse(text, nullptr, false);  // written by dump(): always valid
    }
  }
  return doc;
}

void checkJsonDepth(const std::string& text, const std::string& file) {
  constexpr int kMaxDepth = 256;
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        inString = false;
      }
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth) {
        throw InputError(file + ": JSON nested deeper than " + std::to_string(kMaxDepth) +
                         " levels (at byte " + std::to_string(i) + ")");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

json loadJsonFile(const std::string& path, const std::string& what) {
  const std::string text = readTextFile(path, what.c_str());
  checkJsonDepth(text, path);
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(path + ": " + describeParseError(text, e));
  } catch (const json::exception& e) {  // e.g. 1e400: a number no double holds
    throw InputError(path + ": invalid JSON: " + e.what());
  }
}

TransferFunction loadPreset(const std::string& path) {
  return presetFromJson(loadJsonFile(path, "preset"), path);
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  writeBytesAtomically(path, content.data(), content.size());
}

void writeBytesAtomically(const std::string& path, const void* data, std::size_t size) {
  writeOutput(path, data, size);
}

void savePreset(const TransferFunction& tf, const std::string& path) {
  tf.validate(path);
  writeFileAtomically(path, presetToJson(tf).dump(2) + "\n");
}

}  // namespace tfs
