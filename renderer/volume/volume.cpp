// Volume helpers: voxel types, extents, value access and range.
#include "renderer/volume/volume.h"

#include "renderer/core/error.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace tfs {

std::uint64_t VolumeId::next() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

std::size_t voxelSize(VoxelType type) {
  switch (type) {
    case VoxelType::UInt8:
      return 1;
    case VoxelType::Int16:
    case VoxelType::UInt16:
      return 2;
    case VoxelType::Float32:
      return 4;
  }
  return 1;
}

const char* voxelTypeName(VoxelType type) {
  switch (type) {
    case VoxelType::UInt8:
      return "uint8";
    case VoxelType::Int16:
      return "int16";
    case VoxelType::UInt16:
      return "uint16";
    case VoxelType::Float32:
      return "float32";
  }
  return "?";
}

bool parseVoxelType(const std::string& name, VoxelType& out) {
  if (name == "uint8") {
    out = VoxelType::UInt8;
  } else if (name == "int16") {
    out = VoxelType::Int16;
  } else if (name == "uint16") {
    out = VoxelType::UInt16;
  } else if (name == "float32") {
    out = VoxelType::Float32;
  } else {
    return false;
  }
  return true;
}

glm::dmat3 Volume::boxToDisplay() const {
  if (!oriented) {
    return glm::dmat3(1.0);
  }
  // LPS (x = Left, y = Posterior, z = Superior) to display (Left, Superior, Anterior = -P);
  // glm matrices are built from columns.
  const glm::dmat3 lpsToDisplay(glm::dvec3(1, 0, 0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0));
  // Orthonormalise the directions (files round them; a sheared grid is shown unsheared).
  glm::dvec3 i = glm::normalize(directions[0]);
  glm::dvec3 j = glm::normalize(directions[1] - glm::dot(directions[1], i) * i);
  const double hand = glm::dot(glm::cross(i, j), directions[2]) < 0.0 ? -1.0 : 1.0;
  const glm::dvec3 k = hand * glm::cross(i, j);
  return lpsToDisplay * glm::dmat3(i, j, k);
}

glm::dvec3 Volume::extent() const { return glm::dvec3(dims[0], dims[1], dims[2]) * spacing; }

double Volume::voxelLength() const { return std::min({spacing.x, spacing.y, spacing.z}); }

namespace {
template <typename T>
T load(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

template <typename T>
std::array<double, 2> rangeOf(const std::vector<std::uint8_t>& bytes) {
  const std::size_t n = bytes.size() / sizeof(T);
  if (n == 0) {
    return {0.0, 0.0};
  }
  T lo = std::numeric_limits<T>::max();
  T hi = std::numeric_limits<T>::lowest();
  const std::uint8_t* p = bytes.data();
  for (std::size_t i = 0; i < n; ++i, p += sizeof(T)) {
    const T v = load<T>(p);
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(v)) {
        continue;  // NaN and infinite voxels do not define the range (they render transparent)
      }
    }
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (lo > hi) {
    return {0.0, 0.0};
  }
  return {static_cast<double>(lo), static_cast<double>(hi)};
}
}  // namespace

double sampleTrilinear(const Volume& volume, const glm::dvec3& tc) {
  // Texel i has its centre at (i + 0.5) / n; positions in the outer half texel clamp to the edge.
  double f[3];
  int i0[3];
  int i1[3];
  for (int a = 0; a < 3; ++a) {
    const int n = volume.dims[static_cast<std::size_t>(a)];
    const double x = std::clamp(tc[a] * n - 0.5, 0.0, static_cast<double>(n - 1));
    const double fl = std::floor(x);
    i0[a] = static_cast<int>(fl);
    i1[a] = std::min(i0[a] + 1, n - 1);
    f[a] = x - fl;
  }
  double result = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const int x = (corner & 1) ? i1[0] : i0[0];
    const int y = (corner & 2) ? i1[1] : i0[1];
    const int z = (corner & 4) ? i1[2] : i0[2];
    const double w = ((corner & 1) ? f[0] : 1.0 - f[0]) * ((corner & 2) ? f[1] : 1.0 - f[1]) *
                     ((corner & 4) ? f[2] : 1.0 - f[2]);
    const double v = volume.value(x, y, z);
    if (!std::isfinite(v)) {
      return std::numeric_limits<double>::quiet_NaN();  // the GPU's mix() spreads it too
    }
    result += w * v;
  }
  return result;
}

glm::dvec3 sampleGradient(const Volume& volume, const glm::dvec3& tc) {
  glm::dvec3 g(0.0);
  for (int a = 0; a < 3; ++a) {
    glm::dvec3 e(0.0);
    e[a] = 1.0 / volume.dims[static_cast<std::size_t>(a)];
    g[a] = (sampleTrilinear(volume, tc + e) - sampleTrilinear(volume, tc - e)) /
           (2.0 * volume.spacing[a]);
  }
  return g;
}

