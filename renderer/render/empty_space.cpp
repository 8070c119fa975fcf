// Empty-space skipping's block ranges and occupancy; see empty_space.h.
#include "renderer/render/empty_space.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include "renderer/core/parallel.h"

namespace tfs {

namespace {
constexpr int kBlock = BlockRanges::kBlock;

/// The blocks whose samples read voxel c along one axis: trilinear samples in block b (voxels
/// [8b, 8b + 8)) read voxels 8b - 1 ... 8b + 8.
int firstBlock(int c) {
  return std::max(0, static_cast<int>(std::ceil((c - kBlock) / double(kBlock))));
}
int lastBlock(int c, int blocks) { return std::min(blocks - 1, (c + 1) / kBlock); }

/// The data values of slices z - 1, z, z + 1 (clamped to the volume, as the texture clamps), as
/// floats, so that the central differences read each voxel from memory once per slice.
class SliceRing {
 public:
  explicit SliceRing(const Volume& volume) : v_(volume) {}
  /// Makes slices z - 1, z, z + 1 available to at(-1 | 0 | 1, ...); a slice held already is
  /// kept, not read again.
  void moveTo(int z) {
    std::array<std::vector<float>, 3> next;
    std::array<int, 3> nextLoaded{-1, -1, -1};
    std::array<bool, 3> taken{false, false, false};
    for (std::size_t k = 0; k < 3; ++k) {
      const int want = std::clamp(z + static_cast<int>(k) - 1, 0, v_.dims[2] - 1);
      nextLoaded[k] = want;
      if (k > 0 && nextLoaded[k - 1] == want) {
        next[k] = next[k - 1];  // clamped at a face: the same slice twice
        continue;
      }
      for (std::size_t o = 0; o < 3 && next[k].empty(); ++o) {
        if (!taken[o] && loaded_[o] == want) {
          next[k] = std::move(slices_[o]);
          taken[o] = true;
        }
      }
      if (next[k].empty()) {
        load(want, next[k]);
      }
    }
    slices_ = std::move(next);
    loaded_ = nextLoaded;
  }
  float at(int k, int x, int y) const {
    x = std::clamp(x, 0, v_.dims[0] - 1);
    y = std::clamp(y, 0, v_.dims[1] - 1);
    const int slot = k + 1;  // below, at, above
    return slices_[static_cast<std::size_t>(slot)]
                  [static_cast<std::size_t>(y) * static_cast<std::size_t>(v_.dims[0]) +
                   static_cast<std::size_t>(x)];
  }

 private:
  void load(int z, std::vector<float>& out) const {
    out.resize(static_cast<std::size_t>(v_.dims[0]) * static_cast<std::size_t>(v_.dims[1]));
    for (int y = 0; y < v_.dims[1]; ++y) {
      for (int x = 0; x < v_.dims[0]; ++x) {
        out[static_cast<std::size_t>(y) * static_cast<std::size_t>(v_.dims[0]) +
            static_cast<std::size_t>(x)] = static_cast<float>(v_.value(x, y, z));
      }
    }
  }

  const Volume& v_;
  std::array<std::vector<float>, 3> slices_;
  std::array<int, 3> loaded_{-1, -1, -1};
};

/// Per block: the range of each component of the voxels' central differences, and the largest
/// magnitude.
struct GradientBox {
  std::array<float, 3> lo{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                          std::numeric_limits<float>::max()};
  std::array<float, 3> hi{std::numeric_limits<float>::lowest(),
                          std::numeric_limits<float>::lowest(),
                          std::numeric_limits<float>::lowest()};
  float magnitude = 0.0f;
  void take(const std::array<float, 3>& d, float m) {
    for (std::size_t a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], d[a]);
      hi[a] = std::max(hi[a], d[a]);
    }
    magnitude = std::max(magnitude, m);
  }
};

/// `x` as a float, infinite beyond the float range (a cast would be undefined there): a voxel
/// whose gradient a float cannot hold has an infinite g on the GPU too, and is transparent.
float toFloat(double x) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (x > kMax) {
    return std::numeric_limits<float>::infinity();
  }
  if (x < -kMax) {
    return -std::numeric_limits<float>::infinity();
  }
  return static_cast<float>(x);
}

/// The distance from 0 to the box lo..hi of vectors: the smallest magnitude in it.
float distanceToZero(const GradientBox& box) {
  double d2 = 0.0;
  for (std::size_t a = 0; a < 3; ++a) {
    const double gap = box.lo[a] > 0.0f ? box.lo[a] : (box.hi[a] < 0.0f ? -box.hi[a] : 0.0);
    d2 += gap * gap;
  }
  // A lower bound: rounded down to the largest float where it is larger.
  return static_cast<float>(std::min(std::sqrt(d2), double(std::numeric_limits<float>::max())));
}

