// --tf: a file, or a preset by name or stem.
#include "app/tf_argument.h"

#include <filesystem>

#include "app/user_folders.h"
#include "renderer/core/error.h"
#include "renderer/formats/tf/tf_formats.h"

namespace tfs::app {
namespace fs = std::filesystem;

std::vector<PresetEntry> knownPresets() {
  std::vector<PresetEntry> out = builtInPresets();
  std::vector<std::string> errors;
  for (PresetEntry& e : scanPresetDir(userPresetDir(), errors)) {
    out.push_back(std::move(e));
  }
  return out;
}

namespace {
/// True when `arg` is a file, or FILE#NAME of one (a map of a many-map file).
bool namesAFile(const std::string& arg) {
  std::error_code ec;
  if (fs::exists(arg, ec)) {
    return true;
  }
  const std::size_t hash = arg.rfind('#');
  return hash != std::string::npos && hash > 0 && fs::exists(arg.substr(0, hash), ec);
}

/// A path-like argument (a folder or an extension) that names nothing is a missing file, not a
/// misspelt preset.
bool looksLikeAPath(const std::string& arg) {
  return arg.find('/') != std::string::npos || fs::path(arg).has_extension();
}
}  // namespace

TransferFunction loadTfArgument(const std::string& arg, std::vector<std::string>* warnings,
                                std::array<int, 3> dims, double gradientMax) {
  if (namesAFile(arg) || looksLikeAPath(arg)) {
    return loadAnyTransferFunction(arg, warnings, dims, gradientMax);
  }
  const std::vector<PresetEntry> presets = knownPresets();
  const PresetLookup found = findPreset(presets, arg);
  if (found.entry != nullptr) {
    TransferFunction tf = found.entry->tf;
    tf.markChanged();
    return tf;
  }
  std::string message = "--tf " + arg + ": no such file, and no preset has that name or file stem";
  if (!found.near.empty()) {
    message += "; near:";
    for (std::size_t i = 0; i < found.near.size(); ++i) {
      const PresetEntry& e = *found.near[i];
      message += (i == 0 ? " \"" : ", \"") + e.name + "\" (" + e.stem + ")";
    }
  }
  throw InputError(message + " (tfstudio presets lists them all)");
}

}  // namespace tfs::app
