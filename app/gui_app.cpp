// The GUI's frame loop (one try per frame: an error is shown and the last good state kept),
// volume loading as it lands, presets, screenshots and the frame log.
#include <epoxy/gl.h>
// GLFW after epoxy: epoxy provides the GL declarations.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_internal.h>
#include <malloc.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <utility>

#include "app/gui_app.h"
#include "app/render_options.h"
#include "app/tf_argument.h"
#include "app/user_folders.h"
#include "renderer/core/error.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/tf/tf_formats.h"
#include "renderer/image/image_diff.h"
#include "renderer/image/image_io.h"
#include "ui/orientation_marker.h"
#include "ui/text_clipping.h"

namespace tfs::app {
namespace fs = std::filesystem;

App::App(GLFWwindow* window, GLFWwindow* uploadWindow, GuiOptions options, Persisted persisted,
         std::string glRenderer)
    : window_(window),
      options_(std::move(options)),
      p_(std::move(persisted)),
      glRenderer_(std::move(glRenderer)),
      uploadWindow_(uploadWindow) {
  doc_.settings = p_.settings;
  doc_.camera = p_.camera;
  // --layout over the layout of the last session.
  slices_.fourViews = options_.layout.empty() ? p_.fourViews : options_.layout == "four";
  slices_.grey = p_.sliceWindow;
  slices_.labelFill = p_.labelFill;
  slices_.labelOutline = p_.labelOutline;
  presets_.presetRange = p_.presetRange;
  reimportPresetFiles();
  rescanUserPresets(true);
  if (!options_.frameLog.empty()) {
    hooks_.frameLog.reset(std::fopen(options_.frameLog.c_str(), "w"));
  }
  if (!options_.pin.empty()) {
    int x = 0;
    int y = 0;
    if (parsePixel(options_.pin, static_cast<int>(ranges::kMaxImageSide),
                   static_cast<int>(ranges::kMaxImageSide), x, y)) {
      inspector_.pinPixelLater(x, y);
    } else {
      showError("--pin " + options_.pin + ": expected X,Y (pixels from the view's top left)");
    }
  }
  // A test's switches. Clipped text is found from the glyph quads, which are then the only
  // font-atlas quads (lines are drawn as polygons).
  if (hooks_.checkClipping) {
    ImGui::GetStyle().AntiAliasedLinesUseTex = false;
  }
  notices_.showShortcuts = hooks_.showShortcuts;
  notices_.configNote = p_.startupNote;
  session_.crashed = findCrashedSession();
  hooks_.soak.seconds = options_.soak;
  if (options_.screenshot.empty() || options_.remember) {
    session_.autosave.emplace(autosavePath(static_cast<long>(::getpid())), 1.0);
    session_.keyframesAutosave.emplace(autosaveAnimationPath(session_.autosave->file()), 1.0);
  }
}

void App::initialLoad(const std::string& volume, const std::string& tfPath) {
  if (!options_.labels.empty()) {
    // Opened once the first volume lands (over a scene's own labels).
    SceneLabels l;
    l.path = options_.labels;
    l.tablePath = options_.labelTable;
    labels_.pending = l;
  }
  if (session_.crashed) {
    std::cerr << "note: the session of " << session_.crashed->when << " (process "
              << session_.crashed->pid << ") ended without closing; its autosave "
              << session_.crashed->file.string()
              << (options_.restore ? " is restored" : " is offered for restore") << "\n";
    if (options_.restore && restoreCrashedSession()) {
      return;
    }
    session_.showRestore = !options_.restore;
  }
  if (!options_.animation.empty()) {
    keyframes_.panel.time = options_.animationTime;
    keyframes_.pendingExport = options_.exportMovie;
    openAnimation(options_.animation);
  } else if (!options_.scene.empty()) {
    openScene(options_.scene, volume);
  } else {
    if (options_.spacing) {
      const glm::dvec3& sp = *options_.spacing;
      rememberSpacing(p_, volume, std::array<double, 3>{sp.x, sp.y, sp.z});
    }
    startLoad(volume);
    // Relaunched on the last volume: its working TF, settings and camera come back with it.
    if (tfPath.empty() && volume == p_.lastVolume && p_.tf.is_object()) {
      restoreLastSession(volume);
    }
  }
  if (!tfPath.empty() && needsVolumeGradientMax(tfPath) && loading_.active()) {
    session_.pendingTfPath = tfPath;  // its gradient axis is relative to the volume on its way
  } else if (!tfPath.empty()) {
    loadPresetFile(tfPath);
    if (session_.pendingScene) {
      session_.pendingScene->tf.reset();  // --tf beside --scene replaces the scene's TF
    }
  }
  if (notices_.showError && !options_.screenshot.empty()) {
    std::cerr << "error: " << notices_.error << "\n";
    exitCode_ = 2;
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
  }
}

void App::prepareTexture(LoadedVolume& loaded) {
  if (uploadWindow_ == nullptr) {
    return;
  }
  const std::lock_guard<std::mutex> lock(uploadMutex_);
  glfwMakeContextCurrent(uploadWindow_);
  struct Release {
    Release() = default;
    Release(const Release&) = delete;
    Release& operator=(const Release&) = delete;
    ~Release() { glfwMakeContextCurrent(nullptr); }
  } release;
  loaded.texture = makeVolumeTexture(loaded.volume);
}

void App::warmVariants() {
  if (uploadWindow_ == nullptr || warming_.exchange(true)) {
    return;
  }
  if (warmer_.joinable()) {
    warmer_.join();  // the last batch, finished (warming_ was false)
  }
  warmer_ = std::jthread([this, keys = caster_.commonVariants()] {
    const std::lock_guard<std::mutex> lock(uploadMutex_);
    glfwMakeContextCurrent(uploadWindow_);
    try {
      programs_->prepare(keys);
    } catch (const std::exception&) {
      // A variant that does not build is reported when a frame needs it.
    }
    glfwMakeContextCurrent(nullptr);
    warming_ = false;
  });
}

void App::startLoad(const std::string& spec, const std::optional<RawSpec>& raw,
                    const std::optional<glm::dvec3>& spacing) {
  std::optional<glm::dvec3> given = spacing;
  if (!given) {
    if (const auto remembered = rememberedSpacing(p_, spec)) {
      given = glm::dvec3((*remembered)[0], (*remembered)[1], (*remembered)[2]);
    }
  }
  loading_.start(spec, raw, given);
}

void App::showError(const std::string& message) {
  notices_.error = message;
  notices_.showError = true;
}

void App::say(const std::string& text, double seconds) {
  notices_.message = text;
  notices_.messageUntil = glfwGetTime() + seconds;
}

void App::chooseDefaultTf() {
  // What the file says it is picks the first TF (shown, and one undo step away from the last).
  if (!doc_.volume) {
    doc_.tf = TransferFunction::defaultRamp(0.0, 1.0);
    doc_.tfIsDefault = true;
    return;
  }
  DefaultChoice choice = defaultTransferFunction(*doc_.volume, doc_.histogram, presets_.builtIn());
  if (doc_.volume->channelCount() > 1) {
    // A multi-channel stack: each channel in its dye's colour (docs/contract.md §11).
    choice.tf = TransferFunction::channelRamp(0, doc_.volume->range[0], doc_.volume->range[1]);
    choice.reason = "a ramp in each channel's dye colour";
  }
  doc_.tf = std::move(choice.tf);
  doc_.tf.markChanged();
  if (doc_.tf.shading) {
    doc_.settings.shading = *doc_.tf.shading;
  }
  doc_.tfIsDefault = true;
  if (editor_.history.size() > 0) {
    editor_.history.commit(doc_.tf);
  }
  doc_.defaultReason = choice.reason;
}

void App::pollLoad() {
  std::optional<LoadedVolume> loaded;
  const std::string spec = loading_.spec();
  const std::optional<RawSpec> raw = loading_.raw();
  try {
    loaded = loading_.poll();
  } catch (const LoadCancelled&) {
    session_.pendingScene.reset();
    say("load cancelled");
    return;
  } catch (const DataOutsideFolder& e) {
    // Ask, naming the file it would read; "Read it" allows such files and loads again.
    notices_.outsideData = {spec, raw, e.what()};
    notices_.showOutsideData = true;
    if (!options_.screenshot.empty()) {
      std::cerr << "error: " << e.what() << "\n";
      exitCode_ = 2;
      glfwSetWindowShouldClose(window_, GLFW_TRUE);
    }
    return;
  } catch (const std::exception& e) {
    session_.pendingScene.reset();
    showError(e.what());
    if (!options_.screenshot.empty()) {
      std::cerr << "error: " << e.what() << "\n";
      exitCode_ = 2;
      glfwSetWindowShouldClose(window_, GLFW_TRUE);
    }
    return;
  }
  if (!loaded) {
    return;
  }
  auto v = std::make_shared<Volume>(std::move(loaded->volume));
  // The ranges and (with an upload context) the texture came from the loading thread; without
  // one the upload happens here. Throws when the GPU cannot take the volume: the old one stays
  // (the frame's catch shows the error).
  if (loaded->texture) {
    caster_.adoptVolume(*v, std::move(*loaded->texture), std::move(loaded->blocks));
  } else {
    caster_.setVolume(*v, std::move(loaded->blocks));
  }
  warmVariants();
  const bool fromScene = session_.pendingScene && session_.pendingSceneSpec == spec;
  // Patient data opens in the anterior view (docs/contract.md §2) when it is new to this session (a
  // scene brings its own camera).
  if (!fromScene && v->oriented && (!doc_.volume || doc_.volume->source != v->source)) {
    doc_.camera.azimuth = 0.0;
    doc_.camera.elevation = 0.0;
    doc_.camera.pan = {0.0, 0.0};
  }
  const bool another = !doc_.volume || doc_.volume->source != v->source;
  if (!fromScene && another) {
    doc_.settings.crop.reset();  // crop planes belong to the volume they were set on
  }
  if (another) {
    slices_.forgetWindow();  // and a grey window to the values it was set for
  }
  // Each volume its own TF: the one it had this session, else the TF on show when it suits the
  // data, else the default for its modality (the user's TF one click and one undo away).
  const TfOnOpen onOpen = !fromScene && another ? doc_.openVolume(*v) : TfOnOpen::Keep;
  doc_.volume = v;
  doc_.volumeSpec = spec;
  doc_.volumeRaw = loaded->raw;
  doc_.volumeSpacing = loaded->spacing;
  doc_.histogram = std::move(loaded->histogram);
  doc_.joint = std::move(loaded->joint);
  doc_.gradientMax = doc_.joint.gHi;
  // The previous volume was freed on this thread, its data allocated on the loader's: give the
  // freed pages back, so that a session of many loads does not keep the largest ever loaded.
  malloc_trim(0);
  const std::vector<SceneChannel> sceneChannels =
      fromScene ? session_.pendingScene->volume.channels : std::vector<SceneChannel>{};
  if (fromScene) {
    applyScene(*session_.pendingScene);
  } else if (onOpen == TfOnOpen::Remembered) {
    editor_.history.commit(doc_.tf);
  } else if (onOpen == TfOnOpen::Default || doc_.tfIsDefault) {
    chooseDefaultTf();
  }
  session_.pendingScene.reset();
  if (fromScene && !session_.restoringFrom.empty()) {
    std::error_code ec;
    fs::remove(session_.restoringFrom, ec);  // restored: this session's autosave takes over
    session_.restoringFrom.clear();
  }
  channelsAfterLoad(*v, sceneChannels);
  labelsAfterLoad(another);
  seriesAfterLoad(std::move(loaded->series));
  editor_.viewSet = false;
  changes_.force = true;
  p_.lastVolume = spec;  // a synthetic spec too: a relaunch opens it again
  if (spec.rfind("synthetic:", 0) != 0) {
    rememberRecent(p_.recentVolumes, spec);
  }
  announceLoad(spec, loaded->seconds, onOpen);
  if (!session_.pendingTfPath.empty()) {
    loadPresetFile(std::exchange(session_.pendingTfPath, {}));
  }
}

void App::saveScreenshot(const std::string& path) {
  int fbw = 0;
  int fbh = 0;
  glfwGetFramebufferSize(window_, &fbw, &fbh);
  std::vector<float> pixels(static_cast<std::size_t>(fbw) * static_cast<std::size_t>(fbh) * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, fbw, fbh, GL_RGBA, GL_FLOAT, pixels.data());
  for (std::size_t i = 3; i < pixels.size(); i += 4) {
    pixels[i] = 1.0f;
  }
  writeImage(path, fbw, fbh, pixels);
}

void App::buildUi() {
  ImGui_ImplOpenGL3_NewFrame();
  deliverInput();
  ImGui_ImplGlfw_NewFrame();
  // The buttons as the queue has them (the backend read the live state, which may be a later
  // press of the same button).
  for (std::size_t b = 0; b < input_.buttonDown.size(); ++b) {
    ImGui::GetIO().MouseDown[b] = input_.buttonDown[b];
  }
  if (input_.buttonPointer) {
    ImGui::GetIO().MousePos = ImVec2(static_cast<float>(input_.buttonPointer->x),
                                     static_cast<float>(input_.buttonPointer->y));
  }
  ImGui::NewFrame();
  inImGuiFrame_ = true;
  logInputForTests();
  drawMenu();
  drawLeftPanel();
  drawEditorPanel();
  drawStatusBar();
  drawPopups();
  const ImGuiIO& io = ImGui::GetIO();
  view_.x = p_.leftPanelWidth;
  view_.y = ImGui::GetFrameHeight();
  view_.w = std::max(1.0f, io.DisplaySize.x - view_.x);
  view_.h = std::max(1.0f, io.DisplaySize.y - view_.y - p_.editorHeight - ImGui::GetFrameHeight());
  const bool inspecting = inspector_.active();
  if (inspecting) {
    view_.w = std::max(1.0f, view_.w - InspectorController::kPanelWidth);
  }
  // The inspector's panel goes right of the whole view area, the slices' panes included.
  const float viewRight = view_.x + view_.w;
  layoutSliceViews();
  handleViewInput();
  drawSliceViews();
  if (inspector_.active() && !inspecting) {
    // Pinned this frame: the panel opens now (the pin keeps its offset from the view's centre).
    view_.w = std::max(1.0f, view_.w - InspectorController::kPanelWidth);
  }
  if (inspector_.active()) {
    updateProbe();
    drawInspectorPanel(inspecting ? viewRight : view_.x + view_.w);
    drawPinOverlay();
  }
  if (doc_.volume) {
    ui::drawOrientationMarker(ImGui::GetBackgroundDrawList(),
                              ImVec2(view_.x + view_.w - 48.0f, view_.y + view_.h - 48.0f), 28.0f,
                              doc_.camera, doc_.volume->oriented);
  }
  if (p_.compare.enabled) {
    drawCompareOverlay();
  }
  ImGui::Render();
  inImGuiFrame_ = false;
}

void App::drawCompareOverlay() {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const ImVec2 at(view_.x + 8, view_.y + 6);
  // The switch flipped stays named in both modes.
  dl->AddText(at, IM_COL32(255, 255, 255, 220), compareLabel(p_.compare.what));
  if (!p_.compare.heatmap) {
    const float x = view_.x + p_.compare.split * view_.w;
    ImGui::GetBackgroundDrawList()->AddLine(ImVec2(x, view_.y), ImVec2(x, view_.y + view_.h),
                                            IM_COL32(255, 255, 255, 160));
    return;
  }
  // The heat map's legend: its colours against the difference they stand for, and what that is.
  const float line = ImGui::GetTextLineHeightWithSpacing();
  const ImVec2 bar(at.x, at.y + line + 2);
  constexpr float kWidth = 220.0f;
  constexpr int kSteps = 44;
  for (int i = 0; i < kSteps; ++i) {
    const glm::vec3 c = heatColour((i + 0.5) / kSteps);
    const float x0 = bar.x + kWidth * static_cast<float>(i) / kSteps;
    dl->AddRectFilled(ImVec2(x0, bar.y), ImVec2(x0 + kWidth / kSteps + 0.5f, bar.y + 12),
                      IM_COL32(static_cast<int>(c.r * 255), static_cast<int>(c.g * 255),
                               static_cast<int>(c.b * 255), 255));
  }
  dl->AddRect(bar, ImVec2(bar.x + kWidth, bar.y + 12), IM_COL32(200, 200, 200, 255));
  const float s = p_.compare.heatScale;
  char tick[32];
  const float ty = bar.y + 14;
  dl->AddText(ImVec2(bar.x, ty), IM_COL32(230, 230, 230, 255), "0");
  std::snprintf(tick, sizeof tick, "%.3g", 0.5 * s);
  dl->AddText(ImVec2(bar.x + kWidth * 0.5f - ImGui::CalcTextSize(tick).x * 0.5f, ty),
              IM_COL32(230, 230, 230, 255), tick);
  std::snprintf(tick, sizeof tick, "%.3g or more", s);
  dl->AddText(ImVec2(bar.x + kWidth - ImGui::CalcTextSize(tick).x, ty),
              IM_COL32(230, 230, 230, 255), tick);
  dl->AddText(ImVec2(bar.x, ty + line), IM_COL32(200, 200, 200, 255),
              "per pixel: max over R, G, B of |left - right|, colour values 0..1");
}

void App::frame() {
  if (hooks_.slowFrameMs > 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(hooks_.slowFrameMs));
  }
  if (!pendingDrop_.empty()) {
    startLoad(pendingDrop_);
    pendingDrop_.clear();
  }
  pollLoad();
  soakStep();
  stepAnimation();
  stepPlayback();
  buildUi();
  renderView();
  readProbeGpuPixel();
  autosave();
}

