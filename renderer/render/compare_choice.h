// What a compare view compares: the switch its right half flips, by name (CLI --compare,
// settings files) and label (GUI), and the state the GUI keeps of it. GL-free, so that ui/ and
// the settings files need nothing of the views that render it (compare_view.h).
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "renderer/render/render_settings.h"

namespace tfs {

/// What the right half of a compare view differs in.
enum class CompareWhat {
  Compositing,        ///< front-to-back vs back-to-front
  Association,        ///< associated vs non-associated colours
  OpacityCorrection,  ///< correction on vs off
  EarlyTermination,   ///< on vs off
  Filtering,          ///< exact vs texture-unit filtering
  Step,               ///< step vs 4x step
  Classification,     ///< post vs pre-integrated classification
  Shadows,            ///< shadows off (the light local to each sample) vs on
};

/// One row per CompareWhat: its name (CLI `--compare`, settings files) and its label (GUI).
struct CompareWhatInfo {
  CompareWhat what;
  const char* name;
  const char* label;
};
std::span<const CompareWhatInfo> compareChoices();
const char* compareName(CompareWhat what);
const char* compareLabel(CompareWhat what);
std::optional<CompareWhat> parseCompareName(std::string_view name);

/// Settings of the right half: `a` with one switch flipped.
RenderSettings compareSettings(const RenderSettings& a, CompareWhat what);

/// What the caller chose for the compare view this frame.
struct CompareChoice {
  bool enabled = false;  ///< off: only the left view renders, over the whole rectangle
  CompareWhat what = CompareWhat::OpacityCorrection;
  bool heatmap = false;     ///< show max |left - right| instead of the two halves
  double heatScale = 0.05;  ///< difference shown as full scale in the heat map
  bool operator==(const CompareChoice&) const = default;
};

/// The compare view as the GUI keeps it (the panel, the settings file).
struct CompareState {
  bool enabled = false;
  CompareWhat what = CompareWhat::OpacityCorrection;
  bool heatmap = false;
  float split = 0.5f;       ///< where the halves meet, fraction of the view width
  float heatScale = 0.05f;  ///< difference shown as full scale in the heat map
  CompareChoice choice() const { return {enabled, what, heatmap, heatScale}; }
};

}  // namespace tfs
