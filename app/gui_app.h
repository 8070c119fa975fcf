// The GUI application object: the state of one window (volume, TF, views, dialogs) and its parts.
// Its member functions are spread by concern: gui_app.cpp (the frame loop, loading, presets),
// gui_panels.cpp (menu, panels, status bar, popups and dialogs), gui_view.cpp (the volume view:
// camera input and rendering). runGui (gui.cpp) makes the window and runs it.
#pragma once

#include <epoxy/gl.h>
// GLFW after epoxy: epoxy provides the GL declarations.
#include <GLFW/glfw3.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <glm/vec2.hpp>

#include "app/app_state.h"
#include "app/autosave.h"
#include "app/background_load.h"
#include "app/channels_controller.h"
#include "app/document.h"
#include "app/gui.h"
#include "app/input_queue.h"
#include "app/inspector_controller.h"
#include "app/keyframes_controller.h"
#include "app/labels_controller.h"
#include "app/movie_export.h"
#include "app/persist.h"
#include "app/preset_shelf.h"
#include "app/slice_views.h"
#include "app/soak_driver.h"
#include "app/test_hooks.h"
#include "renderer/formats/scene/animation.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/tf/preset_library.h"
#include "renderer/formats/tf/tf_formats.h"
#include "renderer/gpu/compare_view.h"
#include "renderer/gpu/ray_caster.h"
#include "renderer/gpu/series_player.h"
#include "renderer/render/ray_probe.h"
#include "renderer/render/slice.h"
#include "ui/animation_panel.h"
#include "ui/crop_handles.h"
#include "ui/file_dialog.h"
#include "ui/labels_panel.h"
#include "ui/preset_browser.h"
#include "ui/ray_inspector.h"
#include "ui/tf_editor.h"
#include "ui/tf_editor_2d.h"

namespace tfs::app {

class App {
 public:
  /// `uploadWindow`: a hidden window whose context shares objects with `window`'s, for making
  /// volume textures on the loading thread (null: they are made on the UI thread).
  App(GLFWwindow* window, GLFWwindow* uploadWindow, GuiOptions options, Persisted persisted,
      std::string glRenderer);

  /// Starts loading `volume`; loads `tfPath` too when given (errors shown, or fatal in screenshot
  /// mode).
  void initialLoad(const std::string& volume, const std::string& tfPath);
  void onDrop(const std::string& path) { pendingDrop_ = path; }
  /// A key or mouse-button event from GLFW: delivered to ImGui at the next frames, one transition
  /// per key and button per frame (input_queue.h).
  void queueInput(InputEvent e);
  /// The pointer as GLFW's motion events report it, in their order (window coordinates).
  void notePointer(double x, double y) { input_.pointer = {x, y}; }
  std::optional<glm::dvec2> pointerFromEvents() const { return input_.pointer; }
  /// Runs frames until the window closes; saves the settings. Returns the exit code.
  int run();

 private:
  // gui_app.cpp: frames, loading, presets
  void frame();
  void buildUi();
  void drawCompareOverlay();
  void afterFrame();
  void showError(const std::string& message);
  /// Starts loading `spec` with `spacing` over the file's own, else the spacing the user gave
  /// this file before (remembered per file), else the file's.
  void startLoad(const std::string& spec, const std::optional<RawSpec>& raw = std::nullopt,
                 const std::optional<glm::dvec3>& spacing = std::nullopt);
  /// Relaunched on the last volume: its TF, label map and keyframes come back with it (each
  /// that does not read is left out, with a note).
  void restoreLastSession(const std::string& volume);
  /// What the next launch restores: the working TF, settings, camera, layout, labels and
  /// keyframes, into the session store's record.
  void rememberSession();
  /// The status line says `text` for `seconds`.
  void say(const std::string& text, double seconds = 3.0);
  void pollLoad();
  /// The status line's word on a volume that landed: the time, its TF and its warnings.
  void announceLoad(const std::string& spec, double seconds, TfOnOpen onOpen);
  void prepareTexture(LoadedVolume& loaded);
  /// Starts building the current volume's common shader variants on another thread (when the
  /// app has an upload context and no such build is running).
  void warmVariants();
  void chooseDefaultTf();
  void loadPresetFile(const std::string& path);

