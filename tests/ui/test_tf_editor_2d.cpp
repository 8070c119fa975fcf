// The 2D TF editor without a window: an ImGui context fed with mouse and key events, asserting
// what the widgets and the gradient-opacity curve became, and that each edit is one undo step.
#include <gtest/gtest.h>
#include <imgui.h>

#include <functional>

#include <imgui_internal.h>

#include "imgui_test_support.h"
#include "ui/tf_editor_2d.h"

using namespace tfs;
using namespace tfs::ui;

namespace {

class Editor2DTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGuiIO& io = test::createTestImGuiContext(ImVec2(1000, 600));
    io.KeyMap[ImGuiKey_Delete] = 300;
    io.KeyMap[ImGuiKey_Z] = 301;
    io.KeyMap[ImGuiKey_Y] = 302;
    tf.color = {{0.0, {0.2, 0.4, 0.8}}, {1000.0, {1, 1, 1}}};
    tf.opacity = {{0.0, 0.0}, {1000.0, 0.2}};
    joint.lo = 0.0;
    joint.hi = 1000.0;
    joint.gHi = 200.0;
    joint.nv = 32;
    joint.ng = 16;
    joint.counts.assign(32 * 16, 3);
    input.histogram = &joint;
    input.rangeLo = 0.0;
    input.rangeHi = 1000.0;
    input.gradientMax = 200.0;
    input.viewLo = 0.0;
    input.viewHi = 1000.0;
    input.canvasHeight = 200.0f;
    frame();
    frame();
  }
  void TearDown() override { ImGui::DestroyContext(); }

  bool frame(ImVec2 mouse = ImVec2(-100, -100), bool left = false, bool right = false,
             const std::function<void(ImGuiIO&)>& extra = {}) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = mouse;
    io.MouseDown[0] = left;
    io.MouseDown[1] = right;
    if (extra) {
      extra(io);
    }
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(1000, 600));
    ImGui::Begin("editor2d");
    const bool changed = drawTf2DEditor(tf, state, history, input);
    ImGui::End();
    ImGui::Render();
    for (bool& k : io.KeysDown) {
      k = false;
    }
    return changed;
  }
  /// The canvas point of value v (data units) and gradient g.
  ImVec2 at(double v, double g) const {
    const ImVec2 a = state.canvasMin;
    const ImVec2 b = state.canvasMax;
    return {a.x + static_cast<float>(v / 1000.0) * (b.x - a.x),
            b.y - static_cast<float>(g / 200.0) * (b.y - a.y)};
  }
  /// The γ strip's point of gradient g and factor f.
  ImVec2 gammaAt(double g, double f) const {
    const ImVec2 a = state.gammaMin;
    const ImVec2 b = state.gammaMax;
    return {a.x + static_cast<float>(g / 200.0) * (b.x - a.x),
            b.y - static_cast<float>(f) * (b.y - a.y)};
  }
  void click(ImVec2 p, bool right = false) {
    frame(p);
    frame(p, !right, right);
    frame(p);
  }
  void drag(ImVec2 from, ImVec2 to) {
    frame(from);
    frame(from, true);
    for (int i = 1; i <= 4; ++i) {
      const float t = static_cast<float>(i) / 4.0f;
      frame(ImVec2(from.x + (to.x - from.x) * t, from.y + (to.y - from.y) * t), true);
    }
    frame(to);
  }

  TransferFunction tf;
  Tf2DEditorState state;
  TfHistory history;
  JointHistogram joint;
  Tf2DEditorInput input;
};

}  // namespace

TEST_F(Editor2DTest, ADoubleClickAddsATriangleOverTheBoundaryThereAsOneUndoStep) {
  const ImVec2 p = at(400.0, 80.0);
  frame(p);
  frame(p, true);
  frame(p);
  frame(p, true);  // the second press: a double-click
  frame(p);
  ASSERT_EQ(tf.widgets.size(), 1u);
  const TfWidget& w = tf.widgets[0];
  EXPECT_EQ(w.shape, WidgetShape::Triangle);
  EXPECT_NEAR(w.c, 400.0, 3.0);
  EXPECT_NEAR(w.g1, 1.5 * 80.0, 2.0);
  EXPECT_NEAR(w.g0, 0.5 * 80.0, 1.0);
  EXPECT_TRUE(tf.usesGradient());
  EXPECT_EQ(state.selected, 0);
  ASSERT_TRUE(history.canUndo());
  history.undo(tf);
  EXPECT_TRUE(tf.widgets.empty());
}

