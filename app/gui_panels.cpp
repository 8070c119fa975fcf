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

namespace {
/// A chosen save path with `ext` appended unless it already ends in it (the dialogs' rule).
std::string withExtension(const std::string& chosen, const char* ext) {
  return fs::path(chosen).extension() == ext ? chosen : chosen + ext;
}
}  // namespace

// The menu and the shortcuts open the same dialogs, from one place each.
fs::path App::dialogFolder(const char* kind, const fs::path& fallback) const {
  auto it = p_.folders.find(kind);
  std::error_code ec;
  if (it != p_.folders.end() && fs::is_directory(it->second, ec)) {
    return it->second;
  }
  return fallback;
}

void App::openVolumeDialog() {
  dialogPurpose_ = DialogPurpose::OpenVolume;
  dialog_.open(
      "Open volume", ui::FileDialog::Mode::Open,
      dialogFolder("volume", p_.lastVolume.empty() ? fs::current_path()
                                                   : fs::path(p_.lastVolume).parent_path()),
      volumeFileExtensions());
  dialog_.allowFolders(true);
}

void App::openExportDialog() {
  dialogPurpose_ = DialogPurpose::ExportTf;
  dialog_.open("Export transfer function", ui::FileDialog::Mode::Save,
               dialogFolder("export", fs::current_path()), {".json", ".1dt"},
               doc_.tf.name + ".json");
  dialog_.setFormats({{"ParaView / VTK colour map (.json)", ".json"},
                      {"ImageVis3D 1D TF (.1dt)", ".1dt"},
                      {"TF Studio preset (.json)", ".json"}},
                     exportFormat_);
}

