// Empty-space skipping's block ranges and occupancy; see empty_space.h.
#include "renderer/render/empty_space.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tfs {

BlockRanges computeBlockRanges(const Volume& volume) {
  constexpr int kBlock = BlockRanges::kBlock;
  BlockRanges r;
  for (std::size_t a = 0; a < 3; ++a) {
    r.blocks[a] = (volume.dims[a] + kBlock - 1) / kBlock;
  }
  const std::size_t count = static_cast<std::size_t>(r.blocks[0]) * r.blocks[1] * r.blocks[2];
  r.min.assign(count, std::numeric_limits<float>::max());
  r.max.assign(count, std::numeric_limits<float>::lowest());
  // Each voxel widens the ranges of every block whose samples it can reach: trilinear samples in
  // block b (voxels [8b, 8b + 8)) read voxels 8b - 1 ... 8b + 8.
  auto firstBlock = [](int c) {
    return std::max(0, static_cast<int>(std::ceil((c - kBlock) / double(kBlock))));
  };
  for (int z = 0; z < volume.dims[2]; ++z) {
    const int bz0 = firstBlock(z);
    const int bz1 = std::min(r.blocks[2] - 1, (z + 1) / kBlock);
    for (int y = 0; y < volume.dims[1]; ++y) {
      const int by0 = firstBlock(y);
      const int by1 = std::min(r.blocks[1] - 1, (y + 1) / kBlock);
      for (int x = 0; x < volume.dims[0]; ++x) {
        const auto v = static_cast<float>(volume.value(x, y, z));
        if (!std::isfinite(v)) {
          continue;  // NaN and infinite voxels render transparent: they occupy nothing
        }
        const int bx0 = firstBlock(x);
        const int bx1 = std::min(r.blocks[0] - 1, (x + 1) / kBlock);
        for (int bz = bz0; bz <= bz1; ++bz) {
          for (int by = by0; by <= by1; ++by) {
            for (int bx = bx0; bx <= bx1; ++bx) {
              const std::size_t i =
                  (static_cast<std::size_t>(bz) * r.blocks[1] + by) * r.blocks[0] + bx;
              r.min[i] = std::min(r.min[i], v);
              r.max[i] = std::max(r.max[i], v);
            }
          }
        }
      }
    }
  }
  return r;
}

std::vector<std::uint8_t> blockOccupancy(const BlockRanges& ranges, const BakedTable& table) {
  // Entries with opacity > 0, as prefix counts.
  std::vector<int> prefix(static_cast<std::size_t>(table.size) + 1, 0);
  for (int i = 0; i < table.size; ++i) {
    prefix[static_cast<std::size_t>(i) + 1] =
        prefix[static_cast<std::size_t>(i)] +
        (table.rgba[static_cast<std::size_t>(i) * 4 + 3] > 0.0f ? 1 : 0);
  }
  const double scale = (table.size - 1) / (table.hi - table.lo);
  std::vector<std::uint8_t> occ(ranges.min.size());
  for (std::size_t b = 0; b < occ.size(); ++b) {
    if (!(ranges.min[b] <= ranges.max[b])) {
      occ[b] = 0;  // no finite voxel
      continue;
    }
    const double u0 = (ranges.min[b] - table.lo) * scale;
    const double u1 = (ranges.max[b] - table.lo) * scale;
    const int i0 = std::clamp(static_cast<int>(std::floor(u0)) - 1, 0, table.size - 1);
    const int i1 = std::clamp(static_cast<int>(std::ceil(u1)) + 1, 0, table.size - 1);
    occ[b] =
        prefix[static_cast<std::size_t>(i1) + 1] - prefix[static_cast<std::size_t>(i0)] > 0 ? 1 : 0;
  }
  return occ;
}

}  // namespace tfs
