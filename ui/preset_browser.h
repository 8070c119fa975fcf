// The preset browser: every built-in, user and imported preset (each map of a many-map file such
// as Slicer's presets.xml) in one list with a thumbnail (the colour bar under the opacity curve),
// filtered by words of the name and by source.
#pragma once

#include <string>
#include <vector>

#include "renderer/formats/tf/preset_library.h"

struct ImDrawList;
struct ImVec2;

namespace tfs::ui {

struct BrowserItem {
  const PresetEntry* entry = nullptr;
  std::string source;  ///< "built-in", "yours", or the file the preset was imported from
};

struct PresetBrowserState {
  std::string filter;  ///< words that must all appear in the name or the source (any case)
  std::string source;  ///< empty: every source
};

/// True when `item` passes the browser's filter and source choice.
bool presetMatches(const BrowserItem& item, const PresetBrowserState& state);

/// The row's label: the preset's name, with "(colour map)" for a colour map, and where it comes
/// from ("yours: my-ct.json", "built-in") when another row's name looks the same (any case).
std::string browserLabel(const std::vector<BrowserItem>& items, std::size_t index);

/// Import notes grouped by kind: "NAME: what" notes with the same `what` become one group naming
/// its maps (a ParaView file of 184 maps in Lab says so once, not 184 times). In first-seen order.
struct NoteGroup {
  std::string what;
  std::vector<std::string> names;  ///< the maps it concerns (empty for a note without a name)
};
std::vector<NoteGroup> groupNotes(const std::vector<std::string>& notes);

/// Draws the browser; returns the index in `items` of the preset clicked this frame, or -1.
int drawPresetBrowser(const std::vector<BrowserItem>& items, PresetBrowserState& state);

/// The TF as a small picture in [min, max]: its colour over the span of its points, the opacity
/// curve drawn over it.
void drawTfThumbnail(ImDrawList* dl, const ImVec2& min, const ImVec2& max,
                     const TransferFunction& tf);

}  // namespace tfs::ui
