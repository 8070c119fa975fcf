// Double-precision CPU oracles for the tests: the same discrete model the GPU runs, along one ray,
// and the continuous emission-absorption integral for piecewise-constant media.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/render/camera.h"
#include "renderer/render/render_settings.h"
#include "renderer/tf/transfer_function.h"
#include "renderer/volume/labels.h"
#include "renderer/volume/volume.h"

namespace tfs {

struct ReferenceResult {
  glm::dvec4 rgba{0.0};  ///< final pixel (background applied)
  std::uint64_t samples = 0;
};

/// The discrete model along the ray of pixel (i, j) of a width x height image: same clipping,
/// segments, midpoint samples, partial last segment, opacity correction, association, compositing
/// order and early termination as the GPU. Classification samples the TF exactly (no table).
/// Shadows (docs/contract.md §7) are: each sample's shadow ray marched to the box's face. Jitter,
/// shading and crop planes are not modelled (asserted off). With `labels` (mode mask,
/// docs/contract.md §9): each sample's α at the reference step times its nearest voxel's m (0
/// hidden), its colour the label's where it has one.
struct ReferenceLabels {
  const LabelMap* map = nullptr;
  const LabelTable* table = nullptr;
};
ReferenceResult referencePixel(const Volume& volume, const TransferFunction& tf,
                               const RenderSettings& settings, const Camera& camera, int width,
                               int height, int i, int j, ReferenceLabels labels = {});

/// A piece of a piecewise-constant medium along a ray, listed from the eye.
struct MediumSegment {
  double length = 0.0;
  double kappa = 0.0;     ///< extinction coefficient (per unit length)
  glm::dvec3 color{0.0};  ///< non-associated emission colour Ĉ
};

/// The continuous integral I = Σ Ĉ_i (1 - e^{-κ_i L_i}) Π_{j<i} e^{-κ_j L_j} with the background
/// behind; alpha is 1 - Π e^{-κ_i L_i}.
glm::dvec4 continuousIntegral(const std::vector<MediumSegment>& segments,
                              const glm::dvec3& background);

/// The discrete model of docs/contract.md §1 on a piecewise-constant medium (segments from the
/// eye), marched with step `step` (in the medium's length units) and reference step
/// `referenceStep`; alpha of a segment is 1 - e^{-κ referenceStep}. Used to show the discrete model
/// converges to (or, with correction on, equals) the continuous integral.
glm::dvec4 discreteIntegral(const std::vector<MediumSegment>& segments, double step,
                            double referenceStep, const RenderSettings& settings);

}  // namespace tfs