  // gui_scene.cpp: scene files (docs/contract.md §5)
  /// Starts loading the scene's volume (or `volumeOverride`); the scene's TF, settings and camera
  /// apply when the volume lands, so a failure anywhere keeps the current state. Errors shown.
  void openScene(const std::string& path, const std::string& volumeOverride = "");
  /// Applies the scene whose volume just landed.
  void applyScene(const Scene& scene);
  /// Saves the view as a scene (atomic); throws on failure.
  void saveSceneTo(const std::string& path);
  /// The view as a scene whose volume path is written for a scene file at `sceneFile`.
  Scene currentScene(const std::string& sceneFile) const;
  /// File › Export for ParaView: the view as a pvpython script (export-paraview's writer).
  void exportParaViewTo(const std::string& path);
  /// Autosaves the state when it has changed and settled (every frame; cheap between ticks).
  void autosave();
  /// Opens the crashed session's autosave (its volume, TF, settings and camera).
  /// Opens the crashed session's autosave; false (with a note) when it is not a good scene.
  bool restoreCrashedSession();
  /// Where the scene dialogs start: the last scene folder, else the latest scene's, else here.
  std::filesystem::path sceneFolder() const;
  void openSceneDialog();
  void openSaveSceneDialog();
  void drawSceneMenuItems();
  void rescanUserPresets(bool force);
  void saveScreenshot(const std::string& path);
  void writeFrameLog();

  // gui_panels.cpp
  void openVolumeDialog();
  void openExportDialog();
  /// The folder the dialog of `kind` showed last, else `fallback`.
  std::filesystem::path dialogFolder(const char* kind, const std::filesystem::path& fallback) const;
  void openSavePresetDialog();
  void drawMenu();
  void drawLeftPanel();
  /// The volume's facts above the tabs: name, size, spacing (Set), values, orientation, notes.
  void drawVolumeInfo();
  void drawPresetList();
  void drawEditorPanel();
  void drawStatusBar();
  void drawPreviousTfOffer();
  void reimportPresetFiles();
  /// Saves the TF as a user preset at `chosen`, named as the file.
  void savePresetAs(const std::string& chosen);
  /// Ctrl in the view: a click pins the pixel, a drag scales the opacity.
  void handleCtrlDrag();
  /// The TF's level, width and opacity factor in the status line (during a drag in the view).
  void showWindowLevel();
  void drawPopups();
  /// The info panel's Voxel spacing popup: a spacing over the file's own, or the file's again.
  void drawSpacingPopup();
  /// "Restore the last session?": a crashed session's autosave restored or discarded.
  void drawRestorePopup();
  void onDialogChosen(const std::string& chosen);

  // gui_animation.cpp: keyframes and movies (docs/contract.md §8)
  void drawAnimationTab();
  /// Each frame: playback, an export that ended, --animation and --export-movie once the
  /// volume has landed.
  void stepAnimation();
  /// The view shows the animation at the panel's time (TF, settings and camera).
  void showAnimationTime();
  /// Adds the view as a keyframe at the panel's time, or (replace >= 0) puts it in that one.
  void addViewKeyframe(int replace);
  void openAnimation(const std::string& path);
  /// The crashed session's keyframes from their autosave, which is then removed (a bad one is
  /// moved aside, with a note; the scene is restored either way).
  void restoreKeyframes(const std::filesystem::path& file);
  /// The Movie tab's dialogs: Open, Save and Export movie.
  void onAnimationDialogChosen(const std::string& chosen);
  void saveAnimationTo(const std::string& path);
  /// Starts Export movie to `chosen` (a sequence's name is numbered); errors shown.
  void startMovieExport(const std::string& chosen);

