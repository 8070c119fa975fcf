// Label maps and tables: the checks, the distinct colours and the mask rule of docs/contract.md §9.
#include "renderer/volume/labels.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>

#include "renderer/core/error.h"

namespace tfs {

std::optional<LabelMode> parseLabelMode(const std::string& name) {
  for (int i = 0; i < 2; ++i) {
    if (name == kLabelModeNames[i]) {
      return static_cast<LabelMode>(i);
    }
  }
  return std::nullopt;
}

namespace {

std::uint64_t nextLabelStamp() {
  static std::atomic<std::uint64_t> next{1};
  return next++;
}

/// Voxel (x, y, z)'s centre in patient millimetres.
glm::dvec3 patientPoint(const Volume& v, double x, double y, double z) {
  return v.origin + v.directions * (glm::dvec3(x, y, z) * v.spacing);
}

std::string dimsText(const std::array<int, 3>& d) {
  return std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]);
}

void checkGrid(const Volume& labels, const Volume& intensity, LabelMap& map) {
  const std::string both = labels.source + " and " + intensity.source;
  if (labels.dims != intensity.dims) {
    throw InputError(labels.source + ": the label map is " + dimsText(labels.dims) +
                     " voxels but the volume " + intensity.source + " is " +
                     dimsText(intensity.dims) + ": a label map must lie on the volume's grid");
  }
  constexpr double kTolerance = 1e-3;  // mm (docs/contract.md §9)
  if (labels.oriented && intensity.oriented) {
    double worst = 0.0;
    for (int c = 0; c < 8; ++c) {
      const double x = (c & 1) != 0 ? intensity.dims[0] - 1 : 0;
      const double y = (c & 2) != 0 ? intensity.dims[1] - 1 : 0;
      const double z = (c & 4) != 0 ? intensity.dims[2] - 1 : 0;
      worst = std::max(
          worst, glm::length(patientPoint(labels, x, y, z) - patientPoint(intensity, x, y, z)));
    }
    if (!(worst <= kTolerance)) {
      char text[160];
      std::snprintf(text, sizeof text,
                    ": the grids differ by up to %.4g mm at the box's corners (at most 1e-3 mm "
                    "allowed): a label map must lie on the volume's grid",
                    worst);
      throw InputError(labels.source + " and " + intensity.source + text);
    }
    return;
  }
  if (!labels.oriented && intensity.oriented) {
    map.warnings.push_back(labels.source +
                           ": the label map has no orientation; it is taken on the grid of " +
                           intensity.source);
    return;
  }
  const glm::dvec3 d = glm::abs(labels.spacing - intensity.spacing);
  if (!(std::max({d.x, d.y, d.z}) <= kTolerance)) {
    char text[200];
    std::snprintf(text, sizeof text,
                  ": the spacings differ (%g x %g x %g mm against %g x %g x %g mm): a label map "
                  "must lie on the volume's grid",
                  labels.spacing.x, labels.spacing.y, labels.spacing.z, intensity.spacing.x,
                  intensity.spacing.y, intensity.spacing.z);
    throw InputError(both + text);
  }
  if (labels.oriented) {
    map.warnings.push_back(intensity.source + " has no orientation; the orientation of " +
                           labels.source + " is not used");
  }
}

}  // namespace

LabelMap labelMapFromVolume(const Volume& labels, const Volume& intensity) {
  LabelMap map;
  map.source = labels.source;
  checkGrid(labels, intensity, map);
  map.dims = labels.dims;
  const std::size_t n = labels.voxelCount();
  map.ids.resize(n);
  std::vector<bool> seen(kMaxLabelId + 1, false);
  std::size_t i = 0;
  for (int z = 0; z < labels.dims[2]; ++z) {
    for (int y = 0; y < labels.dims[1]; ++y) {
      for (int x = 0; x < labels.dims[0]; ++x, ++i) {
        const double v = labels.value(x, y, z);
        if (!(v >= 0.0 && v <= kMaxLabelId && v == std::floor(v))) {
          char text[200];
          std::snprintf(text, sizeof text,
                        ": voxel (%d, %d, %d) holds %g; a label map holds integer ids 0..%d", x, y,
                        z, v, kMaxLabelId);
          throw InputError(labels.source + text);
        }
        const auto id = static_cast<std::uint16_t>(v);
        map.ids[i] = id;
        seen[id] = true;
      }
    }
  }
  for (int id = 0; id <= kMaxLabelId; ++id) {
    if (seen[static_cast<std::size_t>(id)]) {
      map.present.push_back(id);
    }
  }
  map.stamp = nextLabelStamp();
  return map;
}