void App::afterFrame() {
  const ImGuiIO& io = ImGui::GetIO();
  if (!options_.screenshot.empty() && times_.fullFrames >= options_.frames && !loading_.active() &&
      !movieExport_.running() && keyframes_.pendingExport.empty() && !keyframes_.showOnLoad) {
    try {
      if (!options_.saveScene.empty()) {
        saveSceneTo(options_.saveScene);
        std::cout << "wrote " << options_.saveScene << "\n";
      }
      saveScreenshot(options_.screenshot);
      std::cout << "wrote " << options_.screenshot << "\n";
      if (hooks_.checkClipping) {
        for (const ui::ClippedText& c : ui::findClippedText()) {
          std::cout << "clipped text: window '" << c.window << "' at " << c.x << "," << c.y << ": "
                    << c.what << "\n";
        }
      }
      std::cout << "layout: view " << view_.x << " " << view_.y << " " << view_.w << " " << view_.h
                << " editor " << p_.leftPanelWidth << " "
                << io.DisplaySize.y - ImGui::GetFrameHeight() - p_.editorHeight << " "
                << io.DisplaySize.x - p_.leftPanelWidth << " " << p_.editorHeight << "\n";
      if (slices_.fourViews && doc_.volume) {
        // Each slice image's top-left corner and one voxel's size on the screen (for tests).
        std::cout << "slices:";
        for (const SlicePane& pane : panes_) {
          std::cout << " " << pane.image0.x << " " << pane.image0.y << " " << pane.pixel.x << " "
                    << pane.pixel.y;
        }
        std::cout << " cursor " << slices_.cursor[0] << " " << slices_.cursor[1] << " "
                  << slices_.cursor[2] << "\n";
      }
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      exitCode_ = 1;
    }
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
  }
  if (wantScreenshot_) {
    wantScreenshot_ = false;
    char name[64];
    const std::time_t now = std::time(nullptr);
    std::strftime(name, sizeof name, "tfstudio-%Y%m%d-%H%M%S.png", std::localtime(&now));
    try {
      saveScreenshot(name);
      notices_.message = std::string("saved ") + name;
    } catch (const std::exception& e) {
      notices_.message = e.what();
    }
    notices_.messageUntil = glfwGetTime() + 4.0;
  }
}

