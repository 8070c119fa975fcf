// The baked tables read as the GPU's linear textures read them; see table_lookup.h.
#include "renderer/render/table_lookup.h"

#include <algorithm>
#include <cmath>

namespace tfs {

glm::dvec4 lookupTable(const BakedTable& table, double data) {
  if (!std::isfinite(data)) {
    return glm::dvec4(0.0);
  }
  const double x = std::clamp((data - table.lo) / (table.hi - table.lo) * (table.size - 1), 0.0,
                              static_cast<double>(table.size - 1));
  const int i0 = static_cast<int>(std::floor(x));
  const int i1 = std::min(i0 + 1, table.size - 1);
  const double f = x - i0;
  glm::dvec4 out;
  for (int c = 0; c < 4; ++c) {
    const double a = table.rgba[static_cast<std::size_t>(i0) * 4 + static_cast<std::size_t>(c)];
    const double b = table.rgba[static_cast<std::size_t>(i1) * 4 + static_cast<std::size_t>(c)];
    out[c] = a + (b - a) * f;
  }
  return out;
}

glm::dvec4 lookupTable2D(const BakedTable2D& table, double data, double g) {
  if (!std::isfinite(data) || !std::isfinite(g)) {
    return glm::dvec4(0.0);
  }
  const double x = std::clamp((data - table.lo) / (table.hi - table.lo) * (table.nv - 1), 0.0,
                              static_cast<double>(table.nv - 1));
  const double y =
      std::clamp(g / table.gHi * (table.ng - 1), 0.0, static_cast<double>(table.ng - 1));
  const int i0 = static_cast<int>(std::floor(x));
  const int j0 = static_cast<int>(std::floor(y));
  const int i1 = std::min(i0 + 1, table.nv - 1);
  const int j1 = std::min(j0 + 1, table.ng - 1);
  const double fx = x - i0;
  const double fy = y - j0;
  auto at = [&](int i, int j, int c) {
    return static_cast<double>(
        table.rgba[(static_cast<std::size_t>(j) * static_cast<std::size_t>(table.nv) +
                    static_cast<std::size_t>(i)) *
                       4 +
                   static_cast<std::size_t>(c)]);
  };
  glm::dvec4 out;
  for (int c = 0; c < 4; ++c) {
    const double lo = at(i0, j0, c) + (at(i1, j0, c) - at(i0, j0, c)) * fx;
    const double hi = at(i0, j1, c) + (at(i1, j1, c) - at(i0, j1, c)) * fx;
    out[c] = lo + (hi - lo) * fy;
  }
  return out;
}

glm::dvec3 tableMapping(const std::array<double, 2>& domain, double a, double b, int tableSize) {
  const auto n = static_cast<double>(tableSize);
  const double k = (n - 1.0) / (n * (domain[1] - domain[0]));
  glm::dvec3 map(a * k, (b - domain[0]) * k + 0.5 / n, 1.0);
  if (map.x != 0.0 && std::abs(map.x) < 0x1p-60) {
    map.z = 0x1p-64;
    map.x /= map.z;
  }
  return map;
}

}  // namespace tfs