  // gui_labels.cpp: label maps (docs/contract.md §9)
  void drawLabelsTab();
  /// Opens the label map at `path` (and its table, when given) on the volume on show; on an
  /// error the labels on show stay and the error is shown.
  void openLabels(const std::string& path, const std::string& tablePath,
                  const std::optional<LabelTable>& table = std::nullopt,
                  LabelMode mode = LabelMode::Mask);
  void closeLabels();
  /// After a volume landed: a volume of another source drops the labels, the same one takes
  /// them again (the caster dropped them), and labels asked for (--labels, a scene) open now.
  void labelsAfterLoad(bool another);
  /// Hands the table as edited to the caster before a render (cheap when it did not change).
  void syncLabels();
  /// Hands the visible channels to the caster as its physical mix (gui_channels.cpp) and returns
  /// the TF it renders its own channel with (channel 0's, transparent when hidden).
  const TransferFunction& syncChannels();
  /// The Render tab's channel list: swatch, name, visibility, solo, the channel the editor edits.
  void drawChannelList();
  /// A landed volume's further channels to their casters, and the channel list reset.
  void channelsAfterLoad(const Volume& volume, const std::vector<SceneChannel>& scene);
  /// After any change of the labels (map, table, mode): what the views and probe key on.
  void labelsChanged();
  void onLabelsDialogChosen(const std::string& chosen);

  // gui_slices.cpp: the four-view layout (docs/contract.md §9)
  /// With the four-view layout: the 3D view takes the top-left quarter of the view's area, the
  /// axial, coronal and sagittal slices the others.
  void layoutSliceViews();
  /// The three slices through the cursor: their images (made again when what they show
  /// changed), the cursor, orientation letters, hover readouts and clicks.
  void drawSliceViews();
  /// The planes' outlines through the cursor in the 3D view.
  void drawPlaneOutlines();
  /// Pane p's image, cursor, title and orientation letters.
  void drawSlicePane(int p);
  /// The pointer over pane p: the wheel, a click, the readout; the value under it, if any.
  std::optional<double> sliceInput(int p);
  /// Pins the ray inspector on the 3D view's pixel through the voxel's centre.
  void pinThroughVoxel(const std::array<int, 3>& voxel);
  /// The grey window, once it is on and has none: the TF's visible span on the volume on show.
  void ensureSliceWindow();
  /// View menu: grey slices on and off, and their window (the TF's span, a CT window).
  void drawSliceWindowMenu();
  /// A right-drag on a slice in grey: the window's width (left, right) and level (up, down).
  void dragSliceWindow(bool free);
  /// The test log's lines for the grey window and the cursor (TFS_TEST_KEY_LOG).
  void logSliceWindow();
  void logSliceCursor();
  /// Each pane's wanted image (as a key), the finished job's images, and a job for what is stale.
  std::array<std::string, 3> sliceKeys();
  void takeSliceImages();
  void startSliceJob(std::array<std::string, 3> wanted);
  void updateSliceImages();

  // gui_time.cpp: time series played back (docs/contract.md §13)
  /// A landed volume's series (null: a single volume): its player starts at step 0.
  void seriesAfterLoad(std::shared_ptr<const TimeSeries> series);
  /// Each frame: the clock moves the wanted step while playing, and a prepared step is shown.
  void stepPlayback();
  /// The time slider, Play/Pause, rate, loop and the histogram's scope, under the volume's info.
  void drawTimeControls();
  /// The status line's part for playback ("step 3 of 20", or that it waits for one); empty
  /// without a series.
  std::string playbackStatus() const;

  // gui_soak.cpp (scripts/soak)
  void soakStep();

  // gui_view.cpp
  void handleViewInput();
  void renderView();
  /// The view in framebuffer pixels: the framebuffer's size and the view's rectangle in it (GL:
  /// bottom-left origin), whose size is the image the caster renders.
  struct ViewPixels {
    int fbw = 0, fbh = 0, x = 0, y = 0, w = 1, h = 1;
  };
  ViewPixels viewPixels() const;

  // gui_inspector.cpp: the ray inspector (Ctrl+click pins a pixel)
  /// Pins the pixel under (x, y) (ImGui coordinates) and opens the inspector.
  void pinAt(float x, float y);
  /// Recomputes the probe when its inputs changed; reads the GPU's pixel once it is rendered.
  void updateProbe();
  /// The inspector panel, right of the view, at `x`.
  void drawInspectorPanel(float x);
  /// The pinned pixel's marker in the view, and the held ray as a line.
  void drawPinOverlay();
  /// After the frame's render: the GPU's pixel of the probed ray, once its full image is done.
  void readProbeGpuPixel();
  void writeProbeLog();

