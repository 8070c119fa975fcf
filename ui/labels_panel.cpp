// The Labels panel: the table's rows, edited in place, with an undo stack of whole tables (a table
// is a few kilobytes; an edit is a click or one drag).
#include "ui/labels_panel.h"

#include <algorithm>
#include <cstdio>

#include "ui/draw_util.h"

namespace tfs::ui {

namespace {

constexpr std::size_t kMaxUndo = 200;

void pushUndo(const LabelTable& before, LabelsPanelState& state) {
  state.undo.push_back(before);
  if (state.undo.size() > kMaxUndo) {
    state.undo.erase(state.undo.begin());
  }
  state.redo.clear();
}

ImVec4 itemRect() {
  const ImVec2 a = ImGui::GetItemRectMin();
  const ImVec2 b = ImGui::GetItemRectMax();
  return {a.x, a.y, b.x, b.y};
}

void tooltipOf(const char* text) {
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("%s", text);
  }
}

/// One label's row; true when it changed. `before` is the table as it was before this frame's
/// edits (pushed on undo when an edit starts).
bool drawRow(int id, LabelEntry& e, LabelTable& table, const LabelTable& before, bool first,
             LabelsPanelState& state) {
  bool changed = false;
  ImGui::PushID(id);
  if (ImGui::Checkbox("##visible", &e.visible)) {
    pushUndo(before, state);
    changed = true;
  }
  if (first) {
    state.rects.firstVisible = itemRect();
  }
  tooltipOf("Show or hide this label");
  ImGui::SameLine();
  if (e.colour) {
    float c[3] = {static_cast<float>(e.colour->r), static_cast<float>(e.colour->g),
                  static_cast<float>(e.colour->b)};
    if (ImGui::ColorEdit3("##colour", c, ImGuiColorEditFlags_NoInputs)) {
      e.colour = glm::dvec3(c[0], c[1], c[2]);
      changed = true;
    }
    if (ImGui::IsItemActivated()) {
      pushUndo(before, state);
    }
  } else {
    ImGui::TextDisabled("TF");
    tooltipOf("No colour of its own: the TF's colour shows through");
  }
  ImGui::SameLine();
  const float opacityWidth = 90.0f;
  const float onlyWidth = ImGui::CalcTextSize("only").x + 2.0f * ImGui::GetStyle().FramePadding.x;
  const float nameWidth = std::max(40.0f, ImGui::GetContentRegionAvail().x - opacityWidth -
                                              onlyWidth - 2.0f * ImGui::GetStyle().ItemSpacing.x);
  char idText[16];
  std::snprintf(idText, sizeof idText, "%d ", id);
  const std::string name = fitText(idText + e.name, nameWidth);
  ImGui::TextUnformatted(name.c_str());
  tooltipOf((idText + e.name).c_str());
  ImGui::SameLine(ImGui::GetContentRegionMax().x - opacityWidth - onlyWidth -
                  ImGui::GetStyle().ItemSpacing.x);
  ImGui::SetNextItemWidth(opacityWidth);
  float m = static_cast<float>(e.opacity);
  if (ImGui::SliderFloat("##m", &m, 0.0f, 1.0f, "m %.2f")) {
    e.opacity = m;
    changed = true;
  }
  if (ImGui::IsItemActivated()) {
    pushUndo(before, state);
  }
  if (first) {
    state.rects.firstOpacity = itemRect();
  }
  tooltipOf("Opacity factor m: the TF's opacity times m inside this label (docs/contract.md §9)");
  ImGui::SameLine();
  if (ImGui::SmallButton("only")) {
    showOnlyLabel(table, id, state);
    changed = true;
  }
  if (first) {
    state.rects.firstOnly = itemRect();
  }
  tooltipOf("Show this label alone (the others hidden)");
  ImGui::PopID();
  return changed;
}

}  // namespace

void setAllLabelsVisible(LabelTable& table, bool visible, LabelsPanelState& state) {
  pushUndo(table, state);
  for (auto& [id, e] : table.entries) {
    // Label 0 is the background: "all on" leaves it as it is.
    if (id != 0) {
      e.visible = visible;
    }
  }
}

