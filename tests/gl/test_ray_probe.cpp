// The ray probe (renderer/render/ray_probe.h) against the GPU's pixels and docs/contract.md §1: its
// final colour and opacity are the rendered pixel's, and its samples lie where the model says.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <utility>
#include <vector>

#include "gl_test_support.h"
#include "renderer/render/ray_probe.h"
#include "renderer/render/shader_variant.h"
#include "renderer/volume/synthetic.h"

using namespace tfs;
using namespace tfs::test;

namespace {

class RayProbe : public GlTest {
 protected:
  /// The largest |probe - GPU| over every third pixel of a w x h render, with the probe's blocks
  /// those the caster skips with.
  static double worstDifference(const Volume& v, const TransferFunction& tf,
                                const RenderSettings& s, const Camera& cam, int w, int h,
                                int* terminated = nullptr) {
    const Image gpu = render(v, tf, s, cam, w, h);
    double worst = 0.0;
    for (int j = 1; j < h; j += 3) {
      for (int i = 1; i < w; i += 3) {
        ProbeRequest req{w, h, i, j};
        req.integralStep = 0.0;
        const ProbeResult p = probeRay(v, tf, s, cam, req, caster_->blocks());
        if (terminated != nullptr && p.terminatedAt >= 0) {
          ++*terminated;
        }
        for (int c = 0; c < 4; ++c) {
          worst = std::max(worst, std::abs(p.pixel[c] - gpu.at(i, j, c)));
        }
      }
    }
    return worst;
  }
};

TransferFunction sphereTf() {
  TransferFunction tf;
  tf.color = {{-0.5, {1.0, 0.9, 0.8}}, {0.0, {0.9, 0.3, 0.1}}, {0.6, {0.1, 0.2, 0.9}}};
  tf.opacity = {{-0.5, 0.6}, {0.0, 0.25}, {0.3, 0.0}};
  return tf;
}

/// The volumes, TFs and oblique camera the probe's pixels are checked against the GPU's with.
struct ProbeScenes {
  Volume ml = makeSynthetic("synthetic:marschner-lobb:24");
  Volume sphere = makeSynthetic("synthetic:sphere:20");
  Camera cam = [] {
    Camera c;
    c.azimuth = 35;
    c.elevation = -20;
    c.zoom = 1.2;
    return c;
  }();
  /// Each volume with its TF.
  std::vector<std::pair<const Volume*, TransferFunction>> cases() const {
    return {{&ml, marschnerLobbBand()}, {&sphere, sphereTf()}};
  }
};

/// The centre ray of a 10-voxel box of κ such that one voxel has opacity 0.05, seen straight
/// down z (orthographic, 16², pixel 8, 8), probed with `s`.
ProbeResult probeTenVoxelBox(const RenderSettings& s) {
  static const Volume v = makeSynthetic("synthetic:constant:10,10,10:1");
  TransferFunction tf;
  tf.color = {{0.0, {0.2, 0.6, 1.0}}};
  tf.opacity = {{0.0, 0.05}};
  return probeRay(v, tf, s, axisCamera(), ProbeRequest{16, 16, 8, 8}, BlockRanges{});
}

}  // namespace

TEST_F(RayProbe, FinalPixelIsTheRenderedPixelInEveryOrderAndSwitch) {
  const ProbeScenes scenes;
  const Camera& cam = scenes.cam;
  for (const auto& [v, tf] : scenes.cases()) {
    int terminated = 0;
    for (Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
      for (bool ert : {false, true}) {
        for (bool associated : {true, false}) {
          RenderSettings s;
          s.compositing = order;
          s.earlyTermination = ert;
          s.ertThreshold = 0.6;  // low enough that rays do stop
          s.associated = associated;
          s.step = 0.7;
          const double d = worstDifference(*v, tf, s, cam, 40, 40, &terminated);
          std::cout << v->source << " " << nameOf(kCompositingNames, order) << " ert " << ert
                    << " associated " << associated << ": max |probe - GPU| = " << d << "\n";
          EXPECT_LE(d, 1e-4);
        }
      }
    }
    EXPECT_GT(terminated, 0) << "no ray terminated early: the ERT cases tested nothing";
  }
}