void App::writeFrameLog() {
  if (!hooks_.frameLog) {
    return;
  }
  const ProgressiveStatus& st = views_.left().status();
  // The four-view layout: the slice views' cost this frame (images remade or not).
  char slicesText[48] = "";
  if (slices_.fourViews) {
    std::snprintf(slicesText, sizeof slicesText, " slices=%.3f", times_.sliceDrawMs);
  }
  // The wall clock (seconds since the epoch) lets a script line frames up with its input marks.
  const double wall =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  std::fprintf(
      hooks_.frameLog.get(), "%.2f %.2f %s %s %s %dx%d/%d@%.2f %.3f %d %.2f%s%s\n", times_.frameMs,
      st.lastPassMs,
      editor_.dragging || editor2D_.drag != ui::Tf2DEditorState::Drag::None ? "tf-drag" : "-",
      drags_.camera ? "orbit" : (drags_.light ? "light" : "-"),
      st.complete ? "full" : (st.rowsDone > 0 ? "refine" : "preview"), st.width, st.height,
      st.previewDivisor, st.previewStep, wall, st.bands, st.worstBandMs,
      loading_.active() ? " loading" : "", slicesText);
  std::fflush(hooks_.frameLog.get());
}

int App::run() {
  auto lastFrame = std::chrono::steady_clock::now();
  while (!glfwWindowShouldClose(window_) && !closeRequestedBySignal()) {
    const bool idle = !loading_.active() && views_.complete() && options_.screenshot.empty() &&
                      !keyframes_.panel.playing && !movieExport_.running() &&
                      !(player_ && (play_.playing || player_->shown() != play_.step));
    const auto waitStart = std::chrono::steady_clock::now();
    if (idle) {
      glfwWaitEventsTimeout(0.25);  // nothing to refine: do not spin
    } else {
      glfwPollEvents();
    }
    input_.polledAt = glfwGetTime();
    const auto workStart = std::chrono::steady_clock::now();
    // The frame's time counts from the event that woke it, not from the idle wait before it.
    lastFrame += idle ? workStart - waitStart : std::chrono::steady_clock::duration::zero();
    // One try per frame: whatever a frame throws (a shader variant that fails to build, a GPU
    // that refuses a volume, a read-back) is shown, and the app goes on with its last good state.
    try {
      frame();
    } catch (const std::exception& e) {
      if (inImGuiFrame_) {
        ImGui::ErrorCheckEndFrameRecover(nullptr);
        ImGui::EndFrame();
        ImGui::Render();
        inImGuiFrame_ = false;
      }
      std::cerr << "error (shown in the window): " << e.what() << "\n";
      showError(e.what());
      changes_.force = true;
    }
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    afterFrame();
    glfwSwapBuffers(window_);
    ++times_.count;
    const auto now = std::chrono::steady_clock::now();
    times_.frameMs = std::chrono::duration<double, std::milli>(now - lastFrame).count();
    lastFrame = now;
    // What the frame costs besides the view's own rendering (the UI, its drawing, the swap): the
    // preview gets what is left of the frame-time target.
    const double busyMs = std::chrono::duration<double, std::milli>(now - workStart).count();
    times_.uiOverheadMs =
        0.8 * times_.uiOverheadMs + 0.2 * std::max(0.0, busyMs - times_.viewWorkMs);
    writeFrameLog();
  }
  loading_.cancel();
  if (!options_.saveAnimation.empty()) {
    try {
      saveAnimationTo(options_.saveAnimation);
    } catch (const std::exception& e) {
      std::cerr << "warning: the animation is not saved: " << e.what() << "\n";
    }
  }
  if (session_.autosave) {
    session_.autosave->remove();  // a clean exit: nothing to restore
    session_.keyframesAutosave->remove();
  }
  if (options_.screenshot.empty() || options_.remember) {
    rememberSession();
    glfwGetWindowPos(window_, &p_.windowX, &p_.windowY);
    glfwGetWindowSize(window_, &p_.windowWidth, &p_.windowHeight);
    std::string err;
    if (!savePersisted(p_, err)) {
      std::cerr << "warning: settings not saved: " << err << "\n";
    }
  }
  return exitCode_;
}

}  // namespace tfs::app
