// The input queue hands ImGui one transition per key and button per frame: a tap within one
// frame arrives as a press then a release, a chord in order, and nothing is dropped.
#include <gtest/gtest.h>

#include "app/input_queue.h"

namespace tfs::app {
namespace {

InputEvent key(int code, bool down, double t = 0.0) {
  const bool modifier = code >= 340 && code <= 347;  // GLFW's Shift, Ctrl, Alt, Super
  return {InputEvent::Kind::Key, code, 0, down, 0, t, modifier};
}
InputEvent button(int code, bool down, double t) {
  return {InputEvent::Kind::MouseButton, code, 0, down, 0, t};
}

TEST(InputQueue, ATapWithinOneFrameIsAPressThenARelease) {
  InputQueue q;
  q.push(key(261, true));  // Delete down and up between two frames
  q.push(key(261, false));
  auto f = q.takeFrame();
  ASSERT_EQ(f.size(), 1u);
  EXPECT_TRUE(f[0].down);
  f = q.takeFrame();
  ASSERT_EQ(f.size(), 1u);
  EXPECT_FALSE(f[0].down);
  EXPECT_TRUE(q.takeFrame().empty());
  EXPECT_TRUE(q.empty());
}

TEST(InputQueue, CtrlZTappedInOneFrameArrivesWithCtrlHeld) {
  InputQueue q;
  for (const InputEvent& e : {key(341, true), key(90, true), key(90, false), key(341, false)}) {
    q.push(e);
  }
  auto f = q.takeFrame();
  ASSERT_EQ(f.size(), 2u) << "Ctrl and Z down together";
  EXPECT_EQ(f[0].code, 341);
  EXPECT_EQ(f[1].code, 90);
  f = q.takeFrame();
  ASSERT_EQ(f.size(), 2u) << "then both up";
  EXPECT_FALSE(f[0].down);
  EXPECT_FALSE(f[1].down);
}

// xdotool's "key ctrl+o" (and a quick hand) lets Ctrl go before O: within one slow frame ImGui
// would see O pressed with Ctrl already up.
TEST(InputQueue, CtrlLetGoBeforeOIsStillCtrlO) {
  InputQueue q;
  for (const InputEvent& e : {key(341, true), key(79, true), key(341, false), key(79, false)}) {
    q.push(e);
  }
  auto f = q.takeFrame();
  ASSERT_EQ(f.size(), 2u) << "Ctrl and O down together";
  EXPECT_TRUE(f[0].down && f[1].down);
  f = q.takeFrame();
  ASSERT_EQ(f.size(), 2u) << "then both up";
  EXPECT_FALSE(f[0].down || f[1].down);
}

// O pressed before Ctrl is O, not Ctrl+O; a Ctrl+click keeps its Ctrl the same way.
TEST(InputQueue, AModifierChangeAfterAPressWaitsForTheNextFrame) {
  InputQueue q;
  q.push(key(79, true));
  q.push(key(341, true));
  EXPECT_EQ(q.takeFrame().size(), 1u) << "O alone";
  EXPECT_EQ(q.takeFrame().size(), 1u) << "then Ctrl";
  q.push(key(341, false));
  q.takeFrame();
  q.push(key(341, true));
  q.push(button(0, true, 1.0));
  q.push(key(341, false));
  q.push(button(0, false, 1.1));
  auto f = q.takeFrame();
  ASSERT_EQ(f.size(), 2u) << "Ctrl and the click";
  f = q.takeFrame();
  ASSERT_EQ(f.size(), 2u) << "then Ctrl up and the release";
}

TEST(InputQueue, ADoubleClickWithinOneFrameIsFourFrames) {
  InputQueue q;
  q.push(button(0, true, 1.00));
  q.push(button(0, false, 1.03));
  q.push(button(0, true, 1.11));
  q.push(button(0, false, 1.14));
  q.push(key(65, true, 1.12));  // a key in between waits its turn behind the button
  int frames = 0;
  int presses = 0;
  while (!q.empty() && frames < 10) {
    for (const InputEvent& e : q.takeFrame()) {
      presses += e.kind == InputEvent::Kind::MouseButton && e.down ? 1 : 0;
    }
    ++frames;
  }
  EXPECT_EQ(presses, 2);
  EXPECT_EQ(frames, 4);
}

}  // namespace
}  // namespace tfs::app
