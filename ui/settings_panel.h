// The render settings panel (the optical model's switches with their explanations), the camera
// panel and the compare-view choices. Edit models, return whether anything changed.
#pragma once

#include <array>
#include <string>

#include "renderer/image/image_diff.h"
#include "renderer/render/compare_choice.h"
#include "renderer/render/render_settings.h"
#include "renderer/tf/transfer_function.h"

namespace tfs::ui {

/// The compare view's choices (renderer/render/compare_choice.h): what the user picked.
using CompareState = tfs::CompareState;

/// The difference the compare view measured, for the panel; `valid` false while none is known.
struct CompareFigures {
  bool valid = false;
  bool fromPreview = false;
  DiffStats stats;
};

/// The render settings panel. `tf` is edited for its reference step (part of the preset).
bool drawRenderSettings(RenderSettings& settings, TransferFunction& tf);
/// The compare-view section; returns true when the choice changed. `figures` are the
/// difference statistics shown under it.
bool drawCompare(CompareState& compare, const CompareFigures& figures);
/// Camera values, typed or dragged, and a Reset button; returns true when the camera changed.
bool drawCamera(Camera& camera);
/// The crop box: six planes in voxels of a volume of `dims`, dragged or typed; returns true when
/// the crop changed.
bool drawCrop(RenderSettings& settings, const std::array<int, 3>& dims);

}  // namespace tfs::ui
