// A pane of the window in ImGui coordinates (top-left origin, pixels of the display).
#pragma once

namespace tfs::app {

struct ViewRect {
  float x = 0, y = 0, w = 1, h = 1;
  bool contains(float px, float py) const { return px >= x && px < x + w && py >= y && py < y + h; }
};

}  // namespace tfs::app
