// The subcommands of tfstudio (docs/contract.md §4), one file each: cmd_render.cpp (render, info,
// export-paraview), cmd_probe.cpp, cmd_bench.cpp, cmd_presets.cpp, cmd_movie.cpp, cmd_slice.cpp,
// cmd_convert.cpp, and cmd_gui.cpp for the GUI's own flags. main.cpp holds the table of them and
// maps exceptions to exit codes.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

#include "app/render_options.h"
#include "renderer/render/render_settings.h"

namespace tfs::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitOther = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNoGl = 3;

/// A subcommand added to the command line: its parsed state, and what runs when it was chosen.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command addRenderCommand(CLI::App& cli);
Command addInfoCommand(CLI::App& cli);
Command addBenchCommand(CLI::App& cli);
Command addProbeCommand(CLI::App& cli);
Command addExportCommand(CLI::App& cli);
Command addPresetsCommand(CLI::App& cli);
Command addMovieCommand(CLI::App& cli);
Command addSliceCommand(CLI::App& cli);
Command addConvertCommand(CLI::App& cli);

/// One row per subcommand: the name on the command line and how it is added.
struct CommandEntry {
  const char* name;
  Command (*add)(CLI::App& cli);
};
inline constexpr CommandEntry kCommands[] = {
    {"render", addRenderCommand},  {"bench", addBenchCommand},
    {"probe", addProbeCommand},    {"export-paraview", addExportCommand},
    {"info", addInfoCommand},      {"presets", addPresetsCommand},
    {"movie", addMovieCommand},    {"slice", addSliceCommand},
    {"convert", addConvertCommand}};

/// The GUI: its own flags (no subcommand).
int runGuiCommand(int argc, char** argv);

/// Notes on stderr for flags that have no effect with the others given.
void noteIneffectiveOptions(const RenderOptions& o, const RenderSettings& s);
/// Every output is checked before the work (renderer/core/output_file.h has the rule).
void checkOutputFolder(const std::string& out);
/// The median of `v` (0 when empty): what the benchmarks quote.
double median(std::vector<double> v);
/// Refuses (InputError) a WxH render that the address-space limit cannot hold.
void checkImageMemory(int width, int height);

}  // namespace tfs::app
