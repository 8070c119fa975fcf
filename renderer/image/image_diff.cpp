// Differences of two rendered images; see image_diff.h.
#include "renderer/image/image_diff.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "renderer/core/error.h"

namespace tfs {

glm::vec3 heatColour(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return {static_cast<float>(std::min(1.0, 3.0 * t)),
          static_cast<float>(std::clamp(3.0 * t - 1.0, 0.0, 1.0)),
          static_cast<float>(std::clamp(3.0 * t - 2.0, 0.0, 1.0))};
}

DiffStats diffImages(const std::vector<float>& a, const std::vector<float>& b, double scale,
                     std::vector<float>* heat) {
  if (a.size() != b.size() || a.size() % 4 != 0) {
    throw Error("diffImages: images of " + std::to_string(a.size() / 4) + " and " +
                std::to_string(b.size() / 4) + " RGBA pixels cannot be compared");
  }
  DiffStats s;
  const std::size_t n = a.size() / 4;
  if (heat != nullptr) {
    heat->assign(n * 4, 0.0f);
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double d = 0.0;
    for (int c = 0; c < 3; ++c) {
      d = std::max(d, static_cast<double>(std::abs(a[i * 4 + c] - b[i * 4 + c])));
    }
    s.maxAbs = std::max(s.maxAbs, d);
    sum += d;
    if (heat != nullptr) {
      const glm::vec3 h = heatColour(d / std::max(scale, 1e-12));
      float* o = heat->data() + i * 4;
      o[0] = h.r;
      o[1] = h.g;
      o[2] = h.b;
      o[3] = 1.0f;
    }
  }
  s.meanAbs = n > 0 ? sum / static_cast<double>(n) : 0.0;
  return s;
}

}  // namespace tfs
