// The ray probe's classification: the caster's baked table (1D, or 2D for a TF that classifies by
// gradient) and the label map's mask over it, as the shader's classify() and labelled() apply
// them (resources/shaders/raycast/classification.glsl). Internal to the probe and its light.
#pragma once

#include <optional>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/render/empty_space.h"
#include "renderer/render/ray_probe.h"
#include "renderer/render/table_lookup.h"
#include "renderer/tf/transfer_function.h"
#include "renderer/volume/labels.h"
#include "renderer/volume/volume.h"

namespace tfs::probe {

/// The caster's table for a render: over values, or over (value, gradient) for a TF that
/// classifies by gradient (docs/contract.md §6).
struct Classifier {
  BakedTable one;
  std::optional<BakedTable2D> two;
  // Labels (mode mask): the map, its table, and Δt̃/Δt_ref (1 without opacity correction).
  const LabelMap* labels = nullptr;
  const LabelTable* labelTable = nullptr;
  double labelRatio = 1.0;
  glm::dvec4 at(double value, double gradient) const {
    return two ? lookupTable2D(*two, value, gradient) : lookupTable(one, value);
  }
  /// The label table's entry at tc (all shown, m = 1, no colour without labels).
  glm::vec4 labelEntry(const glm::dvec3& tc) const {
    return labels != nullptr ? labelLookup(*labelTable, labelAt(*labels, tc))
                             : glm::vec4(-1.0f, -1.0f, -1.0f, 1.0f);
  }
  /// A physical mix's further channels: each volume and its table baked as `one` is.
  struct Mix {
    const Volume* volume = nullptr;
    BakedTable table;
    bool fused = false;  ///< on a grid of its own: sampled through toChannel, inside its box
    glm::dmat4 toChannel{1.0};
  };
  std::vector<Mix> mix;
  /// e0 (the probed volume's classification, `value0` its value) mixed with the channels of
  /// `mix` at tc as the shader's mixChannels(); each channel's part into `s`, and in `strongest`
  /// the channel (0: the probed volume) with the largest κ, whose gradient shading uses.
  glm::dvec4 mixed(const glm::dvec4& e0, double value0, const glm::dvec3& tc, bool associated,
                   double stepVoxels, ProbeSample& s, int& strongest) const;
  /// Classification e at tc under its label, as the shader's labelled().
  glm::dvec4 labelled(const glm::dvec4& e, const glm::dvec3& tc, bool associated) const {
    return labels != nullptr ? applyLabel(e, labelEntry(tc), labelRatio, associated) : e;
  }
};

/// The probe sample's label fields at tc.
void noteLabel(ProbeSample& s, const Classifier& table, const glm::dvec3& tc);

/// The volume's largest voxel gradient, the 2D table's gradient axis as the caster sets it: from
/// the block ranges when the caller has them, else computed once per volume and kept.
double volumeGradientMax(const Volume& volume, const BlockRanges& blocks);

}  // namespace tfs::probe
