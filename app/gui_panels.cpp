// The GUI's panels: menu, settings and presets on the left, the TF editor at the bottom, the
// status bar, popups and the file dialog's outcome. The widgets themselves are in ui/.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/gui_app.h"
#include "app/user_folders.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/tf/tf_formats.h"
#include "renderer/formats/volume/volume_loader.h"
#include "ui/draw_util.h"
#include "ui/key_bindings.h"
#include "ui/preset_browser.h"
#include "ui/settings_panel.h"

namespace tfs::app {
namespace fs = std::filesystem;

void App::drawMenu() {
  if (!ImGui::BeginMainMenuBar()) {
    return;
  }
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open volume...", "Ctrl+O")) {
      openVolumeDialog();
    }
    if (const std::string recent = ui::drawRecentMenu("Open recent volume", p_.recentVolumes);
        !recent.empty()) {
      startLoad(recent);
    }
    if (ImGui::MenuItem("Load preset...")) {
      dialogs_.purpose = Dialogs::Purpose::LoadPreset;
      dialogs_.dialog.open("Load preset", ui::FileDialog::Mode::Open,
                           dialogFolder("preset", userPresetDir()),
                           {".json", ".vp", ".xml", ".itf", ".tfi", ".1dt", ".2dt"});
    }
    ui::tooltip(
        "tfstudio presets, ParaView colour maps (.json), Slicer (.vp, presets.xml), Inviwo (.itf), "
        "Voreen (.tfi), ImageVis3D (.1dt, .2dt)");
    if (ImGui::MenuItem("Export TF...")) {
      openExportDialog();
    }
    if (ImGui::MenuItem("Save preset as...", "Ctrl+S")) {
      openSavePresetDialog();
    }
    ImGui::Separator();
    drawSceneMenuItems();
    ImGui::Separator();
    if (ImGui::MenuItem("Screenshot", "F12")) {
      wantScreenshot_ = true;
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) {
      glfwSetWindowShouldClose(window_, GLFW_TRUE);
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Reset camera", "R")) {
      doc_.camera = Camera{};
    }
    if (ImGui::MenuItem("Fit TF range")) {
      editor_.viewSet = false;
    }
    if (ImGui::MenuItem("Slice views", nullptr, slices_.fourViews, doc_.volume != nullptr)) {
      slices_.fourViews = !slices_.fourViews;
      changes_.force = true;
    }
    drawSliceWindowMenu();
    if (ImGui::MenuItem("Ray inspector", "Ctrl+click", inspector_.active())) {
      if (inspector_.active()) {
        inspector_.close();
      } else {
        pinAt(view_.x + 0.5f * view_.w, view_.y + 0.5f * view_.h);  // the view's centre
      }
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Shortcuts")) {
      notices_.showShortcuts = true;
    }
    if (ImGui::MenuItem("About")) {
      notices_.showAbout = true;
    }
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void App::drawVolumeInfo() {
  if (!doc_.volume) {
    return;
  }
  // Short lines that fit the panel; the whole text in the tooltips.
  const std::string name = fs::path(doc_.volume->source).filename().string();
  ImGui::TextUnformatted(name.empty() ? doc_.volume->source.c_str() : name.c_str());
  ui::tooltip(doc_.volume->source.c_str());
  ImGui::TextDisabled("%d x %d x %d %s", doc_.volume->dims[0], doc_.volume->dims[1],
                      doc_.volume->dims[2], voxelTypeName(doc_.volume->type));
  ImGui::TextDisabled("spacing %.4g x %.4g x %.4g%s", doc_.volume->spacing.x,
                      doc_.volume->spacing.y, doc_.volume->spacing.z,
                      doc_.volumeSpacing ? " (given)" : "");
  ImGui::SameLine();
  if (ImGui::SmallButton("Set##spacing")) {
    dialogs_.spacing = {doc_.volume->spacing.x, doc_.volume->spacing.y, doc_.volume->spacing.z};
    ImGui::OpenPopup("Voxel spacing");
  }
  ui::tooltip(
      "The voxel spacing in mm, for files that say none (image stacks, NumPy, raw) or "
      "say it wrong; remembered for this file");
  drawSpacingPopup();
  ImGui::TextDisabled("values %.6g .. %.6g", doc_.volume->range[0], doc_.volume->range[1]);
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("orientation: %s", doc_.volume->orientation.c_str());
  for (const std::string& w : doc_.volume->warnings) {
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "warning: %s", w.c_str());
  }
  ImGui::PopTextWrapPos();
  ui::tooltip(
      "Oriented volumes are shown as they lie in the patient: azimuth 0, elevation 0 "
      "is the anterior view (face toward you, head up, patient left on the right)");
  drawTimeControls();
}

