// GPU renders against closed forms of the emission-absorption model (docs/contract.md §1), float
// output.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>

#include "gl_test_support.h"
#include "renderer/core/error.h"
#include "renderer/formats/volume/readers.h"
#include "renderer/volume/synthetic.h"

using namespace tfs;
using namespace tfs::test;

namespace {

class ClosedForms : public GlTest {
 protected:
  // A homogeneous box 8 x 8 x 40 voxels; seen along z, every central ray crosses L = 40 voxels.
  static constexpr double kL = 40.0;
  static constexpr double kAlpha = 0.05;
  const glm::dvec3 kColor{0.9, 0.6, 0.3};

  static const Volume& box() {
    static const Volume v = makeSynthetic("synthetic:constant:8,8,40:1");
    return v;
  }
  TransferFunction flatTf() const {
    TransferFunction tf;
    tf.color = {{0.0, kColor}};
    tf.opacity = {{0.0, kAlpha}};
    return tf;
  }
  glm::dvec4 centre(const RenderSettings& s) {
    const Image img = render(box(), flatTf(), s, axisCamera(), 16, 16);
    return {img.at(8, 8, 0), img.at(8, 8, 1), img.at(8, 8, 2), img.at(8, 8, 3)};
  }
  /// The central ray through the box cropped to `crop` (cut out when `inverse`) crosses
  /// `length` voxels: in both orders and at steps 0.3 … 3 its pixel is the slab's closed form.
  void expectSlabInEveryOrderAndStep(const std::array<double, 6>& crop, bool inverse, double length,
                                     const std::string& what) {
    const double expected = 1.0 - std::pow(1.0 - kAlpha, length);
    for (Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
      for (double step : {0.3, 0.7, 1.0, 1.5, 1.7, 3.0}) {
        RenderSettings s;
        s.step = step;
        s.compositing = order;
        s.earlyTermination = false;
        s.crop = crop;
        s.cropInverse = inverse;
        expectColour(centre(s), expected, expected,
                     what + ", " +
                         (order == Compositing::FrontToBack ? "front-to-back" : "back-to-front") +
                         ", step " + std::to_string(step));
      }
    }
  }
  void expectColour(const glm::dvec4& got, double opacityFactor, double alpha,
                    const std::string& what) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(got[c], kColor[c] * opacityFactor, 1e-4) << what << " channel " << c;
    }
    EXPECT_NEAR(got.a, alpha, 1e-4) << what << " alpha";
  }
};

const char* name(Compositing c) {
  return c == Compositing::FrontToBack ? "front-to-back" : "back-to-front";
}

}  // namespace

TEST_F(ClosedForms, HomogeneousBoxWithOpacityCorrectionIsExactAtAnyStep) {
  const double expected = 1.0 - std::pow(1.0 - kAlpha, kL / 1.0);
  for (Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
    for (double step : {0.3, 0.5, 1.0, 1.5, 2.0}) {
      RenderSettings s;
      s.step = step;
      s.compositing = order;
      s.earlyTermination = false;
      expectColour(centre(s), expected, expected,
                   std::string(name(order)) + " step " + std::to_string(step));
    }
  }
}

TEST_F(ClosedForms, CropPlanesCutTheSlabExactlyAtAnyStep) {
  // Crop z to [10, 26] of the 40 voxels: every central ray now crosses L = 16 voxels, entering
  // and leaving at crop planes, and the exact last segment makes it exact at any step.
  expectSlabInEveryOrderAndStep({0, 8, 0, 8, 10, 26}, false, 16.0, "cropped");
  // Crop planes outside the box change nothing; a crop that keeps nothing leaves the background.
  RenderSettings s;
  s.earlyTermination = false;
  s.crop = std::array<double, 6>{0, 100, 0, 100, 0, 100};
  const double whole = 1.0 - std::pow(1.0 - kAlpha, kL);
  expectColour(centre(s), whole, whole, "crop beyond the box");
  s.crop = std::array<double, 6>{0, 8, 0, 8, 40, 41};
  expectColour(centre(s), 0.0, 0.0, "crop past the far face");
}

