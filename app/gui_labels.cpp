// The Labels tab: a label map on the volume on show, its table edited in the panel (with undo),
// the files that hold them, and the caster kept in step (docs/contract.md §9).
#include <filesystem>
#include <fstream>

#include "app/gui_app.h"
#include "renderer/core/output_file.h"
#include "renderer/formats/labels/label_io.h"

namespace tfs::app {

namespace fs = std::filesystem;

void App::openLabels(const std::string& path, const std::string& tablePath,
                     const std::optional<LabelTable>& table, LabelMode mode) {
  if (!doc_.volume) {
    showError(path + ": open a volume first: a label map lies on a volume's grid");
    return;
  }
  try {
    auto map = std::make_shared<LabelMap>(loadLabelMap(path, *doc_.volume));
    LabelTable given;
    if (table) {
      given = *table;
    } else if (!tablePath.empty()) {
      given = loadLabelTable(tablePath);
    }
    LabelTable complete = completeLabelTable(given, *map);
    caster_.setLabels(*map);
    caster_.setLabelTable(complete, mode);
    doc_.labels = std::move(map);
    doc_.labelTable = std::move(complete);
    doc_.labelMode = mode;
    doc_.labelsSpec = path;
    doc_.labelTablePath = tablePath;
    labelsPanel_ = {};
    message_ = "labels " + path + ": " + std::to_string(doc_.labels->present.size()) + " ids" +
               (doc_.labels->warnings.empty() ? "" : "; " + doc_.labels->warnings.front());
    messageUntil_ = glfwGetTime() + 5.0;
    labelsChanged();
  } catch (const std::exception& e) {
    showError(e.what());
  }
}

void App::closeLabels() {
  caster_.clearLabels();
  doc_.labels.reset();
  doc_.labelTable = {};
  doc_.labelsSpec.clear();
  doc_.labelTablePath.clear();
  labelsPanel_ = {};
  labelsChanged();
}

void App::labelsAfterLoad(bool another) {
  if (pendingLabels_) {
    const SceneLabels l = std::exchange(pendingLabels_, {}).value();
    openLabels(l.path, l.tablePath, l.table, l.mode);
    return;
  }
  if (another) {
    if (doc_.labels) {
      closeLabels();
    }
    return;
  }
  if (doc_.labels) {
    try {
      caster_.setLabels(*doc_.labels);  // the caster drops labels with every volume it takes
    } catch (const std::exception& e) {
      showError(e.what());
      closeLabels();
    }
  }
}

void App::labelsChanged() {
  ++labelsVersion_;
  forceInvalidate_ = true;
}

void App::syncLabels() {
  if (doc_.labels) {
    caster_.setLabelTable(doc_.labelTable, doc_.labelMode);
  }
}

void App::drawLabelsTab() {
  const ui::LabelsPanelActions act =
      ui::drawLabelsPanel(doc_.labelTable, doc_.labelMode, doc_.labels.get(), labelsPanel_);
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
    dialogPurpose_ = DialogPurpose::OpenLabels;
    dialog_.open("Open label map", ui::FileDialog::Mode::Open, folder, volumeFileExtensions());
  }
  if (act.openTable) {
    dialogPurpose_ = DialogPurpose::OpenLabelTable;
    dialog_.open("Open label table", ui::FileDialog::Mode::Open, folder,
                 {".ctbl", ".txt", ".label", ".lut"});
  }
  if (act.saveTable) {
    dialogPurpose_ = DialogPurpose::SaveLabelTable;
    dialog_.open("Save label table", ui::FileDialog::Mode::Save, folder, {".ctbl", ".txt"},
                 "labels.ctbl");
  }
}

void App::onLabelsDialogChosen(const std::string& chosen) {
  p_.folders["labels"] = dialog_.folder().string();
  switch (dialogPurpose_) {
    case DialogPurpose::OpenLabels:
      openLabels(chosen, "");
      break;
    case DialogPurpose::OpenLabelTable:
      if (doc_.labels) {
        try {
          LabelTable t = completeLabelTable(loadLabelTable(chosen), *doc_.labels);
          labelsPanel_.undo.push_back(doc_.labelTable);
          labelsPanel_.redo.clear();
          doc_.labelTable = std::move(t);
          doc_.labelTablePath = chosen;
          labelsChanged();
        } catch (const std::exception& e) {
          showError(e.what());
        }
      }
      break;
    case DialogPurpose::SaveLabelTable:
      try {
        const std::string text = labelTableToSlicer(doc_.labelTable);
        writeOutput(chosen, text.data(), text.size());
        message_ = "saved the label table to " + chosen;
        messageUntil_ = glfwGetTime() + 3.0;
      } catch (const std::exception& e) {
        showError(e.what());
      }
      break;
    default:
      break;
  }
}

}  // namespace tfs::app
