// The volume view: camera control from mouse and keys, and rendering through the compare view
// (one progressive view, or two halves and their difference) into the window's framebuffer.
#include <epoxy/gl.h>
// GLFW after epoxy: epoxy provides the GL declarations.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <stdexcept>

#include "app/gui_app.h"
#include "ui/key_bindings.h"

namespace tfs::app {

namespace {
constexpr double kFrameBudgetMs = 40.0;
// While input changes, a frame should take this long at most: the preview gets what the UI leaves
// of it (on llvmpipe the UI itself takes a large share of a frame), within these bounds.
constexpr double kFrameTargetMs = 30.0;
constexpr double kMinPreviewMs = 5.0;
constexpr double kPreviewShareOfBudget = 0.6;
// How long the pointer rests mid-drag before the view starts refining.
constexpr double kSettleSeconds = 0.1;
}  // namespace

void App::showWindowLevel() {
  const TfWindow w = windowOf(doc_.tf);
  const double lo = doc_.volume ? doc_.volume->range[0] : 0.0;
  const double hi = doc_.volume ? doc_.volume->range[1] : 1.0;
  const double scale = doc_.tf.space == TfSpace::Normalized ? hi - lo : 1.0;
  const bool ct = doc_.volume && doc_.volume->modality == "CT";
  char text[160];
  std::snprintf(text, sizeof text, "TF level %.5g, width %.5g%s; peak opacity x %.3g",
                doc_.tf.toDataX(w.level, lo, hi), w.width * scale, ct ? " HU" : "",
                static_cast<double>(editor_.opacityFactor));
  say(text);
}

void App::handleCtrlDrag() {
  if (!drags_.ctrlPress) {
    return;
  }
  ImGuiIO& io = ImGui::GetIO();
  const glm::vec2 at(io.MousePos.x, io.MousePos.y);
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    if (!drags_.opacity) {
      pinAt(drags_.ctrlPress->x, drags_.ctrlPress->y);  // a click, not a drag
    }
    drags_.ctrlPress.reset();
    drags_.opacity = false;
    editor_.viewAdjusting = false;  // the editor commits the step on its next frame
    return;
  }
  if (!drags_.opacity && glm::distance(at, *drags_.ctrlPress) > 4.0f) {
    drags_.opacity = true;
    editor_.viewAdjusting = true;
    if (!editor_.adjustBase) {
      editor_.adjustBase = doc_.tf;
    }
  }
  if (drags_.opacity && io.MouseDelta.y != 0.0f) {
    // Up: more opaque; 100 pixels double or halve every opacity.
    editor_.opacityFactor =
        std::clamp(editor_.opacityFactor * std::exp2(-io.MouseDelta.y / 100.0f), 0.0f, 1000.0f);
    ui::applyAdjustment(editor_, doc_.tf);
    showWindowLevel();
  }
}

void App::handleLightDrag() {
  if (!drags_.light) {
    return;
  }
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    drags_.light = false;
    return;
  }
  const ImVec2 d = ImGui::GetIO().MouseDelta;
  if (d.x == 0.0f && d.y == 0.0f) {
    return;
  }
  // As the orbit's 0.4 degrees a pixel: right turns the light right, up turns it up.
  const glm::dvec3 extent = doc_.volume ? doc_.volume->extent() : glm::dvec3(1.0);
  const CameraFrame frame =
      resolveCamera(doc_.camera, extent, std::max(1, static_cast<int>(view_.w)),
                    std::max(1, static_cast<int>(view_.h)));
  Light& light = doc_.settings.shadows.light;
  light = turnLight(light, d.x * 0.4, -d.y * 0.4, frame.right, frame.up);
  char text[120];
  if (light.frame == LightFrame::Camera) {
    std::snprintf(text, sizeof text, "Light from the camera: azimuth %.0f deg, elevation %.0f deg",
                  light.value.x, light.value.y);
  } else {
    const glm::dvec3 v = glm::normalize(light.value);
    std::snprintf(text, sizeof text, "Light fixed in the scene: toward %.2f, %.2f, %.2f", v.x, v.y,
                  v.z);
  }
  say(text);
}

