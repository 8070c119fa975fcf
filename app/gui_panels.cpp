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
#include "ui/key_bindings.h"
#include "ui/settings_panel.h"

namespace tfs::app {
namespace fs = std::filesystem;

// The menu and the shortcuts open the same dialogs, from one place each.
void App::openVolumeDialog() {
  dialogPurpose_ = DialogPurpose::OpenVolume;
  dialog_.open("Open volume", ui::FileDialog::Mode::Open,
               p_.lastVolume.empty() ? fs::current_path() : fs::path(p_.lastVolume).parent_path(),
               volumeFileExtensions());
}

void App::openSavePresetDialog() {
  dialogPurpose_ = DialogPurpose::SavePreset;
  std::error_code ec;
  fs::create_directories(userPresetDir(), ec);
  dialog_.open("Save preset", ui::FileDialog::Mode::Save, userPresetDir(), {".json"},
               tf_.name + ".json");
}

void App::drawMenu() {
  if (!ImGui::BeginMainMenuBar()) {
    return;
  }
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open volume...", "Ctrl+O")) {
      openVolumeDialog();
    }
    if (ImGui::MenuItem("Load preset...")) {
      dialogPurpose_ = DialogPurpose::LoadPreset;
      dialog_.open("Load preset", ui::FileDialog::Mode::Open, userPresetDir(),
                   {".json", ".vp", ".xml", ".itf", ".tfi", ".1dt"});
    }
    ui::tooltip(
        "tfstudio presets, ParaView colour maps (.json), Slicer (.vp, presets.xml), Inviwo (.itf), "
        "Voreen (.tfi), ImageVis3D (.1dt)");
    if (ImGui::MenuItem("Export TF...")) {
      dialogPurpose_ = DialogPurpose::ExportTf;
      dialog_.open("Export transfer function (.json ParaView, .1dt ImageVis3D)",
                   ui::FileDialog::Mode::Save, fs::current_path(), {".json", ".1dt"},
                   tf_.name + ".1dt");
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
      p_.camera = Camera{};
    }
    if (ImGui::MenuItem("Fit TF range")) {
      editor_.viewSet = false;
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Shortcuts")) {
      showShortcuts_ = true;
    }
    if (ImGui::MenuItem("About")) {
      showAbout_ = true;
    }
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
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
  if (volume_) {
    ImGui::Text("%s", volume_->source.c_str());
    ImGui::TextDisabled("%d x %d x %d %s, spacing %.3g x %.3g x %.3g", volume_->dims[0],
                        volume_->dims[1], volume_->dims[2], voxelTypeName(volume_->type),
                        volume_->spacing.x, volume_->spacing.y, volume_->spacing.z);
    ImGui::TextDisabled("values %.6g .. %.6g", volume_->range[0], volume_->range[1]);
    ImGui::TextDisabled("orientation: %s", volume_->orientation.c_str());
    ui::tooltip(
        "Oriented volumes are shown as they lie in the patient: azimuth 0, elevation 0 "
        "is the anterior view (face toward you, head up, patient left on the right)");
  }
  if (loading_.active()) {
    ImGui::ProgressBar(loading_.progress(), ImVec2(-80, 0),
                       ("loading " + fs::path(loading_.spec()).filename().string()).c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      loading_.cancel();
    }
    ui::tooltip("Stop loading; the current volume stays");
  }
  if (ImGui::CollapsingHeader("Render settings", ImGuiTreeNodeFlags_DefaultOpen)) {
    ui::drawRenderSettings(p_.settings, tf_);
  }
  if (ImGui::CollapsingHeader("Compare", ImGuiTreeNodeFlags_DefaultOpen)) {
    ui::drawCompare(p_.compare, views_);
  }
  if (ImGui::CollapsingHeader("Camera")) {
    ui::drawCamera(p_.camera);
  }
  if (ImGui::CollapsingHeader("Presets", ImGuiTreeNodeFlags_DefaultOpen)) {
    drawPresetList();
  }
  const float w = ImGui::GetWindowSize().x;
  if (std::abs(w - p_.leftPanelWidth) > 0.5f) {
    p_.leftPanelWidth = std::clamp(w, 240.0f, io.DisplaySize.x * 0.6f);
  }
  ImGui::End();
}