JointHistogram computeJointHistogram(const Volume& volume, int valueBins, int gradientBins,
                                     double gradientHi) {
  JointHistogram h;
  h.lo = volume.range[0];
  h.hi = volume.range[1] > volume.range[0] ? volume.range[1] : volume.range[0] + 1.0;
  h.gHi = gradientHi > 0.0 ? gradientHi : 1.0;
  h.nv = std::max(valueBins, 1);
  h.ng = std::max(gradientBins, 1);
  h.counts.assign(static_cast<std::size_t>(h.nv) * static_cast<std::size_t>(h.ng), 0);
  const auto& d = volume.dims;
  // The voxels' central differences, neighbours clamped as the texture clamps: each voxel's g.
  auto at = [&](int x, int y, int z) {
    return volume.value(std::clamp(x, 0, d[0] - 1), std::clamp(y, 0, d[1] - 1),
                        std::clamp(z, 0, d[2] - 1));
  };
  for (int z = 0; z < d[2]; ++z) {
    for (int y = 0; y < d[1]; ++y) {
      for (int x = 0; x < d[0]; ++x) {
        const double v = volume.value(x, y, z);
        const glm::dvec3 g((at(x + 1, y, z) - at(x - 1, y, z)) / (2.0 * volume.spacing.x),
                           (at(x, y + 1, z) - at(x, y - 1, z)) / (2.0 * volume.spacing.y),
                           (at(x, y, z + 1) - at(x, y, z - 1)) / (2.0 * volume.spacing.z));
        const double m = std::sqrt(glm::dot(g, g));
        if (!std::isfinite(v) || !std::isfinite(m)) {
          continue;
        }
        // Clamped before the cast: a gradient of 1e300 (a hostile spacing) is no int.
        const auto i = static_cast<int>(
            std::clamp((v - h.lo) / (h.hi - h.lo) * h.nv, 0.0, static_cast<double>(h.nv - 1)));
        const auto j =
            static_cast<int>(std::clamp(m / h.gHi * h.ng, 0.0, static_cast<double>(h.ng - 1)));
        ++h.counts[static_cast<std::size_t>(j) * static_cast<std::size_t>(h.nv) +
                   static_cast<std::size_t>(i)];
      }
    }
  }
  return h;
}

std::uint64_t JointHistogram::maxCount() const {
  std::uint64_t m = 0;
  for (const auto c : counts) {
    m = std::max(m, c);
  }
  return m;
}

double Volume::stored(int x, int y, int z) const {
  assert(x >= 0 && y >= 0 && z >= 0 && x < dims[0] && y < dims[1] && z < dims[2]);
  const std::size_t index = (static_cast<std::size_t>(z) * static_cast<std::size_t>(dims[1]) +
                             static_cast<std::size_t>(y)) *
                                static_cast<std::size_t>(dims[0]) +
                            static_cast<std::size_t>(x);
  const std::uint8_t* p = data.data() + index * voxelSize(type);
  switch (type) {
    case VoxelType::UInt8:
      return *p;
    case VoxelType::Int16:
      return load<std::int16_t>(p);
    case VoxelType::UInt16:
      return load<std::uint16_t>(p);
    case VoxelType::Float32:
      return load<float>(p);
  }
  return 0.0;
}

void Volume::updateRange() {
  std::array<double, 2> r{};
  switch (type) {
    case VoxelType::UInt8:
      r = rangeOf<std::uint8_t>(data);
      break;
    case VoxelType::Int16:
      r = rangeOf<std::int16_t>(data);
      break;
    case VoxelType::UInt16:
      r = rangeOf<std::uint16_t>(data);
      break;
    case VoxelType::Float32:
      r = rangeOf<float>(data);
      break;
  }
  const double a = r[0] * slope + intercept;
  const double b = r[1] * slope + intercept;
  range = {std::min(a, b), std::max(a, b)};
}

Volume Volume::withoutVoxels() const {
  Volume g;
  g.dims = dims;
  g.spacing = spacing;
  g.type = type;
  g.slope = slope;
  g.intercept = intercept;
  g.range = range;
  g.source = source;
  g.modality = modality;
  g.oriented = oriented;
  g.directions = directions;
  g.origin = origin;
  g.orientation = orientation;
  return g;
}

bool sameGrid(const Volume& a, const Volume& b) {
  return a.dims == b.dims && a.spacing == b.spacing && a.oriented == b.oriented &&
         (!a.oriented || (a.directions == b.directions && a.origin == b.origin));
}

