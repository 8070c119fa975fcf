// The Labels panel (docs/contract.md §9): one row per label of the map (visible, colour, name,
// opacity factor m, "only"), all on or off, the mode, and undo and redo of every edit. Edits the
// label table directly; opening and saving files comes back as actions.
#pragma once

#include <imgui.h>

#include <string>
#include <vector>

#include "renderer/volume/labels.h"

namespace tfs::ui {

struct LabelsPanelState {
  /// The tables before each edit (undo) and after each undone one (redo).
  std::vector<LabelTable> undo;
  std::vector<LabelTable> redo;
  /// Where the controls were drawn last (screen coordinates: min x, min y, max x, max y), for
  /// tests that click them; the rows' controls are those of the first row with an id > 0.
  struct Rects {
    ImVec4 firstVisible{0, 0, 0, 0};
    ImVec4 firstOnly{0, 0, 0, 0};
    ImVec4 firstOpacity{0, 0, 0, 0};
    ImVec4 allOn{0, 0, 0, 0};
    ImVec4 allOff{0, 0, 0, 0};
    ImVec4 undo{0, 0, 0, 0};
    ImVec4 redo{0, 0, 0, 0};
  } rects;
};

struct LabelsPanelActions {
  bool edited = false;  ///< the table or the mode changed (the view re-renders)
  bool openMap = false;
  bool openTable = false;
  bool saveTable = false;
  bool clear = false;  ///< drop the label map
};

/// Draws the panel into the current ImGui window. `map` null: only Open label map.
LabelsPanelActions drawLabelsPanel(LabelTable& table, LabelMode& mode, const LabelMap* map,
                                   LabelsPanelState& state);

/// The edits the panel makes, for its buttons and for tests: each pushes the table before it on
/// the undo stack and clears redo. `id` shown alone: every other label hidden, it shown.
void setAllLabelsVisible(LabelTable& table, bool visible, LabelsPanelState& state);
void showOnlyLabel(LabelTable& table, int id, LabelsPanelState& state);
/// Undoes or redoes the last edit; false when there is none.
bool undoLabels(LabelTable& table, LabelsPanelState& state);
bool redoLabels(LabelTable& table, LabelsPanelState& state);

}  // namespace tfs::ui