TEST_F(ClosedForms, AnInverseCropCutsTheCropBoxOutExactlyAtAnyStep) {
  // Cut z 10..26 out of the 40 voxels: every central ray crosses 10 + 14 = 24 voxels, in two
  // spans that end and start at the crop box's faces, each with its exact last segment.
  expectSlabInEveryOrderAndStep({0, 8, 0, 8, 10, 26}, true, 24.0, "cut out");
  const double whole = 1.0 - std::pow(1.0 - kAlpha, kL);
  RenderSettings s;
  s.earlyTermination = false;
  s.cropInverse = true;
  expectColour(centre(s), whole, whole, "no crop box: nothing is cut");
  // The central ray (x = 4) misses a crop box of x 0..2: its whole length stays.
  s.crop = std::array<double, 6>{0, 2, 0, 8, 10, 26};
  expectColour(centre(s), whole, whole, "a crop box beside the ray");
  // Cut at the near and the far end: one span of 30 voxels.
  s.crop = std::array<double, 6>{0, 8, 0, 8, 0, 10};
  const double thirty = 1.0 - std::pow(1.0 - kAlpha, 30.0);
  expectColour(centre(s), thirty, thirty, "cut at one end");
  s.crop = std::array<double, 6>{0, 8, 0, 8, 30, 40};
  expectColour(centre(s), thirty, thirty, "cut at the other end");
  s.crop = std::array<double, 6>{0, 8, 0, 8, 0, 40};
  expectColour(centre(s), 0.0, 0.0, "everything cut");
}

TEST_F(ClosedForms, RaysOfMoreThanSixtyFiveThousandSamplesAreNotCutShort) {
  // llvmpipe stops a loop after 65535 iterations: at step 0.0005 the 40 voxels take 80000
  // samples, so the ray caster marches in nested loops of at most 32768.
  const double expected = 1.0 - std::pow(1.0 - kAlpha, kL);
  for (Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
    RenderSettings s;
    s.step = 0.0005;
    s.compositing = order;
    s.earlyTermination = false;
    EXPECT_NEAR(centre(s).a, expected, 1e-3) << name(order);
  }
  // Below the smallest step the loops allow, the render is refused, not cut short.
  RenderSettings tiny;
  tiny.step = 1e-5;
  EXPECT_THROW(centre(tiny), InputError);
}

TEST_F(ClosedForms, NaNAndInfiniteVoxelsAreTransparentAndPoisonNothing) {
  Volume v = makeSynthetic("synthetic:constant:8,8,40:1");
  auto setVoxel = [&](int x, int y, int z, float value) {
    const std::size_t i = (static_cast<std::size_t>(z) * 8 + y) * 8 + x;
    std::memcpy(v.data.data() + i * sizeof(float), &value, sizeof(float));
  };
  setVoxel(4, 4, 20, std::numeric_limits<float>::quiet_NaN());
  setVoxel(3, 4, 10, std::numeric_limits<float>::infinity());
  setVoxel(4, 3, 30, -std::numeric_limits<float>::infinity());
  v.updateRange();
  EXPECT_DOUBLE_EQ(v.range[0], 1.0) << "the range ignores them";
  EXPECT_DOUBLE_EQ(v.range[1], 1.0);
  const double clean = 1.0 - std::pow(1.0 - kAlpha, kL);
  for (bool shading : {false, true}) {
    for (RenderMode mode : {RenderMode::Composite, RenderMode::MaximumIntensity}) {
      RenderSettings s;
      s.earlyTermination = false;
      s.shading.enabled = shading;
      s.mode = mode;
      const Image img = render(v, flatTf(), s, axisCamera(), 16, 16);
      for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 16; ++x) {
          for (int c = 0; c < 4; ++c) {
            ASSERT_TRUE(std::isfinite(img.at(x, y, c))) << x << "," << y << " channel " << c;
          }
        }
      }
      if (mode == RenderMode::Composite) {
        // The centre ray (between voxels 3 and 4) meets all three: the samples of their cells,
        // two voxels each along z, are left out, so it is a little more transparent than the
        // clean box, never NaN nor the TF's top entry.
        const double a = img.at(8, 8, 3);
        EXPECT_LT(a, clean);
        EXPECT_GT(a, 1.0 - std::pow(1.0 - kAlpha, kL - 6.5)) << (shading ? "shaded" : "");
      }
    }
  }
}

