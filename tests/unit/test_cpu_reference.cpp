// The CPU oracles: the continuous integral, the discrete model's agreement with it, and the
// reference ray caster on a homogeneous box.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "renderer/formats/volume/readers.h"
#include "renderer/volume/synthetic.h"
#include "tests/support/cpu_reference.h"

using namespace tfs;

TEST(ContinuousIntegral, HomogeneousSlab) {
  const glm::dvec3 c(0.9, 0.5, 0.1);
  const glm::dvec4 r = continuousIntegral({{10.0, 0.2, c}}, glm::dvec3(0.0));
  const double a = 1.0 - std::exp(-2.0);
  EXPECT_NEAR(r.r, 0.9 * a, 1e-15);
  EXPECT_NEAR(r.b, 0.1 * a, 1e-15);
  EXPECT_NEAR(r.a, a, 1e-15);
}

TEST(ContinuousIntegral, TwoLayersWithBackground) {
  // Front layer attenuates the back layer and the background.
  const glm::dvec4 r =
      continuousIntegral({{1.0, 1.0, {1, 0, 0}}, {2.0, 0.5, {0, 1, 0}}}, {0, 0, 1});
  const double t1 = std::exp(-1.0);
  const double t2 = std::exp(-1.0);
  EXPECT_NEAR(r.r, 1.0 - t1, 1e-15);
  EXPECT_NEAR(r.g, t1 * (1.0 - t2), 1e-15);
  EXPECT_NEAR(r.b, t1 * t2, 1e-15);
  EXPECT_NEAR(r.a, 1.0 - t1 * t2, 1e-15);
}

TEST(DiscreteModel, EqualsContinuousWhenSegmentsAlignWithLayers) {
  const std::vector<MediumSegment> medium = {
      {3.0, 0.3, {1.0, 0.2, 0.1}}, {1.5, 1.1, {0.1, 0.9, 0.2}}, {4.5, 0.05, {0.3, 0.3, 1.0}}};
  const glm::dvec4 exact = continuousIntegral(medium, glm::dvec3(0.25));
  RenderSettings s;
  s.background = glm::dvec3(0.25);
  s.earlyTermination = false;
  for (double step : {0.5, 0.25, 1.5}) {
    for (Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
      s.compositing = order;
      const glm::dvec4 d = discreteIntegral(medium, step, 1.0, s);
      for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(d[c], exact[c], 1e-12) << "step " << step << " channel " << c;
      }
    }
  }
}

TEST(DiscreteModel, ConvergesToContinuousWhenSegmentsStraddleLayers) {
  const std::vector<MediumSegment> medium = {{1.1, 0.7, {1, 0.5, 0}}, {2.3, 0.2, {0, 0.5, 1}}};
  const glm::dvec4 exact = continuousIntegral(medium, glm::dvec3(0.0));
  RenderSettings s;
  s.earlyTermination = false;
  double previous = 1.0;
  for (double step : {0.4, 0.13, 0.037, 0.0113}) {
    const glm::dvec4 d = discreteIntegral(medium, step, 1.0, s);
    const double err = std::abs(d.r - exact.r) + std::abs(d.b - exact.b);
    EXPECT_LT(err, previous) << "step " << step;
    previous = err;
  }
  EXPECT_LT(previous, 2e-3);
}

TEST(ReferencePixel, HomogeneousBoxMatchesClosedForm) {
  const Volume v = makeSynthetic("synthetic:constant:8,8,40:1");
  TransferFunction tf;
  tf.color = {{0.0, {0.9, 0.6, 0.3}}};
  tf.opacity = {{0.0, 0.05}};
  Camera cam;
  cam.azimuth = 0;
  cam.elevation = 0;
  cam.projection = Projection::Orthographic;
  RenderSettings s;
  s.earlyTermination = false;
  for (double step : {0.3, 0.5, 1.0, 1.5, 2.0}) {
    s.step = step;
    const ReferenceResult r = referencePixel(v, tf, s, cam, 16, 16, 8, 8);
    const double a = 1.0 - std::pow(0.95, 40.0);
    EXPECT_NEAR(r.rgba.r, 0.9 * a, 1e-12) << step;
    EXPECT_NEAR(r.rgba.a, a, 1e-12) << step;
    EXPECT_EQ(r.samples, static_cast<std::uint64_t>(std::ceil(40.0 / step - 1e-4)));
  }
}

TEST(SampleVolume, TrilinearCellCentredClampToEdge) {
  Volume v = makeSynthetic("synthetic:constant:2,1,1:0");
  float values[2] = {10.0f, 20.0f};
  std::memcpy(v.data.data(), values, sizeof values);
  EXPECT_DOUBLE_EQ(sampleTrilinear(v, {0.25, 0.5, 0.5}), 10.0);  // texel centre
  EXPECT_DOUBLE_EQ(sampleTrilinear(v, {0.5, 0.5, 0.5}), 15.0);
  EXPECT_DOUBLE_EQ(sampleTrilinear(v, {0.1, 0.5, 0.5}), 10.0);  // outer half texel clamps
  EXPECT_DOUBLE_EQ(sampleTrilinear(v, {0.95, 0.5, 0.5}), 20.0);
}