TEST_F(Editor2DTest, AWidgetMovesByItsInsideAndResizesByItsHandles) {
  TfWidget r;
  r.shape = WidgetShape::Rectangle;
  r.v0 = 200.0;
  r.v1 = 400.0;
  r.g0 = 40.0;
  r.g1 = 120.0;
  tf.widgets = {r};
  history.reset(tf);
  frame();
  // Move it by its middle: 100 data units right, 20 per mm up.
  drag(at(300.0, 80.0), at(400.0, 100.0));
  ASSERT_EQ(tf.widgets.size(), 1u);
  EXPECT_NEAR(tf.widgets[0].v0, 300.0, 3.0);
  EXPECT_NEAR(tf.widgets[0].v1, 500.0, 3.0);
  EXPECT_NEAR(tf.widgets[0].g0, 60.0, 1.5);
  EXPECT_NEAR(tf.widgets[0].g1, 140.0, 1.5);
  EXPECT_EQ(state.selected, 0);
  // Its top-right corner (handle 3) to (700, 180): only v1 and g1 move.
  drag(at(500.0, 140.0), at(700.0, 180.0));
  EXPECT_NEAR(tf.widgets[0].v0, 300.0, 3.0);
  EXPECT_NEAR(tf.widgets[0].v1, 700.0, 3.0);
  EXPECT_NEAR(tf.widgets[0].g0, 60.0, 1.5);
  EXPECT_NEAR(tf.widgets[0].g1, 180.0, 1.5);
  // Two drags, two undo steps.
  history.undo(tf);
  EXPECT_NEAR(tf.widgets[0].v1, 500.0, 3.0);
  history.undo(tf);
  EXPECT_NEAR(tf.widgets[0].v1, 400.0, 1e-9);
  EXPECT_FALSE(history.canUndo());
}

TEST_F(Editor2DTest, TheDeleteKeyRemovesTheSelectedWidget) {
  TfWidget g;
  g.shape = WidgetShape::Gaussian;
  g.cv = 500.0;
  g.cg = 100.0;
  g.sv = 50.0;
  g.sg = 20.0;
  tf.widgets = {g};
  history.reset(tf);
  frame();
  click(at(500.0, 100.0));
  ASSERT_EQ(state.selected, 0);
  frame(at(500.0, 100.0), false, false, [](ImGuiIO& io) { io.KeysDown[300] = true; });
  frame();
  EXPECT_TRUE(tf.widgets.empty());
  EXPECT_EQ(state.selected, -1);
  history.undo(tf);
  EXPECT_EQ(tf.widgets.size(), 1u);
}

TEST_F(Editor2DTest, TheGammaStripAddsDragsAndDeletesPoints) {
  click(gammaAt(50.0, 0.2));
  click(gammaAt(150.0, 0.9));
  ASSERT_EQ(tf.gradientOpacity.size(), 2u);
  EXPECT_NEAR(tf.gradientOpacity[0].g, 50.0, 1.0);
  EXPECT_NEAR(tf.gradientOpacity[0].factor, 0.2, 0.03);
  EXPECT_NEAR(tf.gradientFactor(100.0), 0.55, 0.05);
  drag(gammaAt(150.0, 0.9), gammaAt(120.0, 0.5));
  EXPECT_NEAR(tf.gradientOpacity[1].g, 120.0, 1.0);
  EXPECT_NEAR(tf.gradientOpacity[1].factor, 0.5, 0.03);
  click(gammaAt(50.0, 0.2), true);
  ASSERT_EQ(tf.gradientOpacity.size(), 1u);
  // Each click, the drag and the delete: four steps back to no curve.
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(history.undo(tf)) << i;
  }
  EXPECT_TRUE(tf.gradientOpacity.empty());
}

