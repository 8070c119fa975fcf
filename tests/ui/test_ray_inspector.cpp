// The ray inspector's picking without a window: an ImGui context fed with mouse events over the
// value plot of a real probe (renderer/render/ray_probe.h), asserting the TF that results.
#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>

#include "imgui_test_support.h"
#include "renderer/render/ray_probe.h"
#include "renderer/volume/synthetic.h"
#include "ui/ray_inspector.h"

using namespace tfs;
using namespace tfs::ui;

namespace {

class InspectorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test::createTestImGuiContext(ImVec2(500, 700));
    volume = makeSynthetic("synthetic:marschner-lobb:32");
    tf.color = {{0.0, {0.2, 0.2, 0.2}}, {255.0, {0.9, 0.9, 0.9}}};
    tf.opacity = {{0.0, 0.0}, {255.0, 0.2}};
    ProbeRequest req{32, 32, 16, 15};
    probe = probeRay(volume, tf, RenderSettings{}, Camera{}, req, BlockRanges{});
    ASSERT_TRUE(probe.hit);
    input.probe = &probe;
    input.tf = &tf;
    input.rangeLo = volume.range[0];
    input.rangeHi = volume.range[1];
    frame();
    frame();
  }
  void TearDown() override { ImGui::DestroyContext(); }

  RayInspectorActions frame(ImVec2 mouse = ImVec2(-100, -100), bool left = false) {
    return test::panelFrame("inspector", ImVec2(500, 700), mouse, left,
                            [&] { return drawRayInspector(state, input); });
  }
  /// A point on the value plot at distance t along the ray.
  ImVec2 atT(double t) const {
    return ImVec2(rayTToScreenX(state, t), 0.5f * (state.valueMin.y + state.valueMax.y));
  }

  Volume volume;
  TransferFunction tf;
  ProbeResult probe;
  RayInspectorState state;
  RayInspectorInput input;
};

}  // namespace

TEST_F(InspectorTest, HoverShowsTheValueOfTheSampleUnderTheCursor) {
  const ProbeSample& s = probe.samples[probe.samples.size() / 3];
  frame(atT(s.t));
  frame(atT(s.t));
  ASSERT_TRUE(state.hoverValue.has_value());
  EXPECT_DOUBLE_EQ(*state.hoverValue, s.value);
  frame(ImVec2(-100, -100));
  EXPECT_FALSE(state.hoverValue.has_value());
}

TEST_F(InspectorTest, AClickOnTheValuePlotAddsABumpThereWithThePickedColour) {
  const ProbeSample& s = probe.samples[probe.samples.size() / 2];
  state.bumpColor[0] = 1.0f;
  state.bumpColor[1] = 0.0f;
  state.bumpColor[2] = 0.0f;
  state.bumpHeight = 0.7f;
  const ImVec2 p = atT(s.t);
  frame(p);
  frame(p, true);
  const RayInspectorActions act = frame(p, false);
  ASSERT_TRUE(act.addBump.has_value());
  EXPECT_DOUBLE_EQ(act.addBump->centre, s.value);
  EXPECT_EQ(act.addBump->shape, BumpShape::Gaussian);
  // What the app does with it: the TF gets the bump, and that value its colour.
  const TransferFunction after = withBump(tf, *act.addBump, input.rangeLo, input.rangeHi);
  ASSERT_EQ(after.gaussians.size(), 1u);
  EXPECT_DOUBLE_EQ(after.gaussians[0].center, s.value);
  EXPECT_NEAR(after.gaussians[0].width, state.bumpWidth, 1e-4);
  EXPECT_NEAR(after.sampleOpacity(s.value), std::min(1.0, tf.sampleOpacity(s.value) + 0.7), 1e-6);
  EXPECT_NEAR(after.sampleColor(s.value).r, 1.0, 1e-12);
  EXPECT_NEAR(after.sampleColor(s.value).g, 0.0, 1e-12);
  // Two widths away the colours are the TF's own.
  const double far = s.value + 3.0 * state.bumpWidth;
  EXPECT_NEAR(after.sampleColor(far).g, tf.sampleColor(far).g, 1e-12);
  EXPECT_NO_THROW(after.validate("bumped"));
}

TEST_F(InspectorTest, ATentIsThreeOpacityPoints) {
  state.shape = 1;
  const ProbeSample& s = probe.samples[probe.samples.size() / 2];
  const ImVec2 p = atT(s.t);
  frame(p);
  frame(p, true);
  const RayInspectorActions act = frame(p, false);
  ASSERT_TRUE(act.addBump.has_value());
  const TransferFunction after = withBump(tf, *act.addBump, input.rangeLo, input.rangeHi);
  EXPECT_TRUE(after.gaussians.empty());
  EXPECT_EQ(after.opacity.size(), tf.opacity.size() + 3);
  EXPECT_NEAR(after.sampleOpacity(s.value), state.bumpHeight, 1e-6);
  EXPECT_NO_THROW(after.validate("tent"));
}

TEST_F(InspectorTest, ADragSelectsTheValuesAlongAStretchAndAddsNothing) {
  const double t0 = probe.samples[10].t;
  const double t1 = probe.samples[30].t;
  frame(atT(t0));
  frame(atT(t0), true);
  frame(atT(0.5 * (t0 + t1)), true);
  frame(atT(t1), true);
  const RayInspectorActions act = frame(atT(t1), false);
  EXPECT_FALSE(act.addBump.has_value());
  ASSERT_TRUE(state.selection.has_value());
  double lo = 1e300;
  double hi = -1e300;
  for (std::size_t k = 10; k <= 30; ++k) {
    lo = std::min(lo, probe.samples[k].value);
    hi = std::max(hi, probe.samples[k].value);
  }
  EXPECT_NEAR((*state.selection)[0], lo, 1e-9);
  EXPECT_NEAR((*state.selection)[1], hi, 1e-9);
}

TEST_F(InspectorTest, AClickOnTheGradientPlotAsksForATriangleAtThatSamplesValueAndGradient) {
  const ProbeSample& s = probe.samples[probe.samples.size() / 2];
  // g is the length of the central differences the caster takes, per mm.
  EXPECT_GT(s.gradient, 0.0);
  const ImVec2 p(rayTToScreenX(state, s.t), 0.5f * (state.gradientMin.y + state.gradientMax.y));
  ASSERT_GT(state.gradientMax.y, state.gradientMin.y);
  frame(p);
  const RayInspectorActions act = frame(p, true);
  frame(p);
  ASSERT_TRUE(act.addTriangle.has_value());
  EXPECT_DOUBLE_EQ((*act.addTriangle)[0], s.value);
  EXPECT_DOUBLE_EQ((*act.addTriangle)[1], s.gradient);
  EXPECT_FALSE(act.addBump.has_value());
}