void showOnlyLabel(LabelTable& table, int id, LabelsPanelState& state) {
  pushUndo(table, state);
  for (auto& [other, e] : table.entries) {
    e.visible = other == id;
  }
}

bool undoLabels(LabelTable& table, LabelsPanelState& state) {
  if (state.undo.empty()) {
    return false;
  }
  state.redo.push_back(table);
  table = std::move(state.undo.back());
  state.undo.pop_back();
  return true;
}

bool redoLabels(LabelTable& table, LabelsPanelState& state) {
  if (state.redo.empty()) {
    return false;
  }
  state.undo.push_back(table);
  table = std::move(state.redo.back());
  state.redo.pop_back();
  return true;
}

LabelsPanelActions drawLabelsPanel(LabelTable& table, LabelMode& mode, const LabelMap* map,
                                   LabelsPanelState& state) {
  LabelsPanelActions act;
  if (ImGui::Button("Open label map...")) {
    act.openMap = true;
  }
  tooltipOf("An integer volume on the volume's grid: a segmentation (NRRD, NIfTI, MetaImage, ...)");
  if (map == nullptr) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("No label map: open one to colour the volume label by label.");
    ImGui::PopStyleColor();
    return act;
  }
  ImGui::SameLine();
  if (ImGui::Button("Close")) {
    act.clear = true;
  }
  tooltipOf("Drop the label map: the TF alone classifies again");
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("%s: %zu labels", map->source.c_str(), map->present.size());
  ImGui::PopTextWrapPos();
  if (ImGui::Button("Open table...")) {
    act.openTable = true;
  }
  tooltipOf("3D Slicer's colour table (id name R G B A) or ITK-SNAP's label description file");
  ImGui::SameLine();
  if (ImGui::Button("Save table...")) {
    act.saveTable = true;
  }
  tooltipOf("Save the table as 3D Slicer's colour table text");
  int m = static_cast<int>(mode);
  ImGui::SetNextItemWidth(160.0f);
  if (ImGui::Combo("Mode", &m, "mask\0off\0")) {
    mode = static_cast<LabelMode>(m);
    act.edited = true;
  }
  tooltipOf(
      "mask: the TF's opacity times each label's factor m, in the label's colour; off: the TF "
      "alone");
  if (ImGui::Button("All on")) {
    setAllLabelsVisible(table, true, state);
    act.edited = true;
  }
  state.rects.allOn = itemRect();
  ImGui::SameLine();
  if (ImGui::Button("All off")) {
    setAllLabelsVisible(table, false, state);
    act.edited = true;
  }
  state.rects.allOff = itemRect();
  ImGui::SameLine();
  ImGui::BeginDisabled(state.undo.empty());
  if (ImGui::Button("Undo")) {
    act.edited |= undoLabels(table, state);
  }
  state.rects.undo = itemRect();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(state.redo.empty());
  if (ImGui::Button("Redo")) {
    act.edited |= redoLabels(table, state);
  }
  state.rects.redo = itemRect();
  ImGui::EndDisabled();
  ImGui::Separator();
  const LabelTable before = table;
  ImGui::BeginChild("label-rows", ImVec2(0, 0), false);
  // The rows of the ids the map holds (a table may list many more); clipped, so a map of
  // thousands of labels costs only the rows on screen.
  const std::vector<int>& ids = map->present;
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(ids.size()));
  const int firstShown = ids.size() > 1 && ids[0] == 0 ? 1 : 0;
  while (clipper.Step()) {
    for (int row = clipper.DisplayStart; row < clipper.DisplayEnd; ++row) {
      const int id = ids[static_cast<std::size_t>(row)];
      auto it = table.entries.find(id);
      if (it == table.entries.end()) {
        continue;
      }
      act.edited |= drawRow(id, it->second, table, before, row == firstShown, state);
    }
  }
  ImGui::EndChild();
  return act;
}

}  // namespace tfs::ui
