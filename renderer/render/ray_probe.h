// The ray probe: one pixel's ray marched on the CPU with the GPU's discrete model, sample by
// sample, so that a user (the GUI's ray inspector) or a script (`tfstudio probe`) sees how the
// pixel comes about: the interpolated value, the opacity and colour each segment composites, what
// it adds to the pixel, the accumulation, where early termination stopped and where empty-space
// skipping leapt. It classifies through the same baked table as the GPU (same size, domain,
// opacity correction and association), so its pixel equals the rendered one to float rounding.
// No GL here.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/render/empty_space.h"
#include "renderer/render/render_settings.h"
#include "renderer/tf/transfer_function.h"
#include "renderer/volume/labels.h"
#include "renderer/volume/volume.h"

namespace tfs {

/// What the GPU did with a sample.
enum class SampleFate {
  Composited,       ///< taken and composited
  Skipped,          ///< in an empty block that empty-space skipping leapt over (opacity 0)
  AfterTermination  ///< beyond the point where early termination stopped the ray
};
const char* sampleFateName(SampleFate fate);

/// One channel's part of a sample of a physical mix (docs/contract.md §11).
struct ProbeChannelSample {
  double value = 0.0;     ///< the channel's interpolated value
  double alpha = 0.0;     ///< its opacity Ã_k for the whole step (from its table)
  glm::dvec3 color{0.0};  ///< its Ĉ_k (non-associated)
  double kappa = 0.0;     ///< κ_k per voxel: −ln(1 − Ã_k) over the step in voxels
};

/// One segment of the ray, listed from the eye.
struct ProbeSample {
  int segment = 0;      ///< k, 0 at the eye
  double t = 0.0;       ///< the sample's distance from the ray's entry, in voxels
  double length = 0.0;  ///< the segment's length in voxels (the step, or f·step for the last)
  double value = 0.0;   ///< interpolated data value (NaN when the cell holds a non-finite voxel)
  double gradient =
      0.0;  ///< g = |∇v| there, per mm (docs/contract.md §6), what a 2D TF classifies by
  glm::dvec3 tfColor{0.0};  ///< Ĉ from the table (non-associated)
  double tfAlpha = 0.0;     ///< α(v) of the TF itself (at the reference step, uncorrected)
  double alpha = 0.0;       ///< the opacity composited for this segment: Ã, or 1 − (1 − Ã)^f
  glm::dvec3 color{0.0};    ///< the colour composited: Ĉ·alpha (associated) or Ĉ; lit if on
  /// T_L, the transmittance toward the light (docs/contract.md §7) with shadows on (1 when off; 0
  /// for a transparent sample, whose light the shader never marches).
  double light = 1.0;
  /// What this sample adds to the final pixel: the transmittance in front of it times its colour
  /// (front-to-back: (1 − A') · C_i with A' accumulated before it).
  glm::dvec3 contribution{0.0};
  /// (C', A') after this sample in the compositing order (back-to-front: from the back up to it).
  glm::dvec4 accumulated{0.0};
  SampleFate fate = SampleFate::Composited;
  /// The nearest voxel's label with a label map (docs/contract.md §9), else -1; `labelShown`: its
  /// entry lets it show (a hidden label's sample is transparent, and MIP passes it by).
  int label = -1;
  bool labelShown = true;
  /// The last segment of its span (the ray's, or of one of the two an inverse crop leaves):
  /// partial, and never followed by a termination test.
  bool spanEnd = false;
  /// A physical mix's channels at this sample, the probed volume's first (empty: one channel).
  std::vector<ProbeChannelSample> channels;
};

/// Which pixel, in which image. The pixel is (i, j), i to the right and j upward from the bottom
/// row (docs/contract.md §2); `framebufferOrigin` is where the image's pixel (0, 0) lies in its
/// framebuffer (the jitter hash is of framebuffer pixels).
struct ProbeRequest {
  int width = 0;
  int height = 0;
  int i = 0;
  int j = 0;
  std::array<int, 2> framebufferOrigin{0, 0};
  /// Also integrate the ray at this fine step (voxels), with the exact TF and opacity correction:
  /// the continuous integral to the discretisation's error. 0: skip it.
  double integralStep = 0.01;
  /// A label map on the volume's grid and its table: the ray classified in mode mask.
  const LabelMap* labels = nullptr;
  const LabelTable* labelTable = nullptr;
  /// Further channels mixed physically with the probed volume (docs/contract.md §11), each on its
  /// grid with its TF; their extinctions and emissions add, as the GPU's MIX_CHANNELS variant.
  struct MixChannel {
    const Volume* volume = nullptr;
    const TransferFunction* tf = nullptr;
    /// A volume joined from another file: the probed volume's texture coordinates to its own.
    bool fused = false;
    glm::dmat4 toChannel{1.0};
  };
  std::vector<MixChannel> mix{};
};

struct ProbeResult {
  bool hit = false;  ///< the ray meets the (cropped) box
  /// Where the ray enters and leaves, in the display frame (world units), for drawing it.
  glm::dvec3 entry{0.0};
  glm::dvec3 exit{0.0};
  double lengthVoxels = 0.0;  ///< entry to exit
  double stepVoxels = 0.0;
  std::vector<ProbeSample> samples;
  /// The index in `samples` at which A' reached the threshold (early termination); -1: none.
  int terminatedAt = -1;
  /// Runs of skipped samples as [first, last] indices into `samples`.
  std::vector<std::array<int, 2>> leaps;
  glm::dvec4 pixel{0.0};  ///< the final pixel, background applied, alpha = A'
  /// MIP: the largest value on the ray (NaN if none).
  double maximum = 0.0;
  /// The integral at ProbeRequest::integralStep (pixel value with the background), when asked.
  glm::dvec4 integral{0.0};
  double integralStep = 0.0;
};

/// Marches the pixel's ray. `blocks` (the caster's block ranges; may be empty) marks the samples
/// that empty-space skipping leaps over when it is in effect.
ProbeResult probeRay(const Volume& volume, const TransferFunction& tf,
                     const RenderSettings& settings, const Camera& camera,
                     const ProbeRequest& request, const BlockRanges& blocks);

/// The per-sample table as CSV (header: t, value, alpha, r, g, b, contribution r, g, b,
/// accumulated r, g, b, a, and the sample's fate), then the final pixel as comment lines.
std::string probeCsv(const ProbeResult& result);

}  // namespace tfs
