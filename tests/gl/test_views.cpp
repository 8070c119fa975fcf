// The interactive views: ProgressiveView's preview/refine cycle, CompareView's matched halves and
// heat map, the ray caster re-baking its table when the TF changes, and size checks that used to
// be silent.
#include <gtest/gtest.h>

#include "gl_test_support.h"
#include "renderer/core/error.h"
#include "renderer/gpu/compare_view.h"
#include "renderer/gpu/progressive_view.h"
#include "renderer/image/image_diff.h"
#include "renderer/volume/synthetic.h"

namespace tfs::test {
namespace {

class Views : public GlTest {
 protected:
  void SetUp() override {
    volume_ = makeSynthetic("synthetic:marschner-lobb:24");
    caster_->setVolume(volume_);
    uploaded_ = 0;  // the fixture's render() uploads its own again
    tf_ = marschnerLobbBand();
  }
  Volume volume_;
  TransferFunction tf_;
  RenderSettings settings_;
  Camera camera_;
};

TEST_F(Views, ProgressiveViewRefinesToTheDirectRender) {
  ProgressiveView view;
  constexpr int kW = 48;
  constexpr int kH = 40;
  // A budget so small that every band is the smallest, 8 rows (band edges are kept on multiples
  // of 8): a frame for each eighth row, each a part of the image.
  view.update(*caster_, tf_, settings_, camera_, kW, kH, false, 1e-6);
  EXPECT_FALSE(view.status().complete);
  EXPECT_EQ(view.status().rowsDone, 0) << "the first frame is the preview";
  int frames = 0;
  while (!view.status().complete && frames < 100) {
    view.update(*caster_, tf_, settings_, camera_, kW, kH, false, 1e-6);
    ++frames;
  }
  ASSERT_TRUE(view.status().complete);
  EXPECT_EQ(frames, kH / 8) << "refined in bands of 8 rows, not at once";
  const std::vector<float> progressive = view.readFull();
  caster_->setVolume(volume_);
  const Image direct = render(volume_, tf_, settings_, camera_, kW, kH);
  ASSERT_EQ(progressive.size(), direct.rgba.size());
  double maxDiff = 0.0;
  for (std::size_t i = 0; i < progressive.size(); ++i) {
    maxDiff = std::max(maxDiff, static_cast<double>(std::abs(progressive[i] - direct.rgba[i])));
  }
  EXPECT_LT(maxDiff, 1e-6) << "the bands together are the full image";
  // Interacting keeps it at the preview.
  view.invalidate();
  view.update(*caster_, tf_, settings_, camera_, kW, kH, true, 40.0);
  view.update(*caster_, tf_, settings_, camera_, kW, kH, true, 40.0);
  EXPECT_EQ(view.status().rowsDone, 0);
  EXPECT_FALSE(view.status().complete);
}

// The preview's ladder: the resolution falls to a quarter, then the step grows (only with opacity
// correction), and only then the resolution falls further.
TEST(PreviewLadder, QuarterResolutionBeforeTheStepAndTheStepBeforeCoarser) {
  int lastDivisor = 1;
  double lastFactor = 1.0;
  bool reachedQuarter = false;
  for (int i = 0; i < previewLevelCount(); ++i) {
    const PreviewLevel l = previewLevel(i, true);
    EXPECT_GE(l.divisor, lastDivisor);
    EXPECT_GE(l.stepFactor, lastFactor);
    if (l.stepFactor > 1.0) {
      EXPECT_GE(l.divisor, 4) << "the step grows only once the preview is at 1/4";
    }
    if (l.divisor > 4) {
      EXPECT_GE(l.stepFactor, 1.5) << "coarser than 1/4 only after the step has grown";
    }
    EXPECT_LE(l.stepFactor, 1.5) << "a larger step leaves holes in thin bone";
    reachedQuarter = reachedQuarter || l.divisor == 4;
    EXPECT_EQ(previewLevel(i, false).stepFactor, 1.0) << "without correction the step stays";
    EXPECT_EQ(previewLevel(i, false).divisor, l.divisor);
    lastDivisor = l.divisor;
    lastFactor = l.stepFactor;
  }
  EXPECT_TRUE(reachedQuarter);
}

// However slow the preview is against its own target, it stays at 1/4 of the resolution while each
// pass fits the frame budget.
TEST_F(Views, PreviewStaysAtAQuarterWhileItFitsTheBudget) {
  ProgressiveView view;
  view.setPreviewBudget(1e-6);  // every preview pass is "over"
  for (int i = 0; i < 3 * previewLevelCount(); ++i) {
    view.update(*caster_, tf_, settings_, camera_, 64, 48, true, 1e6);
    EXPECT_LE(view.status().previewDivisor, 4) << "pass " << i;
  }
  EXPECT_EQ(view.status().previewDivisor, 4);
  EXPECT_DOUBLE_EQ(view.status().previewStep, std::max(settings_.step, 1.0) * 1.5)
      << "the step grew instead";
  // One pass over the whole budget (a spike: another process, a shader built) keeps the quarter.
  view.update(*caster_, tf_, settings_, camera_, 64, 48, true, 1e-6);
  view.update(*caster_, tf_, settings_, camera_, 64, 48, true, 1e6);
  EXPECT_EQ(view.status().previewDivisor, 4) << "one slow pass";
  // A budget no pass fits: coarser than 1/4 after all.
  for (int i = 0; i < 3; ++i) {
    view.update(*caster_, tf_, settings_, camera_, 64, 48, true, 1e-6);
  }
  EXPECT_GT(view.status().previewDivisor, 4);
}

// With time to spare the whole refinement runs in one frame, as several bands (each sized to half
// the budget from its predicted cost), and the bands together are the direct render.
TEST_F(Views, RefinementFillsTheFrameBudgetWithBands) {
  ProgressiveView view;
  constexpr int kW = 48;
  constexpr int kH = 40;
  view.update(*caster_, tf_, settings_, camera_, kW, kH, false, 1e6);  // the preview
  ASSERT_FALSE(view.status().complete);
  view.update(*caster_, tf_, settings_, camera_, kW, kH, false, 1e6);
  ASSERT_TRUE(view.status().complete) << "one frame of a huge budget finishes the image";
  EXPECT_GE(view.status().bands, 1);
  EXPECT_LE(view.status().worstBandMs, view.status().lastPassMs);
  const std::vector<float> first = view.readFull();
  // Again, now with the row profile of the first refinement to size its bands.
  view.invalidate();
  for (int i = 0; i < 200 && !view.status().complete; ++i) {
    view.update(*caster_, tf_, settings_, camera_, kW, kH, false, 1e-6);
    // Band edges on multiples of 8 rows: a rasteriser's pixel blocks are not shaded twice.
    if (!view.status().complete) {
      EXPECT_EQ(view.status().rowsDone % 8, 0) << "after " << view.status().rowsDone << " rows";
    }
  }
  ASSERT_TRUE(view.status().complete);
  EXPECT_EQ(view.readFull(), first) << "banding does not change the image";
}

// Bug: the right half's preview size was read and dropped, and the two halves chose their preview
// resolutions independently: after the left view had adapted (compare off), turning compare on
// compared a 1/4-size left preview with a full-size right one over the shorter buffer.
TEST_F(Views, CompareHalvesShareThePreviewSize) {
  CompareView view;
  CompareChoice choice;
  choice.what = CompareWhat::OpacityCorrection;
  constexpr int kW = 64;
  constexpr int kH = 48;
  for (int i = 0; i < 4; ++i) {  // compare off, a tiny budget: the left preview gets coarser
    view.update(*caster_, tf_, settings_, camera_, choice, kW, kH, true, 1e-6);
  }
  ASSERT_GT(view.left().status().previewDivisor, 1);
  choice.enabled = true;
  view.update(*caster_, tf_, settings_, camera_, choice, kW, kH, true, 1e-6);
  int lw = 0;
  int lh = 0;
  int rw = 0;
  int rh = 0;
  view.left().readPreview(lw, lh);
  view.right().readPreview(rw, rh);
  EXPECT_EQ(lw, rw);
  EXPECT_EQ(lh, rh);
  ASSERT_TRUE(view.statsValid());
  EXPECT_TRUE(view.statsFromPreview());
  EXPECT_EQ(view.diffWidth(), lw);
  EXPECT_EQ(view.diffHeight(), lh);
  EXPECT_GT(view.stats().maxAbs, 0.0) << "correction on vs off differs at step 0.5";
}

// Bug: changing the heat map's full scale did not recompute the heat map.
TEST_F(Views, HeatScaleChangeRecomputesTheHeatMap) {
  CompareView view;
  CompareChoice choice;
  choice.enabled = true;
  choice.heatmap = true;
  choice.what = CompareWhat::OpacityCorrection;
  choice.heatScale = 1.0;
  for (int i = 0; i < 200 && !view.complete(); ++i) {
    view.update(*caster_, tf_, settings_, camera_, choice, 32, 32, false, 40.0);
  }
  ASSERT_TRUE(view.complete());
  ASSERT_TRUE(view.statsValid());
  EXPECT_FALSE(view.statsFromPreview());
  const std::vector<float> before = view.heat();
  ASSERT_EQ(before.size(), 32u * 32u * 4u);
  choice.heatScale = 1e-3;  // nothing else changes
  view.update(*caster_, tf_, settings_, camera_, choice, 32, 32, false, 40.0);
  const std::vector<float> after = view.heat();
  ASSERT_EQ(after.size(), before.size());
  double sumBefore = 0.0;
  double sumAfter = 0.0;
  for (std::size_t i = 0; i < before.size(); i += 4) {
    sumBefore += before[i];
    sumAfter += after[i];
  }
  EXPECT_GT(sumAfter, sumBefore * 2.0) << "a 1000x smaller full scale shows more heat";
}

TEST_F(Views, TableIsRebakedWhenTheTfVersionChanges) {
  settings_.emptySpaceSkipping = false;
  caster_->setVolume(volume_);
  const Image a = render(volume_, tf_, settings_, camera_, 24, 24);
  // Same object, edited in place: only its version stamp tells the caster.
  for (auto& o : tf_.opacity) {
    o.alpha = std::min(1.0, o.alpha * 3.0 + 0.05);
  }
  tf_.markChanged();
  const Image b = render(volume_, tf_, settings_, camera_, 24, 24);
  EXPECT_GT(maxAbsDiff(a, b), 0.05) << "the edit must reach the image";
}

TEST_F(Views, SizeMismatchesAreErrorsNotSilentTruncation) {
  const std::vector<float> a(4 * 4 * 4, 0.5f);
  const std::vector<float> b(4 * 3 * 4, 0.5f);
  EXPECT_THROW(diffImages(a, b, 1.0, nullptr), Error);
  gl::OffscreenTarget target(4, 4);
  EXPECT_THROW(target.upload(b), GlError);
  EXPECT_NO_THROW(target.upload(a));
}

}  // namespace
}  // namespace tfs::test
