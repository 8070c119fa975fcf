// Transfer-function import: detection of the format and the Slicer, Inviwo, Voreen and ImageVis3D
// readers (ParaView maps in paraview.cpp, export in tf_export.cpp).
#include "renderer/formats/tf/tf_formats.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/common.hpp>
#include <pugixml.hpp>
#include <sstream>

#include "renderer/core/error.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/tf/import_util.h"
#include "renderer/formats/tf/preset_io.h"

namespace tfs {
namespace fs = std::filesystem;
using detail::finishImportedTf;
using detail::fromParaView;
using detail::lowerExtension;
using detail::parseNumbers;
using detail::readText;
using nlohmann::json;

namespace {

// ---- Slicer ----
/// Slicer's shading (vtkVolumeProperty's shade, ambient, diffuse, specular, specular power): the
/// same Blinn-Phong terms as ours. A missing term keeps our default; a given one is checked
/// against the same range as everywhere else (setting_ranges.h): NaN or 1e39 is an error.
Shading slicerShading(const std::string& where, bool shade, const std::vector<double>& ambient,
                      const std::vector<double>& diffuse, const std::vector<double>& specular,
                      const std::vector<double>& power) {
  Shading s;
  s.enabled = shade;
  auto take = [&where](const std::vector<double>& v, double& out, const SettingRange& range,
                       const char* key) {
    if (v.empty()) {
      return;
    }
    if (v.size() != 1) {
      throw InputError(where + ": " + key + ": expected one number, got " +
                       std::to_string(v.size()));
    }
    checkSetting(v[0], range, where + ": " + key);
    out = v[0];
  };
  take(ambient, s.ambient, ranges::kAmbient, "ambient");
  take(diffuse, s.diffuse, ranges::kDiffuse, "diffuse");
  take(specular, s.specular, ranges::kSpecular, "specular");
  take(power, s.shininess, ranges::kShininess, "specular power");
  return s;
}

TransferFunction fromSlicerCurves(const std::string& name, const std::vector<double>& opacity,
                                  const std::vector<double>& color, const std::string& where) {
  TransferFunction tf;
  tf.name = name;
  tf.space = TfSpace::Data;
  // A count, then that many values: compared as doubles (a count of -1 or 1e300 must not be
  // cast), and a curve must hold at least one point.
  auto countMatches = [](const std::vector<double>& v, std::size_t per) {
    return !v.empty() && v[0] == static_cast<double>(v.size() - 1) && (v.size() - 1) % per == 0;
  };
  if (!countMatches(opacity, 2)) {
    throw InputError(
        where + ": scalarOpacity: expected a count followed by that many values (x, alpha pairs)");
  }
  if (!countMatches(color, 4)) {
    throw InputError(where +
                     ": colorTransfer: expected a count followed by that many values (x, r, g, b)");
  }
  if (opacity.size() < 3) {
    throw InputError(where + ": scalarOpacity: the curve is empty (no points)");
  }
  if (color.size() < 5) {
    throw InputError(where + ": colorTransfer: the curve is empty (no points)");
  }
  for (std::size_t i = 1; i + 1 < opacity.size(); i += 2) {
    tf.opacity.push_back({opacity[i], opacity[i + 1]});
  }
  for (std::size_t i = 1; i + 3 < color.size(); i += 4) {
    tf.color.push_back({color[i], {color[i + 1], color[i + 2], color[i + 3]}});
  }
  finishImportedTf(tf, where);
  return tf;
}

/// Slicer's gradient opacity ("count g factor ..."), vtkVolumeProperty's curve over the gradient
/// magnitude in data units per mm, as γ (docs/contract.md §6). Repeated g make a step, as in VTK
/// (the repeat moves a hair to the right). A curve that is 1 at every g >= 0 (most of Slicer's
/// presets carry "4 0 1 255 1") changes nothing and is left out: the TF stays one-dimensional.
void setSlicerGradientOpacity(TransferFunction& tf, const std::vector<double>& numbers,
                              const std::string& where) {
  if (numbers.empty() || numbers[0] != static_cast<double>(numbers.size() - 1) ||
      (numbers.size() - 1) % 2 != 0 || numbers.size() < 3) {
    throw InputError(where +
                     ": gradientOpacity: expected a count followed by that many values (g, "
                     "factor pairs)");
  }
  std::vector<GradientOpacityPoint> pts;
  for (std::size_t i = 1; i + 1 < numbers.size(); i += 2) {
    pts.push_back({numbers[i], std::clamp(numbers[i + 1], 0.0, 1.0)});
  }
  std::stable_sort(
      pts.begin(), pts.end(),
      [](const GradientOpacityPoint& a, const GradientOpacityPoint& b) { return a.g < b.g; });
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (!(pts[i].g > pts[i - 1].g)) {
      const double span = std::max(1.0, std::abs(pts.back().g - pts.front().g));
      pts[i].g = pts[i - 1].g + span * 1e-9;
    }
  }
  TransferFunction probe;
  probe.gradientOpacity = pts;
  bool effect = probe.gradientFactor(0.0) != 1.0;
  for (const auto& p : pts) {
    effect |= p.g > 0.0 && p.factor != 1.0;
  }
  if (effect) {
    tf.gradientOpacity = std::move(pts);
    tf.validate(where);
  }
}

TransferFunction fromSlicerVp(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    if (!line.empty()) {
      lines.push_back(line);
    }
  }
  // interpolation, shade, ambient, diffuse, specular, specular power, scalar opacity,
  // gradient opacity, colour transfer.
  if (lines.size() < 9) {
    throw InputError(
        path + ": a Slicer .vp file has 9 lines (interpolation ... colour transfer), this has " +
        std::to_string(lines.size()));
  }
  TransferFunction tf =
      fromSlicerCurves(fs::path(path).stem().string(), parseNumbers(lines[6], path + ": line 7"),
                       parseNumbers(lines[8], path + ": line 9"), path);
  tf.shading = slicerShading(path, lines[1] == "1", parseNumbers(lines[2], path + ": line 3"),
                             parseNumbers(lines[3], path + ": line 4"),
                             parseNumbers(lines[4], path + ": line 5"),
                             parseNumbers(lines[5], path + ": line 6"));
  setSlicerGradientOpacity(tf, parseNumbers(lines[7], path + ": line 8"), path + ": line 8");
  return tf;
}

