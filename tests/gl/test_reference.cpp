// GPU image against the double-precision CPU reference of the same discrete model.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "gl_test_support.h"
#include "renderer/formats/volume/readers.h"
#include "renderer/volume/synthetic.h"
#include "tests/support/cpu_reference.h"

using namespace tfs;
using namespace tfs::test;

namespace {

class GpuVsCpu : public GlTest {
 protected:
  static double compare(const Volume& v, const TransferFunction& tf, const RenderSettings& settings,
                        const Camera& cam, int w, int h) {
    // The reference takes every sample; skipping (tested on its own) would change the counts.
    RenderSettings s = settings;
    s.emptySpaceSkipping = false;
    const Image gpu = render(v, tf, s, cam, w, h);
    double worst = 0.0;
    std::uint64_t cpuSamples = 0;
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        const ReferenceResult r = referencePixel(v, tf, s, cam, w, h, i, j);
        cpuSamples += r.samples;
        for (int c = 0; c < 4; ++c) {
          worst = std::max(worst, std::abs(r.rgba[c] - gpu.at(i, j, c)));
        }
      }
    }
    // Sample counts may differ by a few rays whose box entry/exit rounds differently in float.
    EXPECT_NEAR(static_cast<double>(gpu.stats.samples), static_cast<double>(cpuSamples),
                0.002 * static_cast<double>(cpuSamples));
    return worst;
  }
};

}  // namespace

TEST_F(GpuVsCpu, MarschnerLobbUint8) {
  const Volume v = makeSynthetic("synthetic:marschner-lobb:24");
  RenderSettings s;
  s.earlyTermination = false;
  for (Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
    s.compositing = order;
    const double d = compare(v, marschnerLobbBand(), s, Camera{}, 40, 40);
    std::cout << "uint8 Marschner-Lobb, "
              << (order == Compositing::FrontToBack ? "front-to-back" : "back-to-front")
              << ": max |GPU - CPU| = " << d << "\n";
    EXPECT_LE(d, 2e-3);
  }
}

TEST_F(GpuVsCpu, FloatSphereWithEveryToggle) {
  const Volume v = makeSynthetic("synthetic:sphere:20");
  TransferFunction tf;
  tf.color = {{-0.5, {1.0, 0.9, 0.8}}, {0.0, {0.9, 0.3, 0.1}}, {0.6, {0.1, 0.2, 0.9}}};
  tf.opacity = {{-0.5, 0.4}, {0.0, 0.15}, {0.3, 0.0}};
  Camera cam;
  cam.azimuth = 55;
  cam.elevation = -25;
  cam.zoom = 1.3;
  struct Case {
    const char* what;
    RenderSettings s;
  };
  std::vector<Case> cases;
  RenderSettings base;
  base.earlyTermination = false;
  base.step = 0.7;
  cases.push_back({"default", base});
  RenderSettings s = base;
  s.associated = false;
  cases.push_back({"non-associated", s});
  s = base;
  s.opacityCorrection = false;
  cases.push_back({"no correction", s});
  s = base;
  s.background = {0.3, 0.5, 0.7};
  s.referenceStep = 2.0;
  cases.push_back({"background, reference step 2", s});
  for (const auto& c : cases) {
    const double d = compare(v, tf, c.s, cam, 32, 32);
    std::cout << "float sphere, " << c.what << ": max |GPU - CPU| = " << d << "\n";
    EXPECT_LE(d, 2e-3) << c.what;
  }
  Camera ortho = cam;
  ortho.projection = Projection::Orthographic;
  EXPECT_LE(compare(v, tf, base, ortho, 32, 32), 2e-3) << "orthographic";
}

TEST_F(GpuVsCpu, TextureUnitFilteringErrorIsBoundedAndReported) {
  // The texture unit filters with fixed-point weights, and llvmpipe rounds R8 results to 8 bits:
  // this is why exact (shader) filtering is the default. Report the size of the difference.
  RenderSettings s;
  s.earlyTermination = false;
  s.exactFiltering = false;
  const Volume ml = makeSynthetic("synthetic:marschner-lobb:24");
  const double d8 = compare(ml, marschnerLobbBand(), s, Camera{}, 40, 40);
  const Volume sphere = makeSynthetic("synthetic:sphere:20");
  TransferFunction tf;
  tf.color = {{-0.5, {1.0, 0.9, 0.8}}, {0.6, {0.1, 0.2, 0.9}}};
  tf.opacity = {{-0.5, 0.4}, {0.3, 0.0}};
  const double d32 = compare(sphere, tf, s, Camera{}, 32, 32);
  std::cout
      << "--filtering hardware (the texture unit on the native format): max |GPU - CPU| uint8 "
      << d8 << ", float32 " << d32 << "\n";
  RecordProperty("hardware_filtering_error_uint8", std::to_string(d8));
  RecordProperty("hardware_filtering_error_float32", std::to_string(d32));
  EXPECT_LT(d8, 0.05);
  EXPECT_LT(d32, 0.05);
}