bool App::handleCropHandles(bool inView) {
  if (!doc_.volume || !doc_.settings.crop || p_.compare.enabled) {
    drags_.cropHandles = {};
    return false;
  }
  const ImGuiIO& io = ImGui::GetIO();
  const bool popupOpen =
      ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  // A drag begins on a handle only: not over a window, not with Ctrl or Shift (the view's own
  // gestures), not while the camera turns.
  const bool mayStart =
      !io.WantCaptureMouse && inView && !popupOpen && !drags_.camera && !io.KeyCtrl && !io.KeyShift;
  const glm::dvec3 extent = doc_.volume->extent();
  const CameraFrame frame =
      inBoxFrame(resolveCamera(doc_.camera, extent, std::max(1, static_cast<int>(view_.w)),
                               std::max(1, static_cast<int>(view_.h))),
                 doc_.volume->boxToDisplay());
  ui::editCropInView(ImGui::GetBackgroundDrawList(), {view_.x, view_.y, view_.w, view_.h}, frame,
                     extent, doc_.volume->dims, *doc_.settings.crop, drags_.cropHandles, mayStart,
                     doc_.settings.cropInverse);
  return drags_.cropHandles.dragging >= 0 || (mayStart && drags_.cropHandles.hovered >= 0);
}

void App::handleCameraDrag() {
  if (!drags_.camera) {
    return;
  }
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Right) &&
      !ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
    drags_.camera = false;
    return;
  }
  Camera& cam = doc_.camera;
  const ImVec2 d = ImGui::GetIO().MouseDelta;
  if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    cam.azimuth -= d.x * 0.4;
    cam.elevation =
        std::clamp(cam.elevation + d.y * 0.4, -Camera::kMaxElevation, Camera::kMaxElevation);
  } else if (ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
    cam.zoom = std::clamp(cam.zoom * std::exp(-d.y * 0.01), Camera::kMinZoom, Camera::kMaxZoom);
  } else if (ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
    cam.pan.x -= d.x / view_.h / cam.zoom;
    cam.pan.y += d.y / view_.h / cam.zoom;
  }
}

void App::handleViewInput() {
  ImGuiIO& io = ImGui::GetIO();
  const bool inView = view_.contains(io.MousePos.x, io.MousePos.y);
  Camera& cam = doc_.camera;
  // The crop box's handles take the pointer first; the view's gestures get it when they do not.
  const bool pointerFree = !handleCropHandles(inView) && !io.WantCaptureMouse && inView;
  if (pointerFree && io.KeyCtrl && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    // Ctrl+click pins this pixel for the ray inspector; Ctrl+drag up or down scales the opacity
    // (Slicer's gesture): which one is known when the button is let go or the mouse moves.
    drags_.ctrlPress = glm::vec2(io.MousePos.x, io.MousePos.y);
  } else if (pointerFree && io.KeyAlt && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    // Alt+drag turns the light (docs/contract.md §7), turning shadows on if they were off.
    drags_.light = true;
    if (!doc_.settings.shadows.enabled) {
      doc_.settings.shadows.enabled = true;
      say("Shadows on: Alt+drag turns the light");
    }
  } else if (pointerFree && io.KeyShift && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    // Shift+drag: window/level of the whole TF (horizontal shifts, vertical spreads), as in
    // Slicer; one undo step when the button is let go.
    editor_.viewAdjusting = true;
    if (!editor_.adjustBase) {
      editor_.adjustBase = doc_.tf;
    }
  } else if (pointerFree) {
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) ||
        ImGui::IsMouseClicked(ImGuiMouseButton_Right) ||
        ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
      drags_.camera = true;
    }
    if (io.MouseWheel != 0.0f) {
      cam.zoom = std::clamp(cam.zoom * std::pow(1.1, static_cast<double>(io.MouseWheel)),
                            Camera::kMinZoom, Camera::kMaxZoom);
    }
  }
  handleCtrlDrag();
  if (editor_.viewAdjusting && !drags_.opacity) {
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      editor_.viewAdjusting = false;  // the editor commits the step on its next frame
    } else if ((io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) && editor_.adjustBase) {
      // A drag across the view moves the level by the window's width.
      const double width = windowOf(*editor_.adjustBase).width;
      editor_.levelShift += io.MouseDelta.x / std::max(view_.w, 1.0f) * (width > 0.0 ? width : 1.0);
      editor_.windowWidth = std::clamp(
          editor_.windowWidth * std::exp(-static_cast<double>(io.MouseDelta.y) * 0.005), 1e-3, 1e3);
      ui::applyAdjustment(editor_, doc_.tf);
      showWindowLevel();
    }
  }
  handleLightDrag();
  handleCameraDrag();
  // Keys act on the view only when no dialog, menu or other popup is open: a modal dialog
  // leaves the view as it is (typing "r" or "5" while browsing a folder moved the camera).
  const bool popupOpen =
      ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  if (!io.WantCaptureKeyboard && !popupOpen) {
    if (ui::actionPressed(ui::Action::ResetCamera)) {
      cam = Camera{};
    }
    // Keys 1-6: the named views (docs/contract.md §2), upright; [ and ] roll.
    const ui::Action views[] = {ui::Action::ViewAnterior, ui::Action::ViewPosterior,
                                ui::Action::ViewLeft,     ui::Action::ViewRight,
                                ui::Action::ViewSuperior, ui::Action::ViewInferior};
    static_assert(std::size(views) == kNamedViews.size());
    for (std::size_t i = 0; i < kNamedViews.size(); ++i) {
      if (ui::actionPressed(views[i])) {
        lookFrom(cam, kNamedViews[i]);
      }
    }
    if (ui::actionPressed(ui::Action::RollLeft)) {
      cam.roll = std::remainder(cam.roll - 15.0, 360.0);
    }
    if (ui::actionPressed(ui::Action::RollRight)) {
      cam.roll = std::remainder(cam.roll + 15.0, 360.0);
    }
  }
  if (ui::actionPressed(ui::Action::OpenVolume)) {
    openVolumeDialog();
  }
  if (ui::actionPressed(ui::Action::SavePreset)) {
    openSavePresetDialog();
  }
  if (ui::actionPressed(ui::Action::Screenshot)) {
    wantScreenshot_ = true;
  }
}