// ---- 1dt ----
TransferFunction from1dt(const std::string& text, const std::string& path) {
  const auto v = parseNumbers(text, path);
  if (v.empty() || v[0] < 1 || v[0] != std::floor(v[0])) {
    throw InputError(path + ": line 1: expected the number of entries");
  }
  // Compared as doubles first: a count of 2^62 must not wrap 1 + 4n around.
  const std::size_t held = (v.size() - 1) / 4;
  if (v[0] > static_cast<double>(held)) {
    throw InputError(path + ": expected " +
                     std::to_string(static_cast<long long>(std::min(v[0], 9e18))) +
                     " lines of r g b a, found " + std::to_string(held));
  }
  const auto n = static_cast<std::size_t>(v[0]);
  if (v.size() < 1 + 4 * n) {
    throw InputError(path + ": expected " + std::to_string(n) + " lines of r g b a, found " +
                     std::to_string((v.size() - 1) / 4));
  }
  TransferFunction tf;
  tf.name = fs::path(path).stem().string();
  tf.space = TfSpace::Normalized;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
    const double* e = &v[1 + 4 * i];
    tf.color.push_back({x, {e[0], e[1], e[2]}});
    tf.opacity.push_back({x, e[3]});
  }
  finishImportedTf(tf, path);
  return tf;
}