/// The gradient bounds of every block from its boxes, with 0 in each component along which the
/// block touches the box's faces: there a sample's difference reaches past the last voxel, and
/// the texture's clamp makes part of it 0.
void finishGradients(BlockRanges& r, std::vector<GradientBox>& boxes) {
  for (int bz = 0; bz < r.blocks[2]; ++bz) {
    for (int by = 0; by < r.blocks[1]; ++by) {
      for (int bx = 0; bx < r.blocks[0]; ++bx) {
        const std::size_t i = (static_cast<std::size_t>(bz) * r.blocks[1] + by) * r.blocks[0] + bx;
        GradientBox& box = boxes[i];
        const std::array<bool, 3> face{bx == 0 || bx == r.blocks[0] - 1,
                                       by == 0 || by == r.blocks[1] - 1,
                                       bz == 0 || bz == r.blocks[2] - 1};
        for (std::size_t a = 0; a < 3; ++a) {
          if (face[a] && box.lo[a] <= box.hi[a]) {
            box.lo[a] = std::min(box.lo[a], 0.0f);
            box.hi[a] = std::max(box.hi[a], 0.0f);
          }
        }
        const bool any = box.lo[0] <= box.hi[0];
        r.gradMin[i] = any ? distanceToZero(box) : 0.0f;
        r.gradMax[i] = box.magnitude;
        r.gradientMax = std::max(r.gradientMax, static_cast<double>(box.magnitude));
      }
    }
  }
}

/// Widens the value and gradient ranges of every block whose samples read voxel (x, y, z).
void takeVoxel(BlockRanges& r, std::vector<GradientBox>& boxes, int x, int y, int z, float v,
               const std::array<float, 3>& d, float m, bool gradientFinite) {
  const int bz0 = firstBlock(z);
  const int bz1 = lastBlock(z, r.blocks[2]);
  const int by0 = firstBlock(y);
  const int by1 = lastBlock(y, r.blocks[1]);
  const int bx0 = firstBlock(x);
  const int bx1 = lastBlock(x, r.blocks[0]);
  for (int bz = bz0; bz <= bz1; ++bz) {
    for (int by = by0; by <= by1; ++by) {
      for (int bx = bx0; bx <= bx1; ++bx) {
        const std::size_t i = (static_cast<std::size_t>(bz) * r.blocks[1] + by) * r.blocks[0] + bx;
        r.min[i] = std::min(r.min[i], v);
        r.max[i] = std::max(r.max[i], v);
        if (gradientFinite) {
          boxes[i].take(d, m);
        }
      }
    }
  }
}
}  // namespace

BlockRanges computeBlockRanges(const Volume& volume) {
  BlockRanges r;
  static std::atomic<std::uint64_t> lastId{0};
  r.id = ++lastId;
  for (std::size_t a = 0; a < 3; ++a) {
    r.blocks[a] = (volume.dims[a] + kBlock - 1) / kBlock;
  }
  const std::size_t count = static_cast<std::size_t>(r.blocks[0]) * r.blocks[1] * r.blocks[2];
  r.min.assign(count, std::numeric_limits<float>::max());
  r.max.assign(count, std::numeric_limits<float>::lowest());
  r.gradMin.assign(count, 0.0f);
  r.gradMax.assign(count, 0.0f);
  if (count == 0) {
    return r;
  }
  std::vector<GradientBox> boxes(count);
  // Central differences in data units per mm, D_a = (v(+1) - v(-1)) / (2 s_a), the neighbours
  // clamped to the volume as the texture clamps them.
  const std::array<double, 3> half{0.5 / volume.spacing.x, 0.5 / volume.spacing.y,
                                   0.5 / volume.spacing.z};
  SliceRing ring(volume);
  for (int z = 0; z < volume.dims[2]; ++z) {
    ring.moveTo(z);
    for (int y = 0; y < volume.dims[1]; ++y) {
      for (int x = 0; x < volume.dims[0]; ++x) {
        const float v = ring.at(0, x, y);
        if (!std::isfinite(v)) {
          continue;  // NaN and infinite voxels render transparent: they occupy nothing
        }
        const std::array<float, 3> d{
            toFloat((double(ring.at(0, x + 1, y)) - ring.at(0, x - 1, y)) * half[0]),
            toFloat((double(ring.at(0, x, y + 1)) - ring.at(0, x, y - 1)) * half[1]),
            toFloat((double(ring.at(1, x, y)) - ring.at(-1, x, y)) * half[2])};
        const float m =
            toFloat(std::sqrt(double(d[0]) * d[0] + double(d[1]) * d[1] + double(d[2]) * d[2]));
        takeVoxel(r, boxes, x, y, z, v, d, m, std::isfinite(m));
      }
    }
  }
  finishGradients(r, boxes);
  return r;
}

