// The UI's font: DejaVu Sans (Debian's fonts-dejavu-core), with the glyphs the UI and its
// tooltips write (Latin-1 and Latin Extended-A for "Ĉ", Greek, dashes and arrows, mathematical
// operators), so that none shows as "?".
#pragma once

#include <string>

struct ImGuiIO;

namespace tfs::ui {

/// Where the font is looked for: $TFS_FONT, then Debian's DejaVu Sans.
std::string uiFontPath();

/// Adds the font at `pixels` (already multiplied by the display's content scale) as the default
/// font. Returns the file used, or "" when none was found (ImGui's built-in ASCII font stays).
std::string loadUiFont(ImGuiIO& io, float pixels);

}  // namespace tfs::ui
