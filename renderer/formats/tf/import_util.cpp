// Helpers the TF importers share; see import_util.h.
#include "renderer/formats/tf/import_util.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <glm/common.hpp>

#include "renderer/core/error.h"
#include "renderer/core/files.h"

namespace tfs::detail {

std::string readText(const std::string& path) { return readTextFile(path, "transfer function"); }

namespace {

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

}  // namespace

void finishImportedTf(TransferFunction& tf, const std::string& where) {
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

std::vector<double> parseNumbers(const std::string& text, const std::string& where) {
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

}  // namespace tfs::detail
