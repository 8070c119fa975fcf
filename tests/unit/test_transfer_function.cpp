// TransferFunction: piecewise-linear sampling and baking against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/core/error.h"
#include "renderer/tf/transfer_function.h"

using namespace tfs;

namespace {
TransferFunction flat(glm::dvec3 rgb, double alpha) {
  TransferFunction tf;
  tf.color = {{0.0, rgb}};
  tf.opacity = {{0.0, alpha}};
  return tf;
}
}  // namespace

TEST(TransferFunction, PiecewiseLinearWithEndValuesHeld) {
  TransferFunction tf;
  tf.color = {{0.0, {0.0, 0.0, 0.0}}, {10.0, {1.0, 0.5, 0.0}}};
  tf.opacity = {{2.0, 0.0}, {4.0, 1.0}, {8.0, 0.2}};
  EXPECT_DOUBLE_EQ(tf.sampleOpacity(-5.0), 0.0);
  EXPECT_DOUBLE_EQ(tf.sampleOpacity(3.0), 0.5);
  EXPECT_DOUBLE_EQ(tf.sampleOpacity(4.0), 1.0);
  EXPECT_DOUBLE_EQ(tf.sampleOpacity(6.0), 0.6);
  EXPECT_DOUBLE_EQ(tf.sampleOpacity(100.0), 0.2);
  EXPECT_DOUBLE_EQ(tf.sampleColor(5.0).r, 0.5);
  EXPECT_DOUBLE_EQ(tf.sampleColor(5.0).g, 0.25);
  EXPECT_DOUBLE_EQ(tf.sampleColor(20.0).g, 0.5);
}

TEST(TransferFunction, GaussianBumpAddsAndClamps) {
  TransferFunction tf = flat({1, 1, 1}, 0.1);
  tf.gaussians = {{5.0, 1.0, 0.5}};
  EXPECT_NEAR(tf.sampleOpacity(5.0), 0.6, 1e-12);
  EXPECT_NEAR(tf.sampleOpacity(6.0), 0.1 + 0.5 * std::exp(-0.5), 1e-12);
  tf.gaussians = {{5.0, 1.0, 1.0}};
  EXPECT_DOUBLE_EQ(tf.sampleOpacity(5.0), 1.0);
}

TEST(TransferFunction, BakeWithCorrectionAndAssociation) {
  const TransferFunction tf = flat({0.2, 0.4, 0.6}, 0.5);
  // Step 0.5 voxels, reference 1: Ã = 1 − 0.5^0.5 = 0.2928932188134524.
  const double corrected = 0.2928932188134524;
  struct Case {
    bool correction, associated;
    double alpha, rScale;
  };
  const Case cases[] = {{true, true, corrected, corrected},
                        {true, false, corrected, 1.0},
                        {false, true, 0.5, 0.5},
                        {false, false, 0.5, 1.0}};
  for (const auto& c : cases) {
    const BakedTable t = tf.bake(1024, 0.0, 1.0, {0.5, 1.0, c.correction, c.associated}, 0.0, 1.0);
    ASSERT_EQ(t.size, 1024);
    ASSERT_EQ(t.rgba.size(), 4096u);
    for (int i : {0, 511, 1023}) {
      const float* e = &t.rgba[static_cast<std::size_t>(i) * 4];
      EXPECT_NEAR(e[3], c.alpha, 1e-7) << c.correction << c.associated;
      EXPECT_NEAR(e[0], 0.2 * c.rScale, 1e-7);
      EXPECT_NEAR(e[1], 0.4 * c.rScale, 1e-7);
      EXPECT_NEAR(e[2], 0.6 * c.rScale, 1e-7);
    }
  }
}

TEST(TransferFunction, BakeCorrectionExponentFollowsStepOverReference) {
  const TransferFunction tf = flat({1, 1, 1}, 0.3);
  // Step 2, reference 0.5: Ã = 1 − 0.7^4 = 0.7599.
  const BakedTable t = tf.bake(1024, 0.0, 1.0, {2.0, 0.5, true, true}, 0.0, 1.0);
  EXPECT_NEAR(t.rgba[3], 0.7599, 1e-7);
  // Fully opaque stays opaque, fully transparent stays transparent.
  EXPECT_EQ(flat({1, 1, 1}, 1.0).bake(1024, 0, 1, {0.3, 1.0, true, true}, 0, 1).rgba[3], 1.0f);
  EXPECT_EQ(flat({1, 1, 1}, 0.0).bake(1024, 0, 1, {0.3, 1.0, true, true}, 0, 1).rgba[3], 0.0f);
}

