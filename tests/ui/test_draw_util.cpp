// The drawing helpers keep the UI's geometry small without changing the picture: breakpoints keep
// every piece of a piecewise-linear curve (a step stays a step), gradients are exact at their
// breakpoints, and the preset thumbnail is drawn through the TF's own points.
#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>

#include "imgui_test_support.h"
#include "ui/draw_util.h"
#include "ui/preset_browser.h"

namespace tfs::ui {
namespace {

TEST(DrawUtil, BreakpointsKeepEveryPointInsideHoweverClose) {
  // 26.5 and 26.6 are a step inside one pixel: dropping either would smear it over the next piece.
  const std::vector<float> xs =
      breakpoints(0.0f, 72.0f, {50.0f, 26.6f, -5.0f, 26.5f, 27.0f, 80.0f});
  EXPECT_EQ(xs, (std::vector<float>{0.0f, 26.5f, 26.6f, 27.0f, 50.0f, 72.0f}));
  EXPECT_EQ(breakpoints(10.0f, 20.0f, {}), (std::vector<float>{10.0f, 20.0f}));
}

TEST(DrawUtil, MorePiecesThanColumnsGiveOnePerColumn) {
  std::vector<float> at;
  at.reserve(256);
  for (int i = 0; i < 256; ++i) {
    at.push_back(10.0f + 0.2f * static_cast<float>(i));  // 256 stops over 51 pixels
  }
  const std::vector<float> xs = breakpoints(0.0f, 60.0f, at);
  ASSERT_EQ(xs.size(), 61u);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    EXPECT_FLOAT_EQ(xs[i], static_cast<float>(i));
  }
}

class DrawListTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test::createTestImGuiContext(ImVec2(400, 300));
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(400, 300));
    ImGui::Begin("draw");
    dl = ImGui::GetWindowDrawList();
    first = dl->VtxBuffer.Size;
  }
  void TearDown() override {
    ImGui::End();
    ImGui::Render();
    ImGui::DestroyContext();
  }
  /// The colour of a vertex drawn at p (to float rounding) since SetUp, or 0 if none is there.
  ImU32 colourAt(ImVec2 p) const {
    for (int i = first; i < dl->VtxBuffer.Size; ++i) {
      if (std::abs(dl->VtxBuffer[i].pos.x - p.x) < 1e-4f &&
          std::abs(dl->VtxBuffer[i].pos.y - p.y) < 1e-4f) {
        return dl->VtxBuffer[i].col;
      }
    }
    return 0;
  }
  int drawn() const { return dl->VtxBuffer.Size - first; }

  ImDrawList* dl = nullptr;
  int first = 0;
};

TEST_F(DrawListTest, AGradientIsOneQuadPerPieceWithTheColoursAtItsBreakpoints) {
  const std::vector<float> xs = {10.0f, 30.0f, 31.0f, 90.0f};
  const auto colour = [](float x) { return IM_COL32(static_cast<int>(x), 0, 255, 255); };
  addGradient(dl, ImVec2(10.0f, 5.0f), ImVec2(90.0f, 25.0f), xs, colour);
  EXPECT_EQ(drawn(), 4 * 3);
  for (float x : xs) {
    EXPECT_EQ(colourAt(ImVec2(x, 5.0f)), colour(x)) << x;
    EXPECT_EQ(colourAt(ImVec2(x, 25.0f)), colour(x)) << x;
  }
}

TEST_F(DrawListTest, TheFillUnderACurveHasItsPointsAsCorners) {
  const std::vector<ImVec2> curve = {{0.0f, 50.0f}, {40.0f, 10.0f}, {41.0f, 60.0f}};
  const std::vector<ImU32> colours = {IM_COL32(255, 0, 0, 90), IM_COL32(0, 255, 0, 90),
                                      IM_COL32(0, 0, 255, 90)};
  addFilledUnder(dl, curve, colours, 100.0f);
  EXPECT_EQ(drawn(), 4 * 2);
  EXPECT_EQ(dl->IdxBuffer.Size % 3, 0);
  for (std::size_t i = 0; i < curve.size(); ++i) {
    EXPECT_EQ(colourAt(curve[i]), colours[i]);
    EXPECT_EQ(colourAt(ImVec2(curve[i].x, 100.0f)), colours[i]);
  }
}

TEST_F(DrawListTest, AThumbnailDrawsAStepAsAStepInFewVertices) {
  // Black up to 100, white from 101: a step well inside one of the thumbnail's 72 pixels.
  TransferFunction tf;
  tf.color = {{0.0, {0, 0, 0}}, {100.0, {0, 0, 0}}, {101.0, {1, 1, 1}}, {1000.0, {1, 1, 1}}};
  tf.opacity = {{0.0, 0.0}, {100.0, 0.0}, {101.0, 1.0}, {1000.0, 1.0}};
  const ImVec2 lo(0.0f, 0.0f);
  const ImVec2 hi(72.0f, 20.0f);
  drawTfThumbnail(dl, lo, hi, tf);
  const float step0 = 72.0f * 100.0f / 1000.0f;
  const float step1 = 72.0f * 101.0f / 1000.0f;
  EXPECT_EQ(colourAt(ImVec2(step0, 0.0f)), IM_COL32(0, 0, 0, 255));
  EXPECT_EQ(colourAt(ImVec2(step1, 0.0f)), IM_COL32(255, 255, 255, 255));
  // Three gradient pieces and two polylines of four points, against 48 steps and 96 lines.
  EXPECT_LT(drawn(), 120);
}

}  // namespace
}  // namespace tfs::ui
