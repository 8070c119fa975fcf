// The Labels tab: a label map on the volume on show, its table edited in the panel (with undo),
// the files that hold them, and the caster kept in step (docs/contract.md §9).
#include <imgui.h>

#include <filesystem>
#include <fstream>

#include "app/gui_app.h"
#include "renderer/core/output_file.h"
#include "renderer/formats/labels/label_io.h"
#include "ui/draw_util.h"

namespace tfs::app {

namespace fs = std::filesystem;

void App::openLabels(const std::string& path, const std::string& tablePath,
                     const std::optional<LabelTable>& table, LabelMode mode) {
  try {
    // The controller takes the map only once it and its table have loaded; the caster then
    // takes them too (a failure there closes them, so that the two never differ).
    const std::string said = labels_.open(doc_, path, tablePath, table, mode);
    try {
      caster_.setLabels(*doc_.labels);
      caster_.setLabelTable(doc_.labelTable, doc_.labelMode);
    } catch (const std::exception&) {
      closeLabels();
      throw;
    }
    say(said, 5.0);
    changes_.force = true;
  } catch (const std::exception& e) {
    showError(e.what());
  }
}

void App::closeLabels() {
  caster_.clearLabels();
  labels_.close(doc_);
  changes_.force = true;
}

void App::labelsAfterLoad(bool another) {
  switch (labels_.afterLoad(doc_, another)) {
    case LabelsController::AfterLoad::OpenPending: {
      const SceneLabels l = std::exchange(labels_.pending, {}).value();
      openLabels(l.path, l.tablePath, l.table, l.mode);
      break;
    }
    case LabelsController::AfterLoad::Close:
      closeLabels();
      break;
    case LabelsController::AfterLoad::Keep:
      try {
        caster_.setLabels(*doc_.labels);  // the caster drops labels with every volume it takes
      } catch (const std::exception& e) {
        showError(e.what());
        closeLabels();
      }
      break;
    case LabelsController::AfterLoad::None:
      break;
  }
}

void App::labelsChanged() {
  labels_.changed();
  changes_.force = true;
}

void App::syncLabels() {
  if (doc_.labels) {
    caster_.setLabelTable(doc_.labelTable, doc_.labelMode);
  }
}

void App::drawLabelsTab() {
  {
    // Over the slices (View › Slice views), as Slicer's fill and outline; shown without a map
    // too (greyed), so that opening one moves nothing.
    ImGui::BeginDisabled(!doc_.labels);
    float fill = static_cast<float>(slices_.labelFill);
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10.0f);
    if (ImGui::SliderFloat("Slice fill##labels", &fill, 0.0f, 1.0f, "%.2f")) {
      slices_.labelFill = fill;
    }
    ui::tooltip(
        "How strongly each label's colour fills its voxels on the slices (0: outline only)");
    ImGui::SameLine();
    ImGui::Checkbox("Outline##labels", &slices_.labelOutline);
    ui::tooltip("Each label's boundary in its full colour on the slices");
    ImGui::EndDisabled();
    ImGui::Separator();
  }
  const ui::LabelsPanelActions act =
      ui::drawLabelsPanel(doc_.labelTable, doc_.labelMode, doc_.labels.get(), labels_.panel);
  if (act.edited) {
    labelsChanged();
  }
  if (act.clear) {
    closeLabels();
  }
  const fs::path folder =
      dialogFolder("labels", doc_.volumeSpec.empty() ? fs::current_path()
                                                     : fs::path(doc_.volumeSpec).parent_path());
  if (act.openMap) {
    dialogs_.purpose = Dialogs::Purpose::OpenLabels;
    dialogs_.dialog.open("Open label map", ui::FileDialog::Mode::Open, folder,
                         volumeFileExtensions());
  }
  if (act.openTable) {
    dialogs_.purpose = Dialogs::Purpose::OpenLabelTable;
    dialogs_.dialog.open("Open label table", ui::FileDialog::Mode::Open, folder,
                         {".ctbl", ".txt", ".label", ".lut"});
  }
  if (act.saveTable) {
    dialogs_.purpose = Dialogs::Purpose::SaveLabelTable;
    dialogs_.dialog.open("Save label table", ui::FileDialog::Mode::Save, folder, {".ctbl", ".txt"},
                         "labels.ctbl");
  }
}

void App::onLabelsDialogChosen(const std::string& chosen) {
  p_.folders["labels"] = dialogs_.dialog.folder().string();
  switch (dialogs_.purpose) {
    case Dialogs::Purpose::OpenLabels:
      openLabels(chosen, "");
      break;
    case Dialogs::Purpose::OpenLabelTable:
      try {
        labels_.loadTable(doc_, chosen);
        changes_.force = true;
      } catch (const std::exception& e) {
        showError(e.what());
      }
      break;
    case Dialogs::Purpose::SaveLabelTable:
      try {
        const std::string text = labelTableToSlicer(doc_.labelTable);
        writeOutput(chosen, text.data(), text.size());
        say("saved the label table to " + chosen);
      } catch (const std::exception& e) {
        showError(e.what());
      }
      break;
    default:
      break;
  }
}

}  // namespace tfs::app