// The Add buttons put a new widget where the joint histogram has boundary voxels and no widget
// stands: first on the fullest column (off the flat g = 0 row), then on the next one; the flat
// interiors' row does not count; without a histogram, the middle of the view.
TEST(PlaceNewWidget, GoesWhereTheHistogramHasMassAndNoWidgetStands) {
  TransferFunction tf;
  tf.space = TfSpace::Data;
  JointHistogram h;
  h.lo = 0.0;
  h.hi = 64.0;
  h.gHi = 10.0;
  h.nv = 64;
  h.ng = 10;
  h.counts.assign(static_cast<std::size_t>(h.nv * h.ng), 0);
  auto put = [&](int v, int g, std::uint64_t n) {
    h.counts[static_cast<std::size_t>(g * h.nv + v)] = n;
  };
  put(50, 0, 100000);  // a flat interior: many voxels at g = 0
  put(10, 5, 400);     // the strongest boundary
  put(10, 2, 50);
  put(40, 7, 300);  // the second
  WidgetPlace p = placeNewWidget(tf, &h, 0.0, 64.0, 10.0, 0.0, 64.0);
  EXPECT_DOUBLE_EQ(p.v, 10.5);
  EXPECT_DOUBLE_EQ(p.g, 5.5);
  tf.widgets.push_back(triangleAt(tf, p.v, p.g, 0.0, 64.0));
  p = placeNewWidget(tf, &h, 0.0, 64.0, 10.0, 0.0, 64.0);
  EXPECT_DOUBLE_EQ(p.v, 40.5) << "the first boundary has a widget: the second gets the next";
  EXPECT_DOUBLE_EQ(p.g, 7.5);
  p = placeNewWidget(tf, &h, 20.0, 35.0, 10.0, 0.0, 64.0);
  EXPECT_DOUBLE_EQ(p.v, 27.5) << "nothing in view: the middle";
  EXPECT_DOUBLE_EQ(p.g, 4.0);
  p = placeNewWidget(tf, nullptr, 0.0, 64.0, 10.0, 0.0, 64.0);
  EXPECT_DOUBLE_EQ(p.v, 32.0);
}

TEST(TriangleAt, CentresOnTheValueAndBracketsTheGradient) {
  TransferFunction tf;
  tf.space = TfSpace::Normalized;
  tf.color = {{0.0, {1, 0, 0}}, {1.0, {0, 0, 1}}};
  tf.opacity = {{0.0, 0.0}, {1.0, 1.0}};
  const TfWidget w = triangleAt(tf, 750.0, 40.0, 500.0, 1000.0);
  EXPECT_DOUBLE_EQ(w.c, 0.5);  // normalized: the TF's own space
  EXPECT_DOUBLE_EQ(w.g0, 20.0);
  EXPECT_DOUBLE_EQ(w.g1, 60.0);
  EXPECT_NEAR(w.w, 0.05, 1e-12);
  EXPECT_NEAR(w.rgb.r, 0.5, 1e-12);
}

// One history for the whole TF: Ctrl+Z and Ctrl+Y work in this editor as in the curves tab, and
// its own Undo and Redo buttons step through the same history.
TEST_F(Editor2DTest, UndoAndRedoWorkHereByKeysAndButtons) {
  history.reset(tf);
  const TransferFunction original = tf;
  const ImVec2 p = at(300.0, 60.0);
  frame(p);
  frame(p, true);
  frame(p);
  frame(p, true);  // a double-click: a triangle, one undo step
  frame(p);
  ASSERT_EQ(tf.widgets.size(), 1u);
  ASSERT_EQ(state.selected, 0);
  auto ctrlKey = [&](int index) {
    frame(ImVec2(-100, -100), false, false, [&](ImGuiIO& io) {
      io.KeysDown[index] = true;
      io.KeyCtrl = true;
    });
    ImGui::GetIO().KeyCtrl = false;
    frame();
  };
  ctrlKey(301);  // Ctrl+Z
  EXPECT_TRUE(tf.widgets.empty()) << "Ctrl+Z in the value x gradient editor";
  EXPECT_EQ(state.selected, -1) << "the widget it selected has gone";
  ctrlKey(302);  // Ctrl+Y
  EXPECT_EQ(tf.widgets.size(), 1u);
  // The buttons: Undo is the toolbar's first item, Redo the next.
  const ImGuiWindow* window = ImGui::FindWindowByName("editor2d");
  ASSERT_NE(window, nullptr);
  const ImVec2 undo(window->DC.CursorStartPos.x + 6.0f, window->DC.CursorStartPos.y + 6.0f);
  click(undo);
  EXPECT_TRUE(tf.widgets.empty()) << "the Undo button";
  const float redoX = undo.x + ImGui::CalcTextSize("Undo").x +
                      2.0f * ImGui::GetStyle().FramePadding.x + ImGui::GetStyle().ItemSpacing.x;
  click(ImVec2(redoX + 2.0f, undo.y));
  EXPECT_EQ(tf.widgets.size(), 1u) << "the Redo button";
  click(undo);
  EXPECT_TRUE(tf.sameContent(original));
}
