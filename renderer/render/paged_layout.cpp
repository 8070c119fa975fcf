// The bricks of a multiresolution volume and the levels a view needs of them.
#include "renderer/render/paged_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace tfs {

PagedLayout PagedLayout::plan(const std::vector<std::array<int, 3>>& levelDims, int brick) {
  PagedLayout p;
  p.brick = brick;
  const std::size_t n = std::min<std::size_t>(levelDims.size(), kMaxLevels);
  int offset = 0;
  for (std::size_t k = 0; k < n; ++k) {
    PagedLevel l;
    l.dims = levelDims[k];
    for (int a = 0; a < 3; ++a) {
      const auto i = static_cast<std::size_t>(a);
      l.grid[i] = std::max(1, (l.dims[i] - 1 + brick - 1) / brick);
      l.scale[a] = static_cast<double>(levelDims[0][i]) / std::ldexp(1.0, static_cast<int>(k));
    }
    p.levels.push_back(l);
  }
  offset = p.levels.empty() ? 0 : p.levels[0].brickCount();  // the wanted levels come first
  for (PagedLevel& l : p.levels) {
    l.offset = offset;
    offset += l.brickCount();
  }
  return p;
}

int PagedLayout::pageEntries() const {
  return levels.empty() ? 0 : levels.back().offset + levels.back().brickCount();
}

int PagedLayout::entry(const BrickKey& k) const {
  const PagedLevel& l = levels[static_cast<std::size_t>(k.level)];
  return l.offset + k.brick[0] + l.grid[0] * (k.brick[1] + l.grid[1] * k.brick[2]);
}

std::array<int, 3> PagedLayout::brickOrigin(const BrickKey& k) const {
  return {k.brick[0] * brick, k.brick[1] * brick, k.brick[2] * brick};
}

std::array<int, 3> PagedLayout::brickVoxels(const BrickKey& k) const {
  const PagedLevel& l = levels[static_cast<std::size_t>(k.level)];
  std::array<int, 3> v{};
  for (std::size_t a = 0; a < 3; ++a) {
    v[a] = std::min(brick, l.dims[a] - 1 - k.brick[a] * brick) + 1;
    v[a] = std::max(v[a], 1);
  }
  return v;
}

