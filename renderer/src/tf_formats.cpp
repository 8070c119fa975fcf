// Transfer-function import/export for ParaView, Slicer, Inviwo, Voreen and ImageVis3D files.
#include "tfs/tf_formats.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/common.hpp>
#include <pugixml.hpp>
#include <sstream>

#include "tfs/error.h"
#include "tfs/preset_io.h"

namespace tfs {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open transfer function file");
  }
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string lowerExt(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

/// Drops points whose x repeats (keeps the last value at that x) and sorts; other tools allow
/// duplicates to make steps, ours needs strictly increasing x: a duplicate becomes a point a hair
/// to the right.
template <typename Point>
void makeStrictlyIncreasing(std::vector<Point>& pts) {
  std::stable_sort(pts.begin(), pts.end(),
                   [](const Point& a, const Point& b) { return a.x < b.x; });
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (!(pts[i].x > pts[i - 1].x)) {
      const double span = std::max(1.0, std::abs(pts.back().x - pts.front().x));
      pts[i].x = pts[i - 1].x + span * 1e-9;
    }
  }
}

void finish(TransferFunction& tf, const std::string& where) {
  makeStrictlyIncreasing(tf.color);
  makeStrictlyIncreasing(tf.opacity);
  for (auto& c : tf.color) {
    c.rgb = glm::clamp(c.rgb, 0.0, 1.0);
  }
  for (auto& o : tf.opacity) {
    o.alpha = std::clamp(o.alpha, 0.0, 1.0);
  }
  if (tf.opacity.empty()) {
    tf.opacity = {{tf.color.empty() ? 0.0 : tf.color.front().x, 0.0},
                  {tf.color.empty() ? 1.0 : tf.color.back().x, 0.5}};
  }
  if (tf.color.empty()) {
    tf.color = {{tf.opacity.front().x, glm::dvec3(1.0)}};
  }
  tf.validate(where);
}

std::vector<double> numbers(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  std::vector<double> out;
  std::string w;
  while (in >> w) {
    try {
      std::size_t used = 0;
      out.push_back(std::stod(w, &used));
      if (used != w.size()) {
        throw std::invalid_argument(w);
      }
    } catch (const std::exception&) {
      throw InputError(where + ": '" + w + "' is not a number");
    }
  }
  return out;
}

// ---- VTK piecewise function with midpoint and sharpness (vtkPiecewiseFunction::GetValue) ----
double vtkSegment(double v1, double v2, double s, double midpoint, double sharpness) {
  s = s < midpoint ? 0.5 * s / midpoint : 0.5 + 0.5 * (s - midpoint) / (1.0 - midpoint);
  if (sharpness > 0.99) {
    return s < 0.5 ? v1 : v2;
  }
  if (sharpness < 0.01) {
    return (1.0 - s) * v1 + s * v2;
  }
  s = s < 0.5 ? 0.5 * std::pow(2.0 * s, 1.0 + 10.0 * sharpness)
              : 1.0 - 0.5 * std::pow(2.0 * (1.0 - s), 1.0 + 10.0 * sharpness);
  const double ss = s * s;
  const double sss = ss * s;
  const double h1 = 2 * sss - 3 * ss + 1;
  const double h2 = -2 * sss + 3 * ss;
  const double h3 = sss - 2 * ss + s;
  const double h4 = sss - ss;
  const double t = (1.0 - sharpness) * (v2 - v1);
  return h1 * v1 + h2 * v2 + h3 * t + h4 * t;
}