  GLFWwindow* window_;
  GuiOptions options_;
  /// The session store's record (window, panels, recent files, folders); its settings and camera
  /// are the document's, copied in when it is saved.
  Persisted p_;
  Document doc_;
  std::string glRenderer_;

  /// The shader variants, shared by the caster and the thread that builds the common ones.
  std::shared_ptr<ProgramCache> programs_ = std::make_shared<ProgramCache>();
  RayCaster caster_{programs_};
  CompareView views_;
  ui::TfEditorState editor_;
  ui::Tf2DEditorState editor2D_;
  bool editorGradientTab_ = false;  ///< the editor shows value x gradient, not the curves

  // The controllers (each drivable from tests/ui) and the window's own state (app_state.h).
  PresetShelf presets_;
  KeyframesController keyframes_;
  MovieExport movieExport_;
  LabelsController labels_;
  ChannelsController channels_;
  /// Channels 1 on of a multi-channel volume, each in its caster (caster_ holds channel 0).
  std::vector<std::unique_ptr<RayCaster>> channelCasters_;
  /// Every channel in one texture, which the mix samples once a step (none: they differ).
  VolumeTexture packedChannels_;
  std::string channelsNote_;  ///< why the mix shows channel 0 alone now (empty: it does not)
  SliceViews slices_;
  /// The series on show and its player (null for a single volume), and the playback state.
  std::shared_ptr<const TimeSeries> series_;
  std::unique_ptr<SeriesPlayer> player_;
  struct Playback {
    int step = 0;        ///< the step wanted (shown once the player has it)
    double clock = 0.0;  ///< the time in steps while playing
    bool playing = false;
    float rate = 10.0f;  ///< steps a second
    bool loop = true;
    bool seriesHistogram = false;  ///< the editor's histogram: the whole series, not the step
    Histogram stepHistogram;       ///< the step on show's
    Histogram series;              ///< sampled over the series (made when first asked for)
    double lastTime = 0.0;
  } play_;
  InspectorController inspector_;
  SessionState session_;
  Notices notices_;
  Dialogs dialogs_;
  ViewChanges changes_;
  ViewDrags drags_;
  PointerInput input_;
  FrameTimes times_;
  TestHooks hooks_ = TestHooks::fromEnvironment();

  /// The slice panes' images (GL textures), made on another thread and uploaded here.
  struct SlicePane {
    gl::Texture texture;
    SliceAxes axes;
    int index = -1;
    ImVec2 image0{0, 0};  ///< the image's top-left corner in it
    ImVec2 pixel{1, 1};   ///< one slice pixel on the screen
    std::string key;      ///< what the image shows (remade when it changes)
    int texWidth = 0;
    int texHeight = 0;
  };
  std::array<SlicePane, 3> panes_;
  /// The slice images being made on another thread (renderSlice: milliseconds for a head CT).
  struct SliceImage {
    std::vector<std::uint8_t> rgba;
    int width = 0;
    int height = 0;
    std::string key;  ///< empty: this pane was not remade
    double ms = 0.0;
  };
  std::future<std::array<SliceImage, 3>> sliceJob_;

  GLFWwindow* uploadWindow_;
  std::mutex uploadMutex_;  ///< one loading thread at a time has the upload context
  BackgroundLoad loading_{[this](LoadedVolume& l) { prepareTexture(l); }};
  std::string pendingDrop_;
  ViewRect view_;
  bool inImGuiFrame_ = false;
  bool wantScreenshot_ = false;
  int exitCode_ = 0;

  /// Turns the light by the pointer's motion while an Alt+drag lasts.
  void handleLightDrag();
  /// Orbits, zooms or pans while a plain drag in the view lasts.
  void handleCameraDrag();
  /// Draws the crop box's handles over the view and drags its faces; true while they have the
  /// pointer (the camera then keeps still).
  bool handleCropHandles(bool inView);
  void deliverInput();
  void logInputForTests();

  /// Builds the common shader variants of a volume that has landed, with the upload context, so
  /// that a switch flipped later needs no compile in a frame. Last: joined before the rest goes.
  std::atomic<bool> warming_{false};
  std::jthread warmer_;
};

}  // namespace tfs::app
