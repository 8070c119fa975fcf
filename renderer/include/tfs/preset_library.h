// The presets a user can pick from: built into the binary (resources/presets) and in the user's
// preset folder ($XDG_CONFIG_HOME/tfstudio/presets, else ~/.config/tfstudio/presets).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tfs/transfer_function.h"

namespace tfs {

struct PresetEntry {
  std::string name;
  std::string path;  ///< file path; empty for built-in presets
  bool builtIn = false;
  bool colormapOnly =
      false;  ///< "tfstudio.kind": "colormap": applying it replaces only the colour curve
  TransferFunction tf;
};

/// The user's configuration folder for TF Studio ($XDG_CONFIG_HOME/tfstudio or ~/.config/tfstudio).
std::filesystem::path configDir();
/// configDir() / "presets".
std::filesystem::path userPresetDir();

/// The built-in presets, parsed from the embedded resources.
std::vector<PresetEntry> builtInPresets();
/// Presets in `dir` (*.json), sorted by name. Files that fail to load are reported in `errors`
/// ("file: problem") and skipped.
std::vector<PresetEntry> scanPresetDir(const std::filesystem::path& dir,
                                       std::vector<std::string>& errors);

/// Applies `entry` to `tf`: the whole TF, or only its colour curve for a colour map (the colour
/// map's normalized x is mapped onto the x span of `tf`'s opacity curve, or [lo, hi]).
void applyPreset(const PresetEntry& entry, TransferFunction& tf, double lo, double hi);

}  // namespace tfs
