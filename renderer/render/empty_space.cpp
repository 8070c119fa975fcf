// Empty-space skipping's block ranges and occupancy; see empty_space.h.
#include "renderer/render/empty_space.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

namespace tfs {

BlockRanges computeBlockRanges(const Volume& volume) {
  constexpr int kBlock = BlockRanges::kBlock;
  BlockRanges r;
  static std::atomic<std::uint64_t> lastId{0};
  r.id = ++lastId;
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

namespace {
// out[i] = a[i] & b[i] & c[i], eight bytes at a time (the build's -O2 does not vectorise these
// loops, and the leaps must stay within a TF edit's few milliseconds).
void and3(const std::uint8_t* a, const std::uint8_t* b, const std::uint8_t* c, std::uint8_t* out,
          std::size_t n) {
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t x = 0;
    std::uint64_t y = 0;
    std::uint64_t z = 0;
    std::memcpy(&x, a + i, 8);
    std::memcpy(&y, b + i, 8);
    std::memcpy(&z, c + i, 8);
    x &= y & z;
    std::memcpy(out + i, &x, 8);
  }
  for (; i < n; ++i) {
    out[i] = a[i] & b[i] & c[i];
  }
}

// The erosion of the set `in` by a 3x3x3 cube (outside the grid counting as set), one axis at a
// time, into `out`; `tmp` is scratch.
void erodeByCube(const std::vector<std::uint8_t>& in, std::vector<std::uint8_t>& tmp,
                 std::vector<std::uint8_t>& out, const std::array<int, 3>& blocks) {
  const auto nx = static_cast<std::size_t>(blocks[0]);
  const auto ny = static_cast<std::size_t>(blocks[1]);
  const auto nz = static_cast<std::size_t>(blocks[2]);
  // x: within each row.
  for (std::size_t row = 0; row < ny * nz; ++row) {
    const std::uint8_t* r = in.data() + row * nx;
    std::uint8_t* o = tmp.data() + row * nx;
    if (nx == 1) {
      o[0] = r[0];
      continue;
    }
    o[0] = r[0] & r[1];
    and3(r, r + 1, r + 2, o + 1, nx - 2);
    o[nx - 1] = r[nx - 2] & r[nx - 1];
  }
  // y and z: whole rows (planes) against their neighbours.
  const auto along = [](const std::vector<std::uint8_t>& src, std::vector<std::uint8_t>& dst,
                        std::size_t stride, std::size_t n, std::size_t outer) {
    for (std::size_t o = 0; o < outer; ++o) {
      for (std::size_t j = 0; j < n; ++j) {
        const std::uint8_t* c = src.data() + (o * n + j) * stride;
        and3(j > 0 ? c - stride : c, c, j + 1 < n ? c + stride : c,
             dst.data() + (o * n + j) * stride, stride);
      }
    }
  };
  along(tmp, out, nx, ny, nz);
  along(out, tmp, nx * ny, nz, 1);
  out.swap(tmp);
}
}  // namespace

std::vector<std::uint8_t> blockLeaps(const std::vector<std::uint8_t>& occupancy,
                                     const std::array<int, 3>& blocks) {
  // E_1: the empty blocks; E_(r+1), those whose cube of radius r is empty, is E_r eroded by a
  // 3x3x3 cube. The sets are nested, so an empty block's leap is the number of sets holding it.
  std::vector<std::uint8_t> set(occupancy.size());
  for (std::size_t b = 0; b < set.size(); ++b) {
    set[b] = occupancy[b] != 0 ? 0 : 1;
  }
  std::vector<std::uint8_t> leap = set;
  std::vector<std::uint8_t> tmp(set.size());
  std::vector<std::uint8_t> next(set.size());
  for (int r = 1; r < kMaxLeap; ++r) {
    erodeByCube(set, tmp, next, blocks);
    set.swap(next);
    // leap += set, eight bytes at a time: no byte carries (a leap is at most kMaxLeap).
    std::uint64_t any = 0;
    std::size_t b = 0;
    for (; b + 8 <= set.size(); b += 8) {
      std::uint64_t l = 0;
      std::uint64_t e = 0;
      std::memcpy(&l, leap.data() + b, 8);
      std::memcpy(&e, set.data() + b, 8);
      l += e;
      any |= e;
      std::memcpy(leap.data() + b, &l, 8);
    }
    for (; b < set.size(); ++b) {
      leap[b] = static_cast<std::uint8_t>(leap[b] + set[b]);
      any |= set[b];
    }
    if (any == 0) {
      break;
    }
  }
  return leap;
}

LeapCache::Leaps LeapCache::leaps(const BlockRanges& ranges, const BakedTable& table,
                                  bool* rebuilt) {
  std::vector<std::uint8_t> visible(static_cast<std::size_t>(std::max(table.size, 0)));
  for (std::size_t i = 0; i < visible.size(); ++i) {
    visible[i] = table.rgba[i * 4 + 3] > 0.0f ? 1 : 0;
  }
  const bool same = valid_ && ranges.id != 0 && ranges.id == rangesId_ && table.size == size_ &&
                    table.lo == lo_ && table.hi == hi_ && visible == visible_;
  if (!same) {
    leaps_ = std::make_shared<const std::vector<std::uint8_t>>(
        blockLeaps(blockOccupancy(ranges, table), ranges.blocks));
    valid_ = true;
    rangesId_ = ranges.id;
    size_ = table.size;
    lo_ = table.lo;
    hi_ = table.hi;
    visible_ = std::move(visible);
  }
  if (rebuilt != nullptr) {
    *rebuilt = !same;
  }
  return leaps_;
}

}  // namespace tfs