TEST_F(ClosedForms, HomogeneousBoxWithReferenceStepOverride) {
  // α is the opacity of a sample 0.5 voxel long: the box is 80 reference steps deep.
  const double expected = 1.0 - std::pow(1.0 - kAlpha, kL / 0.5);
  RenderSettings s;
  s.step = 0.7;
  s.referenceStep = 0.5;
  s.earlyTermination = false;
  expectColour(centre(s), expected, expected, "reference step 0.5");
}

TEST_F(ClosedForms, WithoutCorrectionTheImageDependsOnTheStep) {
  for (Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
    for (double step : {0.25, 0.5, 1.0, 2.0, 4.0}) {
      RenderSettings s;
      s.step = step;
      s.compositing = order;
      s.opacityCorrection = false;
      s.earlyTermination = false;
      const double expected = 1.0 - std::pow(1.0 - kAlpha, kL / step);
      expectColour(centre(s), expected, expected,
                   std::string(name(order)) + " step " + std::to_string(step));
    }
  }
}

TEST_F(ClosedForms, NonAssociatedColoursFollowTheGeometricSeries) {
  for (double step : {0.5, 1.0, 2.0}) {
    RenderSettings s;
    s.step = step;
    s.associated = false;
    s.earlyTermination = false;
    const double a = 1.0 - std::pow(1.0 - kAlpha, step);  // Ã after correction
    const double n = kL / step;
    const double factor = (1.0 - std::pow(1.0 - a, n)) / a;
    const glm::dvec4 got = centre(s);
    for (int c = 0; c < 3; ++c) {
      // Relative tolerance: the factor is large (up to ~17), the absolute 1e-4 scales with it.
      EXPECT_NEAR(got[c], kColor[c] * factor, 1e-4 * std::max(1.0, factor)) << "step " << step;
    }
    EXPECT_NEAR(got.a, 1.0 - std::pow(1.0 - a, n), 1e-4);
  }
}

TEST_F(ClosedForms, BackgroundShowsThroughTheRemainingTransmittance) {
  RenderSettings s;
  s.background = {0.2, 0.4, 0.8};
  s.earlyTermination = false;
  const double a = 1.0 - std::pow(1.0 - kAlpha, kL);
  const glm::dvec4 got = centre(s);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(got[c], kColor[c] * a + (1.0 - a) * s.background[c], 1e-4);
  }
  // A ray that misses the box shows the background with alpha 0.
  const Image img = render(box(), flatTf(), s, axisCamera(), 16, 16);
  EXPECT_NEAR(img.at(0, 0, 2), 0.8, 1e-6);
  EXPECT_EQ(img.at(0, 0, 3), 0.0f);
}

namespace {
class Marschner : public GlTest {
 protected:
  static const Volume& ml() {
    static const Volume v = makeSynthetic("synthetic:marschner-lobb:32");
    return v;
  }
  static TransferFunction opaqueRamp() {
    TransferFunction tf;
    tf.color = {{60.0, {0.1, 0.3, 1.0}}, {200.0, {1.0, 0.9, 0.2}}};
    tf.opacity = {{60.0, 0.0}, {200.0, 0.6}};
    return tf;
  }
  static Camera view() { return Camera{}; }
};
}  // namespace

TEST_F(Marschner, FrontToBackEqualsBackToFront) {
  for (bool associated : {true, false}) {
    for (double step : {0.5, 0.77}) {
      RenderSettings s;
      s.step = step;
      s.associated = associated;
      s.earlyTermination = false;
      s.emptySpaceSkipping = false;  // so that both orders take the same samples
      const Image ftb = render(ml(), marschnerLobbBand(), s, view(), 64, 64);
      s.compositing = Compositing::BackToFront;
      const Image btf = render(ml(), marschnerLobbBand(), s, view(), 64, 64);
      const double d = maxAbsDiff(ftb, btf);
      EXPECT_LE(d, 1e-4) << "associated " << associated << " step " << step;
      EXPECT_EQ(ftb.stats.samples, btf.stats.samples);
    }
  }
}