TEST_F(RayProbe, MatchesTheGpuWithShadingJitterCropAndMip) {
  const Volume v = makeSynthetic("synthetic:marschner-lobb:24");
  const TransferFunction tf = marschnerLobbBand();
  RenderSettings shaded;
  shaded.shading.enabled = true;
  RenderSettings jitter;
  jitter.jitter = true;
  RenderSettings crop;
  crop.crop = std::array<double, 6>{3, 20, 0, 24, 2.5, 21};
  RenderSettings mip;
  mip.mode = RenderMode::MaximumIntensity;
  // The crop box cut out: two spans per ray, shaded, in both orders, with early termination and
  // empty-space skipping (a low threshold, so that some rays stop in their first span).
  RenderSettings cut = crop;
  cut.cropInverse = true;
  cut.shading.enabled = true;
  cut.ertThreshold = 0.5;
  RenderSettings cutBack = cut;
  cutBack.compositing = Compositing::BackToFront;
  RenderSettings cutMip = cut;
  cutMip.mode = RenderMode::MaximumIntensity;
  RenderSettings cutPre = cut;
  cutPre.classification = Classification::PreIntegrated;
  for (const RenderSettings* s :
       {&shaded, &jitter, &crop, &mip, &cut, &cutBack, &cutMip, &cutPre}) {
    const double d = worstDifference(v, tf, *s, Camera{}, 36, 30);
    EXPECT_LE(d, 1e-4) << describeShaderKey(shaderKey(shaderInputsFor(*s)));
  }
}

TEST_F(RayProbe, AnInverseCropLeavesTwoSpansEachEndingAtTheCropBoxFaces) {
  // A 10-voxel box seen straight down z with z 3..7 cut out: spans of 3 and 3 voxels.
  RenderSettings s;
  s.step = 0.7;
  s.earlyTermination = false;
  s.crop = std::array<double, 6>{0, 10, 0, 10, 3, 7};
  s.cropInverse = true;
  const ProbeResult p = probeTenVoxelBox(s);
  ASSERT_TRUE(p.hit);
  EXPECT_NEAR(p.lengthVoxels, 6.0, 1e-9);
  // 3 / 0.7 = 4.29: five segments a span, the fifth partial, the second span's from 7 voxels.
  ASSERT_EQ(p.samples.size(), 10u);
  double total = 0.0;
  for (const ProbeSample& smp : p.samples) {
    total += smp.length;
  }
  EXPECT_NEAR(total, 6.0, 1e-9);
  EXPECT_TRUE(p.samples[4].spanEnd && p.samples[9].spanEnd && !p.samples[5].spanEnd);
  EXPECT_NEAR(p.samples[5].t, 7.0 + 0.35, 1e-9) << "t counts from the entry, across the cut";
  const double alpha = 1.0 - std::pow(1.0 - 0.05, 6.0);
  EXPECT_NEAR(p.pixel.a, alpha, 1e-5);
  EXPECT_NEAR(p.integral.a, alpha, 1e-9);
}

TEST_F(RayProbe, SamplesFollowTheMidpointRuleWithAPartialLastSegment) {
  // A 10-voxel box seen straight down z: every ray is 10 voxels long.
  RenderSettings s;
  s.step = 0.3;
  s.earlyTermination = false;
  const ProbeResult p = probeTenVoxelBox(s);
  ASSERT_TRUE(p.hit);
  EXPECT_NEAR(p.lengthVoxels, 10.0, 1e-9);
  // 10 / 0.3 = 33.33: 33 full segments and one of a third.
  ASSERT_EQ(p.samples.size(), 34u);
  double total = 0.0;
  for (std::size_t k = 0; k < 33; ++k) {
    EXPECT_NEAR(p.samples[k].t, (static_cast<double>(k) + 0.5) * 0.3, 1e-9);
    EXPECT_NEAR(p.samples[k].length, 0.3, 1e-12);
    total += p.samples[k].length;
  }
  const double f = 10.0 / 0.3 - 33.0;
  EXPECT_NEAR(p.samples[33].length, f * 0.3, 1e-9);
  EXPECT_NEAR(p.samples[33].t, 33 * 0.3 + 0.5 * f * 0.3, 1e-9);
  total += p.samples[33].length;
  EXPECT_NEAR(total, 10.0, 1e-9);
  // Exact at any step: the homogeneous slab's closed form C = Ĉ (1 - e^{-κL}), and the fine
  // integral agrees.
  const double alpha = 1.0 - std::pow(1.0 - 0.05, 10.0);
  EXPECT_NEAR(p.pixel.a, alpha, 1e-5);
  EXPECT_NEAR(p.pixel.b, 1.0 * alpha, 1e-5);
  EXPECT_NEAR(p.integral.a, alpha, 1e-9);
  // Each sample adds (1 - A') C_i, and the contributions sum to the pixel.
  glm::dvec3 sum(0.0);
  for (const ProbeSample& smp : p.samples) {
    sum += smp.contribution;
  }
  EXPECT_NEAR(sum.g, p.pixel.g, 1e-12);
  // A step of 0.5 divides the ray: 20 full segments.
  s.step = 0.5;
  const ProbeResult q = probeTenVoxelBox(s);
  ASSERT_EQ(q.samples.size(), 20u);
  EXPECT_NEAR(q.samples.back().length, 0.5, 1e-9);
  EXPECT_NEAR(q.samples.back().t, 9.75, 1e-9);
}

