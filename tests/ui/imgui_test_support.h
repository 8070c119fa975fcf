// An ImGui context for widget tests: no window, no backend; the caller injects input.
#pragma once

#include <array>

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

/// One frame with the mouse at `mouse`, its left button down or not: `draw` runs in a window
/// named `name` at (0, 0) of `size`; its result is the frame's.
template <class Draw>
auto panelFrame(const char* name, ImVec2 size, ImVec2 mouse, bool left, Draw&& draw) {
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = mouse;
  io.MouseDown[0] = left;
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(size);
  ImGui::Begin(name);
  auto result = draw();
  ImGui::End();
  ImGui::Render();
  return result;
}

/// The left button's state in the frames of a click: over the item first (ImGui hovers before
/// it presses), pressed, released, and one frame more for what the release starts.
inline constexpr std::array<bool, 4> kClickFrames{false, true, false, false};

/// The centre of a rectangle given as (x0, y0, x1, y1).
inline ImVec2 centreOf(const ImVec4& r) { return {0.5f * (r.x + r.z), 0.5f * (r.y + r.w)}; }

}  // namespace tfs::test
