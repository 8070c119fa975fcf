// The presets a user can pick from: built into the binary (resources/presets), and those in a
// folder of preset files (the app passes the user's folder, app/user_folders.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "renderer/tf/transfer_function.h"
#include "renderer/volume/volume.h"

namespace tfs {

struct PresetEntry {
  std::string name;
  std::string path;  ///< file path; empty for built-in presets
  std::string stem;  ///< the file's name without ".json" (built-ins: their resource's)
  bool builtIn = false;
  bool colormapOnly =
      false;  ///< "tfstudio.kind": "colormap": applying it replaces only the colour curve
  TransferFunction tf;
};

/// The built-in presets, parsed from the embedded resources.
std::vector<PresetEntry> builtInPresets();
/// Presets in `dir` (*.json), sorted by name. Files that fail to load are reported in `errors`
/// ("file: problem") and skipped.
std::vector<PresetEntry> scanPresetDir(const std::filesystem::path& dir,
                                       std::vector<std::string>& errors);

/// The preset a user named on the command line or in a scene: the one whose name or file stem is
/// `text` (any case; a name before a stem, built-ins first as `entries` lists them), else none
/// with up to five near ones (a word in common, or a few letters off) for the error message.
struct PresetLookup {
  const PresetEntry* entry = nullptr;
  std::vector<const PresetEntry*> near;
};
PresetLookup findPreset(const std::vector<PresetEntry>& entries, const std::string& text);
/// The name a preset saved as `path` is listed under: the file's name without ".json", as the
/// user typed it ("my xray turbo.json" -> "my xray turbo").
std::string presetNameForFile(const std::string& path);
/// Where a preset comes from, for lists and messages: "built-in" or its file.
std::string presetSource(const PresetEntry& entry);

/// The transfer function a volume opens with when the user has not picked one, and why (shown
/// to the user): the band for the Marschner-Lobb signal; "CT skin + bone" for modality CT or a
/// Hounsfield-like range (integers from <= -900 to >= 1000); "MRI head" for modality MR; else a
/// grey ramp over the histogram's 1-99 % range.
struct DefaultChoice {
  TransferFunction tf;
  std::string reason;
};
DefaultChoice defaultTransferFunction(const Volume& volume, const Histogram& histogram,
                                      const std::vector<PresetEntry>& builtIns);

/// Applies `entry` to `tf`: the whole TF, or only its colour curve for a colour map (the colour
/// map's normalized x is mapped onto the data's value range [lo, hi], as ParaView does).
void applyPreset(const PresetEntry& entry, TransferFunction& tf, double lo, double hi);

}  // namespace tfs
