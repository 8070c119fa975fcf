// synthetic:cells: a fluorescence-microscopy-like stack of up to four channels, made here so that
// tests and benchmarks of channels need no download.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/volume/synthetic.h"

namespace tfs {

namespace {

/// A small deterministic generator (the same volume on every machine).
class Random {
 public:
  explicit Random(std::uint32_t seed) : state_(seed) {}
  double next() {
    state_ = state_ * 1664525u + 1013904223u;
    std::uint32_t h = state_;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    return static_cast<double>(h) / 4294967296.0;
  }
  double in(double lo, double hi) { return lo + (hi - lo) * next(); }

 private:
  std::uint32_t state_;
};

struct Cell {
  std::array<double, 3> centre;
  std::array<double, 3> radii;  ///< the nucleus's semi-axes
  double membrane;              ///< the cell's radius
};

/// Adds `f(distance in voxels to the object)` to `field` in the box [lo, hi] of voxels.
template <typename F>
void addAround(std::vector<float>& field, int n, const std::array<double, 3>& lo,
               const std::array<double, 3>& hi, F f) {
  const auto clampI = [n](double x) { return std::clamp(static_cast<int>(x), 0, n - 1); };
  for (int z = clampI(lo[2]); z <= clampI(hi[2]); ++z) {
    for (int y = clampI(lo[1]); y <= clampI(hi[1]); ++y) {
      for (int x = clampI(lo[0]); x <= clampI(hi[0]); ++x) {
        const std::size_t i = (static_cast<std::size_t>(z) * n + y) * n + x;
        field[i] += static_cast<float>(f(x, y, z));
      }
    }
  }
}

/// Every channel over a camera's dark floor with shot-like noise, as 16-bit counts, one channel
/// after the other.
std::vector<std::uint8_t> toCounts(const std::vector<std::vector<float>>& fields,
                                   std::size_t voxels) {
  std::vector<std::uint8_t> planar(voxels * 2 * fields.size());
  for (std::size_t k = 0; k < fields.size(); ++k) {
    Random noise(777u + static_cast<std::uint32_t>(k));
    for (std::size_t i = 0; i < voxels; ++i) {
      const double signal = fields[k][i];
      const double value = 100.0 + signal + (noise.next() - 0.5) * (20.0 + 0.1 * signal);
      const auto q = static_cast<std::uint16_t>(std::clamp(std::nearbyint(value), 0.0, 65535.0));
      std::memcpy(planar.data() + (k * voxels + i) * 2, &q, 2);
    }
  }
  return planar;
}

}  // namespace

Volume makeSyntheticCells(const std::string& spec, int n, int channels) {
  if (channels < 1 || channels > kMaxChannels) {
    throw InputError(spec + ": channels: expected 1 to " + std::to_string(kMaxChannels));
  }
  const double s = n / 128.0;  // sizes are given for a 128^3 stack
  Random random(12345u);
  std::vector<Cell> cells;
  for (int i = 0; i < 14; ++i) {
    Cell c;
    const double r = random.in(7.0, 11.0) * s;
    c.centre = {random.in(0.2, 0.8) * n, random.in(0.2, 0.8) * n, random.in(0.25, 0.75) * n};
    c.radii = {r * random.in(0.9, 1.3), r * random.in(0.8, 1.1), r * random.in(0.7, 1.0)};
    c.membrane = r * random.in(1.7, 2.1);
    cells.push_back(c);
  }
  const std::size_t voxels = static_cast<std::size_t>(n) * n * n;
  std::vector<std::vector<float>> fields(static_cast<std::size_t>(channels),
                                         std::vector<float>(voxels, 0.0f));
  // 0: nuclei, bright ellipsoids with soft edges.
  for (const Cell& c : cells) {
    const double reach = 1.4;
    addAround(fields[0], n,
              {c.centre[0] - c.radii[0] * reach, c.centre[1] - c.radii[1] * reach,
               c.centre[2] - c.radii[2] * reach},
              {c.centre[0] + c.radii[0] * reach, c.centre[1] + c.radii[1] * reach,
               c.centre[2] + c.radii[2] * reach},
              [&](int x, int y, int z) {
                const double dx = (x - c.centre[0]) / c.radii[0];
                const double dy = (y - c.centre[1]) / c.radii[1];
                const double dz = (z - c.centre[2]) / c.radii[2];
                const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
                return 3000.0 / (1.0 + std::exp((d - 1.0) * 12.0));
              });
  }
  // 1: membranes, thin shells around each nucleus.
  if (channels > 1) {
    for (const Cell& c : cells) {
      const double m = c.membrane + 3.0 * s;
      addAround(fields[1], n, {c.centre[0] - m, c.centre[1] - m, c.centre[2] - m},
                {c.centre[0] + m, c.centre[1] + m, c.centre[2] + m}, [&](int x, int y, int z) {
                  const double d = std::sqrt((x - c.centre[0]) * (x - c.centre[0]) +
                                             (y - c.centre[1]) * (y - c.centre[1]) +
                                             (z - c.centre[2]) * (z - c.centre[2]));
                  const double w = (d - c.membrane) / (1.2 * s);
                  return 1800.0 * std::exp(-w * w);
                });
    }
  }
  // 2: filaments, tubes wandering through the stack (a helix each).
  if (channels > 2) {
    for (int f = 0; f < 6; ++f) {
      const double phase = random.in(0.0, 6.28);
      const double radius = random.in(0.1, 0.3) * n;
      const std::array<double, 2> axis{random.in(0.3, 0.7) * n, random.in(0.3, 0.7) * n};
      for (int k = 0; k < 4 * n; ++k) {
        const double t = static_cast<double>(k) / (4.0 * n);
        const std::array<double, 3> p{axis[0] + radius * std::cos(phase + 9.0 * t),
                                      axis[1] + radius * std::sin(phase + 9.0 * t), t * n};
        const double w = 1.6 * s;
        addAround(fields[2], n, {p[0] - 2 * w, p[1] - 2 * w, p[2] - 2 * w},
                  {p[0] + 2 * w, p[1] + 2 * w, p[2] + 2 * w}, [&](int x, int y, int z) {
                    const double d2 =
                        (x - p[0]) * (x - p[0]) + (y - p[1]) * (y - p[1]) + (z - p[2]) * (z - p[2]);
                    return 90.0 * std::exp(-d2 / (w * w));
                  });
      }
    }
  }
  // 3: vesicles, small bright dots scattered in the cytoplasm.
  if (channels > 3) {
    for (int i = 0; i < 300; ++i) {
      const std::array<double, 3> p{random.in(0.05, 0.95) * n, random.in(0.05, 0.95) * n,
                                    random.in(0.1, 0.9) * n};
      const double w = random.in(1.0, 2.0) * s;
      addAround(fields[3], n, {p[0] - 3 * w, p[1] - 3 * w, p[2] - 3 * w},
                {p[0] + 3 * w, p[1] + 3 * w, p[2] + 3 * w}, [&](int x, int y, int z) {
                  const double d2 =
                      (x - p[0]) * (x - p[0]) + (y - p[1]) * (y - p[1]) + (z - p[2]) * (z - p[2]);
                  return 2500.0 * std::exp(-d2 / (w * w));
                });
    }
  }
  const std::vector<std::uint8_t> planar = toCounts(fields, voxels);
  Volume v;
  v.source = spec;
  v.dims = {n, n, n};
  v.type = VoxelType::UInt16;
  v.modality = "fluorescence (synthetic)";
  splitChannels(v, planar, channels, ChannelLayout::Planar, spec);
  static const char* const kNames[] = {"nuclei", "membranes", "filaments", "vesicles"};
  for (int k = 0; k < channels; ++k) {
    (k == 0 ? v : v.channels[static_cast<std::size_t>(k - 1)]).channelName = kNames[k];
  }
  return v;
}

}  // namespace tfs
