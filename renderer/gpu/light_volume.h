// The interactive shadow mode's light volume (docs/contract.md §7): T_L at the texel centres of a
// grid aligned with the light, built on the GPU by the light pass (resources/shaders/raycast/
// light_pass.glsl) and rebuilt only when what it depends on changes: the volume, the TF table,
// the light's direction in the box, the crop and the step.
//
// The grid's w axis points toward the light, so that every column of texels lies on one ray
// toward the light and T_L is carried down it with no interpolation; a grid of the volume's own
// axes, swept slice by slice, filters T_L once per slice, and the blur that piles up lost whole
// lit regions under the head CT's skull (docs/performance.md).
#pragma once

#include <array>
#include <cstdint>

#include <glm/vec3.hpp>

#include "renderer/gpu/gl.h"

namespace tfs {

/// A grid whose axes are u, v (across the light) and w = ℓ, spanning the crop box's extent along
/// each, in texels of equal size per axis.
struct LightGrid {
  std::array<int, 3> dims{1, 1, 1};
  glm::dvec3 stepU{0.0};  ///< one texel along u, box frame
  glm::dvec3 stepV{0.0};
  glm::dvec3 stepW{0.0};   ///< one texel toward the light
  glm::dvec3 corner{0.0};  ///< the centre of texel (0, 0, 0)
  /// Box frame to texture coordinates: tc_a = dot(rows[a].xyz, p) + rows[a].w.
  std::array<std::array<float, 4>, 3> rows{};
  /// The longest texel edge (world units).
  double texel = 0.0;
};

/// The most texels a light volume holds (2 bytes each): on llvmpipe 2^20 build in ~38 ms, 2^21
/// in ~52 ms for a mean error against the exact mode of 0.0065 and 0.0047 on the head CT.
inline constexpr std::int64_t kLightVolumeTexels = std::int64_t{1} << 20;
/// The interactive view's previews take a light volume of this many: a few ms to build, so that
/// orbiting with a camera light (a rebuild each frame) keeps its frame rate.
/// The light pass's samples per texel along the light, at most.
inline constexpr int kMaxSamples = 4;
inline constexpr std::int64_t kPreviewLightVolumeTexels = std::int64_t{1} << 15;

/// The grid for the unit vector `light` (box frame) over the crop box lo..hi: texels no smaller
/// than `voxel`, at most `texels` of them.
LightGrid lightGridFor(const glm::dvec3& light, const glm::dvec3& lo, const glm::dvec3& hi,
                       double voxel, std::int64_t texels = kLightVolumeTexels);

/// What a light volume is built from; a build is redone when any of it differs.
struct LightVolumeInputs {
  std::uint32_t passKey = 0;      ///< the light pass's variant (shader_variant.h)
  std::uint64_t volumeStamp = 0;  ///< the caster's volume, counted
  /// The caster's classification, counted: a new TF, range or reference step, not a new step
  /// (with opacity correction the table's α at any step gives the same κ, and T_L with it).
  std::uint64_t classStamp = 0;
  std::int64_t texels = kLightVolumeTexels;  ///< the grid's budget
  std::array<float, 3> light{};              ///< ℓ in the box frame
  std::array<float, 3> clipLo{};
  std::array<float, 3> clipHi{};
  std::array<float, 3> cutLo{};
  std::array<float, 3> cutHi{};
  float voxel = 0.0f;  ///< a voxel's length: the light's samples are a voxel apart or less
  bool operator==(const LightVolumeInputs&) const = default;
};

class LightVolume {
 public:
  /// Builds the light volume on `grid` for `in` unless the last build had the same inputs.
  /// `program`: the light pass of in.passKey, with the Frame block (binding 0) and the volume's
  /// and the table's textures bound as for a render (the Frame's step is the table's, whose α
  /// the pass turns into κ). Returns whether it built.
  bool update(const LightVolumeInputs& in, const LightGrid& grid, GLuint program);
  /// Forgets the last build, so that the next update builds (for timing a build).
  void invalidate() { valid_ = false; }

  GLuint texture() const { return texture_.id(); }
  std::array<int, 3> grid() const { return dims_; }
  std::uint64_t builds() const { return builds_; }
  std::uint64_t bytesOnGpu() const;

 private:
  gl::Texture texture_;
  std::array<int, 3> dims_{0, 0, 0};
  LightVolumeInputs built_;
  bool valid_ = false;
  std::uint64_t builds_ = 0;
};

}  // namespace tfs