void App::drawLeftPanel() {
  const ImGuiIO& io = ImGui::GetIO();
  const float top = ImGui::GetFrameHeight();
  const float statusH = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(0, top), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(p_.leftPanelWidth, io.DisplaySize.y - top - statusH),
                           ImGuiCond_Always);
  ImGui::Begin("Settings", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar);
  drawVolumeInfo();
  if (loading_.active()) {
    ImGui::ProgressBar(loading_.progress(), ImVec2(-80, 0),
                       ("loading " + fs::path(loading_.spec()).filename().string()).c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      loading_.cancel();
    }
    ui::tooltip("Stop loading; the current volume stays");
  }
  // Tabs, so that every part (the presets above all) is a click away, never a scroll.
  if (ImGui::BeginTabBar("left-tabs")) {
    if (presets_.selectTab) {
      options_.panel = "presets";
      presets_.selectTab = false;
    }
    auto flag = [&](const char* tab) {
      return options_.panel == tab ? ImGuiTabItemFlags_SetSelected : ImGuiTabItemFlags_None;
    };
    const ImGuiTabItemFlags presetsFlag = flag("presets");
    const ImGuiTabItemFlags renderFlag = flag("render");
    const ImGuiTabItemFlags cameraFlag = flag("camera");
    const ImGuiTabItemFlags compareFlag = flag("compare");
    const ImGuiTabItemFlags animationFlag = flag("animation");
    const ImGuiTabItemFlags labelsFlag = flag("labels");
    options_.panel.clear();  // selected once
    // Each tab's contents scroll on their own, so that a scroll bar never narrows the tab bar
    // (whose labels then would not fit).
    auto tab = [](const char* label, ImGuiTabItemFlags flags, const auto& contents) {
      if (ImGui::BeginTabItem(label, nullptr, flags)) {
        ImGui::BeginChild("##tab-contents");
        contents();
        ImGui::EndChild();
        ImGui::EndTabItem();
      }
    };
    tab("Presets", presetsFlag, [&] { drawPresetList(); });
    tab("Render", renderFlag, [&] {
      drawChannelList();
      ui::drawRenderSettings(doc_.settings, doc_.tf);
      if (doc_.volume) {
        ImGui::Separator();
        // Named by the patient's axes on an oriented volume (R-L, A-P, S-I), as in Slicer.
        if (doc_.volume->oriented) {
          ui::drawCrop(doc_.settings, doc_.volume->dims,
                       ui::patientPlaneNames(doc_.volume->boxToDisplay()));
        } else {
          ui::drawCrop(doc_.settings, doc_.volume->dims);
        }
      }
    });
    tab("Camera", cameraFlag, [&] { ui::drawCamera(doc_.camera); });
    tab("Compare", compareFlag, [&] {
      ui::drawCompare(p_.compare, {views_.statsValid(), views_.statsFromPreview(), views_.stats()});
    });
    tab("Movie", animationFlag, [&] { drawAnimationTab(); });
    tab("Labels", labelsFlag, [&] { drawLabelsTab(); });
    ImGui::EndTabBar();
  }
  const float w = ImGui::GetWindowSize().x;
  if (std::abs(w - p_.leftPanelWidth) > 0.5f) {
    p_.leftPanelWidth = std::clamp(w, 240.0f, io.DisplaySize.x * 0.6f);
  }
  ImGui::End();
}