// ---- ParaView ----
TransferFunction fromParaView(const json& m, const std::string& where,
                              std::vector<std::string>& warnings) {
  TransferFunction tf;
  tf.name = m.value("Name", fs::path(where).stem().string());
  tf.space = TfSpace::Normalized;
  const std::string at = where + ": " + tf.name;
  std::vector<double> rgb;
  if (auto it = m.find("RGBPoints"); it != m.end()) {
    if (!it->is_array()) {
      throw InputError(at + ": RGBPoints: expected an array of numbers");
    }
    for (const auto& v : *it) {
      if (!v.is_number()) {
        throw InputError(at + ": RGBPoints: expected numbers, got " + v.dump());
      }
      rgb.push_back(v.get<double>());
    }
    if (rgb.size() % 4 != 0 || rgb.empty()) {
      throw InputError(at + ": RGBPoints: " + std::to_string(rgb.size()) +
                       " values; expected groups of x, r, g, b");
    }
  }
  std::vector<double> pts;
  if (auto it = m.find("Points"); it != m.end() && it->is_array()) {
    for (const auto& v : *it) {
      if (!v.is_number()) {
        throw InputError(at + ": Points: expected numbers, got " + v.dump());
      }
      pts.push_back(v.get<double>());
    }
    if (pts.size() % 4 != 0) {
      throw InputError(at + ": Points: " + std::to_string(pts.size()) +
                       " values; expected groups of x, alpha, midpoint, sharpness");
    }
  }
  if (rgb.empty()) {
    auto it = m.find("IndexedColors");
    if (it == m.end() || !it->is_array() || it->empty() || it->size() % 3 != 0) {
      throw InputError(at + ": neither RGBPoints nor IndexedColors: nothing to import");
    }
    // A categorical map: colour i at value i (or the Annotations' values), as steps.
    std::vector<double> values;
    if (auto an = m.find("Annotations"); an != m.end() && an->is_array()) {
      for (std::size_t i = 0; i + 1 < an->size(); i += 2) {
        const auto& v = (*an)[i];
        values.push_back(v.is_number() ? v.get<double>() : std::atof(v.get<std::string>().c_str()));
      }
    }
    const std::size_t n = it->size() / 3;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = i < values.size() ? values[i] : static_cast<double>(i);
      const glm::dvec3 c((*it)[3 * i].get<double>(), (*it)[3 * i + 1].get<double>(),
                         (*it)[3 * i + 2].get<double>());
      rgb.insert(rgb.end(), {x - 0.49, c.r, c.g, c.b, x + 0.49, c.r, c.g, c.b});
    }
    tf.space = TfSpace::Data;
    warnings.push_back(tf.name +
                       ": indexed (categorical) colours imported as steps at their values");
  }
  const std::string space = m.value("ColorSpace", "RGB");
  if (space != "RGB") {
    warnings.push_back(tf.name + ": ColorSpace " + space +
                       " approximated by RGB interpolation between the points");
  }
  double lo = rgb[0];
  double hi = rgb[0];
  for (std::size_t i = 0; i < rgb.size(); i += 4) {
    lo = std::min(lo, rgb[i]);
    hi = std::max(hi, rgb[i]);
  }
  for (std::size_t i = 0; i < pts.size(); i += 4) {
    lo = std::min(lo, pts[i]);
    hi = std::max(hi, pts[i]);
  }
  // ParaView rescales a preset to the data range when it is applied: do the same (normalized).
  auto nx = [&](double x) {
    return tf.space == TfSpace::Data ? x : (hi > lo ? (x - lo) / (hi - lo) : 0.0);
  };
  for (std::size_t i = 0; i < rgb.size(); i += 4) {
    tf.color.push_back({nx(rgb[i]), {rgb[i + 1], rgb[i + 2], rgb[i + 3]}});
  }
  if (pts.empty()) {
    tf.opacity = {{nx(lo), 0.0}, {nx(hi), 0.5}};
  } else {
    bool shaped = false;
    for (std::size_t i = 0; i < pts.size(); i += 4) {
      shaped |= std::abs(pts[i + 2] - 0.5) > 1e-9 || pts[i + 3] > 1e-9;
    }
    for (std::size_t i = 0; i < pts.size(); i += 4) {
      tf.opacity.push_back({nx(pts[i]), pts[i + 1]});
      if (shaped && i + 4 < pts.size()) {
        // Midpoint and sharpness shape the segment to the next point: sample it (16 pieces).
        for (int k = 1; k < 16; ++k) {
          const double s = k / 16.0;
          tf.opacity.push_back({nx(pts[i] + s * (pts[i + 4] - pts[i])),
                                vtkSegment(pts[i + 1], pts[i + 5], s,
                                           std::clamp(pts[i + 2], 1e-3, 1.0 - 1e-3), pts[i + 3])});
        }
      }
    }
    if (shaped) {
      warnings.push_back(tf.name +
                         ": opacity midpoint/sharpness followed with 16 linear pieces per segment");
    }
  }
  finish(tf, at);
  return tf;
}

// ---- Slicer ----
TransferFunction fromSlicerCurves(const std::string& name, const std::vector<double>& opacity,
                                  const std::vector<double>& color, const std::string& where) {
  TransferFunction tf;
  tf.name = name;
  tf.space = TfSpace::Data;
  if (opacity.empty() || static_cast<std::size_t>(opacity[0]) != opacity.size() - 1 ||
      (opacity.size() - 1) % 2 != 0) {
    throw InputError(
        where + ": scalarOpacity: expected a count followed by that many values (x, alpha pairs)");
  }
  if (color.empty() || static_cast<std::size_t>(color[0]) != color.size() - 1 ||
      (color.size() - 1) % 4 != 0) {
    throw InputError(where +
                     ": colorTransfer: expected a count followed by that many values (x, r, g, b)");
  }
  for (std::size_t i = 1; i + 1 < opacity.size(); i += 2) {
    tf.opacity.push_back({opacity[i], opacity[i + 1]});
  }
  for (std::size_t i = 1; i + 3 < color.size(); i += 4) {
    tf.color.push_back({color[i], {color[i + 1], color[i + 2], color[i + 3]}});
  }
  finish(tf, where);
  return tf;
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
      fromSlicerCurves(fs::path(path).stem().string(), numbers(lines[6], path + ": line 7"),
                       numbers(lines[8], path + ": line 9"), path);
  tf.extra["slicer.shade"] = lines[1] == "1";
  return tf;
}