void App::drawPresetList() {
  rescanUserPresets(false);
  auto list = [&](const std::vector<PresetEntry>& entries) {
    for (const auto& e : entries) {
      const std::string label =
          e.name + (e.colormapOnly ? "  (colour map)" : "") + "##" + e.path + e.name;
      if (ImGui::Selectable(label.c_str(), false)) {
        const double lo = volume_ ? volume_->range[0] : 0.0;
        const double hi = volume_ ? volume_->range[1] : 1.0;
        applyPreset(e, tf_, lo, hi);
        if (!e.colormapOnly && e.tf.shading) {
          p_.settings.shading = *e.tf.shading;  // a preset made with shading brings it along
        }
        tfIsDefault_ = false;
        presetPath_ = e.path;
        editor_.history.commit(tf_);
      }
      ui::tooltip(e.colormapOnly ? "Colour map: replaces only the colour curve, spread over the "
                                   "opacity curve's range"
                                 : (e.builtIn ? "Built-in preset" : e.path.c_str()));
    }
  };
  ImGui::TextDisabled("built-in");
  list(presets_);
  ImGui::TextDisabled("yours (%s)", userPresetDir().string().c_str());
  if (userPresets_.empty()) {
    ImGui::TextDisabled("  none yet: File > Save preset as...");
  }
  list(userPresets_);
  for (const auto& e : presetErrors_) {
    ImGui::TextColored(ImVec4(1, 0.5f, 0.3f, 1), "%s", e.c_str());
  }
}

void App::drawEditorPanel() {
  const ImGuiIO& io = ImGui::GetIO();
  const float statusH = ImGui::GetFrameHeight();
  const float x = p_.leftPanelWidth;
  ImGui::SetNextWindowPos(ImVec2(x, io.DisplaySize.y - statusH - p_.editorHeight),
                          ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x - x, p_.editorHeight), ImGuiCond_Always);
  ImGui::Begin("Transfer function", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
  char name[256];
  std::snprintf(name, sizeof name, "%s", tf_.name.c_str());
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 12.0f);
  if (ImGui::InputText("Name", name, sizeof name)) {
    tf_.name = name;
  }
  ui::tooltip("Preset name, saved with it");
  ImGui::SameLine();
  int space = tf_.space == TfSpace::Data ? 0 : 1;
  ImGui::TextDisabled(space == 0 ? "x in data units" : "x normalised over the value range");
  ui::TfEditorInput in;
  in.histogram = volume_ ? &histogram_ : nullptr;
  in.rangeLo = volume_ ? volume_->range[0] : 0.0;
  in.rangeHi = volume_ ? volume_->range[1] : 1.0;
  in.canvasHeight = std::max(
      60.0f, ImGui::GetContentRegionAvail().y - 4.0f * ImGui::GetFrameHeightWithSpacing() - 30.0f);
  if (ui::drawTfEditor(tf_, editor_, in)) {
    tfIsDefault_ = false;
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
    std::snprintf(quality, sizeof quality, "full %dx%d, step %.3g", st.width, st.height,
                  p_.settings.step);
  } else if (st.rowsDone > 0) {
    std::snprintf(quality, sizeof quality, "refining %d%% of %dx%d, step %.3g",
                  100 * st.rowsDone / std::max(st.height, 1), st.width, st.height,
                  p_.settings.step);
  } else {
    std::snprintf(quality, sizeof quality, "preview %dx%d, step %.3g",
                  st.width / std::max(st.previewDivisor, 1),
                  st.height / std::max(st.previewDivisor, 1), st.previewStep);
  }
  ImGui::Text("frame %.1f ms | pass %.1f ms | %s | %s", frameMs_, st.lastPassMs, quality,
              glRenderer_.c_str());
  if (glfwGetTime() < messageUntil_) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.6f, 0.9f, 0.6f, 1), " | %s", message_.c_str());
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

