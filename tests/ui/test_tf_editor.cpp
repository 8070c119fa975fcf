// TF editor widget tests without a window: an ImGui context fed with mouse and key events, frame
// by frame, asserting what the TransferFunction model became.
#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "imgui_test_support.h"
#include "ui/settings_panel.h"
#include "ui/tf_editor.h"

using namespace tfs;
using namespace tfs::ui;

namespace {

class EditorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGuiIO& io = test::createTestImGuiContext(ImVec2(1000, 600));
    // Keys as a backend maps them (1.86: io.KeyMap into io.KeysDown).
    const ImGuiKey keys[] = {ImGuiKey_Delete,     ImGuiKey_Backspace, ImGuiKey_LeftArrow,
                             ImGuiKey_RightArrow, ImGuiKey_UpArrow,   ImGuiKey_DownArrow,
                             ImGuiKey_Enter,      ImGuiKey_Z,         ImGuiKey_Y,
                             ImGuiKey_Escape};
    int index = 300;
    for (ImGuiKey k : keys) {
      io.KeyMap[k] = index++;
    }
    tf.color = {{0.0, {0, 0, 0}}, {255.0, {1, 1, 1}}};
    tf.opacity = {{0.0, 0.0}, {255.0, 0.5}};
    hist.lo = 0;
    hist.hi = 255;
    hist.counts.assign(64, 10);
    input.histogram = &hist;
    input.rangeLo = 0.0;
    input.rangeHi = 255.0;
    input.canvasHeight = 200.0f;
    frame();  // lays the canvas out
    frame();
  }
  void TearDown() override { ImGui::DestroyContext(); }

  /// One frame with the given mouse position and buttons.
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
    ImGui::Begin("editor");
    const bool changed = drawTfEditor(tf, state, input);
    after = ImGui::GetCursorScreenPos();
    ImGui::End();
    if (focusElsewhere) {  // as after a click in the 3D view: another window has the focus
      ImGui::SetNextWindowPos(ImVec2(0, 0));
      ImGui::SetNextWindowSize(ImVec2(10, 10));
      ImGui::SetNextWindowFocus();
      ImGui::Begin("view");
      ImGui::End();
    }
    ImGui::Render();
    for (bool& k : io.KeysDown) {
      k = false;
    }
    io.KeyCtrl = io.KeyShift = false;
    return changed;
  }
  ImVec2 at(double value, double alpha) const {
    return ImVec2(dataToScreenX(state, value), alphaToScreenY(state, alpha));
  }
  void click(ImVec2 p, bool rightButton = false) {
    frame(p);
    frame(p, !rightButton, rightButton);
    frame(p);
  }
  void key(ImGuiKey k, bool ctrl = false, bool shift = false) {
    frame(ImVec2(-100, -100), false, false, [&](ImGuiIO& io) {
      io.KeysDown[io.KeyMap[k]] = true;
      io.KeyCtrl = ctrl;
      io.KeyShift = shift;
    });
    frame();
  }

  bool focusElsewhere = false;
  ImVec2 after{0, 0};  ///< where the editor's last row ended, last frame
  TransferFunction tf;
  TfEditorState state;
  Histogram hist;
  TfEditorInput input;
};

}  // namespace

TEST_F(EditorTest, ClickOnEmptyCanvasAddsAnOpacityPoint) {
  const auto version = tf.version();
  click(at(100.0, 0.8));
  ASSERT_EQ(tf.opacity.size(), 3u);
  EXPECT_NEAR(tf.opacity[1].x, 100.0, 0.5);
  EXPECT_NEAR(tf.opacity[1].alpha, 0.8, 0.01);
  EXPECT_NE(tf.version(), version);
  EXPECT_EQ(state.kind, Selection::Opacity);
  EXPECT_EQ(state.index, 1);
}

