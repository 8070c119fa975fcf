// The render settings panel (the optical model's switches with their explanations), the camera
// panel and the compare-view choices. Edit models, return whether anything changed.
#pragma once

#include <glm/mat3x3.hpp>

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
/// `planeNames`: what each voxel axis's pair of planes is called ("x planes", or "R-L planes"
/// on a volume with patient orientation: patientAxisNames()).
bool drawCrop(RenderSettings& settings, const std::array<int, 3>& dims,
              const std::array<std::string, 3>& planeNames = {"x planes", "y planes", "z planes"});
/// The crop planes' names along each voxel axis for a volume whose box turns into the display
/// frame (x patient Left, y Superior, z Anterior) by `boxToDisplay`: the patient axis the voxel
/// axis runs along, from its low planes to its high ones ("R-L planes", "A-P planes", ...).
std::array<std::string, 3> patientPlaneNames(const glm::dmat3& boxToDisplay);

}  // namespace tfs::ui
