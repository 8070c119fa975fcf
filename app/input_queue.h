// Key and mouse-button events queued between frames, handed to Dear ImGui at most one transition
// per key and button per frame. Debian's ImGui 1.86 keeps only the state of each key when the
// frame starts, so a tap pressed and released within one slow frame (Delete, Enter, Ctrl+Z) was
// lost, and so were the two clicks of a double-click; 1.87's input queue does what this does.
// ImGui reads Ctrl, Shift and Alt once per frame too, so a modifier's change after a press waits
// for the next frame: Ctrl released before O (as xdotool and quick hands do) is still Ctrl+O.
// GLFW-free: the app's callbacks push, its frame loop takes.
#pragma once

#include <deque>
#include <vector>

namespace tfs::app {

struct InputEvent {
  enum class Kind { Key, MouseButton };
  Kind kind = Kind::Key;
  int code = 0;      ///< the GLFW key or mouse button
  int scancode = 0;  ///< keys: the platform's scancode
  bool down = false;
  int mods = 0;
  double time = 0.0;      ///< seconds: when it was polled (the latest it can have happened)
  bool modifier = false;  ///< keys: Ctrl, Shift, Alt or Super
  double earliest = 0.0;  ///< seconds: the earliest it can have happened (the poll before)
  double x = 0.0;         ///< buttons: the pointer when it happened (window coordinates)
  double y = 0.0;
};

class InputQueue {
 public:
  void push(const InputEvent& e);
  /// The events for this frame, in order: up to (not including) the first one whose key or button
  /// has already changed in this frame, or the first modifier change after a press of another key
  /// or a button; the rest wait for the next frame.
  std::vector<InputEvent> takeFrame();
  bool empty() const { return events_.empty(); }
  /// The next event takeFrame would hand out, or null.
  const InputEvent* peek() const { return events_.empty() ? nullptr : &events_.front(); }

 private:
  std::deque<InputEvent> events_;
};

}  // namespace tfs::app
