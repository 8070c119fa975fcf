// The input queue; see input_queue.h.
#include "app/input_queue.h"

#include <algorithm>

namespace tfs::app {

void InputQueue::push(const InputEvent& e) { events_.push_back(e); }

std::vector<InputEvent> InputQueue::takeFrame() {
  std::vector<InputEvent> frame;
  while (!events_.empty()) {
    const InputEvent& e = events_.front();
    const bool seen = std::any_of(frame.begin(), frame.end(), [&](const InputEvent& f) {
      return f.kind == e.kind && f.code == e.code;
    });
    if (seen) {
      break;  // its second transition goes to the next frame, so that ImGui sees both
    }
    const bool afterAPress = std::any_of(frame.begin(), frame.end(),
                                         [](const InputEvent& f) { return f.down && !f.modifier; });
    if (e.modifier && afterAPress) {
      break;  // the press is seen with the modifiers it was made with
    }
    frame.push_back(e);
    events_.pop_front();
  }
  return frame;
}

}  // namespace tfs::app
