// What --tf names (docs/contract.md §4): a file in any format TF Studio imports (FILE#NAME picks
// one map of many), or a built-in or user preset by the name the browser shows or by its file stem.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "renderer/formats/tf/preset_library.h"
#include "renderer/tf/transfer_function.h"

namespace tfs::app {

/// The built-in presets, then those in the user's presets folder (files that fail to load are
/// left out; the GUI reports them).
std::vector<PresetEntry> knownPresets();

/// The transfer function `arg` names. A path that exists is read as a file; otherwise a preset's
/// name or stem. Neither: InputError naming the argument and listing the near presets. Import
/// notes go to `warnings`; `dims` checks formats that store voxel positions, `gradientMax` (the
/// volume's largest gradient per mm, 0 when unknown) scales formats whose gradient axis is
/// relative.
TransferFunction loadTfArgument(const std::string& arg, std::vector<std::string>* warnings,
                                std::array<int, 3> dims, double gradientMax = 0.0);

}  // namespace tfs::app