TEST_F(EditorTest, DragMovesAPointAndEndPointsKeepTheirX) {
  click(at(100.0, 0.2));
  ASSERT_EQ(tf.opacity.size(), 3u);
  // Drag the new point to (150, 0.9).
  ImVec2 p = at(100.0, 0.2);
  frame(p);
  frame(p, true);
  const ImVec2 q = at(150.0, 0.9);
  frame(ImVec2((p.x + q.x) / 2, (p.y + q.y) / 2), true);
  frame(q, true);
  frame(q, false);
  EXPECT_NEAR(tf.opacity[1].x, 150.0, 0.5);
  EXPECT_NEAR(tf.opacity[1].alpha, 0.9, 0.01);
  // The last point changes its opacity but not its x.
  p = at(255.0, 0.5);
  frame(p);
  frame(p, true);
  frame(at(200.0, 0.3), true);
  frame(at(200.0, 0.3));
  EXPECT_DOUBLE_EQ(tf.opacity[2].x, 255.0);
  EXPECT_NEAR(tf.opacity[2].alpha, 0.3, 0.01);
}

TEST_F(EditorTest, RightClickAndDeleteRemovePoints) {
  click(at(60.0, 0.4));
  click(at(180.0, 0.6));
  ASSERT_EQ(tf.opacity.size(), 4u);
  click(at(60.0, 0.4), true);
  ASSERT_EQ(tf.opacity.size(), 3u);
  EXPECT_NEAR(tf.opacity[1].x, 180.0, 0.5);
  click(at(180.0, 0.6));  // select
  key(ImGuiKey_Delete);
  EXPECT_EQ(tf.opacity.size(), 2u);
}

TEST_F(EditorTest, UndoAndRedoTheEdits) {
  const TransferFunction original = tf;
  click(at(100.0, 0.8));
  click(at(200.0, 0.1));
  ASSERT_EQ(tf.opacity.size(), 4u);
  key(ImGuiKey_Z, true);
  EXPECT_EQ(tf.opacity.size(), 3u);
  key(ImGuiKey_Z, true);
  EXPECT_TRUE(tf.sameContent(original));
  key(ImGuiKey_Z, true, true);  // Ctrl+Shift+Z
  EXPECT_EQ(tf.opacity.size(), 3u);
  key(ImGuiKey_Y, true);
  EXPECT_EQ(tf.opacity.size(), 4u);
}

TEST_F(EditorTest, UndoWorksWhereverTheFocusIs) {
  const TransferFunction original = tf;
  click(at(100.0, 0.8));
  ASSERT_EQ(tf.opacity.size(), 3u);
  focusElsewhere = true;
  frame();
  key(ImGuiKey_Z, true);
  EXPECT_TRUE(tf.sameContent(original)) << "Ctrl+Z with the focus in another window";
  key(ImGuiKey_Y, true);
  EXPECT_EQ(tf.opacity.size(), 3u);
}

TEST_F(EditorTest, TheColourPickersChangeIsOneStepThatEscapeOrUndoDrops) {
  const float y = state.barMin.y + 8.0f;
  click(ImVec2(dataToScreenX(state, 128.0), y));  // a new stop, selected: one undo step
  ASSERT_EQ(tf.color.size(), 3u);
  const glm::dvec3 before = tf.color[1].rgb;
  for (ImGuiKey cancel : {ImGuiKey_Escape, ImGuiKey_Z}) {
    key(ImGuiKey_Enter);  // opens the picker
    ASSERT_TRUE(state.pickerOpen);
    tf.color[1].rgb = {0.9, 0.1, 0.1};  // what dragging in the picker does
    key(cancel, cancel == ImGuiKey_Z);
    EXPECT_FALSE(state.pickerOpen);
    EXPECT_EQ(tf.color[1].rgb, before) << "the unfinished change is dropped";
    ASSERT_EQ(tf.color.size(), 3u) << "and the step before it stays";
  }
  // A change the picker keeps (it closes by a click elsewhere) is one step: one undo takes it back.
  key(ImGuiKey_Enter);
  tf.color[1].rgb = {0.2, 0.8, 0.3};
  click(ImVec2(990, 590));
  EXPECT_FALSE(state.pickerOpen);
  EXPECT_EQ(tf.color[1].rgb, glm::dvec3(0.2, 0.8, 0.3));
  key(ImGuiKey_Z, true);
  ASSERT_EQ(tf.color.size(), 3u);
  EXPECT_EQ(tf.color[1].rgb, before);
  key(ImGuiKey_Z, true);
  EXPECT_EQ(tf.color.size(), 2u);
}

