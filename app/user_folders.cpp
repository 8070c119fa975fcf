// The user's folders; see user_folders.h.
#include "app/user_folders.h"

#include <cstdlib>

namespace tfs::app {
namespace fs = std::filesystem;

fs::path configDir() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg != nullptr && *xdg != '\0') {
    return fs::path(xdg) / "tfstudio";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return fs::path(home) / ".config" / "tfstudio";
  }
  return fs::path(".tfstudio");
}

fs::path userPresetDir() { return configDir() / "presets"; }

}  // namespace tfs::app