void App::drawEditorPanel() {
  const ImGuiIO& io = ImGui::GetIO();
  const float statusH = ImGui::GetFrameHeight();
  const float x = p_.leftPanelWidth;
  ImGui::SetNextWindowPos(ImVec2(x, io.DisplaySize.y - statusH - p_.editorHeight),
                          ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x - x, p_.editorHeight), ImGuiCond_Always);
  // No scroll bar: one coming and going would narrow the canvas and rescale its axis under the
  // cursor; the canvas takes the height the rows leave instead.
  ImGui::Begin("Transfer function", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  char name[256];
  std::snprintf(name, sizeof name, "%s", doc_.tf.name.c_str());
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
  if (ImGui::InputText("Name", name, sizeof name)) {
    doc_.tf.name = name;
  }
  ui::tooltip("Preset name, saved with it");
  ImGui::SameLine();
  int space = doc_.tf.space == TfSpace::Data ? 0 : 1;
  ImGui::TextDisabled(space == 0 ? "x in data units" : "x normalised over the value range");
  // The 1D curves, or the classification by value and gradient over the same value axis: two
  // switches on the name's row (a tab bar would take a row from the canvases).
  if (options_.editorTab == "curves" || options_.editorTab == "gradient") {
    editorGradientTab_ = options_.editorTab == "gradient";
    options_.editorTab.clear();  // chosen once
  }
  ImGui::SameLine(0.0f, ImGui::GetFontSize() * 1.5f);
  if (ImGui::RadioButton("Curves", !editorGradientTab_)) {
    editorGradientTab_ = false;
  }
  ui::tooltip("The opacity and colour curves over the value histogram");
  ImGui::SameLine();
  if (ImGui::RadioButton(
          doc_.tf.usesGradient() ? "Value x gradient (in use)###tf2d" : "Value x gradient###tf2d",
          editorGradientTab_)) {
    editorGradientTab_ = true;
  }
  ui::tooltip(
      "Widgets over value and gradient magnitude, on their joint histogram, and the "
      "gradient-opacity curve (docs/contract.md §6)");
  drawPreviousTfOffer();
  if (!editorGradientTab_) {
    ui::TfEditorInput in;
    in.histogram = doc_.volume ? &doc_.histogram : nullptr;
    in.rangeLo = doc_.volume ? doc_.volume->range[0] : 0.0;
    in.rangeHi = doc_.volume ? doc_.volume->range[1] : 1.0;
    in.unit = doc_.volume && doc_.volume->modality == "CT" ? "HU" : "";
    in.canvasHeight = std::max(60.0f, ImGui::GetContentRegionAvail().y -
                                          5.0f * ImGui::GetFrameHeightWithSpacing() - 40.0f);
    if (ui::drawTfEditor(doc_.tf, editor_, in)) {
      doc_.tfIsDefault = false;
    }
  } else {
    ui::Tf2DEditorInput in;
    in.histogram = doc_.volume ? &doc_.joint : nullptr;
    in.rangeLo = doc_.volume ? doc_.volume->range[0] : 0.0;
    in.rangeHi = doc_.volume ? doc_.volume->range[1] : 1.0;
    in.gradientMax = doc_.gradientMax;
    // The 1D editor's value axis once it has one (it fits it when first drawn), else the data.
    in.viewLo = editor_.viewSet ? editor_.viewLo : in.rangeLo;
    in.viewHi = editor_.viewSet ? editor_.viewHi : in.rangeHi;
    if (!(in.viewHi > in.viewLo)) {
      in.viewHi = in.viewLo + 1.0;
    }
    in.unit = doc_.volume && doc_.volume->modality == "CT" ? "HU" : "";
    // Below the canvas: the gradient-opacity row and its strip (ui/tf_editor_2d.cpp).
    in.canvasHeight = std::max(60.0f, ImGui::GetContentRegionAvail().y -
                                          2.0f * ImGui::GetFrameHeightWithSpacing() - 64.0f);
    if (ui::drawTf2DEditor(doc_.tf, editor2D_, editor_.history, in)) {
      doc_.tfIsDefault = false;
    }
  }
  const float h = ImGui::GetWindowSize().y;
  if (std::abs(h - p_.editorHeight) > 0.5f) {
    p_.editorHeight = std::clamp(h, 180.0f, io.DisplaySize.y * 0.7f);
  }
  ImGui::End();
}

