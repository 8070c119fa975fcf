// The GUI's input between GLFW's callbacks and ImGui's frames: events queued as they come and
// handed over frame by frame (input_queue.h), and the log of what ImGui saw, for the GUI tests.
#include <epoxy/gl.h>
// GLFW after epoxy: epoxy provides the GL declarations.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/gui_app.h"

namespace tfs::app {

void App::queueInput(InputEvent e) {
  e.earliest = std::min(e.time, input_.polledAt);
  input_.queue.push(e);
}

void App::deliverInput() {
  ImGuiIO& io = ImGui::GetIO();
  io.MouseDoubleClickTime = PointerInput::kDoubleClickSeconds;
  input_.buttonPointer.reset();
  // A button let go elsewhere than ImGui last saw the pointer (a drag and its release within one
  // slow frame): first a frame with the button still held at the release point, so that the drag
  // gets there, then the release.
  if (const InputEvent* next = input_.queue.peek();
      next != nullptr && next->kind == InputEvent::Kind::MouseButton && !next->down &&
      static_cast<std::size_t>(next->code) < input_.buttonDown.size() &&
      input_.buttonDown[static_cast<std::size_t>(next->code)] &&
      (std::abs(next->x - io.MousePos.x) > 0.5 || std::abs(next->y - io.MousePos.y) > 0.5)) {
    input_.buttonPointer = glm::dvec2(next->x, next->y);
    return;
  }
  for (const InputEvent& e : input_.queue.takeFrame()) {
    if (e.kind == InputEvent::Kind::Key) {
      ImGui_ImplGlfw_KeyCallback(window_, e.code, e.scancode, e.down ? GLFW_PRESS : GLFW_RELEASE,
                                 e.mods);
      continue;
    }
    const auto b = static_cast<std::size_t>(e.code);
    if (b >= input_.buttonDown.size()) {
      continue;
    }
    if (e.down) {
      // A double-click by the clock of the clicks, not of the frames: the two presses reach
      // ImGui frames apart when frames are slow. GLFW gives no event times, only when they were
      // polled, so the gap is the least it can have been: from the first press's poll to the
      // poll before the second's.
      io.MouseDoubleClickTime =
          e.earliest - input_.lastPress[b] < PointerInput::kDoubleClickSeconds ? 1e9f : 0.0f;
      input_.lastPress[b] = e.time;
    }
    input_.buttonDown[b] = e.down;
    input_.buttonPointer = glm::dvec2(e.x, e.y);
  }
}

void App::logInputForTests() {
  if (!hooks_.keyLog) {
    return;
  }
  for (int k = 0; k < 512; ++k) {
    if (ImGui::IsKeyPressed(k, false)) {
      std::fprintf(hooks_.keyLog.get(), "key %d frame %d%s\n", k, times_.count,
                   ImGui::GetIO().KeyCtrl ? " ctrl" : "");
    }
  }
  if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
    std::fprintf(hooks_.keyLog.get(), "double-click frame %d\n", times_.count);
  }
  // What a test's input script waits for instead of sleeping: the first frames drawn, and a
  // dialog up or gone.
  if (times_.count == 3) {
    std::fprintf(hooks_.keyLog.get(), "ready frame %d\n", times_.count);
  }
  const bool popup =
      ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  if (popup != hooks_.popupLogged) {
    std::fprintf(hooks_.keyLog.get(), "popup %s frame %d\n", popup ? "open" : "closed",
                 times_.count);
    hooks_.popupLogged = popup;
  }
  std::fflush(hooks_.keyLog.get());
}

}  // namespace tfs::app
