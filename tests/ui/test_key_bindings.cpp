// The key-binding table: every action has a key that Help shows, and a chord fires only with
// its own modifiers (Ctrl+Z undoes, Ctrl+Shift+Z redoes, and neither fires the other).
#include <gtest/gtest.h>

#include <imgui.h>

#include <set>
#include <string>

#include "imgui_test_support.h"
#include "ui/key_bindings.h"

namespace tfs::ui {
namespace {

TEST(KeyBindings, EveryActionHasAKeyThatHelpShows) {
  std::set<int> bound;
  std::string lastShown;
  for (const KeyBinding& b : keyBindings()) {
    bound.insert(static_cast<int>(b.action));
    if (b.keys[0] != '\0') {
      lastShown = b.keys;
      EXPECT_NE(std::string(b.what), "") << b.keys;
    } else {
      EXPECT_FALSE(lastShown.empty()) << "a continuation row needs a row above it";
    }
  }
  for (int a = 0; a <= static_cast<int>(Action::Cancel); ++a) {
    EXPECT_TRUE(bound.count(a)) << "action " << a << " has no key";
  }
}

class KeyChords : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGuiIO& io = test::createTestImGuiContext(ImVec2(100, 100));
    io.KeyMap[ImGuiKey_Z] = 'Z';
    io.KeyMap[ImGuiKey_Y] = 'Y';
    io.KeyMap[ImGuiKey_PageUp] = 266;  // GLFW_KEY_PAGE_UP
    io.KeyMap[ImGuiKey_PageDown] = 267;
    setFunctionKeyBase(290);  // GLFW_KEY_F1
  }
  void TearDown() override { ImGui::DestroyContext(); }
  /// Presses `key` with the modifiers for one frame; returns which of `a`, `b` fired.
  std::pair<bool, bool> press(int key, bool ctrl, bool shift, Action a, Action b) {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::NewFrame();
    ImGui::Render();
    io.KeysDown[key] = true;
    io.KeyCtrl = ctrl;
    io.KeyShift = shift;
    ImGui::NewFrame();
    const std::pair<bool, bool> fired{actionPressed(a), actionPressed(b)};
    ImGui::Render();
    io.KeysDown[key] = false;
    io.KeyCtrl = io.KeyShift = false;
    return fired;
  }
};

TEST_F(KeyChords, ModifiersSelectTheAction) {
  EXPECT_EQ(press('Z', true, false, Action::Undo, Action::Redo), std::make_pair(true, false));
  EXPECT_EQ(press('Z', true, true, Action::Undo, Action::Redo), std::make_pair(false, true));
  EXPECT_EQ(press('Y', true, false, Action::Undo, Action::Redo), std::make_pair(false, true));
  EXPECT_EQ(press('Z', false, false, Action::Undo, Action::Redo), std::make_pair(false, false));
  EXPECT_EQ(press('S', true, false, Action::SavePreset, Action::OpenVolume),
            std::make_pair(true, false));
  EXPECT_EQ(press('R', false, false, Action::ResetCamera, Action::ViewAnterior),
            std::make_pair(true, false));
  EXPECT_EQ(press(290 + 11, false, false, Action::Screenshot, Action::ResetCamera),
            std::make_pair(true, false));
  EXPECT_EQ(press(266, false, false, Action::SliceNext, Action::SlicePrevious),
            std::make_pair(true, false));
  EXPECT_EQ(press(267, false, false, Action::SliceNext, Action::SlicePrevious),
            std::make_pair(false, true));
}

}  // namespace
}  // namespace tfs::ui