// ---- XML formats ----
TransferFunction fromVoreen(const pugi::xml_node& tfNode, const std::string& path,
                            std::vector<std::string>& warnings) {
  TransferFunction tf;
  tf.name = fs::path(path).stem().string();
  tf.space = TfSpace::Data;
  double d0 = 0.0;
  double d1 = 1.0;
  if (auto domain = tfNode.child("domain")) {
    d0 = domain.attribute("x").as_double(0.0);
    d1 = domain.attribute("y").as_double(1.0);
  } else {
    tf.space = TfSpace::Normalized;
  }
  auto addKey = [&](double x, const pugi::xml_node& c) {
    if (!c) {
      return;
    }
    const glm::dvec3 rgb(c.attribute("r").as_double() / 255.0, c.attribute("g").as_double() / 255.0,
                         c.attribute("b").as_double() / 255.0);
    tf.color.push_back({x, rgb});
    tf.opacity.push_back({x, c.attribute("a").as_double() / 255.0});
  };
  int count = 0;
  for (pugi::xml_node key = tfNode.child("Keys").child("key"); key; key = key.next_sibling("key")) {
    const double t = key.child("intensity").attribute("value").as_double(-1.0);
    if (t < 0.0) {
      throw InputError(path + ": Keys/key[" + std::to_string(count) +
                       "]/intensity: missing or negative");
    }
    const double x = d0 + t * (d1 - d0);
    const bool split =
        std::string(key.child("split").attribute("value").as_string("false")) == "true";
    addKey(x, key.child("colorL"));
    if (split) {
      addKey(x, key.child("colorR"));  // becomes a point a hair to the right: a step
    }
    ++count;
  }
  if (count == 0) {
    throw InputError(path + ": TransFuncIntensity has no Keys/key");
  }
  if (tfNode.child("threshold")) {
    const double lo = tfNode.child("threshold").attribute("x").as_double(0.0);
    const double hi = tfNode.child("threshold").attribute("y").as_double(1.0);
    if (lo > 0.0 || hi < 1.0) {
      warnings.push_back(tf.name + ": Voreen threshold [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "] not applied");
    }
  }
  finishImportedTf(tf, path);
  return tf;
}

TransferFunction fromInviwo(const pugi::xml_node& root, const std::string& path,
                            std::array<int, 3> dims, std::vector<std::string>& warnings) {
  TransferFunction tf;
  tf.name = fs::path(path).stem().string();
  tf.space = TfSpace::Normalized;
  int count = 0;
  for (pugi::xml_node p = root.child("Points").child("Point"); p; p = p.next_sibling("Point")) {
    const pugi::xml_node pos = p.child("pos");
    const pugi::xml_node rgba = p.child("rgba");
    if (!pos || !rgba) {
      throw InputError(path + ": Points/Point[" + std::to_string(count) +
                       "]: expected pos and rgba");
    }
    const double x = pos.attribute("content").as_double();
    tf.color.push_back({x,
                        {rgba.attribute("x").as_double(), rgba.attribute("y").as_double(),
                         rgba.attribute("z").as_double()}});
    tf.opacity.push_back({x, rgba.attribute("w").as_double()});
    ++count;
  }
  if (count == 0) {
    throw InputError(path + ": no Points/Point in the Inviwo transfer function");
  }
  // Inviwo corrects opacity against 150 samples across the volume: its alpha is per 1/150 of the
  // volume's size, i.e. a reference step of maxDim / 150 voxels.
  const int maxDim = std::max({dims[0], dims[1], dims[2]});
  if (maxDim > 0) {
    tf.referenceStep = maxDim / 150.0;
  } else {
    warnings.push_back(
        tf.name +
        ": Inviwo alpha is per 1/150 of the volume; without the volume the reference "
        "step stays 1 voxel");
  }
  tf.extra["inviwo.referenceSamples"] = "150";
  finishImportedTf(tf, path);
  return tf;
}

/// `text` with every comma that precedes (after white space) a ']' or '}' removed, outside strings.
std::string withoutTrailingCommas(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      out += c;
      if (c == '\\' && i + 1 < text.size()) {
        out += text[++i];
      } else if (c == '"') {
        inString = false;
      }
      continue;
    }
    if (c == '"') {
      inString = true;
    } else if (c == ',') {
      const auto next = text.find_first_not_of(" \t\r\n", i + 1);
      if (next != std::string::npos && (text[next] == ']' || text[next] == '}')) {
        continue;
      }
    }
    out += c;
  }
  return out;
}

/// A JSON file: our preset, or one or many ParaView/VTK colour maps.
TfImport importJsonDocument(const std::string& path, const std::string& text);

/// JSON library errors (a number no double holds, a string where a number belongs) become input
/// errors naming the file, as every other problem does.
TfImport importJson(const std::string& path, const std::string& text) {
  try {
    return importJsonDocument(path, text);
  } catch (const json::exception& e) {
    throw InputError(path + ": invalid JSON content: " + e.what());
  }
}

