// The file dialogs: where each starts (the folder its kind showed last), what each opens with,
// and what a chosen file does (open, load, save or export).
#include <imgui.h>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "app/gui_app.h"
#include "app/user_folders.h"
#include "renderer/core/output_file.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/tf/tf_formats.h"
#include "renderer/formats/volume/volume_loader.h"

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
  dialogs_.purpose = Dialogs::Purpose::OpenVolume;
  dialogs_.dialog.open(
      "Open volume", ui::FileDialog::Mode::Open,
      dialogFolder("volume", p_.lastVolume.empty() ? fs::current_path()
                                                   : fs::path(p_.lastVolume).parent_path()),
      volumeFileExtensions());
  dialogs_.dialog.allowFolders(true);
}

void App::openExportDialog() {
  dialogs_.purpose = Dialogs::Purpose::ExportTf;
  dialogs_.dialog.open("Export transfer function", ui::FileDialog::Mode::Save,
                       dialogFolder("export", fs::current_path()), {".json", ".1dt"},
                       doc_.tf.name + ".json");
  dialogs_.dialog.setFormats({{"ParaView / VTK colour map (.json)", ".json"},
                              {"ImageVis3D 1D TF (.1dt)", ".1dt"},
                              {"TF Studio preset (.json)", ".json"}},
                             dialogs_.exportFormat);
}

void App::openSavePresetDialog() {
  dialogs_.purpose = Dialogs::Purpose::SavePreset;
  std::error_code ec;
  fs::create_directories(userPresetDir(), ec);
  dialogs_.dialog.open("Save preset", ui::FileDialog::Mode::Save, userPresetDir(), {".json"},
                       doc_.tf.name + ".json");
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
    say("saved " + path + " as \"" + named.name + "\"");
  } catch (const std::exception& e) {
    showError(e.what());  // nothing written: the old file, if any, stays
  }
}

namespace {

/// The raw layout the Open dialog's fields give, when the chosen file is raw.
std::optional<RawSpec> rawFromDialog(const ui::FileDialog& d) {
  if (!d.chosenIsRaw()) {
    return std::nullopt;
  }
  RawSpec r;
  r.dims = {d.raw.dims[0], d.raw.dims[1], d.raw.dims[2]};
  const VoxelType types[] = {VoxelType::UInt8, VoxelType::Int16, VoxelType::UInt16,
                             VoxelType::Float32};
  r.type = types[std::clamp(d.raw.type, 0, 3)];
  r.spacing = {d.raw.spacing[0], d.raw.spacing[1], d.raw.spacing[2]};
  r.bigEndian = d.raw.bigEndian;
  return r;
}

}  // namespace