TEST(TransferFunction, BakeSamplesEntryValuesOverTheDomain) {
  TransferFunction tf;
  tf.color = {{0.0, {0, 0, 0}}, {100.0, {1, 1, 1}}};
  tf.opacity = {{0.0, 0.0}, {100.0, 1.0}};
  // Entry i holds v = lo + i (hi − lo) / (n − 1): over [0, 100] with 1025 entries, i = 256 is v
  // = 25.
  const BakedTable t = tf.bake(1025, 0.0, 100.0, {1.0, 1.0, false, false}, 0.0, 100.0);
  EXPECT_NEAR(t.rgba[256 * 4 + 3], 0.25, 1e-7);
  EXPECT_NEAR(t.rgba[256 * 4 + 0], 0.25, 1e-7);
  EXPECT_NEAR(t.rgba[1024 * 4 + 3], 1.0, 1e-7);
}

TEST(TransferFunction, NormalizedSpaceMapsOverTheVolumeRange) {
  TransferFunction tf;
  tf.space = TfSpace::Normalized;
  tf.color = {{0.0, {0, 0, 0}}, {1.0, {1, 1, 1}}};
  tf.opacity = {{0.0, 0.0}, {1.0, 1.0}};
  EXPECT_DOUBLE_EQ(tf.toTfX(-500.0, -1000.0, 1000.0), 0.25);
  const BakedTable t = tf.bake(1025, -1000.0, 1000.0, {1.0, 1.0, false, false}, -1000.0, 1000.0);
  EXPECT_NEAR(t.rgba[256 * 4 + 3], 0.25, 1e-7);
}

TEST(TransferFunction, ValidateNamesTheOffendingPoint) {
  TransferFunction tf = flat({1, 1, 1}, 0.5);
  tf.opacity = {{0.0, 0.1}, {1.0, 0.2}, {1.0, 0.3}};
  try {
    tf.validate("t.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("opacity[2].x"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("duplicate"), std::string::npos) << e.what();
  }
}

TEST(TransferFunction, VersionChangesOnEditAndIsUniqueAcrossObjects) {
  TransferFunction a;
  TransferFunction b;
  EXPECT_NE(a.version(), b.version());
  const auto v = a.version();
  a.markChanged();
  EXPECT_NE(a.version(), v);
  TransferFunction c = a;
  EXPECT_EQ(c.version(), a.version());
  EXPECT_TRUE(c.sameContent(a));
}

TEST(TransferFunctionAdjust, ScaleOpacityScalesEveryOpacityAndClamps) {
  TransferFunction tf;
  tf.color = {{100.0, {0, 0, 0}}, {300.0, {1, 1, 1}}};
  tf.opacity = {{100.0, 0.0}, {150.0, 0.5}, {300.0, 0.2}};
  tf.gaussians = {{200.0, 10.0, 0.3}};
  const TransferFunction s = scaleOpacity(tf, 3.0);
  EXPECT_DOUBLE_EQ(s.opacity[1].alpha, 1.0) << "clamped";
  EXPECT_NEAR(s.opacity[2].alpha, 0.6, 1e-12);
  EXPECT_NEAR(s.gaussians[0].height, 0.9, 1e-12);
  EXPECT_DOUBLE_EQ(s.opacity[1].x, 150.0);
}

TEST(TransferFunctionAdjust, RescaleToDataFitsThePointsOntoTheRange) {
  TransferFunction tf;
  tf.color = {{6254.0, {0, 0, 0}}, {19617.0, {1, 1, 1}}};
  tf.opacity = {{6254.0, 0.0}, {12935.5, 0.5}, {19617.0, 0.0}};
  rescaleToData(tf, -1024.0, 2986.0);
  EXPECT_DOUBLE_EQ(tf.opacity.front().x, -1024.0);
  EXPECT_DOUBLE_EQ(tf.opacity.back().x, 2986.0);
  EXPECT_NEAR(tf.opacity[1].x, 981.0, 1e-9);
  EXPECT_TRUE(coverage(tf, -1024.0, 2986.0).reachesData);
}