// The inspector's swatch opens the same picker as a double-click or Enter: Escape drops its
// change there too (ImGui's own swatch picker ignored Escape).
TEST_F(EditorTest, TheSwatchOpensTheSamePickerThatEscapeReverts) {
  const float y = state.barMin.y + 8.0f;
  click(ImVec2(dataToScreenX(state, 128.0), y));
  ASSERT_EQ(state.kind, Selection::Color);
  frame();
  ASSERT_GT(state.swatchMax.x, state.swatchMin.x);
  const glm::dvec3 before = tf.color[1].rgb;
  click(ImVec2(0.5f * (state.swatchMin.x + state.swatchMax.x),
               0.5f * (state.swatchMin.y + state.swatchMax.y)));
  frame();
  ASSERT_TRUE(state.pickerOpen) << "the editor's picker";
  tf.color[1].rgb = {0.9, 0.1, 0.1};
  key(ImGuiKey_Escape);
  EXPECT_FALSE(state.pickerOpen);
  EXPECT_EQ(tf.color[1].rgb, before) << "Escape drops the change";
}

TEST_F(EditorTest, ArrowKeysNudgeTheSelectedPoint) {
  click(at(100.0, 0.5));
  const double x = tf.opacity[1].x;
  key(ImGuiKey_UpArrow);
  EXPECT_NEAR(tf.opacity[1].alpha, 0.51, 0.011);
  key(ImGuiKey_UpArrow, false, true);  // Shift: x10
  EXPECT_NEAR(tf.opacity[1].alpha, 0.61, 0.011);
  key(ImGuiKey_RightArrow);
  EXPECT_GT(tf.opacity[1].x, x);
}

TEST_F(EditorTest, ColourBarAddsAndDeletesStops) {
  const float y = state.barMin.y + 8.0f;
  click(ImVec2(dataToScreenX(state, 128.0), y));
  ASSERT_EQ(tf.color.size(), 3u);
  EXPECT_NEAR(tf.color[1].x, 128.0, 0.5);
  EXPECT_NEAR(tf.color[1].rgb.r, 128.0 / 255.0, 0.01);  // the colour that was there
  click(ImVec2(dataToScreenX(state, 128.0), y), true);
  EXPECT_EQ(tf.color.size(), 2u);
}

TEST_F(EditorTest, HistoryKeepsAtLeastAHundredSteps) {
  TfHistory h;
  TransferFunction t = tf;
  h.reset(t);
  for (int i = 0; i < 150; ++i) {
    t.opacity[1].alpha = i / 150.0;
    h.commit(t);
  }
  int undone = 0;
  while (h.undo(t)) {
    ++undone;
  }
  EXPECT_GE(undone, 100);
  EXPECT_GE(h.limit(), 100u);
}

TEST(CompareSettings, FlipsExactlyOneSwitch) {
  // For every choice: the right half's settings differ from the left's, and putting back the one
  // switch that choice names makes them equal again (so nothing else changed).
  RenderSettings a;
  a.step = 0.5;
  int checked = 0;
  for (const auto& choice : compareChoices()) {
    RenderSettings b = compareSettings(a, choice.what);
    EXPECT_FALSE(b == a) << choice.name << " changes nothing";
    switch (choice.what) {
      case CompareWhat::Compositing:
        EXPECT_EQ(b.compositing, Compositing::BackToFront);
        b.compositing = a.compositing;
        break;
      case CompareWhat::Association:
        EXPECT_FALSE(b.associated);
        b.associated = a.associated;
        break;
      case CompareWhat::OpacityCorrection:
        EXPECT_FALSE(b.opacityCorrection);
        b.opacityCorrection = a.opacityCorrection;
        break;
      case CompareWhat::EarlyTermination:
        EXPECT_FALSE(b.earlyTermination);
        b.earlyTermination = a.earlyTermination;
        break;
      case CompareWhat::Filtering:
        EXPECT_FALSE(b.exactFiltering);
        b.exactFiltering = a.exactFiltering;
        break;
      case CompareWhat::Step:
        EXPECT_DOUBLE_EQ(b.step, 2.0);
        b.step = a.step;
        break;
      case CompareWhat::Classification:
        EXPECT_EQ(b.classification, Classification::PreIntegrated);
        b.classification = a.classification;
        break;
      case CompareWhat::Shadows:
        EXPECT_TRUE(b.shadows.enabled);
        b.shadows.enabled = a.shadows.enabled;
        break;
    }
    EXPECT_TRUE(b == a) << choice.name << " changes more than its switch";
    EXPECT_EQ(parseCompareName(choice.name), choice.what);
    ++checked;
  }
  EXPECT_EQ(checked, 8);
}