TEST_F(RayProbe, EarlyTerminationStopsWhereTheThresholdIsReached) {
  const Volume v = makeSynthetic("synthetic:constant:10,10,40:1");
  TransferFunction tf;
  tf.color = {{0.0, {1.0, 1.0, 1.0}}};
  tf.opacity = {{0.0, 0.3}};
  RenderSettings s;
  s.ertThreshold = 0.95;
  ProbeRequest req{16, 16, 8, 8};
  const ProbeResult p = probeRay(v, tf, s, axisCamera(), req, BlockRanges{});
  ASSERT_GE(p.terminatedAt, 1);
  const auto at = static_cast<std::size_t>(p.terminatedAt);
  EXPECT_GE(p.samples[at].accumulated.a, 0.95);
  EXPECT_LT(p.samples[at - 1].accumulated.a, 0.95);
  EXPECT_EQ(p.samples[at + 1].fate, SampleFate::AfterTermination);
  EXPECT_EQ(p.samples.back().fate, SampleFate::AfterTermination);
  // The colour left out is at most 1 - threshold.
  s.earlyTermination = false;
  const ProbeResult full = probeRay(v, tf, s, axisCamera(), req, BlockRanges{});
  EXPECT_LE(full.pixel.r - p.pixel.r, 1.0 - 0.95 + 1e-12);
  EXPECT_GT(full.pixel.r - p.pixel.r, 0.0);
}

TEST_F(RayProbe, SkippedSamplesAreTransparentAndLeapsChangeNothing) {
  const Volume v = makeSynthetic("synthetic:marschner-lobb:32");
  const TransferFunction tf = marschnerLobbBand();
  const BlockRanges blocks = computeBlockRanges(v);
  RenderSettings s;
  s.earlyTermination = false;
  ProbeRequest req{32, 32, 20, 17};
  const ProbeResult with = probeRay(v, tf, s, Camera{}, req, blocks);
  ASSERT_FALSE(with.leaps.empty()) << "this ray should cross empty blocks";
  for (const auto& leap : with.leaps) {
    for (int k = leap[0]; k <= leap[1]; ++k) {
      EXPECT_EQ(with.samples[static_cast<std::size_t>(k)].alpha, 0.0);
    }
  }
  s.emptySpaceSkipping = false;
  const ProbeResult without = probeRay(v, tf, s, Camera{}, req, blocks);
  EXPECT_TRUE(without.leaps.empty());
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(with.pixel[c], without.pixel[c]);  // bit for bit
  }
}

// Pre-integrated classification: the probe marches the same segments (front and back values
// through the same 2D table, skipping by segment), so its pixel is the GPU's in every order and
// with shading, skipping and termination; its skips add up to the caster's.
TEST_F(RayProbe, PreIntegratedSegmentsAreTheGpuPixels) {
  const ProbeScenes scenes;
  const Camera& cam = scenes.cam;
  for (const auto& [v, tf] : scenes.cases()) {
    for (Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
      for (const double step : {0.7, 2.0}) {
        {
          const bool shading = step > 1.0;
          RenderSettings s;
          s.classification = Classification::PreIntegrated;
          s.compositing = order;
          s.ertThreshold = 0.6;
          s.step = step;
          s.shading.enabled = shading;
          const double d = worstDifference(*v, tf, s, cam, 24, 24);
          std::cout << v->source << " pre-integrated " << nameOf(kCompositingNames, order)
                    << " step " << step << " shading " << shading << ": max |probe - GPU| = " << d
                    << "\n";
          EXPECT_LE(d, 1e-4);
        }
      }
    }
  }
  // The skipped segments the probe marks are the caster's.
  RenderSettings s;
  s.classification = Classification::PreIntegrated;
  s.step = 2.0;
  s.earlyTermination = false;
  const TransferFunction band = marschnerLobbBand();  // one TF version: the probe keeps its table
  const Image gpu = render(scenes.ml, band, s, cam, 20, 20);
  std::uint64_t taken = 0;
  std::uint64_t skipped = 0;
  for (int j = 0; j < 20; ++j) {
    for (int i = 0; i < 20; ++i) {
      ProbeRequest req{20, 20, i, j};
      req.integralStep = 0.0;
      const ProbeResult p = probeRay(scenes.ml, band, s, cam, req, caster_->blocks());
      for (const ProbeSample& x : p.samples) {
        (x.fate == SampleFate::Skipped ? skipped : taken) += 1;
      }
    }
  }
  EXPECT_EQ(taken, gpu.stats.samples);
  EXPECT_EQ(skipped, gpu.stats.samplesSkipped);
  EXPECT_GT(skipped, 0u);
}