namespace {
/// Texture coordinates to the volume's space (patient LPS mm when oriented, else its centred
/// voxel-axis frame in mm).
glm::dmat4 textureToSpace(const Volume& v) {
  const glm::dvec3 dims(v.dims[0], v.dims[1], v.dims[2]);
  // tc -> voxel index (i = tc·n − 0.5) -> millimetres along the voxel axes.
  glm::dmat4 toMm(1.0);
  for (int a = 0; a < 3; ++a) {
    toMm[a][a] = dims[a] * v.spacing[a];
    toMm[3][a] = v.oriented ? -0.5 * v.spacing[a] : -0.5 * dims[a] * v.spacing[a];
  }
  if (!v.oriented) {
    return toMm;  // centred: the box's middle at the origin
  }
  glm::dmat4 place(1.0);
  for (int a = 0; a < 3; ++a) {
    place[a] = glm::dvec4(v.directions[a], 0.0);
  }
  place[3] = glm::dvec4(v.origin, 1.0);
  return place * toMm;
}
}  // namespace

glm::dmat4 textureToTexture(const Volume& from, const Volume& to) {
  if (from.oriented != to.oriented) {
    throw InputError((from.oriented ? to.source : from.source) +
                     ": has no patient orientation, and " +
                     (from.oriented ? from.source : to.source) +
                     " has one: the two cannot be placed in one space");
  }
  return glm::inverse(textureToSpace(to)) * textureToSpace(from);
}

void splitChannels(Volume& v, const std::vector<std::uint8_t>& data, int count,
                   ChannelLayout layout, const std::string& path) {
  if (count < 1 || count > kMaxChannels) {
    throw InputError(path + ": " + std::to_string(count) + " channels: at most " +
                     std::to_string(kMaxChannels) + " are supported");
  }
  const std::size_t size = voxelSize(v.type);
  const std::size_t voxels = v.voxelCount();
  if (data.size() != voxels * size * static_cast<std::size_t>(count)) {
    throw InputError(path + ": the data holds " + std::to_string(data.size()) + " bytes, not the " +
                     std::to_string(voxels * size * static_cast<std::size_t>(count)) + " of " +
                     std::to_string(count) + " channels");
  }
  v.channels.clear();
  for (int k = 0; k < count; ++k) {
    Volume* c = &v;
    if (k > 0) {
      v.channels.push_back(v.withoutVoxels());
      c = &v.channels.back();
    }
    c->channelName = "channel " + std::to_string(k);
    std::vector<std::uint8_t> own(voxels * size);
    if (layout == ChannelLayout::Planar) {
      std::memcpy(own.data(), data.data() + static_cast<std::size_t>(k) * voxels * size,
                  voxels * size);
    } else {
      const std::uint8_t* from = data.data() + static_cast<std::size_t>(k) * size;
      const std::size_t stride = size * static_cast<std::size_t>(count);
      for (std::size_t i = 0; i < voxels; ++i) {
        std::memcpy(own.data() + i * size, from + i * stride, size);
      }
    }
    c->data = std::move(own);
    c->updateRange();
  }
}

std::uint64_t Histogram::maxCount() const {
  std::uint64_t m = 0;
  for (auto c : counts) {
    m = std::max(m, c);
  }
  return m;
}

namespace {
template <typename T>
void accumulate(const Volume& v, Histogram& h) {
  const std::size_t n = v.voxelCount();
  const auto bins = static_cast<double>(h.counts.size());
  const double span = h.hi - h.lo;
  const double scale = span > 0.0 ? bins / span : 0.0;
  const std::uint8_t* p = v.data.data();
  for (std::size_t i = 0; i < n; ++i, p += sizeof(T)) {
    const double value = static_cast<double>(load<T>(p)) * v.slope + v.intercept;
    if (!(value >= h.lo && value <= h.hi)) {
      continue;
    }
    auto b = static_cast<std::size_t>((value - h.lo) * scale);
    h.counts[std::min(b, h.counts.size() - 1)]++;
  }
}
}  // namespace

Histogram computeHistogram(const Volume& volume, int bins, double lo, double hi) {
  Histogram h;
  h.lo = lo < hi ? lo : volume.range[0];
  h.hi = lo < hi ? hi : volume.range[1];
  if (!(h.hi > h.lo)) {
    h.hi = h.lo + 1.0;
  }
  h.counts.assign(static_cast<std::size_t>(std::max(bins, 1)), 0);
  switch (volume.type) {
    case VoxelType::UInt8:
      accumulate<std::uint8_t>(volume, h);
      break;
    case VoxelType::Int16:
      accumulate<std::int16_t>(volume, h);
      break;
    case VoxelType::UInt16:
      accumulate<std::uint16_t>(volume, h);
      break;
    case VoxelType::Float32:
      accumulate<float>(volume, h);
      break;
  }
  return h;
}

}  // namespace tfs
