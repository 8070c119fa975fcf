#include "app/labels_controller.h"

#include <memory>
#include <utility>

#include "renderer/core/error.h"
#include "renderer/formats/labels/label_io.h"

namespace tfs::app {

std::string LabelsController::open(Document& doc, const std::string& path,
                                   const std::string& tablePath,
                                   const std::optional<LabelTable>& table, LabelMode mode) {
  if (!doc.volume) {
    throw InputError(path + ": open a volume first: a label map lies on a volume's grid");
  }
  auto map = std::make_shared<LabelMap>(loadLabelMap(path, *doc.volume));
  LabelTable given;
  if (table) {
    given = *table;
  } else if (!tablePath.empty()) {
    given = loadLabelTable(tablePath);
  }
  doc.labelTable = completeLabelTable(given, *map);
  doc.labels = std::move(map);
  doc.labelMode = mode;
  doc.labelsSpec = path;
  doc.labelTablePath = tablePath;
  panel = {};
  changed();
  return "labels " + path + ": " + std::to_string(doc.labels->present.size()) + " ids" +
         (doc.labels->warnings.empty() ? "" : "; " + doc.labels->warnings.front());
}

void LabelsController::close(Document& doc) {
  doc.labels.reset();
  doc.labelTable = {};
  doc.labelsSpec.clear();
  doc.labelTablePath.clear();
  panel = {};
  changed();
}

void LabelsController::loadTable(Document& doc, const std::string& path) {
  if (!doc.labels) {
    throw InputError(path + ": open a label map first: a table colours a map's ids");
  }
  LabelTable t = completeLabelTable(loadLabelTable(path), *doc.labels);
  panel.undo.push_back(doc.labelTable);
  panel.redo.clear();
  doc.labelTable = std::move(t);
  doc.labelTablePath = path;
  changed();
}

LabelsController::AfterLoad LabelsController::afterLoad(const Document& doc,
                                                        bool anotherSource) const {
  if (pending) {
    return AfterLoad::OpenPending;
  }
  if (!doc.labels) {
    return AfterLoad::None;
  }
  return anotherSource ? AfterLoad::Close : AfterLoad::Keep;
}

}  // namespace tfs::app