namespace {

struct LevelZeroBrick {
  std::array<int, 3> b;
  double distance;  ///< from the eye (perspective) or the view plane (orthographic), world units
  double pixelsPerWorld;
  bool visible;
};

/// Each level-0 brick's place in the view.
std::vector<LevelZeroBrick> levelZeroBricks(const PagedLayout& layout, const CameraFrame& f,
                                            const glm::dvec3& extent) {
  const PagedLevel& l0 = layout.levels[0];
  std::vector<LevelZeroBrick> out;
  out.reserve(static_cast<std::size_t>(l0.brickCount()));
  const glm::dvec3 dims(l0.dims[0], l0.dims[1], l0.dims[2]);
  for (int z = 0; z < l0.grid[2]; ++z) {
    for (int y = 0; y < l0.grid[1]; ++y) {
      for (int x = 0; x < l0.grid[0]; ++x) {
        const std::array<int, 3> b{x, y, z};
        // The texture coordinates its samples lie in: its voxels' centres, out to the box's
        // faces for the first and last bricks (samples there clamp to the edge voxels).
        glm::dvec3 lo;
        glm::dvec3 hi;
        for (int a = 0; a < 3; ++a) {
          const auto i = static_cast<std::size_t>(a);
          lo[a] = b[i] == 0 ? 0.0 : (b[i] * layout.brick + 0.5) / dims[a];
          hi[a] = b[i] == l0.grid[i] - 1 ? 1.0 : ((b[i] + 1) * layout.brick + 0.5) / dims[a];
        }
        lo = lo * extent - extent * 0.5;
        hi = hi * extent - extent * 0.5;
        double minX = std::numeric_limits<double>::infinity();
        double minY = minX;
        double maxX = -minX;
        double maxY = -minX;
        int behind = 0;
        for (int c = 0; c < 8; ++c) {
          const glm::dvec3 p((c & 1) != 0 ? hi.x : lo.x, (c & 2) != 0 ? hi.y : lo.y,
                             (c & 4) != 0 ? hi.z : lo.z);
          double px = 0.0;
          double py = 0.0;
          if (!f.project(p, px, py)) {
            ++behind;
            continue;
          }
          minX = std::min(minX, px);
          maxX = std::max(maxX, px);
          minY = std::min(minY, py);
          maxY = std::max(maxY, py);
        }
        // Wholly behind the eye: out of view; partly: in view (its part in front may show).
        const bool visible =
            behind < 8 &&
            (behind > 0 || (maxX >= 0.0 && minX <= f.width && maxY >= 0.0 && minY <= f.height));
        const glm::dvec3 nearest = glm::clamp(f.eye, lo, hi);
        const double d = f.orthographic ? 0.0 : glm::length(nearest - f.eye);
        const double ppw = f.orthographic ? f.height / (2.0 * f.halfHeight)
                                          : f.height / (2.0 * f.halfHeight * std::max(d, 1e-12));
        out.push_back({b, d, ppw, visible});
      }
    }
  }
  return out;
}

/// The bricks the wanted levels make a frame read, nearest level-0 brick first.
void collect(const PagedLayout& layout, const std::vector<LevelZeroBrick>& l0,
             const std::vector<std::size_t>& order, ViewNeeds& needs) {
  needs.bricks.clear();
  needs.bricksPerLevel.assign(layout.levels.size(), 0);
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(layout.pageEntries()), 0);
  for (std::size_t i : order) {
    if (!l0[i].visible) {
      continue;
    }
    const int level = needs.wanted[i];
    const PagedLevel& l = layout.levels[static_cast<std::size_t>(level)];
    const double f = std::ldexp(1.0, level);
    std::array<int, 3> from{};
    std::array<int, 3> to{};
    for (std::size_t a = 0; a < 3; ++a) {
      // The level-0 voxels this brick's samples touch, one more each side (gradients), in level L.
      const double x0 = l0[i].b[a] * layout.brick - 1.0;
      const double x1 = (l0[i].b[a] + 1) * layout.brick + 1.0;
      const double xl0 = std::max(0.0, (x0 + 0.5) / f - 0.5);
      const double xl1 = std::min(l.dims[a] - 1.0, std::max(0.0, (x1 + 0.5) / f - 0.5));
      from[a] = std::min(static_cast<int>(xl0) / layout.brick, l.grid[a] - 1);
      to[a] = std::min(static_cast<int>(xl1) / layout.brick, l.grid[a] - 1);
    }
    for (int z = from[2]; z <= to[2]; ++z) {
      for (int y = from[1]; y <= to[1]; ++y) {
        for (int x = from[0]; x <= to[0]; ++x) {
          const BrickKey k{level, {x, y, z}};
          auto& s = seen[static_cast<std::size_t>(layout.entry(k))];
          if (s == 0) {
            s = 1;
            needs.bricks.push_back(k);
            ++needs.bricksPerLevel[static_cast<std::size_t>(level)];
          }
        }
      }
    }
  }
}

}  // namespace

ViewNeeds viewNeeds(const PagedLayout& layout, const CameraFrame& frame, const glm::dvec3& extent,
                    double lodPixels, bool full, std::size_t slots) {
  ViewNeeds needs;
  if (layout.levels.empty()) {
    return needs;
  }
  const std::vector<LevelZeroBrick> l0 = levelZeroBricks(layout, frame, extent);
  const PagedLevel& level0 = layout.levels[0];
  double voxel = 0.0;  // level 0's largest voxel edge in world units
  for (int a = 0; a < 3; ++a) {
    voxel = std::max(voxel, extent[a] / level0.dims[static_cast<std::size_t>(a)]);
  }
  needs.wanted.assign(l0.size(), 0);
  for (std::size_t i = 0; i < l0.size(); ++i) {
    int level = 0;
    while (!full && level < layout.coarsest() &&
           voxel * std::ldexp(1.0, level + 1) * l0[i].pixelsPerWorld <= lodPixels) {
      ++level;
    }
    needs.wanted[i] = static_cast<std::uint8_t>(level);
  }
  std::vector<std::size_t> order(l0.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return l0[a].distance < l0[b].distance; });
  collect(layout, l0, order, needs);
  // Too many for the slots: the farthest bricks go a level coarser, an eighth at a time.
  std::size_t far = order.size();
  while (needs.bricks.size() > slots) {
    bool changed = false;
    const std::size_t step = std::max<std::size_t>(1, order.size() / 8);
    far = far > step ? far - step : 0;
    for (std::size_t j = order.size(); j-- > far;) {
      std::uint8_t& w = needs.wanted[order[j]];
      if (w < layout.coarsest()) {
        ++w;
        changed = true;
      }
    }
    if (far == 0 && !changed) {
      break;  // every brick at the coarsest level: what is left must be what the slots hold
    }
    if (far == 0) {
      far = order.size();
    }
    needs.coarsened = true;
    collect(layout, l0, order, needs);
  }
  return needs;
}

}  // namespace tfs
