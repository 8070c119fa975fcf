// The render settings panel (the optical model's switches with their explanations), the camera
// panel and the compare-view choices. Edit models, return whether anything changed.
#pragma once

#include <array>
#include <string>

#include "renderer/render/compare_view.h"
#include "renderer/render/render_settings.h"
#include "renderer/tf/transfer_function.h"

namespace tfs::ui {

/// The compare view's choices (what the user picked; the images and their difference are in
/// tfs::CompareView).
struct CompareState {
  bool enabled = false;
  CompareWhat what = CompareWhat::OpacityCorrection;
  bool heatmap = false;
  float split = 0.5f;       ///< where the halves meet, fraction of the view width
  float heatScale = 0.05f;  ///< difference shown as full scale in the heat map
  CompareChoice choice() const { return {enabled, what, heatmap, heatScale}; }
};

/// The render settings panel. `tf` is edited for its reference step (part of the preset).
bool drawRenderSettings(RenderSettings& settings, TransferFunction& tf);
/// The compare-view section; returns true when the choice changed. `view` supplies the
/// difference statistics shown under it.
bool drawCompare(CompareState& compare, const CompareView& view);
/// Camera values, typed or dragged, and a Reset button; returns true when the camera changed.
bool drawCamera(Camera& camera);
/// The crop box: six planes in voxels of a volume of `dims`, dragged or typed; returns true when
/// the crop changed.
bool drawCrop(RenderSettings& settings, const std::array<int, 3>& dims);

}  // namespace tfs::ui
