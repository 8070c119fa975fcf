// Pre-integrated classification on the GPU: the closed forms it must keep (homogeneous box at any
// step, with and without opacity correction), front-to-back = back-to-front (empty-space skipping
// is tested with post-classification's, Marschner.EmptySpaceSkipping*), and the point of it: at
// step 2 it comes closer to a step-0.05 reference than post-classification does at step 0.5 on a
// steep TF.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "gl_test_support.h"
#include "renderer/volume/synthetic.h"

using namespace tfs;
using namespace tfs::test;

namespace {

class PreIntegrated : public GlTest {
 protected:
  static const Volume& box() {
    static const Volume v = makeSynthetic("synthetic:constant:8,8,40:1");
    return v;
  }
  static const Volume& ml() {
    static const Volume v = makeSynthetic("synthetic:marschner-lobb:32");
    return v;
  }
  static RenderSettings pre() {
    RenderSettings s;
    s.classification = Classification::PreIntegrated;
    return s;
  }
};

}  // namespace

TEST_F(PreIntegrated, HomogeneousBoxIsExactAtAnyStep) {
  TransferFunction tf;
  const glm::dvec3 colour{0.9, 0.6, 0.3};
  tf.color = {{0.0, colour}};
  tf.opacity = {{0.0, 0.05}};
  for (const bool correction : {true, false}) {
    for (const Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
      for (const double step : {0.3, 0.5, 1.0, 2.0, 3.0}) {
        RenderSettings s = pre();
        s.step = step;
        s.compositing = order;
        s.earlyTermination = false;
        s.opacityCorrection = correction;
        const Image img = render(box(), tf, s, axisCamera(), 16, 16);
        // 40 voxels: with correction 40 reference steps; without, 40 / step segments each of the
        // TF's opacity (the last one partial).
        const double a = 1.0 - std::pow(0.95, correction ? 40.0 : 40.0 / step);
        const std::string what = std::string(correction ? "correction" : "no correction") +
                                 (order == Compositing::FrontToBack ? " FTB" : " BTF") + " step " +
                                 std::to_string(step);
        for (int c = 0; c < 3; ++c) {
          EXPECT_NEAR(img.at(8, 8, c), colour[c] * a, 1e-4) << what;
        }
        EXPECT_NEAR(img.at(8, 8, 3), a, 1e-4) << what;
      }
    }
  }
}

TEST_F(PreIntegrated, FrontToBackEqualsBackToFront) {
  for (const bool associated : {true, false}) {
    for (const double step : {0.5, 2.0}) {
      RenderSettings s = pre();
      s.step = step;
      s.associated = associated;
      s.earlyTermination = false;
      s.emptySpaceSkipping = false;
      const Image ftb = render(ml(), marschnerLobbBand(), s, Camera{}, 64, 64);
      s.compositing = Compositing::BackToFront;
      const Image btf = render(ml(), marschnerLobbBand(), s, Camera{}, 64, 64);
      EXPECT_LE(maxAbsDiff(ftb, btf), 1e-4) << "associated " << associated << " step " << step;
      EXPECT_EQ(ftb.stats.samples, btf.stats.samples);
    }
  }
}

// The quality claim, measured: error against post-classification at step 0.05 (exact filtering).
// A high-frequency TF (four shells of opacity 0.9, 0.3 voxels thick) on a smooth field (the
// sphere's distance, linear along a ray: the data are not what limits the step), so what is
// measured is the TF's sampling. On the Marschner-Lobb band, at step 2 the signal itself is
// undersampled and neither classification can help (printed for the README, not asserted).
TEST_F(PreIntegrated, AtStepTwoItBeatsPostClassificationAtHalfAStep) {
  static const Volume sphere = makeSynthetic("synthetic:sphere:64");
  TransferFunction shells;
  shells.color = {{-0.3, {1.0, 0.2, 0.1}},
                  {-0.1, {0.9, 0.8, 0.1}},
                  {0.1, {0.1, 0.8, 0.3}},
                  {0.3, {0.2, 0.3, 1.0}}};
  shells.opacity = {{-0.5, 0.0}};
  for (const double x : {-0.3, -0.1, 0.1, 0.3}) {
    shells.opacity.push_back({x - 0.005, 0.0});
    shells.opacity.push_back({x, 0.9});
    shells.opacity.push_back({x + 0.005, 0.0});
  }
  shells.opacity.push_back({1.5, 0.0});
  struct Errors {
    double postHalf, postTwo, preTwo;
  };
  auto measure = [&](const Volume& volume, const TransferFunction& tf) {
    RenderSettings ref;
    ref.step = 0.05;
    ref.earlyTermination = false;
    ref.emptySpaceSkipping = false;
    const Image reference = render(volume, tf, ref, Camera{}, 64, 64);
    RenderSettings post;
    post.step = 0.5;
    const Image postHalf = render(volume, tf, post, Camera{}, 64, 64);
    post.step = 2.0;
    const Image postTwo = render(volume, tf, post, Camera{}, 64, 64);
    RenderSettings p = pre();
    p.step = 2.0;
    const Image preTwo = render(volume, tf, p, Camera{}, 64, 64);
    std::cout << volume.source << ": RMSE (max) against post-classification at step 0.05: post "
              << "step 0.5 " << rmse(postHalf, reference) << " (" << maxAbsDiff(postHalf, reference)
              << "), post step 2 " << rmse(postTwo, reference) << " ("
              << maxAbsDiff(postTwo, reference) << "), pre-integrated step 2 "
              << rmse(preTwo, reference) << " (" << maxAbsDiff(preTwo, reference) << ")\n";
    return Errors{rmse(postHalf, reference), rmse(postTwo, reference), rmse(preTwo, reference)};
  };
  const Errors e = measure(sphere, shells);
  RecordProperty("rmse_post_0_5", std::to_string(e.postHalf));
  RecordProperty("rmse_pre_2", std::to_string(e.preTwo));
  EXPECT_LT(e.preTwo, e.postHalf);
  EXPECT_LT(e.preTwo * 3.0, e.postTwo) << "at the same step, pre-integration is far closer";
  measure(ml(), marschnerLobbBand());
}

// The caster keeps the last two 2D tables (the progressive view alternates a preview step and
// the full step): going back to a step renders what it rendered before, and a TF edit is never
// served from a kept table.
TEST_F(PreIntegrated, KeptTablesFollowStepsAndTfEdits) {
  TransferFunction tf = marschnerLobbBand();
  RenderSettings a = pre();
  a.step = 2.0;
  RenderSettings b = pre();
  b.step = 0.5;
  const Image a1 = render(ml(), tf, a, Camera{}, 32, 32);
  const Image b1 = render(ml(), tf, b, Camera{}, 32, 32);
  const Image a2 = render(ml(), tf, a, Camera{}, 32, 32);
  EXPECT_EQ(maxAbsDiff(a1, a2), 0.0);
  EXPECT_GT(maxAbsDiff(a1, b1), 0.0);
  tf.opacity.back().alpha = 0.9;  // an edit: the kept tables are of the old TF
  tf.markChanged();
  const Image a3 = render(ml(), tf, a, Camera{}, 32, 32);
  EXPECT_GT(maxAbsDiff(a1, a3), 1e-3);
  RenderSettings c = a;
  c.associated = false;  // another table, evicting one
  render(ml(), tf, c, Camera{}, 32, 32);
  const Image a4 = render(ml(), tf, a, Camera{}, 32, 32);
  EXPECT_EQ(maxAbsDiff(a3, a4), 0.0);
}