App::ViewPixels App::viewPixels() const {
  ViewPixels v;
  glfwGetFramebufferSize(window_, &v.fbw, &v.fbh);
  const ImGuiIO& io = ImGui::GetIO();
  const float sx = io.DisplaySize.x > 0 ? static_cast<float>(v.fbw) / io.DisplaySize.x : 1.0f;
  const float sy = io.DisplaySize.y > 0 ? static_cast<float>(v.fbh) / io.DisplaySize.y : 1.0f;
  // The view: right of the settings panel, above the editor, below the menu bar (GL: bottom-left
  // origin).
  v.x = static_cast<int>(view_.x * sx);
  v.y = v.fbh - static_cast<int>((view_.y + view_.h) * sy);
  v.w = std::max(1, static_cast<int>(view_.w * sx));
  v.h = std::max(1, static_cast<int>(view_.h * sy));
  return v;
}

void App::renderView() {
  const ViewPixels v = viewPixels();
  const int fbw = v.fbw;
  const int fbh = v.fbh;
  const int vx = v.x;
  const int vy = v.y;
  const int vw = v.w;
  const int vh = v.h;

  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fbw, fbh);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(static_cast<float>(doc_.settings.background.r),
               static_cast<float>(doc_.settings.background.g),
               static_cast<float>(doc_.settings.background.b), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (!doc_.volume) {
    return;
  }
  if (hooks_.throwAtFrame >= 0 && times_.count == hooks_.throwAtFrame) {
    throw std::runtime_error("injected test failure (TFS_TEST_THROW_AT_FRAME)");
  }

  const CompareChoice compare = p_.compare.choice();
  const bool changed =
      changes_.force || doc_.tf.version() != changes_.tfVersion ||
      channels_.version() != changes_.channelsVersion || !(doc_.settings == changes_.settings) ||
      !(doc_.camera == changes_.camera) || vw != changes_.viewW || vh != changes_.viewH ||
      compare.enabled != changes_.compare.enabled || compare.what != changes_.compare.what ||
      compare.heatmap != changes_.compare.heatmap;
  if (changed) {
    views_.invalidate();
    times_.fullFrames = 0;
  }
  changes_.force = false;
  changes_.tfVersion = doc_.tf.version();
  changes_.channelsVersion = channels_.version();
  changes_.settings = doc_.settings;
  changes_.camera = doc_.camera;
  changes_.viewW = vw;
  changes_.viewH = vh;
  changes_.compare = compare;

  // Still changing (a drag in progress or an edit this frame): stay at the preview. Between two
  // motion events of a drag (they come every 10-40 ms) the preview is kept as it is; refinement
  // starts once the pointer has rested for kSettleSeconds with the button still held, or at once
  // when the gesture ends.
  const bool gesture = drags_.camera || drags_.light || editor_.dragging ||
                       ImGui::IsAnyItemActive() || keyframes_.panel.playing;
  const double now = glfwGetTime();
  if (changed) {
    changes_.lastChangeTime = now;
  }
  const bool settling = gesture && !changed && now - changes_.lastChangeTime < kSettleSeconds;
  times_.viewWorkMs = 0.0;
  if (!settling) {
    views_.setPreviewBudget(std::clamp(kFrameTargetMs - times_.uiOverheadMs, kMinPreviewMs,
                                       kPreviewShareOfBudget * kFrameBudgetMs));
    const auto t0 = std::chrono::steady_clock::now();
    syncLabels();
    views_.update(caster_, syncChannels(), doc_.settings, doc_.camera, compare, vw, vh,
                  changed && gesture, kFrameBudgetMs);
    times_.viewWorkMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  views_.present(0, vx, vy, vw, vh, p_.compare.split);
  if (views_.complete()) {
    ++times_.fullFrames;
  }
}

}  // namespace tfs::app