void App::drawPopups() {
  if (showError_) {
    ImGui::OpenPopup("Error");
    showError_ = false;
  }
  if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40.0f);
    ImGui::TextUnformatted(error_.c_str());
    ImGui::PopTextWrapPos();
    ImGui::TextDisabled("Nothing was changed: the current volume and transfer function stay.");
    if (ImGui::Button("OK", ImVec2(120, 0))) {
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (showShortcuts_) {
    ImGui::SetNextWindowSize(ImVec2(460, 0), ImGuiCond_Appearing);
    if (ImGui::Begin("Shortcuts", &showShortcuts_)) {
      ui::drawShortcutsTable();
    }
    ImGui::End();
  }
  if (showAbout_) {
    if (ImGui::Begin("About TF Studio", &showAbout_, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::TextUnformatted(
          "TF Studio: an exact emission-absorption ray caster with a TF editor.");
      ImGui::Text("GL: %s", glRenderer_.c_str());
      ImGui::Text("Settings: %s", configDir().string().c_str());
    }
    ImGui::End();
  }
  std::string chosen;
  if (dialog_.draw(chosen)) {
    onDialogChosen(chosen);
    dialogPurpose_ = DialogPurpose::None;
  }
}

void App::onDialogChosen(const std::string& chosen) {
  switch (dialogPurpose_) {
    case DialogPurpose::OpenVolume: {
      std::optional<RawSpec> raw;
      if (dialog_.chosenIsRaw()) {
        RawSpec r;
        r.dims = {dialog_.raw.dims[0], dialog_.raw.dims[1], dialog_.raw.dims[2]};
        const VoxelType types[] = {VoxelType::UInt8, VoxelType::Int16, VoxelType::UInt16,
                                   VoxelType::Float32};
        r.type = types[std::clamp(dialog_.raw.type, 0, 3)];
        r.spacing = {dialog_.raw.spacing[0], dialog_.raw.spacing[1], dialog_.raw.spacing[2]};
        r.bigEndian = dialog_.raw.bigEndian;
        raw = r;
      }
      loading_.start(chosen, raw);
      break;
    }
    case DialogPurpose::LoadPreset:
      loadPresetFile(chosen);
      break;
    case DialogPurpose::SavePreset:
      try {
        std::string path = chosen;
        if (fs::path(path).extension() != ".json") {
          path += ".json";
        }
        savePreset(tf_, path);
        presetPath_ = path;
        rescanUserPresets(true);
        message_ = "saved " + path;
        messageUntil_ = glfwGetTime() + 3.0;
      } catch (const std::exception& e) {
        showError(e.what());
      }
      break;
    case DialogPurpose::ExportTf:
      try {
        exportTransferFunction(tf_, chosen, volume_ ? volume_->range[0] : 0.0,
                               volume_ ? volume_->range[1] : 1.0);
        message_ = "exported " + chosen;
        messageUntil_ = glfwGetTime() + 3.0;
      } catch (const std::exception& e) {
        showError(e.what());
      }
      break;
    case DialogPurpose::OpenScene:
      openScene(chosen);
      break;
    case DialogPurpose::SaveScene:
      try {
        std::string path = chosen;
        if (fs::path(path).extension() != ".json") {
          path += ".json";
        }
        saveSceneTo(path);
        message_ = "saved scene " + path;
        messageUntil_ = glfwGetTime() + 3.0;
      } catch (const std::exception& e) {
        showError(e.what());
      }
      break;
    case DialogPurpose::None:
      break;
  }
}

}  // namespace tfs::app
