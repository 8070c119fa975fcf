// The GUI's presets: the user's folder rescanned, files of many maps listed in the browser (and
// re-imported at the next start), a preset loaded, the browser panel, and the offer to
// bring back the TF a newly opened volume did not suit.
#include <imgui.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "app/gui_app.h"
#include "app/tf_argument.h"
#include "app/user_folders.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/tf/tf_formats.h"
#include "ui/draw_util.h"
#include "ui/preset_browser.h"
#include "ui/tf_editor.h"

namespace tfs::app {
namespace fs = std::filesystem;

void App::rescanUserPresets(bool force) {
  // Re-parse only when the folder's listing (names, sizes, times) changed; a listing is cheap.
  const double now = glfwGetTime();
  if (!force && now - lastPresetScan_ < 2.0) {
    return;
  }
  lastPresetScan_ = now;
  std::string stamp;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(userPresetDir(), ec)) {
    std::error_code ec2;
    stamp += e.path().filename().string() + ":" + std::to_string(e.file_size(ec2)) + ":" +
             std::to_string(e.last_write_time(ec2).time_since_epoch().count()) + ";";
  }
  if (!force && stamp == presetDirStamp_) {
    return;
  }
  presetDirStamp_ = stamp;
  presetErrors_.clear();
  userPresets_ = scanPresetDir(userPresetDir(), presetErrors_);
}

bool App::listPresetFile(const std::string& path, TfImport& imp) {
  if (imp.tfs.size() <= 1) {
    return false;
  }
  std::vector<PresetEntry> entries;
  entries.reserve(imp.tfs.size());
  for (auto& t : imp.tfs) {
    PresetEntry e;
    e.name = t.name;
    e.path = path + "#" + t.name;
    auto kind = t.extra.find("tfstudio.kind");
    e.colormapOnly = kind != t.extra.end() && kind->second == "\"colormap\"";
    e.tf = std::move(t);
    entries.push_back(std::move(e));
  }
  std::erase_if(imported_, [&](const auto& f) { return f.first == path; });
  imported_.emplace_back(path, std::move(entries));
  rememberRecent(p_.importedPresets, path);  // listed again at the next start
  return true;
}

void App::reimportPresetFiles() {
  // The files of the last session, quietly: one that moved or broke is dropped from the list.
  // Oldest first, so that each re-import puts the list back in its order (newest first).
  std::vector<std::string> files = p_.importedPresets;
  std::reverse(files.begin(), files.end());
  p_.importedPresets.clear();
  for (const std::string& file : files) {
    try {
      TfImport imp = importTransferFunctions(file, {0, 0, 0});
      listPresetFile(file, imp);
    } catch (const std::exception& e) {
      std::cerr << "note: the preset file " << file << " is no longer listed: " << e.what() << "\n";
    }
  }
}

void App::loadPresetFile(const std::string& path) {
  try {
    // A file of many maps goes into the preset browser, each map listed, none applied: the user
    // picks one (loading the first would be a guess).
    std::error_code ec;
    if (fs::is_regular_file(path, ec)) {
      TfImport imp = importTransferFunctions(
          path, doc_.volume ? doc_.volume->dims : std::array<int, 3>{0, 0, 0},
          doc_.volume ? doc_.gradientMax : 0.0);
      importNotes_ = imp.warnings;
      const std::size_t n = imp.tfs.size();
      if (listPresetFile(path, imp)) {
        browser_.source = fs::path(path).filename().string();
        browser_.filter.clear();
        selectPresetsTab_ = true;
        message_ = path + " holds " + std::to_string(n) +
                   " transfer functions: pick one in Presets (filter by name)";
        messageUntil_ = glfwGetTime() + 8.0;
        return;
      }
    }
    std::vector<std::string> warnings;
    // A file, or a preset by name or stem (--tf "CT skin + bone", --tf ct-skin-bone).
    doc_.tf = loadTfArgument(path, &warnings,
                             doc_.volume ? doc_.volume->dims : std::array<int, 3>{0, 0, 0},
                             doc_.volume ? doc_.gradientMax : 0.0);
    for (const auto& w : warnings) {
      std::cerr << "note: " << path << ": " << w << "\n";
    }
    importNotes_ = warnings;
    doc_.tf.markChanged();
    if (doc_.tf.shading) {
      doc_.settings.shading = *doc_.tf.shading;  // a preset made with shading brings it along
    }
    doc_.tfIsDefault = false;
    presetPath_ = path;
    editor_.history.commit(doc_.tf);
    editor_.viewSet = false;
    message_ = "loaded preset " + path;
    messageUntil_ = glfwGetTime() + 3.0;
  } catch (const std::exception& e) {
    showError(e.what());  // the current TF stays
  }
}