void App::drawStatusBar() {
  const ImGuiIO& io = ImGui::GetIO();
  const float h = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - h), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, h), ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 2));
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  const ProgressiveStatus& st = views_.left().status();
  char quality[160];
  if (st.complete) {
    std::snprintf(quality, sizeof quality, "full %dx%d, step %.3g, rendered in %.0f ms", st.width,
                  st.height, doc_.settings.step, st.fullMs);
  } else if (st.rowsDone > 0) {
    std::snprintf(quality, sizeof quality, "refining %d%% of %dx%d, step %.3g",
                  100 * st.rowsDone / std::max(st.height, 1), st.width, st.height,
                  doc_.settings.step);
  } else {
    std::snprintf(quality, sizeof quality, "preview %dx%d, step %.3g",
                  st.width / std::max(st.previewDivisor, 1),
                  st.height / std::max(st.previewDivisor, 1), st.previewStep);
  }
  // Render times, not the wait between frames: an idle app sleeps between them.
  std::string status =
      st.complete ? std::string(quality)
                  : "pass " + std::to_string(static_cast<int>(st.lastPassMs)) + " ms | " + quality;
  if (const std::string time = playbackStatus(); !time.empty()) {
    status = time + " | " + status;
  }
  // One line, nothing cut: the message before the renderer's name, which goes first when short
  // of room; a message too long ends in "..." (whole in its tooltip).
  const bool message = glfwGetTime() < notices_.messageUntil && !notices_.message.empty();
  const float room = ImGui::GetContentRegionAvail().x;
  const std::string renderer = " | " + glRenderer_;
  if (!message ||
      ImGui::CalcTextSize((status + renderer + " | " + notices_.message).c_str()).x <= room) {
    status += renderer;
  }
  ImGui::TextUnformatted(status.c_str());
  ui::tooltip(
      "The full image is rendered in bands within a 40 ms budget per frame; 'rendered in' is "
      "the sum of its bands, 'pass' the last band or preview");
  if (message) {
    ImGui::SameLine(0.0f, 0.0f);
    const float left = ImGui::GetContentRegionAvail().x;
    ImGui::TextColored(ImVec4(0.6f, 0.9f, 0.6f, 1), "%s",
                       ui::fitText(" | " + notices_.message, left).c_str());
    ui::tooltip(notices_.message.c_str());
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

void App::drawRestorePopup() {
  if (session_.showRestore) {
    ImGui::OpenPopup("Restore the last session?");
    session_.showRestore = false;
  }
  if (ImGui::BeginPopupModal("Restore the last session?", nullptr,
                             ImGuiWindowFlags_AlwaysAutoResize)) {
    if (session_.crashed) {
      ImGui::Text("The session of %s ended without closing (a crash?).",
                  session_.crashed->when.c_str());
      ImGui::TextUnformatted(session_.crashed->animation.empty()
                                 ? "Its volume, transfer function, settings and camera were "
                                   "autosaved."
                                 : "Its volume, transfer function, settings, camera and "
                                   "keyframes were autosaved.");
      ImGui::TextDisabled("%s", session_.crashed->file.string().c_str());
    }
    if (ImGui::Button("Restore", ImVec2(120, 0))) {
      restoreCrashedSession();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(120, 0)) || ui::actionPressed(ui::Action::Cancel)) {
      if (session_.crashed) {
        std::error_code ec;
        fs::remove(session_.crashed->file, ec);
        if (!session_.crashed->animation.empty()) {
          fs::remove(session_.crashed->animation, ec);
        }
        session_.crashed.reset();
      }
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

void App::drawPopups() {
  if (notices_.showError) {
    ImGui::OpenPopup("Error");
    notices_.showError = false;
  }
  if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40.0f);
    ImGui::TextUnformatted(notices_.error.c_str());
    ImGui::PopTextWrapPos();
    ImGui::TextDisabled("Nothing was changed: the current volume and transfer function stay.");
    if (ImGui::Button("OK", ImVec2(120, 0)) || ui::actionPressed(ui::Action::Cancel)) {
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  drawRestorePopup();
  if (notices_.showOutsideData) {
    ImGui::OpenPopup("Read a file outside the header's folder?");
    notices_.showOutsideData = false;
  }
  if (ImGui::BeginPopupModal("Read a file outside the header's folder?", nullptr,
                             ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40.0f);
    ImGui::TextUnformatted(notices_.outsideData.message.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("Read it", ImVec2(120, 0))) {
      loading_.allowDataOutsideHeaderFolder();  // for this session
      startLoad(notices_.outsideData.spec, notices_.outsideData.raw);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(120, 0)) || ui::actionPressed(ui::Action::Cancel)) {
      session_.pendingScene.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (notices_.showShortcuts) {
    // Below the menu bar and no taller than the window: on a small screen the table scrolls.
    const ImGuiIO& io = ImGui::GetIO();
    const float top = ImGui::GetFrameHeight() + 4.0f;
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, top), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.0f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(0.0f, 0.0f),
                                        ImVec2(io.DisplaySize.x, io.DisplaySize.y - top - 4.0f));
    if (ImGui::Begin("Shortcuts", &notices_.showShortcuts, ImGuiWindowFlags_AlwaysAutoResize)) {
      ui::drawShortcutsTable();
      if (ImGui::IsWindowFocused() && ui::actionPressed(ui::Action::Cancel)) {
        notices_.showShortcuts = false;
      }
    }
    ImGui::End();
  }
  if (notices_.showAbout) {
    if (ImGui::Begin("About TF Studio", &notices_.showAbout, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::TextUnformatted(
          "TF Studio: an exact emission-absorption ray caster with a TF editor.");
      ImGui::Text("GL: %s", glRenderer_.c_str());
      ImGui::Text("Settings: %s", configDir().string().c_str());
      if (ImGui::IsWindowFocused() && ui::actionPressed(ui::Action::Cancel)) {
        notices_.showAbout = false;
      }
    }
    ImGui::End();
  }
  std::string chosen;
  if (dialogs_.dialog.draw(chosen)) {
    onDialogChosen(chosen);
    dialogs_.purpose = Dialogs::Purpose::None;
  }
}

}  // namespace tfs::app