// ---- 1dt ----
TransferFunction from1dt(const std::string& text, const std::string& path) {
  const auto v = numbers(text, path);
  if (v.empty() || v[0] < 1 || v[0] != std::floor(v[0])) {
    throw InputError(path + ": line 1: expected the number of entries");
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
  finish(tf, path);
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
  finish(tf, path);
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
  tf.extra["inviwo.referenceSamples"] = 150;
  finish(tf, path);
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

}  // namespace

TfImport importTransferFunctions(const std::string& path, std::array<int, 3> volumeDims) {
  const std::string text = readText(path);
  const std::string ext = lowerExt(path);
  TfImport out;
  const auto first = text.find_first_not_of(" \t\r\n\xef\xbb\xbf");
  if (first == std::string::npos) {
    throw InputError(path + ": the file is empty");
  }
  const char c = text[first];
  if (c == '{' || c == '[') {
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
            name, numbers(vp.attribute("scalarOpacity").as_string(), where + ": scalarOpacity"),
            numbers(vp.attribute("colorTransfer").as_string(), where + ": colorTransfer"), where);
        tf.extra["slicer.shade"] = std::string(vp.attribute("shade").as_string("0")) == "1";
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
      "presets.xml, Inviwo .itf, Voreen .tfi, ImageVis3D .1dt)");
}

TransferFunction loadAnyTransferFunction(const std::string& spec,
                                         std::vector<std::string>* warnings,
                                         std::array<int, 3> volumeDims) {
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
  TfImport imp = importTransferFunctions(path, volumeDims);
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
  std::string some;
  for (std::size_t i = 0; i < imp.tfs.size() && i < 5; ++i) {
    some += (i ? ", " : "") + imp.tfs[i].name;
  }
  throw InputError(path + ": no transfer function named '" + name + "' (it has " +
                   std::to_string(imp.tfs.size()) + ": " + some +
                   (imp.tfs.size() > 5 ? ", ..." : "") + ")");
}

namespace {
double toData(const TransferFunction& tf, double x, double lo, double hi) {
  return tf.space == TfSpace::Normalized ? lo + x * (hi - lo) : x;
}
}  // namespace

std::string exportParaViewJson(const TransferFunction& tf, double lo, double hi) {
  json rgb = json::array();
  for (const auto& c : tf.color) {
    rgb.insert(rgb.end(), {toData(tf, c.x, lo, hi), c.rgb.r, c.rgb.g, c.rgb.b});
  }
  json pts = json::array();
  std::vector<double> xs;
  for (const auto& o : tf.opacity) {
    xs.push_back(o.x);
  }
  if (!tf.gaussians.empty()) {
    // Gaussians have no ParaView equivalent: sample the summed curve densely.
    const double a = std::min(tf.opacity.front().x, tf.color.front().x);
    const double b = std::max(tf.opacity.back().x, tf.color.back().x);
    for (int i = 0; i <= 256; ++i) {
      xs.push_back(a + (b - a) * i / 256.0);
    }
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  }
  for (double x : xs) {
    pts.insert(pts.end(), {toData(tf, x, lo, hi), tf.sampleOpacity(x), 0.5, 0.0});
  }
  json m = {{"Name", tf.name},
            {"ColorSpace", "RGB"},
            {"RGBPoints", rgb},
            {"Points", pts},
            {"tfstudio.referenceStep", tf.referenceStep}};
  return json::array({m}).dump(2) + "\n";
}

std::string export1dt(const TransferFunction& tf, int n, double lo, double hi) {
  std::ostringstream out;
  out.precision(9);
  n = std::max(n, 2);
  out << n << "\n";
  for (int i = 0; i < n; ++i) {
    const double v = lo + (hi - lo) * i / (n - 1);
    const double x = tf.toTfX(v, lo, hi);
    const glm::dvec4 s = tf.sample(x);
    out << s.r << " " << s.g << " " << s.b << " " << s.a << "\n";
  }
  return out.str();
}

void exportTransferFunction(const TransferFunction& tf, const std::string& path, double lo,
                            double hi) {
  const std::string ext = lowerExt(path);
  if (ext == ".1dt") {
    writeFileAtomically(path, export1dt(tf, 256, lo, hi));
  } else if (ext == ".json") {
    writeFileAtomically(path, exportParaViewJson(tf, lo, hi));
  } else {
    throw InputError(path + ": export formats are .json (ParaView) and .1dt (ImageVis3D)");
  }
}

}  // namespace tfs