void App::drawPresetList() {
  rescanUserPresets(false);
  std::vector<ui::BrowserItem> items;
  items.reserve(presets_.size() + userPresets_.size());
  for (const auto& e : presets_) {
    items.push_back({&e, "built-in"});
  }
  for (const auto& e : userPresets_) {
    items.push_back({&e, "yours"});
  }
  for (const auto& [file, entries] : imported_) {
    for (const auto& e : entries) {
      items.push_back({&e, fs::path(file).filename().string()});
    }
  }
  if (!importNotes_.empty()) {
    const std::vector<ui::NoteGroup> groups = ui::groupNotes(importNotes_);
    if (ImGui::TreeNode("import-notes", "Import notes (%zu kinds, %zu in all)", groups.size(),
                        importNotes_.size())) {
      ImGui::PushTextWrapPos(0.0f);
      for (const auto& g : groups) {
        std::string names;
        for (std::size_t i = 0; i < g.names.size() && i < 3; ++i) {
          names += (i == 0 ? "" : ", ") + g.names[i];
        }
        if (g.names.size() > 3) {
          names += ", ...";
        }
        if (g.names.empty()) {
          ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.4f, 1.0f), "%s", g.what.c_str());
        } else {
          ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.4f, 1.0f), "%s: %zu map%s (%s)", g.what.c_str(),
                             g.names.size(), g.names.size() == 1 ? "" : "s", names.c_str());
        }
      }
      ImGui::PopTextWrapPos();
      ImGui::TreePop();
    }
    ui::tooltip("What the last import approximated (trailing commas, colour spaces, ...)");
  }
  for (const auto& e : presetErrors_) {
    ImGui::TextColored(ImVec4(1, 0.5f, 0.3f, 1), "%s", e.c_str());
  }
  const int clicked = ui::drawPresetBrowser(items, browser_);
  if (clicked < 0) {
    return;
  }
  const PresetEntry& e = *items[static_cast<std::size_t>(clicked)].entry;
  const double lo = doc_.volume ? doc_.volume->range[0] : 0.0;
  const double hi = doc_.volume ? doc_.volume->range[1] : 1.0;
  applyPreset(e, doc_.tf, lo, hi);
  if (!e.colormapOnly && e.tf.shading) {
    doc_.settings.shading = *e.tf.shading;  // a preset made with shading brings it along
  }
  doc_.tfIsDefault = false;
  presetPath_ = e.path;
  editor_.history.commit(doc_.tf);
  editor_.viewSet = false;  // a new preset: the editor shows it whole
}

void App::drawPreviousTfOffer() {
  // On the name's row, so that the editor below does not move when the offer comes or goes.
  if (!doc_.previousTf) {
    return;
  }
  ImGui::SameLine();
  const ImGuiStyle& style = ImGui::GetStyle();
  const float buttons = ImGui::CalcTextSize("Keep the previous TF").x + ImGui::CalcTextSize("x").x +
                        4.0f * style.FramePadding.x + 2.0f * style.ItemSpacing.x;
  const std::string text = "\"" + doc_.previousTf->name + "\" does not suit these data:";
  ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "%s",
                     ui::fitText(text, ImGui::GetContentRegionAvail().x - buttons).c_str());
  ImGui::SameLine();
  if (ImGui::SmallButton("Keep the previous TF")) {
    doc_.tf = *doc_.previousTf;
    doc_.tf.markChanged();
    doc_.tfIsDefault = false;
    doc_.previousTf.reset();
    editor_.history.commit(doc_.tf);
    editor_.viewSet = false;
    return;
  }
  ui::tooltip(
      "The volume opened with the default TF for its data; this brings back the TF you had "
      "(also one Undo away)");
  ImGui::SameLine();
  if (ImGui::SmallButton("x##dismiss-previous")) {
    doc_.previousTf.reset();
  }
  ui::tooltip("Dismiss: keep the TF on show");
}

}  // namespace tfs::app
