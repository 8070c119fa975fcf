// The Animation panel without a window: an ImGui context fed with clicks and drags on its
// controls, asserting the actions and the keyframes that result.
#include <gtest/gtest.h>
#include <imgui.h>

#include "imgui_test_support.h"
#include "ui/animation_panel.h"

using namespace tfs;
using namespace tfs::ui;

namespace {

class AnimationPanelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test::createTestImGuiContext(ImVec2(400, 600));
    frame();
    frame();
  }
  void TearDown() override { ImGui::DestroyContext(); }

  AnimationPanelActions frame(ImVec2 mouse = ImVec2(-100, -100), bool left = false) {
    return test::panelFrame("animation", ImVec2(400, 600), mouse, left,
                            [&] { return drawAnimationPanel(animation, state, exporting); });
  }
  /// Presses and releases at `p`; the actions of every frame, or-ed.
  AnimationPanelActions click(ImVec2 p) {
    AnimationPanelActions all;
    for (const bool down : test::kClickFrames) {
      const AnimationPanelActions a = frame(p, down);
      all.addKeyframe |= a.addKeyframe;
      all.showTime |= a.showTime;
      all.edited |= a.edited;
      all.exportMovie |= a.exportMovie;
    }
    return all;
  }
  static ImVec2 centre(const ImVec4& r) { return test::centreOf(r); }

  void addKeys() {
    for (const double t : {0.0, 2.0, 3.0}) {
      Keyframe k;
      k.time = t;
      k.scene.volume.path = "synthetic:sphere:8";
      k.scene.camera.azimuth = 10.0 * t;
      animation.keyframes.push_back(k);
    }
    frame();
    frame();
  }

  Animation animation;
  AnimationPanelState state;
  MovieExportView exporting;
};

}  // namespace

TEST_F(AnimationPanelTest, AddKeyframeAsksForTheViewAndAnEmptyPanelSaysHow) {
  EXPECT_GT(state.rects.add.z, state.rects.add.x);
  EXPECT_EQ(state.rects.timeline.z, 0.0f) << "no timeline without keyframes";
  EXPECT_TRUE(click(centre(state.rects.add)).addKeyframe);
}

TEST_F(AnimationPanelTest, ScrubbingTheTimelineShowsThatTime) {
  addKeys();
  const ImVec4 r = state.rects.timeline;
  ASSERT_GT(r.z, r.x);
  // A press at three quarters of the slider's width: about 3/4 of the 3 s.
  const ImVec2 p(r.x + 0.75f * (r.z - r.x), 0.5f * (r.y + r.w));
  const AnimationPanelActions a = click(p);
  EXPECT_TRUE(a.showTime);
  EXPECT_NEAR(state.time, 2.25, 0.15);
  EXPECT_FALSE(state.playing);
}

TEST_F(AnimationPanelTest, DeletingAKeyframeEditsTheAnimation) {
  addKeys();
  const AnimationPanelActions a = click(centre(state.rects.firstDelete));
  EXPECT_TRUE(a.edited);
  ASSERT_EQ(animation.keyframes.size(), 2u);
  EXPECT_DOUBLE_EQ(animation.keyframes[0].time, 2.0);
}

TEST_F(AnimationPanelTest, ExportMovieIsAskedForAndPlaybackLoopsOrStops) {
  addKeys();
  EXPECT_TRUE(click(centre(state.rects.exportMovie)).exportMovie);
  state.playing = true;
  state.time = 2.9;
  EXPECT_TRUE(advancePlayback(animation, state, 0.2));
  EXPECT_NEAR(state.time, 0.1, 1e-9);  // looped over the 3 s
  state.loop = false;
  state.time = 2.9;
  advancePlayback(animation, state, 0.2);
  EXPECT_DOUBLE_EQ(state.time, 3.0);
  EXPECT_FALSE(state.playing);
}
