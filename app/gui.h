// The interactive application: a GLFW window with the Dear ImGui editor and the live ray caster.
#pragma once

#include <optional>
#include <string>

#include <glm/vec3.hpp>

namespace tfs::app {

struct GuiOptions {
  std::string volume;      ///< empty: the last volume, else the Marschner-Lobb test signal
  std::string tf;          ///< preset file; empty: a preset matching the volume
  std::string screenshot;  ///< save the window to this PNG after `frames` full-quality frames, exit
  int frames = 5;
  int width = 0;  ///< window size (0: remembered or 1280x800)
  int height = 0;
  std::string compare;    ///< start with the compare view on: compositing, association, ...
  bool heatmap = false;   ///< ... showing the difference heat map
  std::string frameLog;   ///< each frame's times and state (scripts/measure/frame-log-stats)
  std::string scene;      ///< open this scene file (its volume unless `volume` is given)
  std::string saveScene;  ///< with `screenshot`: also save the view as a scene file here
  /// The left panel's tab to start on: presets, render, camera, compare, animation, labels.
  std::string panel;
  std::string editorTab;  ///< the TF editor's tab to start on: curves, gradient
  bool remember = false;  ///< with `screenshot`: read and save the session as a normal run does
  bool restore = false;   ///< restore a crashed session's autosave without asking
  double soak = 0.0;      ///< random edits for this many seconds, then exit (scripts/soak)
  std::string pin;        ///< "X,Y": pin this pixel of the view's image (as a Ctrl+click does)
  std::string probeLog;   ///< append the ray inspector's numbers to this file when they change
  std::string animation;  ///< open this animation file (its keyframes and volume)
  double animationTime = 0.0;  ///< with `animation`: the time shown
  std::string exportMovie;     ///< with `animation`: export the movie here once the volume lands
  std::string saveAnimation;   ///< save the Movie tab's keyframes here when the app closes
  /// "four": the 3D view and the three slices; "3d": the 3D view alone; empty: the last
  /// session's layout.
  std::string layout;
  std::string labels;      ///< a label map on the volume's grid, opened once it has landed
  std::string labelTable;  ///< with `labels`: its table (Slicer's or ITK-SNAP's)
  /// --spacing X,Y,Z: VOLUME's voxel spacing (mm) over its own, remembered for that file.
  std::optional<glm::dvec3> spacing;
};

/// Runs the GUI until the window closes. Returns the process exit code (0, or 2 when the volume
/// or preset given on the command line cannot be loaded in screenshot mode, 3 without a display
/// or OpenGL 4.5).
int runGui(const GuiOptions& options);

/// True once SIGTERM, SIGINT or SIGHUP asked the app to quit: it then closes as from the window's
/// close button (settings saved, the autosave removed), not as a crash.
bool closeRequestedBySignal();

}  // namespace tfs::app
