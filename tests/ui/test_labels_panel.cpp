// The Labels panel without a window: clicks on its rows and buttons, asserting the table that
// results and that every edit can be undone and redone.
#include <gtest/gtest.h>
#include <imgui.h>

#include "imgui_test_support.h"
#include "ui/labels_panel.h"

using namespace tfs;
using namespace tfs::ui;

namespace {

class LabelsPanelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test::createTestImGuiContext(ImVec2(400, 600));
    map.present = {0, 1, 2, 5};
    map.dims = {2, 2, 1};
    map.ids = {0, 1, 2, 5};
    map.source = "seg.nrrd";
    table = completeLabelTable({}, map);
    frame();
    frame();
  }
  void TearDown() override { ImGui::DestroyContext(); }

  LabelsPanelActions frame(ImVec2 mouse = ImVec2(-100, -100), bool left = false) {
    return test::panelFrame("labels", ImVec2(400, 600), mouse, left,
                            [&] { return drawLabelsPanel(table, mode, &map, state); });
  }
  bool click(const ImVec4& r) {
    bool edited = false;
    for (const bool down : test::kClickFrames) {
      edited |= frame(test::centreOf(r), down).edited;
    }
    return edited;
  }
  std::vector<bool> visible() const {
    std::vector<bool> v;
    for (const auto& [id, e] : table.entries) {
      v.push_back(e.visible);
    }
    return v;
  }

  LabelMap map;
  LabelTable table;
  LabelMode mode = LabelMode::Mask;
  LabelsPanelState state;
};

}  // namespace

TEST_F(LabelsPanelTest, TheFirstLabelsCheckboxHidesItAndUndoBringsItBack) {
  EXPECT_EQ(visible(), (std::vector<bool>{false, true, true, true}));
  ASSERT_GT(state.rects.firstVisible.z, state.rects.firstVisible.x);
  EXPECT_TRUE(click(state.rects.firstVisible));
  EXPECT_EQ(visible(), (std::vector<bool>{false, false, true, true}));
  EXPECT_TRUE(click(state.rects.undo));
  EXPECT_EQ(visible(), (std::vector<bool>{false, true, true, true}));
  EXPECT_TRUE(click(state.rects.redo));
  EXPECT_EQ(visible(), (std::vector<bool>{false, false, true, true}));
}

TEST_F(LabelsPanelTest, OnlyShowsOneAndAllOnAndOffLeaveTheBackgroundAlone) {
  EXPECT_TRUE(click(state.rects.firstOnly));
  EXPECT_EQ(visible(), (std::vector<bool>{false, true, false, false}));
  EXPECT_TRUE(click(state.rects.allOn));
  EXPECT_EQ(visible(), (std::vector<bool>{false, true, true, true}));
  EXPECT_TRUE(click(state.rects.allOff));
  EXPECT_EQ(visible(), (std::vector<bool>{false, false, false, false}));
  // Three edits, three undos back to the start.
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(undoLabels(table, state));
  }
  EXPECT_FALSE(undoLabels(table, state));
  EXPECT_EQ(visible(), (std::vector<bool>{false, true, true, true}));
}

TEST_F(LabelsPanelTest, DraggingTheOpacityIsOneUndoStep) {
  const ImVec4 r = state.rects.firstOpacity;
  const float y = 0.5f * (r.y + r.w);
  frame({r.z - 2.0f, y}, false);
  frame({r.z - 2.0f, y}, true);
  for (float x = r.z - 2.0f; x > r.x + 2.0f; x -= 10.0f) {
    frame({x, y}, true);
  }
  frame({r.x + 1.0f, y}, true);
  frame({r.x + 1.0f, y}, false);
  frame();
  EXPECT_LT(table.entries.at(1).opacity, 0.1);
  EXPECT_EQ(state.undo.size(), 1u);
  EXPECT_TRUE(undoLabels(table, state));
  EXPECT_DOUBLE_EQ(table.entries.at(1).opacity, 1.0);
}