glm::dvec3 distinctLabelColour(int id) {
  // Hue by the golden angle; saturation and value alternate a little so that ids far apart in
  // hue but near in number still differ.
  const double h = std::fmod(static_cast<double>(id) * 0.618033988749895, 1.0) * 6.0;
  const double s = (id % 2 == 0) ? 0.65 : 0.85;
  const double v = (id % 3 == 0) ? 0.85 : 0.95;
  const int sector = static_cast<int>(h) % 6;
  const double f = h - std::floor(h);
  const double p = v * (1.0 - s);
  const double q = v * (1.0 - s * f);
  const double t = v * (1.0 - s * (1.0 - f));
  switch (sector) {
    case 0:
      return {v, t, p};
    case 1:
      return {q, v, p};
    case 2:
      return {p, v, t};
    case 3:
      return {p, q, v};
    case 4:
      return {t, p, v};
    default:
      return {v, p, q};
  }
}

LabelTable completeLabelTable(const LabelTable& table, const LabelMap& map) {
  LabelTable out = table;
  for (const int id : map.present) {
    if (out.entries.contains(id)) {
      continue;
    }
    LabelEntry e;
    if (id == 0) {
      e.name = "Background";
      e.visible = false;
    } else {
      e.name = "Label " + std::to_string(id);
      e.colour = distinctLabelColour(id);
    }
    out.entries.emplace(id, e);
  }
  return out;
}

glm::vec4 labelLookup(const LabelTable& table, int id) {
  const auto it = table.entries.find(id);
  if (it == table.entries.end()) {
    return {-1.0f, -1.0f, -1.0f, 0.0f};
  }
  const LabelEntry& e = it->second;
  const glm::vec3 c = e.colour ? glm::vec3(*e.colour) : glm::vec3(-1.0f);
  return {c, e.visible ? static_cast<float>(std::clamp(e.opacity, 0.0, 1.0)) : 0.0f};
}

std::vector<float> labelTableTexels(const LabelTable& table, int maxId, int& rows) {
  rows = maxId / kLabelTableWidth + 1;
  std::vector<float> texels(static_cast<std::size_t>(rows) * kLabelTableWidth * 4);
  for (int id = 0; id < rows * kLabelTableWidth; ++id) {
    const glm::vec4 l = labelLookup(table, id);
    for (int c = 0; c < 4; ++c) {
      texels[static_cast<std::size_t>(id) * 4 + static_cast<std::size_t>(c)] = l[c];
    }
  }
  return texels;
}

int labelAt(const LabelMap& map, const glm::dvec3& tc) {
  std::array<int, 3> v{};
  for (int a = 0; a < 3; ++a) {
    // Voxel i's centre is at (i + 0.5) / n: the nearest is floor(tc · n), the boundary halfway.
    const double i = std::floor(tc[a] * map.dims[static_cast<std::size_t>(a)]);
    v[static_cast<std::size_t>(a)] =
        static_cast<int>(std::clamp(i, 0.0, map.dims[static_cast<std::size_t>(a)] - 1.0));
  }
  return map.at(v[0], v[1], v[2]);
}

glm::dvec4 applyLabel(const glm::dvec4& e, const glm::vec4& l, double ratio, bool associated) {
  const double m = l.a;
  if (!(m > 0.0)) {
    return glm::dvec4(0.0);
  }
  const bool hasColour = l.r >= 0.0f;
  if (m >= 1.0 && !hasColour) {
    return e;
  }
  double a = e.a;
  if (m < 1.0) {
    // Back to the reference step's α, scaled by m, and corrected again: α = α_TF·m holds at the
    // reference step, so opacity correction keeps its invariance.
    const double alphaRef = 1.0 - std::pow(1.0 - e.a, 1.0 / ratio);
    a = 1.0 - std::pow(1.0 - m * alphaRef, ratio);
  }
  glm::dvec3 c;
  if (hasColour) {
    c = glm::dvec3(l.r, l.g, l.b);
  } else if (associated) {
    c = e.a > 0.0 ? glm::dvec3(e) / e.a : glm::dvec3(0.0);
  } else {
    c = glm::dvec3(e);
  }
  return {associated ? c * a : c, a};
}

}  // namespace tfs
