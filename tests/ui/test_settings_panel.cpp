// The render settings' crop section without a window: ticking or unticking "Crop box" moves
// nothing under the pointer (the planes stay, greyed, while the box is off), and the planes of a
// box that is off cannot be dragged into one.
#include <gtest/gtest.h>
#include <imgui.h>

#include "imgui_test_support.h"
#include "renderer/render/render_settings.h"
#include "ui/settings_panel.h"

namespace tfs::ui {
namespace {

class CropSectionTest : public ::testing::Test {
 protected:
  void SetUp() override { test::createTestImGuiContext(ImVec2(600, 600)); }
  void TearDown() override { ImGui::DestroyContext(); }
  /// One frame of the crop section; returns where the content below it starts.
  float frame(RenderSettings& s) {
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(600, 600));
    ImGui::Begin("settings");
    drawCrop(s, {16, 8, 4});
    const float below = ImGui::GetCursorPosY();
    ImGui::End();
    ImGui::Render();
    return below;
  }
};

TEST_F(CropSectionTest, TickingTheCropBoxMovesNothingBelowIt) {
  RenderSettings s;
  const float off = frame(s);
  s.crop = std::array<double, 6>{0, 16, 0, 8, 0, 4};
  const float on = frame(s);
  EXPECT_FLOAT_EQ(on, off) << "the section keeps its height whether the box is on or off";
  s.crop.reset();
  frame(s);
  EXPECT_FALSE(s.crop) << "drawing the greyed planes makes no box";
}

}  // namespace
}  // namespace tfs::ui