TEST_F(Marschner, EarlyTerminationStaysWithinItsBoundAndSavesSamples) {
  RenderSettings s;
  s.earlyTermination = false;
  s.emptySpaceSkipping = false;  // count the samples termination saves, not those skipping saves
  const Image full = render(ml(), opaqueRamp(), s, view(), 64, 64);
  for (double t : {0.8, 0.9, 0.99}) {
    s.earlyTermination = true;
    s.ertThreshold = t;
    const Image ert = render(ml(), opaqueRamp(), s, view(), 64, 64);
    const double d = maxAbsDiff(full, ert);
    std::cout << "threshold " << t << ": max difference " << d << " (bound " << 1.0 - t
              << "), samples " << ert.stats.samples << " of " << full.stats.samples << "\n";
    EXPECT_LE(d, 1.0 - t + 1e-5) << "threshold " << t;
    EXPECT_GT(d, 0.0) << "threshold " << t << " changed nothing: did it terminate?";
    EXPECT_LT(ert.stats.samples, full.stats.samples) << "threshold " << t;
    EXPECT_GT(ert.stats.raysTerminated, 0u) << "threshold " << t;
    EXPECT_LE(ert.stats.raysTerminated, ert.stats.rays);
  }
  EXPECT_EQ(full.stats.raysTerminated, 0u);
  // Threshold 1 never terminates.
  s.ertThreshold = 1.0;
  const Image never = render(ml(), opaqueRamp(), s, view(), 64, 64);
  EXPECT_EQ(never.stats.samples, full.stats.samples);
  EXPECT_EQ(never.stats.raysTerminated, 0u);
  // Back-to-front ignores the switch.
  s.ertThreshold = 0.5;
  s.compositing = Compositing::BackToFront;
  const Image btf = render(ml(), opaqueRamp(), s, view(), 64, 64);
  EXPECT_EQ(btf.stats.samples, full.stats.samples);
  EXPECT_LE(maxAbsDiff(full, btf), 1e-4);
}

TEST_F(Marschner, OpacityCorrectionMakesTheImageIndependentOfTheStep) {
  RenderSettings s;
  s.earlyTermination = false;
  double rmseOn = 0.0;
  double rmseOff = 0.0;
  for (bool correction : {true, false}) {
    s.opacityCorrection = correction;
    s.step = 0.25;
    const Image fine = render(ml(), opaqueRamp(), s, view(), 48, 48);
    s.step = 1.0;
    const Image coarse = render(ml(), opaqueRamp(), s, view(), 48, 48);
    (correction ? rmseOn : rmseOff) = rmse(fine, coarse);
  }
  std::cout << "RMSE step 0.25 vs 1.0: correction on " << rmseOn << ", off " << rmseOff << "\n";
  RecordProperty("rmse_correction_on", std::to_string(rmseOn));
  RecordProperty("rmse_correction_off", std::to_string(rmseOff));
  EXPECT_LT(rmseOn, 0.01);
  EXPECT_LT(rmseOn * 10.0, rmseOff);
}

