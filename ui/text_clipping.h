// Finds text the user cannot read whole: a window whose items run past its edge (with no scroll
// bar to reach them), and glyphs drawn partly outside the rectangle they are clipped to (labels
// placed by hand on a draw list). Call after ImGui::Render(); for tests and the app's clipping
// check. A label that a widget truncates to its own frame (ImGui clips those glyph by glyph on
// the CPU) leaves no trace in the draw data and is not found: give such widgets room by
// construction.
#pragma once

#include <string>
#include <vector>

namespace tfs::ui {

struct ClippedText {
  std::string window;  ///< the window's name
  float x = 0.0f;      ///< where, in screen pixels
  float y = 0.0f;
  std::string what;  ///< "items run 37 px past the right edge", "a glyph cut at the clip rect"
};

/// What the last rendered frame clips (empty when every text is whole).
std::vector<ClippedText> findClippedText();

}  // namespace tfs::ui
