// The soak's random edits (scripts/soak): TF points moved, added and removed, presets applied,
// undo and redo, switches flipped, the camera moved, the compare view toggled, volumes loaded.
// What a user does in an afternoon, in minutes. It acts on the document and the editor's history
// only, so tests drive it without a window; the app counts GL errors and reports memory around it.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "app/document.h"
#include "renderer/formats/tf/preset_library.h"
#include "renderer/render/compare_choice.h"
#include "ui/tf_history.h"

namespace tfs::app {

class SoakDriver {
 public:
  /// `volumes`: what the soak loads in turn (soakVolumes() by default).
  explicit SoakDriver(std::vector<std::string> volumes, std::uint32_t seed = 12345);

  /// What the app does besides the edits the step made to the document.
  struct Step {
    std::string load;  ///< a volume to load now, or ""
  };
  /// One random action at time `now` (seconds): edits `doc` (its TF through `history`, its
  /// settings through the field table, its camera) or `compare`, or asks for a volume (at least
  /// every 20 s).
  Step step(double now, Document& doc, CompareState& compare, ui::TfHistory& history,
            const std::vector<PresetEntry>& presets);

  long actions() const { return actions_; }
  long loads() const { return loads_; }

 private:
  void editTf(Document& doc, ui::TfHistory& history, const std::vector<PresetEntry>& presets);
  void flipSetting(RenderSettings& s);

  std::vector<std::string> volumes_;
  std::mt19937 rng_;
  double lastLoad_ = 0.0;
  long actions_ = 0;
  long loads_ = 0;
};

/// Synthetic volumes of a few sizes and types, and the sample scans when TFS_SAMPLES_DIR has
/// them.
std::vector<std::string> soakVolumes();

}  // namespace tfs::app
