// The window's own state besides its controllers, in groups that say what each part is for:
// the session (autosave, restore, what applies when a load lands), the notices (status line and
// popups), the file dialog, what the view last showed (to know when to render again), the drags
// in the view, the input queue's bookkeeping and the frame's timings. Plain data: App's files
// act on them.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include "app/autosave.h"
#include "app/input_queue.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/render/compare_choice.h"
#include "renderer/render/render_settings.h"
#include "ui/crop_handles.h"
#include "ui/file_dialog.h"

namespace tfs::app {

/// Autosave, the crashed session's restore, and what applies when the volume now loading lands.
struct SessionState {
  std::optional<Scene> pendingScene;  ///< applies when the load of pendingSceneSpec lands
  std::string pendingSceneSpec;
  std::string pendingTfPath;  ///< a TF read against its volume (.2dt), loaded when it lands
  /// On in normal runs, off in screenshot runs without --remember.
  std::optional<Autosaver> autosave;
  std::optional<Autosaver> keyframesAutosave;  ///< beside autosave, while there are keyframes
  double lastSnapshot = -1.0;
  bool autosaveFailed = false;
  std::optional<CrashedSession> crashed;  ///< offered for restore at the start
  bool showRestore = false;
  std::filesystem::path restoringFrom;  ///< deleted once its volume has landed
};

/// The status line's message and the popups that say something.
struct Notices {
  std::string message;
  double messageUntil = 0.0;  ///< glfwGetTime() when the message goes
  std::string error;
  bool showError = false;
  /// A volume whose values lie outside what its header says: open anyway, or not.
  struct OutsideDataRequest {
    std::string spec;
    std::optional<RawSpec> raw;
    std::string message;
  } outsideData;
  bool showOutsideData = false;
  bool showShortcuts = false;
  bool showAbout = false;
  std::string configNote;  ///< a configuration file moved aside, shown with the first load
};

/// The file dialog and what its choice is for.
struct Dialogs {
  enum class Purpose {
    None,
    OpenVolume,
    LoadPreset,
    SavePreset,
    ExportTf,
    OpenScene,
    SaveScene,
    ExportProbe,
    ExportParaView,
    OpenAnimation,
    SaveAnimation,
    ExportMovie,
    OpenLabels,
    OpenLabelTable,
    SaveLabelTable
  };
  ui::FileDialog dialog;
  Purpose purpose = Purpose::None;
  int exportFormat = 0;  ///< the Export dialog's format, kept while the app runs
  /// The Voxel spacing popup's fields (mm), filled from the volume when it opens.
  std::array<double, 3> spacing{1.0, 1.0, 1.0};
};

/// What the view showed when it was last rendered: a change of any starts the image again.
struct ViewChanges {
  std::uint64_t tfVersion = 0;
  std::uint64_t channelsVersion = 0;  ///< ChannelsController::version()
  RenderSettings settings;
  Camera camera;
  CompareChoice compare;
  double lastChangeTime = 0.0;  ///< glfwGetTime() of the last change of what the view shows
  int viewW = 0;
  int viewH = 0;
  bool force = true;  ///< render again whatever changed (labels, a layout switch)
};

/// The drags in the view.
struct ViewDrags {
  bool camera = false;                 ///< a plain drag orbits, zooms or pans
  bool light = false;                  ///< an Alt+drag turns the light
  ui::CropHandles cropHandles;         ///< the crop box's face handles
  std::optional<glm::vec2> ctrlPress;  ///< where a Ctrl+press began
  bool opacity = false;                ///< that press became a Ctrl+drag (opacity)
};

/// Key and mouse events as GLFW reports them, delivered to ImGui one transition per frame.
struct PointerInput {
  static constexpr double kDoubleClickSeconds = 0.30;  ///< ImGui's default
  InputQueue queue;
  std::array<bool, 5> buttonDown{};
  std::array<double, 5> lastPress{-1e9, -1e9, -1e9, -1e9, -1e9};
  double polledAt = 0.0;              ///< when the last poll for events returned (glfwGetTime)
  std::optional<glm::dvec2> pointer;  ///< from motion events; none before the first
  /// The pointer of the last button event handed to ImGui this frame: a press is seen where it
  /// was made, though the pointer may have moved on within the same slow frame.
  std::optional<glm::dvec2> buttonPointer;
};

/// The frame's timings (the frame log and the status line).
struct FrameTimes {
  double frameMs = 0.0;
  double viewWorkMs = 0.0;    ///< this frame's rendering of the view (preview or bands)
  double uiOverheadMs = 0.0;  ///< smoothed cost of a frame besides that
  double slicesMs = 0.0;      ///< the last remake of the slice images
  double sliceDrawMs = 0.0;   ///< this frame's slice views (images, overlays, input)
  int fullFrames = 0;
  int count = 0;  ///< frames so far
};

}  // namespace tfs::app
