// The render settings panel (the optical model's switches with their explanations), the camera
// panel and the compare-view choices. Edit models, return whether anything changed.
#pragma once

#include <string>

#include "renderer/image/image_diff.h"
#include "renderer/render/render_settings.h"
#include "renderer/tf/transfer_function.h"

namespace tfs::ui {

/// What the right half of a compare view differs in.
enum class CompareWhat {
  Compositing,        ///< front-to-back vs back-to-front
  Association,        ///< associated vs non-associated colours
  OpacityCorrection,  ///< correction on vs off
  EarlyTermination,   ///< on vs off
  Filtering,          ///< exact vs texture-unit filtering
  Step,               ///< step vs 4x step
};
inline constexpr int kCompareCount = 6;
const char* compareLabel(CompareWhat what);

struct CompareState {
  bool enabled = false;
  CompareWhat what = CompareWhat::OpacityCorrection;
  bool heatmap = false;
  float split = 0.5f;       ///< where the halves meet, fraction of the view width
  float heatScale = 0.05f;  ///< difference shown as full scale in the heat map
  DiffStats stats;
  bool statsValid = false;
  bool statsFromPreview = false;
};

/// Settings of the right half: `a` with one switch flipped.
RenderSettings compareSettings(const RenderSettings& a, CompareWhat what);

/// The render settings panel. `tf` is edited for its reference step (part of the preset).
bool drawRenderSettings(RenderSettings& settings, TransferFunction& tf);
/// The compare-view section; returns true when the choice changed.
bool drawCompare(CompareState& compare);
/// Camera values, typed or dragged. `resetRequested` is set by the Reset button.
bool drawCamera(Camera& camera);

}  // namespace tfs::ui
