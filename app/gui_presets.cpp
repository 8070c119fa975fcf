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
  presets_.rescanUser(userPresetDir(), glfwGetTime(), force);
}

void App::reimportPresetFiles() { presets_.reimport(p_.importedPresets); }

void App::loadPresetFile(const std::string& path) {
  try {
    const PresetShelf::Loaded loaded = presets_.load(path, doc_, p_.importedPresets);
    if (loaded.listed) {
      say(path + " holds " + std::to_string(loaded.maps) +
              " transfer functions: pick one in Presets (filter by name)",
          8.0);
      return;
    }
    editor_.history.commit(doc_.tf);
    editor_.viewSet = false;
    say("loaded preset " + path);
  } catch (const std::exception& e) {
    showError(e.what());  // the current TF stays
  }
}

void App::drawPresetList() {
  rescanUserPresets(false);
  const std::vector<ui::BrowserItem> items = presets_.items();
  const std::vector<std::string>& importNotes = presets_.importNotes;
  if (!importNotes.empty()) {
    const std::vector<ui::NoteGroup> groups = ui::groupNotes(importNotes);
    if (ImGui::TreeNode("import-notes", "Import notes (%zu kinds, %zu in all)", groups.size(),
                        importNotes.size())) {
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
  ImGui::Checkbox("ParaView maps at their own values", &presets_.presetRange);
  ui::tooltip(
      "On: a ParaView map's points stay at the values its file gives (ParaView's \"use preset "
      "range\", --tf-range preset). Off: the map is stretched over the volume's values, as "
      "ParaView applies a preset by default");
  for (const auto& e : presets_.userErrors()) {
    ImGui::TextColored(ImVec4(1, 0.5f, 0.3f, 1), "%s", e.c_str());
  }
  const int clicked = ui::drawPresetBrowser(items, presets_.browser);
  if (clicked < 0) {
    return;
  }
  const PresetEntry& e = *items[static_cast<std::size_t>(clicked)].entry;
  presets_.apply(e, doc_);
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
