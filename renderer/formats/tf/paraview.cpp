// Import of ParaView/VTK colour-map JSON (one map; the file-level dispatch is in tf_formats.cpp):
// RGBPoints and Points, with VTK's midpoint/sharpness formula followed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "renderer/core/error.h"
#include "renderer/formats/tf/color_space.h"
#include "renderer/formats/tf/import_util.h"
#include "renderer/formats/tf/tf_formats.h"

namespace tfs::detail {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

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

/// A categorical map's RGBPoints: colour i at value i (or the Annotations' values), as steps.
std::vector<double> indexedColorPoints(const json& m, const std::string& at) {
  std::vector<double> rgb;
  auto it = m.find("IndexedColors");
  if (it == m.end() || !it->is_array() || it->empty() || it->size() % 3 != 0) {
    throw InputError(at + ": neither RGBPoints nor IndexedColors: nothing to import");
  }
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
  return rgb;
}

/// ParaView's RGBPoints (x, r, g, b, ...) in `rgb`, for a map in `space`: Lab and Diverging
/// curves followed by stops added between the points (TF Studio's colour curve is linear in
/// RGB); other spaces approximated by RGB, with a note.
void followColorSpace(const std::string& space, const std::string& name, std::vector<double>& rgb,
                      std::vector<std::string>& warnings) {
  if (space == "Lab" || space == "Diverging") {
    std::vector<ColorPoint> stops;
    for (std::size_t i = 0; i + 3 < rgb.size(); i += 4) {
      stops.push_back({rgb[i], {rgb[i + 1], rgb[i + 2], rgb[i + 3]}});
    }
    const std::vector<ColorPoint> dense = resampleColors(
        space == "Lab" ? ColorSpace::Lab : ColorSpace::Diverging, stops, 0.5 / 255.0);
    rgb.clear();
    for (const ColorPoint& p : dense) {
      rgb.insert(rgb.end(), {p.x, p.rgb.r, p.rgb.g, p.rgb.b});
    }
    // One text per kind (the browser groups the notes of many maps by it).
    warnings.push_back(name + ": ColorSpace " + space +
                       " followed by stops added between the points (within 0.5/255 of "
                       "ParaView's curve per channel)");
  } else if (space != "RGB") {
    warnings.push_back(name + ": ColorSpace " + space +
                       " approximated by RGB interpolation between the points");
  }
}

}  // namespace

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
    rgb = indexedColorPoints(m, at);
    tf.space = TfSpace::Data;
    warnings.push_back(tf.name +
                       ": indexed (categorical) colours imported as steps at their values");
  }
  followColorSpace(m.value("ColorSpace", "RGB"), tf.name, rgb, warnings);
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
  // ParaView rescales a preset to the data range when it is applied: do the same (normalized),
  // keeping the file's range for "use preset range" (usePresetRange).
  auto nx = [&](double x) { return tf.toTfX(x, lo, hi); };
  if (tf.space == TfSpace::Normalized && hi > lo) {
    char range[96];
    std::snprintf(range, sizeof range, "[%.17g, %.17g]", lo, hi);
    tf.extra[kPresetRangeKey] = range;
  }
  for (std::size_t i = 0; i < rgb.size(); i += 4) {
    tf.color.push_back({nx(rgb[i]), {rgb[i + 1], rgb[i + 2], rgb[i + 3]}});
  }
  if (pts.empty()) {
    tf.opacity = {{nx(lo), 0.0}, {nx(hi), 0.5}};
    // A colour map only: the preset browser applies it to the colour curve alone.
    tf.extra["tfstudio.kind"] = "\"colormap\"";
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
  finishImportedTf(tf, at);
  return tf;
}

}  // namespace tfs::detail
