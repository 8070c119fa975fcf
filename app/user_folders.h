// Where the app keeps a user's files: settings, ImGui layout and presets, under the XDG config
// folder. App concerns, so they live here and not in renderer/.
#pragma once

#include <filesystem>

namespace tfs::app {

/// The user's configuration folder for TF Studio ($XDG_CONFIG_HOME/tfstudio, else
/// ~/.config/tfstudio, else ./.tfstudio when neither is set).
std::filesystem::path configDir();
/// configDir() / "presets".
std::filesystem::path userPresetDir();

}  // namespace tfs::app