TEST_F(EditorTest, ATfThatMissesTheDataSaysSoAndRescales) {
  // Voreen's walnut TF on a CT: its points at 6254..19617, the data at 0..255 here.
  tf.color = {{6254.0, {1, 0, 0}}, {19617.0, {1, 1, 1}}};
  tf.opacity = {{6254.0, 0.0}, {10000.0, 0.4}, {19617.0, 0.0}};
  tf.markChanged();
  state.history.commit(tf);  // as loading a preset does
  frame();
  EXPECT_TRUE(state.outOfRange);
  state.rescaleRequested = true;
  frame();
  frame();
  EXPECT_FALSE(state.outOfRange);
  EXPECT_DOUBLE_EQ(tf.opacity.front().x, 0.0);
  EXPECT_DOUBLE_EQ(tf.opacity.back().x, 255.0);
  EXPECT_NEAR(tf.opacity[1].x, (10000.0 - 6254.0) / (19617.0 - 6254.0) * 255.0, 1e-9);
  key(ImGuiKey_Z, true);  // one undo step
  EXPECT_DOUBLE_EQ(tf.opacity.back().x, 19617.0);
}

TEST(TfCoverage, NormalizedAndDataSpaces) {
  TransferFunction t = TransferFunction::defaultRamp(100.0, 200.0);
  TfCoverage c = coverage(t, 0.0, 1000.0);
  EXPECT_TRUE(c.reachesData);
  EXPECT_DOUBLE_EQ(c.lo, 100.0);
  EXPECT_DOUBLE_EQ(c.hi, 200.0);
  t.opacity = {{5000.0, 0.0}, {6000.0, 1.0}};
  EXPECT_FALSE(coverage(t, 0.0, 1000.0).reachesData);
  // A normalized TF spans [0, 1] of whatever range it is given: it always meets the data.
  TransferFunction n;
  n.space = TfSpace::Normalized;
  n.color = {{0.0, {0, 0, 0}}, {1.0, {1, 1, 1}}};
  n.opacity = {{0.2, 0.0}, {0.4, 0.6}, {0.6, 0.0}};
  c = coverage(n, -1024.0, 2976.0);
  EXPECT_TRUE(c.reachesData);
  EXPECT_DOUBLE_EQ(c.lo, -1024.0);
  EXPECT_DOUBLE_EQ(c.hi, 2976.0);
}