TfImport importJsonDocument(const std::string& path, const std::string& text) {
  TfImport out;
  checkJsonDepth(text, path);
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    // ParaView writes (and its jsoncpp reads) a comma before a closing bracket; accept that,
    // and nothing else, with a warning.
    try {
      doc = json::parse(withoutTrailingCommas(text));
      out.warnings.emplace_back(
          "trailing commas (not JSON, but ParaView writes them) were ignored");
    } catch (const json::parse_error&) {
      throw InputError(path + ": invalid JSON: " + e.what());
    }
  }
  if (doc.is_object() && doc.contains("format")) {
    out.format = "tfstudio";
    out.tfs.push_back(presetFromJson(doc, path));
    return out;
  }
  const json maps = doc.is_array() ? doc : json::array({doc});
  out.format = "paraview";
  std::size_t i = 0;
  for (const auto& m : maps) {
    if (!m.is_object()) {
      throw InputError(path + ": [" + std::to_string(i) + "]: expected a colour-map object");
    }
    out.tfs.push_back(fromParaView(m, path + "[" + std::to_string(i) + "]", out.warnings));
    ++i;
  }
  if (out.tfs.empty()) {
    throw InputError(path + ": no colour maps in the file");
  }
  return out;
}

}  // namespace

TfImport importTransferFunctions(const std::string& path, std::array<int, 3> volumeDims,
                                 double volumeGradientMax) {
  const std::string text = readText(path);
  const std::string ext = lowerExtension(path);
  TfImport out;
  const auto first = text.find_first_not_of(" \t\r\n\xef\xbb\xbf");
  if (first == std::string::npos) {
    throw InputError(path + ": the file is empty");
  }
  const char c = text[first];
  if (c == '{' || c == '[') {
    return importJson(path, text);
  }
  if (c == '<') {
    pugi::xml_document doc;
    const auto parsed = doc.load_string(text.c_str());
    if (!parsed) {
      throw InputError(path + ": invalid XML: " + std::string(parsed.description()) + " at byte " +
                       std::to_string(parsed.offset));
    }
    const pugi::xml_node root = doc.document_element();
    const std::string rootName = root.name();
    if (rootName == "MRML" || rootName == "VolumeProperty") {
      out.format = "slicer-presets";
      auto one = [&](const pugi::xml_node& vp) {
        const std::string name = vp.attribute("name").as_string("unnamed");
        const std::string where = path + ": VolumeProperty " + name;
        if (!vp.attribute("scalarOpacity") || !vp.attribute("colorTransfer")) {
          throw InputError(where + ": missing scalarOpacity or colorTransfer");
        }
        TransferFunction tf = fromSlicerCurves(
            name,
            parseNumbers(vp.attribute("scalarOpacity").as_string(), where + ": scalarOpacity"),
            parseNumbers(vp.attribute("colorTransfer").as_string(), where + ": colorTransfer"),
            where);
        auto attr = [&](const char* key) {
          return parseNumbers(vp.attribute(key).as_string(""), where + ": " + key);
        };
        tf.shading = slicerShading(where, std::string(vp.attribute("shade").as_string("0")) == "1",
                                   attr("ambient"), attr("diffuse"), attr("specular"),
                                   attr("specularPower"));
        if (vp.attribute("gradientOpacity")) {
          setSlicerGradientOpacity(tf, attr("gradientOpacity"), where);
        }
        out.tfs.push_back(std::move(tf));
      };
      if (rootName == "VolumeProperty") {
        one(root);
      }
      for (pugi::xml_node vp = root.child("VolumeProperty"); vp;
           vp = vp.next_sibling("VolumeProperty")) {
        one(vp);
      }
      if (out.tfs.empty()) {
        throw InputError(path + ": no VolumeProperty elements");
      }
      return out;
    }
    if (rootName == "VoreenData" || rootName == "TransFuncIntensity") {
      out.format = "voreen";
      const pugi::xml_node node =
          rootName == "TransFuncIntensity" ? root : root.child("TransFuncIntensity");
      if (!node) {
        throw InputError(
            path + ": VoreenData without TransFuncIntensity (only 1D intensity TFs are supported)");
      }
      out.tfs.push_back(fromVoreen(node, path, out.warnings));
      return out;
    }
    if (root.child("Points")) {
      out.format = "inviwo";
      out.tfs.push_back(fromInviwo(root, path, volumeDims, out.warnings));
      return out;
    }
    throw InputError(path + ": XML root <" + rootName +
                     "> is not a transfer function TF Studio reads "
                     "(Slicer MRML/VolumeProperty, Voreen TransFuncIntensity, Inviwo Points)");
  }
  if (ext == ".2dt") {
    out.format = "imagevis3d-2dt";
    out.tfs.push_back(detail::from2dt(text, path, volumeGradientMax, out.warnings));
    return out;
  }
  if (std::isdigit(static_cast<unsigned char>(c)) != 0 && ext != ".vp") {
    out.format = "imagevis3d-1dt";
    out.tfs.push_back(from1dt(text, path));
    return out;
  }
  if (ext == ".vp" || std::isdigit(static_cast<unsigned char>(c)) != 0) {
    out.format = "slicer-vp";
    out.tfs.push_back(fromSlicerVp(text, path));
    return out;
  }
  throw InputError(
      path +
      ": not a transfer function TF Studio reads (tfstudio JSON, ParaView JSON, Slicer .vp or "
      "presets.xml, Inviwo .itf, Voreen .tfi, ImageVis3D .1dt or .2dt)");
}

