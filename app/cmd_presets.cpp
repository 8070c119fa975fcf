// tfstudio presets: every preset --tf can name, with the name the browser shows, the file stem
// and where it comes from.
#include <algorithm>
#include <iostream>
#include <string>

#include "app/commands.h"
#include "app/tf_argument.h"

namespace tfs::app {

namespace {
int runPresets() {
  const std::vector<PresetEntry> presets = knownPresets();
  std::size_t nameWidth = 4;
  std::size_t stemWidth = 4;
  for (const PresetEntry& e : presets) {
    nameWidth = std::max(nameWidth, e.name.size());
    stemWidth = std::max(stemWidth, e.stem.size());
  }
  const auto row = [&](const std::string& name, const std::string& stem,
                       const std::string& source) {
    std::cout << name << std::string(nameWidth + 2 - name.size(), ' ') << stem
              << std::string(stemWidth + 2 - stem.size(), ' ') << source << "\n";
  };
  row("name", "stem", "source");
  for (const PresetEntry& e : presets) {
    row(e.name, e.stem, presetSource(e) + (e.colormapOnly ? " (colour map)" : ""));
  }
  return kExitOk;
}
}  // namespace

Command addPresetsCommand(CLI::App& cli) {
  return {cli.add_subcommand("presets",
                             "List the presets --tf can name: name, file stem and source "
                             "(built-in, or a file of the user's presets folder)"),
          [] { return runPresets(); }};
}

}  // namespace tfs::app