TEST(OpacityAxis, SqrtAndLogSpreadLowOpacitiesAndInvert) {
  for (OpacityAxis axis : {OpacityAxis::Linear, OpacityAxis::Sqrt, OpacityAxis::Log}) {
    for (double a : {2e-4, 0.001, 0.012, 0.3, 1.0}) {
      EXPECT_NEAR(axisToOpacity(axis, opacityToAxis(axis, a)), a, 1e-12 * (1.0 + a));
    }
    EXPECT_DOUBLE_EQ(opacityToAxis(axis, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(opacityToAxis(axis, 1.0), 1.0);
  }
  // The skin's 0.012 sits at 1.2 % of the height on a linear axis, 11 % on square root and
  // 52 % on the log axis.
  EXPECT_NEAR(opacityToAxis(OpacityAxis::Sqrt, 0.012), 0.1095, 1e-3);
  EXPECT_NEAR(opacityToAxis(OpacityAxis::Log, 0.012), 0.52, 1e-2);
}

TEST_F(EditorTest, ClicksOnALogAxisAddPointsAtTheOpacityShown) {
  state.opacityAxis = OpacityAxis::Log;
  frame();
  click(at(100.0, 0.01));
  ASSERT_EQ(tf.opacity.size(), 3u);
  EXPECT_NEAR(tf.opacity[1].alpha, 0.01, 0.001);
}

TEST_F(EditorTest, OpacityScaleAndWindowLevelAreOneUndoStepFromACopy) {
  click(at(100.0, 0.2));
  const TransferFunction before = tf;
  // What a drag of "Opacity ×" to 2 and of the width to 0.5 does, frame by frame.
  state.adjustBase = tf;
  for (float f : {1.2f, 1.6f, 2.0f}) {
    state.opacityFactor = f;
    state.windowWidth = 0.5f;
    applyAdjustment(state, tf);
  }
  EXPECT_NEAR(tf.opacity[1].alpha, 2.0 * before.opacity[1].alpha, 1e-9)
      << "from the copy: x 2, not compounded";
  const TfWindow w = windowOf(before);  // about the centre of what is seen
  EXPECT_NEAR(tf.opacity[1].x, w.level + (before.opacity[1].x - w.level) * 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(tf.opacity.back().alpha, 1.0) << "clamped";
  frame();  // nothing active: the editor commits the step
  EXPECT_FALSE(state.adjustBase);
  EXPECT_FLOAT_EQ(state.opacityFactor, 1.0f);
  key(ImGuiKey_Z, true);
  EXPECT_TRUE(tf.sameContent(before));
}

TEST_F(EditorTest, TheCurveIsDrawnThroughItsPointsInFewVertices) {
  // A histogram that changes at every pixel column, and a curve with a step inside one pixel.
  hist.counts.resize(4096);
  for (std::size_t i = 0; i < hist.counts.size(); ++i) {
    hist.counts[i] = 1 + (i * 7919) % 1000;
  }
  tf.opacity = {{0.0, 0.0}, {100.0, 0.0}, {100.2, 0.8}, {200.0, 0.3}, {255.0, 0.5}};
  frame();
  const ImDrawList* editor = nullptr;
  for (int i = 0; i < ImGui::GetDrawData()->CmdListsCount; ++i) {
    const ImDrawList* dl = ImGui::GetDrawData()->CmdLists[i];
    if (dl->_OwnerName != nullptr && std::string(dl->_OwnerName) == "editor") {
      editor = dl;
    }
  }
  ASSERT_NE(editor, nullptr);
  for (const auto& p : tf.opacity) {
    const ImVec2 want = at(p.x, p.alpha);
    float best = 1e9f;
    for (const ImDrawVert& v : editor->VtxBuffer) {
      best = std::min(best, std::abs(v.pos.x - want.x) + std::abs(v.pos.y - want.y));
    }
    EXPECT_LT(best, 0.01f) << "no corner of the curve at x = " << p.x;
  }
  // About one rectangle per histogram column (4 vertices); the fill and curve take a few per
  // point. Before: an anti-aliased line per column (8) and two lines per 2 pixels (16).
  const float width = state.canvasMax.x - state.canvasMin.x;
  EXPECT_LT(static_cast<float>(editor->VtxBuffer.Size), 4.0f * width + 1500.0f);
}

// The level and width stand in data units (the issue: typing -440 in "Shift" moved the TF by
// 1.8 million HU). The field shows the TF's own window, so it stays after each use; typing a
// level moves the seen part's centre there, a drag is one undo step.
TEST_F(EditorTest, TheLevelAndWidthAreInDataUnitsAndStay) {
  tf.color = {{-1000.0, {0, 0, 0}}, {3000.0, {1, 1, 1}}};
  tf.opacity = {{-1000.0, 0.0}, {150.0, 0.0}, {350.0, 0.25}, {1200.0, 0.7}, {3000.0, 0.8}};
  tf.markChanged();
  input.rangeLo = -1024.0;
  input.rangeHi = 3071.0;
  input.unit = "HU";
  state.history.reset(tf);
  frame();
  const TfWindow w0 = windowOf(tf);
  EXPECT_DOUBLE_EQ(w0.level, 1575.0) << "the centre of 150 .. 3000, the part that is seen";
  EXPECT_DOUBLE_EQ(w0.width, 2850.0);
  ASSERT_GT(state.windowFieldMax.x, state.windowFieldMin.x);
  const float y = 0.5f * (state.windowFieldMin.y + state.windowFieldMax.y);
  const ImVec2 level(state.windowFieldMin.x + 20.0f, y);
  // Double-click the level, type -440, Enter.
  frame(level);
  frame(level, true);
  frame(level);
  frame(level, true);
  frame(level);
  ImGui::GetIO().AddInputCharactersUTF8("-440");
  frame(level);
  frame(level, false, false, [](ImGuiIO& io) { io.KeysDown[io.KeyMap[ImGuiKey_Enter]] = true; });
  frame();
  EXPECT_NEAR(windowOf(tf).level, -440.0, 1e-6) << "the level in HU, not in spans";
  EXPECT_NEAR(windowOf(tf).width, 2850.0, 1e-6);
  EXPECT_NEAR(tf.opacity[2].x, 350.0 - 2015.0, 1e-6) << "every point moved by the same HU";
  // A drag of the level to the right: one undo step, and the field keeps the new level.
  const TransferFunction typed = tf;
  const std::size_t steps = state.history.size();
  frame(level);
  frame(level, true);
  for (int i = 1; i <= 10; ++i) {
    frame(ImVec2(level.x + 5.0f * static_cast<float>(i), y), true);
  }
  frame(ImVec2(level.x + 50.0f, y));
  frame();
  const double moved = windowOf(tf).level - windowOf(typed).level;
  EXPECT_GT(moved, 0.0);
  EXPECT_LT(moved, 50.0 * 0.002 * 2850.0 + 1e-6) << "0.2 % of the width per pixel";
  EXPECT_NEAR(windowOf(tf).width, 2850.0, 1e-6) << "the width stays";
  EXPECT_EQ(state.history.size(), steps + 1) << "one undo step for the drag";
  EXPECT_FALSE(state.adjustBase);
  key(ImGuiKey_Z, true);
  EXPECT_TRUE(tf.sameContent(typed));
}

// Nothing moves under the cursor: selecting an opacity point, a colour stop or a Gaussian, and a
// TF that reaches no data (its warning row), leave the canvas and the rows below where they were.
TEST_F(EditorTest, SelectingAPointMovesNothing) {
  frame();
  const ImVec2 canvasMin = state.canvasMin;
  const ImVec2 canvasMax = state.canvasMax;
  const ImVec2 end = after;
  const auto same = [&](const char* what) {
    EXPECT_FLOAT_EQ(state.canvasMin.x, canvasMin.x) << what;
    EXPECT_FLOAT_EQ(state.canvasMin.y, canvasMin.y) << what;
    EXPECT_FLOAT_EQ(state.canvasMax.x, canvasMax.x) << what;
    EXPECT_FLOAT_EQ(state.canvasMax.y, canvasMax.y) << what;
    EXPECT_FLOAT_EQ(after.y, end.y) << what << ": the rows below";
  };
  click(at(100.0, 0.4));
  ASSERT_EQ(state.kind, Selection::Opacity);
  frame();
  same("an opacity point selected");
  click(ImVec2(dataToScreenX(state, 60.0), 0.5f * (state.barMin.y + state.barMax.y)));
  ASSERT_EQ(state.kind, Selection::Color);
  frame();
  same("a colour stop selected");
  tf.gaussians.push_back({128.0, 10.0, 0.3});
  state.kind = Selection::Gaussian;
  state.index = 0;
  frame();
  same("a Gaussian selected");
  state.kind = Selection::None;
  tf.gaussians.clear();
  for (auto& p : tf.opacity) {
    p.x += 10000.0;  // far from the data: the warning row
  }
  tf.markChanged();
  frame();
  frame();
  EXPECT_TRUE(state.outOfRange);
  same("the coverage warning shown");
}

// The value under the cursor stands in the canvas's top corner away from the cursor, not in a
// tooltip over the curve being worked on.
TEST_F(EditorTest, TheHoverReadoutStaysAwayFromTheCursor) {
  for (const double value : {20.0, 235.0}) {
    const ImVec2 mouse = at(value, 0.95);
    frame(mouse);
    frame(mouse);
    ASSERT_GT(state.readoutMax.x, state.readoutMin.x) << "a readout while hovering";
    const bool inside = mouse.x >= state.readoutMin.x && mouse.x <= state.readoutMax.x &&
                        mouse.y >= state.readoutMin.y && mouse.y <= state.readoutMax.y;
    EXPECT_FALSE(inside) << "the readout covers the cursor at x = " << value;
    EXPECT_EQ(mouse.x<500.0f, state.readoutMin.x> 500.0f) << "the other half of the canvas";
    EXPECT_GE(state.readoutMin.x, state.canvasMin.x);
    EXPECT_LE(state.readoutMax.x, state.canvasMax.x);
  }
  frame();
  EXPECT_EQ(state.readoutMax.x, 0.0f) << "none when the cursor is elsewhere";
}

// A colour map of 256 stops (ParaView's Turbo) is one object on the colour bar: a click neither
// selects nor adds a stop until "Edit stops" is ticked.
TEST_F(EditorTest, AColourMapOfManyStopsIsEditedAsOne) {
  tf.color.clear();
  for (int i = 0; i < 256; ++i) {
    const double t = i / 255.0;
    tf.color.push_back({255.0 * t, {t, 1.0 - t, 0.5}});
  }
  tf.markChanged();
  frame();
  EXPECT_TRUE(colourMapMode(state, tf));
  const float y = state.barMin.y + 8.0f;
  click(ImVec2(dataToScreenX(state, 100.0), y));
  EXPECT_EQ(tf.color.size(), 256u) << "no stop added to the map";
  EXPECT_NE(state.kind, Selection::Color);
  state.editStops = true;
  EXPECT_FALSE(colourMapMode(state, tf));
  click(ImVec2(dataToScreenX(state, 100.0), y));
  EXPECT_EQ(state.kind, Selection::Color) << "its stops one by one";
}

// The map as one object: dragged inside it moves as a whole, dragged by an end it stretches with
// the other end fixed; each drag one undo step.
TEST_F(EditorTest, AColourMapMovesAndStretchesAsOne) {
  tf.color.clear();
  for (int i = 0; i < 256; ++i) {
    const double t = i / 255.0;
    tf.color.push_back({50.0 + 100.0 * t, {t, 1.0 - t, 0.5}});
  }
  tf.markChanged();
  state.history.reset(tf);
  frame();
  const TransferFunction original = tf;
  const float y = state.barMin.y + 8.0f;
  auto drag = [&](double from, double to) {
    const ImVec2 p(dataToScreenX(state, from), y);
    const ImVec2 q(dataToScreenX(state, to), y);
    frame(p);
    frame(p, true);
    frame(ImVec2(0.5f * (p.x + q.x), y), true);
    frame(q, true);
    frame(q);
  };
  drag(100.0, 130.0);
  EXPECT_NEAR(tf.color.front().x, 80.0, 0.5) << "moved by 30";
  EXPECT_NEAR(tf.color.back().x, 180.0, 0.5);
  EXPECT_NEAR(tf.color[128].x - tf.color[127].x, 100.0 / 255.0, 1e-9) << "its spacing kept";
  drag(180.0, 230.0);
  EXPECT_NEAR(tf.color.front().x, 80.0, 0.5) << "the low end stays";
  EXPECT_NEAR(tf.color.back().x, 230.0, 0.5) << "the high end stretched";
  EXPECT_NEAR(tf.color[51].x, 80.0 + 150.0 * 51.0 / 255.0, 0.5) << "stops spread evenly";
  EXPECT_EQ(tf.color.size(), 256u);
  EXPECT_NE(state.kind, Selection::Color);
  key(ImGuiKey_Z, true);
  EXPECT_NEAR(tf.color.back().x, 180.0, 0.5) << "one undo: the stretch";
  key(ImGuiKey_Z, true);
  EXPECT_TRUE(tf.sameContent(original)) << "two: the move";
}