TEST_F(Marschner, SkippingFollowsTfEditsThatKeepOrChangeTheVisibleEntries) {
  // The caster keeps its leaps while an edit leaves the same table entries visible (a colour
  // edit) and rebuilds them when it does not. Stale leaps would jump over samples an opacity edit
  // made visible: each image must equal the one without skipping, rendered after the same edit.
  TransferFunction tf = TransferFunction::defaultRamp(0.0, 255.0);
  tf.color = {{0.0, {1.0, 0.5, 0.2}}, {255.0, {1.0, 0.5, 0.2}}};
  tf.opacity = {{0.0, 0.0}, {150.0, 0.0}, {160.0, 0.8}, {170.0, 0.0}, {255.0, 0.0}};
  tf.markChanged();
  RenderSettings on;
  RenderSettings off = on;
  off.emptySpaceSkipping = false;
  const auto check = [&](const char* what) {
    Image a = render(ml(), tf, on, view(), 48, 48);
    const Image b = render(ml(), tf, off, view(), 48, 48);
    EXPECT_EQ(maxAbsDiff(a, b), 0.0) << what;
    EXPECT_GT(a.stats.samplesSkipped, 0u) << what;
    return a;
  };
  const Image first = check("the narrow band");
  tf.color = {{0.0, {0.1, 0.3, 1.0}}, {255.0, {0.1, 0.3, 1.0}}};
  tf.markChanged();
  const Image recoloured = check("after a colour edit");
  EXPECT_GT(maxAbsDiff(first, recoloured), 0.1) << "the colour edit shows";
  EXPECT_EQ(first.stats.samplesSkipped, recoloured.stats.samplesSkipped);
  tf.opacity = {{0.0, 0.0}, {130.0, 0.0}, {160.0, 0.8}, {190.0, 0.0}, {255.0, 0.0}};
  tf.markChanged();
  const Image widened = check("after widening the band");
  EXPECT_LT(widened.stats.samplesSkipped, first.stats.samplesSkipped) << "fewer blocks empty";
}

TEST_F(Marschner, EmptySpaceSkippingGivesTheSameImageWithFewerSamples) {
  // The band TF leaves most of the volume transparent: skipping must not change a single pixel.
  struct Case {
    const char* what;
    RenderSettings s;
    Camera c;
  };
  std::vector<Case> cases;
  RenderSettings base;
  cases.push_back({"default", base, Camera{}});
  RenderSettings s = base;
  s.jitter = true;
  s.step = 0.8;
  cases.push_back({"jitter, step 0.8", s, Camera{}});
  s = base;
  s.shading.enabled = true;
  s.exactFiltering = false;
  cases.push_back({"shading, texture filtering", s, Camera{}});
  s = base;
  s.earlyTermination = false;
  s.opacityCorrection = false;
  Camera top;
  top.projection = Projection::Orthographic;
  top.elevation = 90;
  cases.push_back({"orthographic top, no correction", s, top});
  // Pre-integrated classification skips whole segments inside an empty block.
  s = base;
  s.classification = Classification::PreIntegrated;
  cases.push_back({"pre-integrated", s, Camera{}});
  s.step = 2.0;
  cases.push_back({"pre-integrated, step 2", s, Camera{}});
  s.step = 1.3;
  s.shading.enabled = true;
  cases.push_back({"pre-integrated, shading, step 1.3", s, Camera{}});
  s.earlyTermination = false;
  s.opacityCorrection = false;
  cases.push_back({"pre-integrated, orthographic top, no correction", s, top});
  for (const auto& c : cases) {
    RenderSettings on = c.s;
    RenderSettings off = c.s;
    off.emptySpaceSkipping = false;
    const Image a = render(ml(), marschnerLobbBand(), on, c.c, 64, 64);
    const Image b = render(ml(), marschnerLobbBand(), off, c.c, 64, 64);
    std::cout << c.what << ": samples " << a.stats.samples << " with skipping, " << b.stats.samples
              << " without; max difference " << maxAbsDiff(a, b) << "\n";
    EXPECT_EQ(maxAbsDiff(a, b), 0.0) << c.what << ": skipped samples composite as the identity";
    EXPECT_LT(a.stats.samples, b.stats.samples) << c.what;
    // Every sample is either taken or leapt over: the counts add up to those without skipping.
    EXPECT_GT(a.stats.samplesSkipped, 0u) << c.what;
    EXPECT_EQ(b.stats.samplesSkipped, 0u) << c.what;
    EXPECT_NEAR(static_cast<double>(a.stats.samples + a.stats.samplesSkipped),
                static_cast<double>(b.stats.samples), 1e-3 * static_cast<double>(b.stats.samples))
        << c.what;
  }
}