namespace {

/// Stored values of one row as data values (float, as the texture holds them).
void rowValues(const Volume& v, int y, int z, std::vector<float>& out) {
  const int nx = v.dims[0];
  const std::size_t at = (static_cast<std::size_t>(z) * v.dims[1] + y) * nx;
  out.resize(static_cast<std::size_t>(nx));
  for (int x = 0; x < nx; ++x) {
    double s = 0.0;
    switch (v.type) {
      case VoxelType::UInt8:
        s = v.data[at + x];
        break;
      case VoxelType::Int16:
        s = reinterpret_cast<const std::int16_t*>(v.data.data())[at + x];
        break;
      case VoxelType::UInt16:
        s = reinterpret_cast<const std::uint16_t*>(v.data.data())[at + x];
        break;
      case VoxelType::Float32:
        s = reinterpret_cast<const float*>(v.data.data())[at + x];
        break;
    }
    out[static_cast<std::size_t>(x)] = static_cast<float>(s * v.slope + v.intercept);
  }
}

/// Block b's span of voxels along an axis of n: 8b - 1 ... 8b + 8, inside the axis.
std::pair<int, int> blockSpan(int b, int n) {
  constexpr int k = BlockRanges::kBlock;
  return {std::max(k * b - 1, 0), std::min(k * b + k, n - 1)};
}

}  // namespace