TEST_F(RayProbe, ATwoDimensionalTfIsClassifiedAsTheGpuDoes) {
  // Gradient opacity, a triangle and a rectangle on the band: the probe reads the same 2D table
  // at the same (v, g), in every order, with shading, skipping, crops and MIP.
  const Volume v = makeSynthetic("synthetic:marschner-lobb:24");
  TransferFunction tf = marschnerLobbBand();
  tf.gradientOpacity = {{0.0, 0.3}, {6.0, 1.0}};
  TfWidget t;
  t.shape = WidgetShape::Triangle;
  t.c = 170.0;
  t.w = 30.0;
  t.g0 = 1.0;
  t.g1 = 12.0;
  t.rgb = {1.0, 0.4, 0.1};
  t.alpha = 0.3;
  TfWidget r;
  r.v0 = 60.0;
  r.v1 = 90.0;
  r.g0 = 2.0;
  r.g1 = 9.0;
  r.rgb = {0.1, 0.9, 0.4};
  r.alpha = 0.2;
  tf.widgets = {t, r};
  tf.markChanged();
  RenderSettings plain;
  RenderSettings back;
  back.compositing = Compositing::BackToFront;
  RenderSettings shaded;
  shaded.shading.enabled = true;
  shaded.ertThreshold = 0.5;
  RenderSettings cut;
  cut.crop = std::array<double, 6>{3, 20, 0, 24, 2.5, 21};
  cut.cropInverse = true;
  RenderSettings mip;
  mip.mode = RenderMode::MaximumIntensity;
  for (const RenderSettings* s : {&plain, &back, &shaded, &cut, &mip}) {
    const double d = worstDifference(v, tf, *s, Camera{}, 36, 30);
    EXPECT_LE(d, 1e-4) << describeShaderKey(shaderKey(shaderInputsFor(*s)));
  }
  ProbeRequest req{36, 30, 18, 15};
  const ProbeResult p = probeRay(v, tf, plain, Camera{}, req, caster_->blocks());
  ASSERT_TRUE(p.hit);
  const ProbeSample& s = p.samples[p.samples.size() / 2];
  EXPECT_NEAR(s.tfAlpha, tf.sample2D(s.value, s.gradient).a,
              1e-12);  // the TF's own α(v, g), uncorrected
}

TEST_F(RayProbe, ShadowsLightEachSampleAsTheGpuDoes) {
  // The probe marches the same shadow rays through the same tables: its pixel is the GPU's with
  // the light from the side, behind, with shading, back-to-front, a 2D TF and the inverse crop.
  const Volume v = makeSynthetic("synthetic:marschner-lobb:24");
  TransferFunction band = marschnerLobbBand();
  TransferFunction twoD = band;
  twoD.gradientOpacity = {{0.0, 0.3}, {6.0, 1.0}};
  twoD.markChanged();
  auto lit = [](const char* light) {
    RenderSettings s;
    s.shadows.enabled = true;
    s.shadows.mode = ShadowMode::Exact;  // the probe marches each shadow ray
    s.shadows.light = *parseLight(light);
    s.shadows.anisotropy = 0.2;
    return s;
  };
  RenderSettings side = lit("camera:80,10");
  RenderSettings behind = lit("world:-1,-2,-3");
  behind.compositing = Compositing::BackToFront;
  RenderSettings shaded = lit("camera:-40,30");
  shaded.shading.enabled = true;
  RenderSettings cut = lit("camera:30,60");
  cut.crop = std::array<double, 6>{3, 20, 0, 24, 2.5, 21};
  cut.cropInverse = true;
  for (const RenderSettings* s : {&side, &behind, &shaded, &cut}) {
    for (const TransferFunction* tf : {&band, &twoD}) {
      const double d = worstDifference(v, *tf, *s, Camera{}, 24, 20);
      EXPECT_LE(d, 1e-4) << describeShaderKey(shaderKey(shaderInputsFor(*s))) << ", "
                         << (tf == &band ? "1D" : "2D");
    }
  }
  ProbeRequest req{24, 20, 12, 10};
  const ProbeResult p = probeRay(v, band, side, Camera{}, req, caster_->blocks());
  ASSERT_TRUE(p.hit);
  double least = 1.0;
  for (const ProbeSample& s : p.samples) {
    EXPECT_GE(s.light, 0.0);
    EXPECT_LE(s.light, 1.0);
    least = s.alpha > 0.0 ? std::min(least, s.light) : least;
  }
  EXPECT_LT(least, 0.9) << "some sample on the centre ray lies in a shadow";
}