bool needsVolumeGradientMax(const std::string& spec) { return lowerExtension(spec) == ".2dt"; }

TransferFunction loadAnyTransferFunction(const std::string& spec,
                                         std::vector<std::string>* warnings,
                                         std::array<int, 3> volumeDims, double volumeGradientMax) {
  std::string path = spec;
  std::string name;
  std::error_code ec;
  if (!fs::exists(spec, ec)) {
    const auto hash = spec.rfind('#');
    if (hash != std::string::npos && fs::exists(spec.substr(0, hash), ec)) {
      path = spec.substr(0, hash);
      name = spec.substr(hash + 1);
    }
  }
  // A .1dt file starting with its count would also parse as .vp: the extension decides there.
  TfImport imp = importTransferFunctions(path, volumeDims, volumeGradientMax);
  const TransferFunction* pick = name.empty() ? &imp.tfs.front() : nullptr;
  for (const auto& tf : imp.tfs) {
    if (pick == nullptr && tf.name == name) {
      pick = &tf;
    }
  }
  if (pick != nullptr) {
    if (warnings != nullptr) {
      // Only what concerns the map picked (warnings of a map start with its name).
      warnings->clear();
      for (const auto& w : imp.warnings) {
        const bool ofAMap =
            std::any_of(imp.tfs.begin(), imp.tfs.end(),
                        [&](const TransferFunction& t) { return w.rfind(t.name + ": ", 0) == 0; });
        if (!ofAMap || w.rfind(pick->name + ": ", 0) == 0) {
          warnings->push_back(w);
        }
      }
    }
    return *pick;
  }
  // Names that contain what was typed (any case) first, then the others, up to 60.
  std::vector<std::string> names;
  const std::string typed = detail::lower(name);
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& tf : imp.tfs) {
      const bool close = !typed.empty() && detail::lower(tf.name).find(typed) != std::string::npos;
      if (close == (pass == 0)) {
        names.push_back(tf.name);
      }
    }
  }
  std::string list;
  constexpr std::size_t kMaxNames = 60;
  for (std::size_t i = 0; i < names.size() && i < kMaxNames; ++i) {
    list += (i ? ", " : "") + names[i];
  }
  throw InputError(path + ": no transfer function named '" + name + "' (it has " +
                   std::to_string(imp.tfs.size()) + ": " + list +
                   (names.size() > kMaxNames ? ", ..." : "") + ")");
}

}  // namespace tfs

namespace tfs {

bool usePresetRange(TransferFunction& tf) {
  const auto it = tf.extra.find(kPresetRangeKey);
  if (it == tf.extra.end() || tf.space != TfSpace::Normalized) {
    return false;
  }
  const nlohmann::json range = nlohmann::json::parse(it->second, nullptr, false);
  if (!range.is_array() || range.size() != 2 || !range[0].is_number() || !range[1].is_number()) {
    return false;
  }
  const double lo = range[0].get<double>();
  const double hi = range[1].get<double>();
  if (!(std::isfinite(lo) && std::isfinite(hi) && hi > lo)) {
    return false;
  }
  // The import's own mapping, inverted: x = lo + t (hi - lo) for every position, widths scaled.
  auto at = [&](double t) { return tf.toDataX(t, lo, hi); };
  for (ColorPoint& p : tf.color) {
    p.x = at(p.x);
  }
  for (OpacityPoint& p : tf.opacity) {
    p.x = at(p.x);
  }
  for (GaussianBump& b : tf.gaussians) {
    b.center = at(b.center);
    b.width *= hi - lo;
  }
  tf.space = TfSpace::Data;
  tf.extra.erase(it);
  tf.markChanged();
  return true;
}

}  // namespace tfs
