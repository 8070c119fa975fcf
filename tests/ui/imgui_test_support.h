// An ImGui context for widget tests: no window, no backend; the caller injects input.
#pragma once

#include <imgui.h>

namespace tfs::test {

/// Creates the context with a display of `size`, 60 Hz frames, no .ini file, and a built font
/// atlas (NewFrame needs one). Pair with ImGui::DestroyContext().
inline ImGuiIO& createTestImGuiContext(ImVec2 size) {
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = size;
  io.DeltaTime = 1.0f / 60.0f;
  io.IniFilename = nullptr;
  unsigned char* pixels = nullptr;
  int w = 0;
  int h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  return io;
}

}  // namespace tfs::test
