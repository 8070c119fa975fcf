#include "renderer/render/slice.h"

#include <glm/common.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vector_relational.hpp>

#include <algorithm>
#include <cmath>

namespace tfs {

namespace {

/// What each plane's image needs of the display frame (x patient Left, y Superior, z Anterior):
/// the display axis of its normal, and the display axis and sign its right and up run along.
struct PlaneFrame {
  int normal;
  int right;
  double rightSign;
  int up;
  double upSign;
};
constexpr PlaneFrame kFrames[] = {
    {1, 0, 1.0, 2, 1.0},   // axial, seen from the feet: left on the right, anterior up
    {2, 0, 1.0, 1, 1.0},   // coronal, from the front: left on the right, superior up
    {0, 2, -1.0, 1, 1.0},  // sagittal, from the left: anterior on the left, superior up
};

/// For each display axis, the voxel axis that runs closest to it: the permutation that keeps the
/// most of the directions (an oblique volume gets the nearest axis-aligned frame).
std::array<int, 3> voxelAxisOf(const glm::dmat3& boxToDisplay) {
  static constexpr std::array<std::array<int, 3>, 6> kPerms{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  std::array<int, 3> best = kPerms[0];
  double bestScore = -1.0;
  for (const auto& p : kPerms) {
    // p[d]: the voxel axis for display axis d; column a of the matrix is voxel axis a.
    double score = 1.0;
    for (int d = 0; d < 3; ++d) {
      score *= std::abs(boxToDisplay[p[static_cast<std::size_t>(d)]][d]);
    }
    if (score > bestScore) {
      bestScore = score;
      best = p;
    }
  }
  return best;
}

std::string sideName(bool oriented, int displayAxis, double sign) {
  static const char* const kPatient[3][2] = {{"R", "L"}, {"I", "S"}, {"P", "A"}};
  static const char* const kVoxel[3][2] = {{"-x", "+x"}, {"-y", "+y"}, {"-z", "+z"}};
  const int side = sign > 0.0 ? 1 : 0;
  return oriented ? kPatient[displayAxis][side] : kVoxel[displayAxis][side];
}

double gradientMagnitude(const Volume& v, const std::array<int, 3>& p) {
  // Central differences of the voxel values, the edge voxel repeated beyond the box (the
  // texture's clamp), per millimetre: the caster's gradient at a voxel centre.
  double sum = 0.0;
  for (std::size_t a = 0; a < 3; ++a) {
    std::array<int, 3> lo = p;
    std::array<int, 3> hi = p;
    lo[a] = std::max(p[a] - 1, 0);
    hi[a] = std::min(p[a] + 1, v.dims[a] - 1);
    const double d = (v.value(hi[0], hi[1], hi[2]) - v.value(lo[0], lo[1], lo[2])) /
                     (2.0 * v.spacing[static_cast<glm::length_t>(a)]);
    sum += d * d;
  }
  return std::sqrt(sum);
}

}  // namespace

std::optional<SlicePlane> parseSlicePlane(const std::string& name) {
  for (std::size_t i = 0; i < std::size(kSlicePlaneNames); ++i) {
    if (name == kSlicePlaneNames[i]) {
      return static_cast<SlicePlane>(i);
    }
  }
  return std::nullopt;
}

SliceAxes sliceAxes(const Volume& volume, SlicePlane plane) {
  const glm::dmat3 m = volume.boxToDisplay();
  const std::array<int, 3> axisOf = voxelAxisOf(m);
  const PlaneFrame& f = kFrames[static_cast<int>(plane)];
  SliceAxes s;
  s.normal = axisOf[static_cast<std::size_t>(f.normal)];
  s.right = axisOf[static_cast<std::size_t>(f.right)];
  s.up = axisOf[static_cast<std::size_t>(f.up)];
  s.rightFlip = m[s.right][f.right] * f.rightSign < 0.0;
  s.upFlip = m[s.up][f.up] * f.upSign < 0.0;
  s.width = volume.dims[static_cast<std::size_t>(s.right)];
  s.height = volume.dims[static_cast<std::size_t>(s.up)];
  s.count = volume.dims[static_cast<std::size_t>(s.normal)];
  const bool o = volume.oriented;
  s.edges = {sideName(o, f.right, -f.rightSign), sideName(o, f.right, f.rightSign),
             sideName(o, f.up, f.upSign), sideName(o, f.up, -f.upSign)};
  return s;
}

std::array<int, 3> sliceVoxel(const SliceAxes& axes, int index, int x, int y) {
  std::array<int, 3> v{0, 0, 0};
  v[static_cast<std::size_t>(axes.normal)] = index;
  v[static_cast<std::size_t>(axes.right)] = axes.rightFlip ? axes.width - 1 - x : x;
  v[static_cast<std::size_t>(axes.up)] = axes.upFlip ? y : axes.height - 1 - y;
  return v;
}

std::array<int, 2> slicePixel(const SliceAxes& axes, const std::array<int, 3>& voxel) {
  const int r = voxel[static_cast<std::size_t>(axes.right)];
  const int u = voxel[static_cast<std::size_t>(axes.up)];
  return {axes.rightFlip ? axes.width - 1 - r : r, axes.upFlip ? u : axes.height - 1 - u};
}

std::array<glm::dvec3, 4> sliceOutline(const Volume& volume, const SliceAxes& axes, int index) {
  const glm::dvec3 extent = volume.extent();
  // A voxel's centre i sits at (i + 0.5) * spacing - extent / 2 in the box frame; the outline
  // runs along the box's faces in the plane.
  const auto corner = [&](int x, int y) {
    std::array<int, 3> v = sliceVoxel(axes, index, x, y);
    glm::dvec3 p;
    for (int a = 0; a < 3; ++a) {
      const auto i = static_cast<std::size_t>(a);
      p[a] = (v[i] + 0.5) * volume.spacing[a] - 0.5 * extent[a];
    }
    return p;
  };
  std::array<glm::dvec3, 4> c = {corner(0, 0), corner(axes.width - 1, 0),
                                 corner(axes.width - 1, axes.height - 1),
                                 corner(0, axes.height - 1)};
  // Out from the edge voxels' centres to the faces.
  for (glm::dvec3& p : c) {
    for (const int a : {axes.right, axes.up}) {
      p[a] += (p[a] > 0.0 ? 0.5 : -0.5) * volume.spacing[a];
    }
  }
  return c;
}

glm::dvec3 overlayLabel(const SliceAxes& axes, int index, int x, int y, const SliceLook& look,
                        const glm::dvec3& c) {
  if (look.labels == nullptr || look.labelTable == nullptr) {
    return c;
  }
  const LabelMap& map = *look.labels;
  const auto idAt = [&](int px, int py) {
    const std::array<int, 3> v = sliceVoxel(axes, index, px, py);
    return map.at(v[0], v[1], v[2]);
  };
  const int id = idAt(x, y);
  const glm::vec4 l = labelLookup(*look.labelTable, id);
  if (!(l.a > 0.0f) || l.r < 0.0f) {
    return c;  // hidden, or no colour of its own
  }
  const glm::dvec3 lc(l.r, l.g, l.b);
  if (look.labelOutline) {
    const int nx[4] = {x - 1, x + 1, x, x};
    const int ny[4] = {y, y, y - 1, y + 1};
    for (int k = 0; k < 4; ++k) {
      if (nx[k] >= 0 && nx[k] < axes.width && ny[k] >= 0 && ny[k] < axes.height &&
          idAt(nx[k], ny[k]) != id) {
        return lc;
      }
    }
  }
  const double f = std::clamp(look.labelFill * static_cast<double>(l.a), 0.0, 1.0);
  return c * (1.0 - f) + lc * f;
}

namespace {
/// The classification of voxel p through `tf` (a 2D TF sees its gradient magnitude); 0 where the
/// value or a neighbour is not finite.
glm::dvec4 classifyVoxel(const Volume& volume, const TransferFunction& tf,
                         const std::array<int, 3>& p) {
  const double v = volume.value(p[0], p[1], p[2]);
  if (!std::isfinite(v)) {
    return glm::dvec4(0.0);
  }
  const double tx = tf.toTfX(v, volume.range[0], volume.range[1]);
  const double g = tf.usesGradient() ? gradientMagnitude(volume, p) : 0.0;
  return !std::isfinite(g)   ? glm::dvec4(0.0)
         : tf.usesGradient() ? tf.sample2D(tx, g)
                             : tf.sample(tx);
}

/// A volume joined from another file, at voxel p's centre of `volume` (through its own texture
/// coordinates, nothing outside its box), through `tf` (a 1D look: its gradient is not this
/// grid's).
glm::dvec4 classifyJoined(const Volume& volume, const Volume& joined, const TransferFunction& tf,
                          const std::array<int, 3>& p) {
  const glm::dvec3 tc = (glm::dvec3(p[0], p[1], p[2]) + 0.5) /
                        glm::dvec3(volume.dims[0], volume.dims[1], volume.dims[2]);
  const glm::dvec3 own = glm::dvec3(textureToTexture(volume, joined) * glm::dvec4(tc, 1.0));
  if (!glm::all(glm::greaterThanEqual(own, glm::dvec3(0.0))) ||
      !glm::all(glm::lessThanEqual(own, glm::dvec3(1.0)))) {
    return glm::dvec4(0.0);
  }
  const double v = sampleTrilinear(joined, own);
  return std::isfinite(v) ? tf.sample(tf.toTfX(v, joined.range[0], joined.range[1]))
                          : glm::dvec4(0.0);
}

glm::dvec3 channelColour(const Volume& volume, const SliceLook& look, const std::array<int, 3>& p) {
  glm::dvec3 sum(0.0);
  double alpha = 0.0;
  for (const ChannelLayer& l : look.channels) {
    if (l.visible && l.tf != nullptr) {
      const Volume& c = volume.channel(l.channel);
      const glm::dvec4 s =
          sameGrid(c, volume) ? classifyVoxel(c, *l.tf, p) : classifyJoined(volume, c, *l.tf, p);
      sum += glm::dvec3(s) * s.a;
      alpha += s.a;
    }
  }
  return glm::min(sum + look.background * (1.0 - std::min(alpha, 1.0)), glm::dvec3(1.0));
}
}  // namespace

std::vector<float> renderSlice(const Volume& volume, const SliceAxes& axes, int index,
                               const SliceLook& look) {
  const auto w = static_cast<std::size_t>(axes.width);
  const auto h = static_cast<std::size_t>(axes.height);
  std::vector<float> rgba(w * h * 4, 1.0f);
  const bool gradient = look.tf != nullptr && look.tf->usesGradient();
  for (int y = 0; y < axes.height; ++y) {
    for (int x = 0; x < axes.width; ++x) {
      const std::array<int, 3> p = sliceVoxel(axes, index, x, y);
      const double v = volume.value(p[0], p[1], p[2]);
      glm::dvec3 c;
      if (!look.channels.empty()) {
        c = channelColour(volume, look, p);
      } else if (!std::isfinite(v)) {
        c = look.background;  // a NaN or ±Inf voxel is transparent, as the render makes it
      } else if (look.tf != nullptr) {
        const double tx = look.tf->toTfX(v, volume.range[0], volume.range[1]);
        const double g = gradient ? gradientMagnitude(volume, p) : 0.0;
        const glm::dvec4 s = !std::isfinite(g) ? glm::dvec4(0.0)  // a neighbour is NaN or ±Inf
                             : gradient        ? look.tf->sample2D(tx, g)
                                               : look.tf->sample(tx);
        c = glm::dvec3(s) * s.a + look.background * (1.0 - s.a);
      } else {
        const double lo = look.windowCentre - 0.5 * look.windowWidth;
        c = glm::dvec3(std::clamp((v - lo) / look.windowWidth, 0.0, 1.0));
      }
      c = overlayLabel(axes, index, x, y, look, c);
      float* out = rgba.data() +
                   ((h - 1 - static_cast<std::size_t>(y)) * w + static_cast<std::size_t>(x)) * 4;
      out[0] = static_cast<float>(c.r);
      out[1] = static_cast<float>(c.g);
      out[2] = static_cast<float>(c.b);
    }
  }
  return rgba;
}

double windowDragRate(double startWidth, double dataRange, double paneSize, bool fine) {
  const double range = std::max(dataRange, 1e-9);
  const double width = std::clamp(startWidth, 0.0, range);
  return (width + range / 64.0) / std::max(paneSize, 1.0) * (fine ? 0.2 : 1.0);
}

}  // namespace tfs