void App::openSavePresetDialog() {
  dialogPurpose_ = DialogPurpose::SavePreset;
  std::error_code ec;
  fs::create_directories(userPresetDir(), ec);
  dialog_.open("Save preset", ui::FileDialog::Mode::Save, userPresetDir(), {".json"},
               doc_.tf.name + ".json");
}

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
      loading_.start(recent);
    }
    if (ImGui::MenuItem("Load preset...")) {
      dialogPurpose_ = DialogPurpose::LoadPreset;
      dialog_.open("Load preset", ui::FileDialog::Mode::Open,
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
      forceInvalidate_ = true;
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
  if (doc_.volume) {
    // Short lines that fit the panel; the whole text in the tooltips.
    const std::string name = fs::path(doc_.volume->source).filename().string();
    ImGui::TextUnformatted(name.empty() ? doc_.volume->source.c_str() : name.c_str());
    ui::tooltip(doc_.volume->source.c_str());
    ImGui::TextDisabled("%d x %d x %d %s", doc_.volume->dims[0], doc_.volume->dims[1],
                        doc_.volume->dims[2], voxelTypeName(doc_.volume->type));
    ImGui::TextDisabled("spacing %.4g x %.4g x %.4g", doc_.volume->spacing.x,
                        doc_.volume->spacing.y, doc_.volume->spacing.z);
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
    if (ImGui::BeginTabItem("Presets", nullptr, presetsFlag)) {
      drawPresetList();
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Render", nullptr, renderFlag)) {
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
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Camera", nullptr, cameraFlag)) {
      ui::drawCamera(doc_.camera);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Compare", nullptr, compareFlag)) {
      ui::drawCompare(p_.compare, {views_.statsValid(), views_.statsFromPreview(), views_.stats()});
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Animation", nullptr, animationFlag)) {
      drawAnimationTab();
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Labels", nullptr, labelsFlag)) {
      drawLabelsTab();
      ImGui::EndTabItem();
    }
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
  // One line, nothing cut: the message before the renderer's name, which goes first when short
  // of room; a message too long ends in "..." (whole in its tooltip).
  const bool message = glfwGetTime() < messageUntil_ && !message_.empty();
  const float room = ImGui::GetContentRegionAvail().x;
  const std::string renderer = " | " + glRenderer_;
  if (!message || ImGui::CalcTextSize((status + renderer + " | " + message_).c_str()).x <= room) {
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
                       ui::fitText(" | " + message_, left).c_str());
    ui::tooltip(message_.c_str());
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

void App::drawRestorePopup() {
  if (showRestore_) {
    ImGui::OpenPopup("Restore the last session?");
    showRestore_ = false;
  }
  if (ImGui::BeginPopupModal("Restore the last session?", nullptr,
                             ImGuiWindowFlags_AlwaysAutoResize)) {
    if (crashed_) {
      ImGui::Text("The session of %s ended without closing (a crash?).", crashed_->when.c_str());
      ImGui::TextUnformatted(crashed_->animation.empty()
                                 ? "Its volume, transfer function, settings and camera were "
                                   "autosaved."
                                 : "Its volume, transfer function, settings, camera and "
                                   "keyframes were autosaved.");
      ImGui::TextDisabled("%s", crashed_->file.string().c_str());
    }
    if (ImGui::Button("Restore", ImVec2(120, 0))) {
      restoreCrashedSession();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard", ImVec2(120, 0)) || ui::actionPressed(ui::Action::Cancel)) {
      if (crashed_) {
        std::error_code ec;
        fs::remove(crashed_->file, ec);
        if (!crashed_->animation.empty()) {
          fs::remove(crashed_->animation, ec);
        }
        crashed_.reset();
      }
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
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
    if (ImGui::Button("OK", ImVec2(120, 0)) || ui::actionPressed(ui::Action::Cancel)) {
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  drawRestorePopup();
  if (showOutsideData_) {
    ImGui::OpenPopup("Read a file outside the header's folder?");
    showOutsideData_ = false;
  }
  if (ImGui::BeginPopupModal("Read a file outside the header's folder?", nullptr,
                             ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40.0f);
    ImGui::TextUnformatted(outsideData_.message.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("Read it", ImVec2(120, 0))) {
      loading_.setOptions({true});  // for this session
      loading_.start(outsideData_.spec, outsideData_.raw);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(120, 0)) || ui::actionPressed(ui::Action::Cancel)) {
      pendingScene_.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (showShortcuts_) {
    // Below the menu bar and no taller than the window: on a small screen the table scrolls.
    const ImGuiIO& io = ImGui::GetIO();
    const float top = ImGui::GetFrameHeight() + 4.0f;
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, top), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.0f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(0.0f, 0.0f),
                                        ImVec2(io.DisplaySize.x, io.DisplaySize.y - top - 4.0f));
    if (ImGui::Begin("Shortcuts", &showShortcuts_, ImGuiWindowFlags_AlwaysAutoResize)) {
      ui::drawShortcutsTable();
      if (ImGui::IsWindowFocused() && ui::actionPressed(ui::Action::Cancel)) {
        showShortcuts_ = false;
      }
    }
    ImGui::End();
  }
  if (showAbout_) {
    if (ImGui::Begin("About TF Studio", &showAbout_, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::TextUnformatted(
          "TF Studio: an exact emission-absorption ray caster with a TF editor.");
      ImGui::Text("GL: %s", glRenderer_.c_str());
      ImGui::Text("Settings: %s", configDir().string().c_str());
      if (ImGui::IsWindowFocused() && ui::actionPressed(ui::Action::Cancel)) {
        showAbout_ = false;
      }
    }
    ImGui::End();
  }
  std::string chosen;
  if (dialog_.draw(chosen)) {
    onDialogChosen(chosen);
    dialogPurpose_ = DialogPurpose::None;
  }
}

void App::savePresetAs(const std::string& chosen) {
  try {
    const std::string path = withExtension(chosen, ".json");
    // Listed under the name the user typed: the file's stem becomes the preset's name.
    TransferFunction named = doc_.tf;
    named.name = presetNameForFile(path);
    savePreset(named, path);
    doc_.tf.name = named.name;
    presets_.lastPath = path;
    rescanUserPresets(true);
    message_ = "saved " + path + " as \"" + named.name + "\"";
    messageUntil_ = glfwGetTime() + 3.0;
  } catch (const std::exception& e) {
    showError(e.what());  // nothing written: the old file, if any, stays
  }
}

void App::onDialogChosen(const std::string& chosen) {
  const std::pair<DialogPurpose, const char*> kinds[] = {
      {DialogPurpose::OpenVolume, "volume"},       {DialogPurpose::LoadPreset, "preset"},
      {DialogPurpose::ExportTf, "export"},         {DialogPurpose::OpenScene, "scene"},
      {DialogPurpose::SaveScene, "scene"},         {DialogPurpose::ExportProbe, "probe"},
      {DialogPurpose::ExportParaView, "paraview"}, {DialogPurpose::OpenAnimation, "animation"},
      {DialogPurpose::SaveAnimation, "animation"}, {DialogPurpose::ExportMovie, "movie"}};
  for (const auto& [purpose, kind] : kinds) {
    if (purpose == dialogPurpose_) {
      p_.folders[kind] = dialog_.folder().string();
    }
  }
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
      savePresetAs(chosen);
      break;
    case DialogPurpose::ExportTf:
      try {
        exportFormat_ = dialog_.formatIndex();
        if (exportFormat_ == 2) {
          savePreset(doc_.tf, chosen);
        } else {
          // The format chosen, whatever the name's extension says.
          std::string path = chosen;
          const char* ext = exportFormat_ == 1 ? ".1dt" : ".json";
          if (fs::path(path).extension() != ext) {
            path += ext;
          }
          exportTransferFunction(doc_.tf, path, doc_.volume ? doc_.volume->range[0] : 0.0,
                                 doc_.volume ? doc_.volume->range[1] : 1.0);
        }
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
        const std::string path = withExtension(chosen, ".json");
        saveSceneTo(path);
        message_ = "saved scene " + path;
        messageUntil_ = glfwGetTime() + 3.0;
      } catch (const std::exception& e) {
        showError(e.what());
      }
      break;
    case DialogPurpose::ExportProbe:
      try {
        const std::string path = withExtension(chosen, ".csv");
        if (inspector_.probe()) {
          writeFileAtomically(path, probeCsv(*inspector_.probe()));
          message_ = "exported the ray to " + path;
          messageUntil_ = glfwGetTime() + 3.0;
        }
      } catch (const std::exception& e) {
        showError(e.what());
      }
      break;
    case DialogPurpose::ExportParaView:
      try {
        const std::string path = withExtension(chosen, ".py");
        exportParaViewTo(path);
      } catch (const std::exception& e) {
        showError(e.what());
      }
      break;
    case DialogPurpose::OpenAnimation:
    case DialogPurpose::SaveAnimation:
    case DialogPurpose::ExportMovie:
      onAnimationDialogChosen(chosen);
      break;
    default:  // the Labels tab's (and None, which it ignores)
      onLabelsDialogChosen(chosen);
      break;
  }
}

}  // namespace tfs::app