void App::onDialogChosen(const std::string& chosen) {
  const std::pair<Dialogs::Purpose, const char*> kinds[] = {
      {Dialogs::Purpose::OpenVolume, "volume"},
      {Dialogs::Purpose::LoadPreset, "preset"},
      {Dialogs::Purpose::ExportTf, "export"},
      {Dialogs::Purpose::OpenScene, "scene"},
      {Dialogs::Purpose::SaveScene, "scene"},
      {Dialogs::Purpose::ExportProbe, "probe"},
      {Dialogs::Purpose::ExportParaView, "paraview"},
      {Dialogs::Purpose::OpenAnimation, "animation"},
      {Dialogs::Purpose::SaveAnimation, "animation"},
      {Dialogs::Purpose::ExportMovie, "movie"}};
  for (const auto& [purpose, kind] : kinds) {
    if (purpose == dialogs_.purpose) {
      p_.folders[kind] = dialogs_.dialog.folder().string();
    }
  }
  switch (dialogs_.purpose) {
    case Dialogs::Purpose::OpenVolume:
      startLoad(chosen, rawFromDialog(dialogs_.dialog));
      break;
    case Dialogs::Purpose::LoadPreset:
      loadPresetFile(chosen);
      break;
    case Dialogs::Purpose::SavePreset:
      savePresetAs(chosen);
      break;
    case Dialogs::Purpose::ExportTf:
      try {
        dialogs_.exportFormat = dialogs_.dialog.formatIndex();
        if (dialogs_.exportFormat == 2) {
          savePreset(doc_.tf, chosen);
        } else {
          // The format chosen, whatever the name's extension says.
          std::string path = chosen;
          const char* ext = dialogs_.exportFormat == 1 ? ".1dt" : ".json";
          if (fs::path(path).extension() != ext) {
            path += ext;
          }
          exportTransferFunction(doc_.tf, path, doc_.volume ? doc_.volume->range[0] : 0.0,
                                 doc_.volume ? doc_.volume->range[1] : 1.0);
        }
        say("exported " + chosen);
      } catch (const std::exception& e) {
        showError(e.what());
      }
      break;
    case Dialogs::Purpose::OpenScene:
      openScene(chosen);
      break;
    case Dialogs::Purpose::SaveScene:
      try {
        const std::string path = withExtension(chosen, ".json");
        saveSceneTo(path);
        say("saved scene " + path);
      } catch (const std::exception& e) {
        showError(e.what());
      }
      break;
    case Dialogs::Purpose::ExportProbe:
      try {
        const std::string path = withExtension(chosen, ".csv");
        if (inspector_.probe()) {
          writeFileAtomically(path, probeCsv(*inspector_.probe()));
          say("exported the ray to " + path);
        }
      } catch (const std::exception& e) {
        showError(e.what());
      }
      break;
    case Dialogs::Purpose::ExportParaView:
      try {
        const std::string path = withExtension(chosen, ".py");
        exportParaViewTo(path);
      } catch (const std::exception& e) {
        showError(e.what());
      }
      break;
    case Dialogs::Purpose::OpenAnimation:
    case Dialogs::Purpose::SaveAnimation:
    case Dialogs::Purpose::ExportMovie:
      onAnimationDialogChosen(chosen);
      break;
    default:  // the Labels tab's (and None, which it ignores)
      onLabelsDialogChosen(chosen);
      break;
  }
}

void App::drawSpacingPopup() {
  if (!ImGui::BeginPopup("Voxel spacing")) {
    return;
  }
  ImGui::TextUnformatted("Voxel spacing (mm): x, y, z");
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 14.0f);
  ImGui::InputScalarN("##spacing", ImGuiDataType_Double, dialogs_.spacing.data(), 3, nullptr,
                      nullptr, "%.6g");
  const bool valid = std::all_of(dialogs_.spacing.begin(), dialogs_.spacing.end(),
                                 [](double v) { return ranges::kRawSpacing.range.contains(v); });
  if (!valid) {
    ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.3f, 1.0f), "each must lie in [1e-9, 1e9] mm");
  }
  // Applied by reading the file again with it: the texture, the box and every view follow.
  ImGui::BeginDisabled(!valid);
  if (ImGui::Button("Apply")) {
    rememberSpacing(p_, doc_.volumeSpec, dialogs_.spacing);
    startLoad(doc_.volumeSpec, doc_.volumeRaw);
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!doc_.volumeSpacing);
  if (ImGui::Button("The file's own")) {
    rememberSpacing(p_, doc_.volumeSpec, std::nullopt);
    startLoad(doc_.volumeSpec, doc_.volumeRaw);
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) {
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void App::announceLoad(const std::string& spec, double seconds, TfOnOpen onOpen) {
  notices_.message = "loaded " + spec + " in " + std::to_string(seconds).substr(0, 5) + " s";
  if (doc_.tfIsDefault && !doc_.defaultReason.empty()) {
    notices_.message += "; transfer function: " + doc_.defaultReason;
  }
  if (onOpen == TfOnOpen::Remembered) {
    notices_.message += "; transfer function: the one it had earlier in this session";
  }
  if (!doc_.volume->warnings.empty()) {
    notices_.message += "; " + std::to_string(doc_.volume->warnings.size()) +
                        " warning(s), see the Volume panel: " + doc_.volume->warnings.front();
  }
  if (!notices_.configNote.empty()) {
    notices_.message += "; " + notices_.configNote;  // a configuration file that was moved aside
    notices_.configNote.clear();
  }
  notices_.messageUntil = glfwGetTime() + 6.0;
}

}  // namespace tfs::app
