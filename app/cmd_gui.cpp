// tfstudio with no subcommand: the GUI's own flags (docs/contract.md §4 names the subcommands).
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "renderer/core/error.h"
#include "renderer/core/output_file.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/image/movie_file.h"
#include "renderer/render/compare_choice.h"
#ifdef TFS_HAVE_GUI
#include "app/gui.h"
#endif

namespace tfs::app {

#ifdef TFS_HAVE_GUI
constexpr SettingRange kSoakSeconds{"gui.soak", "--soak", {0.0, 86400.0}, 0.0};
#endif

#ifndef TFS_HAVE_GUI
int runGuiCommand(int /*argc*/, char** /*argv*/) {
  std::cerr << "error: this tfstudio was built without the GUI (TFS_BUILD_GUI=OFF); use "
               "`tfstudio render`, `bench` or `info`\n";
  return kExitNoGl;
}
#else
namespace {

/// The GUI's flags; `size` and `spacing` take --size and --spacing as text (parsed after).
void addGuiOptions(CLI::App& cli, GuiOptions& o, std::string& size, std::string& spacing) {
  cli.add_option("VOLUME", o.volume,
                 "Volume to open (default: the last one, else the Marschner-Lobb signal)");
  cli.add_option("--tf", o.tf, "Transfer-function preset to start with");
  cli.add_option(
      "--screenshot", o.screenshot,
      "Render --frames frames at full quality, save the window (UI included) to this PNG, exit");
  addInteger(cli, "--frames", o.frames, 1, 100000, "Full-quality frames before the screenshot");
  cli.add_option("--size", size, "Window size WxH (default: remembered, else 1280x800)");
  // The compare view's own table: every choice the GUI offers, by the name settings files use.
  std::vector<std::string> compareNames;
  for (const auto& c : compareChoices()) {
    compareNames.emplace_back(compareName(c.what));
  }
  cli.add_option("--compare", o.compare, "Start with the compare view flipping this switch")
      ->check(CLI::IsMember(compareNames));
  cli.add_flag("--heatmap", o.heatmap, "With --compare: show the difference heat map");
  cli.add_option("--scene", o.scene,
                 "Open this scene file (its volume, TF, settings and camera; VOLUME, when given, "
                 "replaces its volume and --tf its TF)");
  cli.add_option("--save-scene", o.saveScene,
                 "With --screenshot: also save the view as a scene file (for `tfstudio render "
                 "--scene`)");
  cli.add_option("--panel", o.panel, "The left panel's tab to start on")
      ->check(CLI::IsMember({"presets", "render", "camera", "compare", "animation", "labels"}));
  cli.add_option("--layout", o.layout,
                 "four: the 3D view beside the axial, coronal and sagittal slices through one "
                 "cursor; 3d: the 3D view alone (default: the last session's layout)")
      ->check(CLI::IsMember({"3d", "four"}));
  cli.add_option("--labels", o.labels,
                 "Open this label map (an integer volume on VOLUME's grid) once the volume has "
                 "landed: the Labels tab colours the volume label by label");
  cli.add_option("--label-table", o.labelTable,
                 "With --labels: its table (3D Slicer's colour table or ITK-SNAP's label file)");
  cli.add_option("--spacing", spacing,
                 "VOLUME's voxel spacing X,Y,Z in mm over the file's own (image stacks, NumPy and "
                 "raw files say none); remembered for that file");
  cli.add_option("--animation", o.animation,
                 "Open this animation file (tfstudio.animation) in the Movie tab, with its "
                 "volume");
  addNumber(cli, "--animation-time", o.animationTime, ranges::kMovieTime,
            "With --animation: show the animation at this time (seconds)");
  cli.add_option("--export-movie", o.exportMovie,
                 "With --animation: export the movie to this file (.mp4, or a %04d pattern) as "
                 "Export movie does; with --screenshot the app waits for it before it exits");
  cli.add_option("--save-animation", o.saveAnimation,
                 "Save the Movie tab's keyframes to this animation file when the app closes");
  cli.add_option("--editor", o.editorTab,
                 "The TF editor's tab to start on: the 1D curves or value x gradient")
      ->check(CLI::IsMember({"curves", "gradient"}));
  cli.add_flag("--remember", o.remember,
               "With --screenshot: start from the remembered session (volume, TF, camera, "
               "settings) and remember it at exit, as a normal run does");
  cli.add_flag("--restore", o.restore,
               "Restore the autosave of a session that ended without closing (a crash), without "
               "asking");
  addNumber(cli, "--soak", o.soak, kSoakSeconds,
            "Edit at random (TF, switches, camera, loads) for this many seconds, count GL "
            "errors, exit (scripts/soak)");
  cli.add_option("--pin", o.pin,
                 "Pin this pixel of the view (X,Y from its top left, as Ctrl+click does) and open "
                 "the ray inspector");
  cli.add_option(
      "--probe-log", o.probeLog,
      "Append the ray inspector's numbers to this file whenever they change (for tests)");
  cli.add_option("--frame-log", o.frameLog,
                 "Write each frame's time and state to this file (for measurements)");
}

}  // namespace

int runGuiCommand(int argc, char** argv) {
  CLI::App cli{
      "TF Studio: edit a transfer function and see the volume rendered live.\n"
      "Subcommands: render (headless image), bench (timing), probe (one pixel's ray), "
      "export-paraview (a pvpython script of the view), info (GL); see `tfstudio render "
      "--help`."};
  app::GuiOptions o;
  std::string size;
  std::string spacing;
  addGuiOptions(cli, o, size, spacing);
  try {
    cli.parse(argc, argv);
    if (!size.empty()) {
      parseSize(size, o.width, o.height);
    }
    if (!spacing.empty()) {
      o.spacing = parseSpacing(spacing, "--spacing");
    }
    if (!o.exportMovie.empty()) {
      // Said before a window opens, as the movie command says it (the export checks the rest).
      if (o.animation.empty()) {
        throw InputError("--export-movie " + o.exportMovie + ": needs --animation FILE");
      }
      const std::string out = movieOutputFor(o.exportMovie, ".png");
      if (!isMp4Path(out)) {
        checkFramePattern(out);
      }
      checkOutput(isMp4Path(out) ? out : framePath(out, 0));
    }
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    cli.exit(e);
    return kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  return runGui(o);
}
#endif

}  // namespace tfs::app