BlockRanges computeValueBlockRanges(const Volume& volume) {
  BlockRanges r;
  static std::atomic<std::uint64_t> lastId{1ULL << 62};
  r.id = ++lastId;
  for (std::size_t a = 0; a < 3; ++a) {
    r.blocks[a] = (volume.dims[a] + kBlock - 1) / kBlock;
  }
  const int nx = volume.dims[0];
  const int ny = volume.dims[1];
  const int nz = volume.dims[2];
  const int bx = r.blocks[0];
  const int by = r.blocks[1];
  const int bz = r.blocks[2];
  const std::size_t count = static_cast<std::size_t>(bx) * by * bz;
  constexpr float kHi = std::numeric_limits<float>::max();
  constexpr float kLo = std::numeric_limits<float>::lowest();
  r.min.assign(count, kHi);
  r.max.assign(count, kLo);
  if (count == 0) {
    return r;
  }
  // Separable: along x per row, then along y per slice, then along z; each over a block's span.
  std::vector<float> lo(static_cast<std::size_t>(nz) * by * bx, kHi);
  std::vector<float> hi(lo.size(), kLo);
  parallelFor(static_cast<std::size_t>(nz), [&](std::size_t zi) {
    const int z = static_cast<int>(zi);
    std::vector<float> row;
    std::vector<float> rowLo(static_cast<std::size_t>(ny) * bx, kHi);
    std::vector<float> rowHi(rowLo.size(), kLo);
    for (int y = 0; y < ny; ++y) {
      rowValues(volume, y, z, row);
      for (int b = 0; b < bx; ++b) {
        const auto [x0, x1] = blockSpan(b, nx);
        float mn = kHi;
        float mx = kLo;
        for (int x = x0; x <= x1; ++x) {
          const float v = row[static_cast<std::size_t>(x)];
          if (std::isfinite(v)) {
            mn = std::min(mn, v);
            mx = std::max(mx, v);
          }
        }
        rowLo[static_cast<std::size_t>(y) * bx + b] = mn;
        rowHi[static_cast<std::size_t>(y) * bx + b] = mx;
      }
    }
    for (int b = 0; b < by; ++b) {
      const auto [y0, y1] = blockSpan(b, ny);
      for (int c = 0; c < bx; ++c) {
        float mn = kHi;
        float mx = kLo;
        for (int y = y0; y <= y1; ++y) {
          mn = std::min(mn, rowLo[static_cast<std::size_t>(y) * bx + c]);
          mx = std::max(mx, rowHi[static_cast<std::size_t>(y) * bx + c]);
        }
        lo[(zi * by + b) * bx + c] = mn;
        hi[(zi * by + b) * bx + c] = mx;
      }
    }
  });
  for (int b = 0; b < bz; ++b) {
    const auto [z0, z1] = blockSpan(b, nz);
    for (std::size_t i = 0; i < static_cast<std::size_t>(by) * bx; ++i) {
      float mn = kHi;
      float mx = kLo;
      for (int z = z0; z <= z1; ++z) {
        mn = std::min(mn, lo[static_cast<std::size_t>(z) * by * bx + i]);
        mx = std::max(mx, hi[static_cast<std::size_t>(z) * by * bx + i]);
      }
      r.min[static_cast<std::size_t>(b) * by * bx + i] = mn;
      r.max[static_cast<std::size_t>(b) * by * bx + i] = mx;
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

std::vector<std::uint8_t> blockOccupancy(const BlockRanges& ranges, const BakedTable2D& table) {
  // Entries with opacity > 0 as a summed-area table: any visible entry in a rectangle of entries
  // is then four lookups.
  const auto nv = static_cast<std::size_t>(table.nv);
  const auto ng = static_cast<std::size_t>(table.ng);
  std::vector<int> sat((nv + 1) * (ng + 1), 0);
  for (std::size_t j = 0; j < ng; ++j) {
    int row = 0;
    for (std::size_t i = 0; i < nv; ++i) {
      row += table.rgba[(j * nv + i) * 4 + 3] > 0.0f ? 1 : 0;
      sat[(j + 1) * (nv + 1) + i + 1] = sat[j * (nv + 1) + i + 1] + row;
    }
  }
  const double vScale = (table.nv - 1) / (table.hi - table.lo);
  const double gScale = table.gHi > 0.0 ? (table.ng - 1) / table.gHi : 0.0;
  // The entries a range can interpolate between, widened by one for float rounding.
  auto span = [](double u0, double u1, int n) {
    return std::array<std::size_t, 2>{
        static_cast<std::size_t>(std::clamp(static_cast<int>(std::floor(u0)) - 1, 0, n - 1)),
        static_cast<std::size_t>(std::clamp(static_cast<int>(std::ceil(u1)) + 1, 0, n - 1))};
  };
  std::vector<std::uint8_t> occ(ranges.min.size());
  for (std::size_t b = 0; b < occ.size(); ++b) {
    if (!(ranges.min[b] <= ranges.max[b])) {
      occ[b] = 0;  // no finite voxel
      continue;
    }
    const auto iv =
        span((ranges.min[b] - table.lo) * vScale, (ranges.max[b] - table.lo) * vScale, table.nv);
    // Ranges filled in by hand may have no gradients: then every row.
    const bool haveG = ranges.gradMin.size() == occ.size() && ranges.gradMax.size() == occ.size();
    const auto ig = haveG ? span(ranges.gradMin[b] * gScale, ranges.gradMax[b] * gScale, table.ng)
                          : std::array<std::size_t, 2>{0, ng - 1};
    const int count = sat[(ig[1] + 1) * (nv + 1) + iv[1] + 1] - sat[ig[0] * (nv + 1) + iv[1] + 1] -
                      sat[(ig[1] + 1) * (nv + 1) + iv[0]] + sat[ig[0] * (nv + 1) + iv[0]];
    occ[b] = count > 0 ? 1 : 0;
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

LeapCache::Leaps LeapCache::cached(const BlockRanges& ranges, std::vector<std::uint8_t> visible,
                                   const std::array<double, 5>& shape, bool* rebuilt,
                                   const std::function<std::vector<std::uint8_t>()>& make) {
  const bool same =
      valid_ && ranges.id != 0 && ranges.id == rangesId_ && shape == shape_ && visible == visible_;
  if (!same) {
    leaps_ = std::make_shared<const std::vector<std::uint8_t>>(blockLeaps(make(), ranges.blocks));
    valid_ = true;
    rangesId_ = ranges.id;
    shape_ = shape;
    visible_ = std::move(visible);
  }
  if (rebuilt != nullptr) {
    *rebuilt = !same;
  }
  return leaps_;
}

LeapCache::Leaps LeapCache::leaps(const BlockRanges& ranges, const BakedTable& table,
                                  bool* rebuilt) {
  std::vector<std::uint8_t> visible(static_cast<std::size_t>(std::max(table.size, 0)));
  for (std::size_t i = 0; i < visible.size(); ++i) {
    visible[i] = table.rgba[i * 4 + 3] > 0.0f ? 1 : 0;
  }
  // A 1D table's shape: no gradient axis (-1 there tells it from any 2D table).
  return cached(ranges, std::move(visible), {double(table.size), -1.0, table.lo, table.hi, 0.0},
                rebuilt, [&] { return blockOccupancy(ranges, table); });
}

LeapCache::Leaps LeapCache::leaps(const BlockRanges& ranges, const BakedTable2D& table,
                                  bool* rebuilt) {
  std::vector<std::uint8_t> visible(table.rgba.size() / 4);
  for (std::size_t i = 0; i < visible.size(); ++i) {
    visible[i] = table.rgba[i * 4 + 3] > 0.0f ? 1 : 0;
  }
  return cached(ranges, std::move(visible),
                {double(table.nv), double(table.ng), table.lo, table.hi, table.gHi}, rebuilt,
                [&] { return blockOccupancy(ranges, table); });
}

}  // namespace tfs
