// The interactive shadow mode (docs/contract.md §7): the light volume against the exact mode on the
// head CT and the Marschner–Lobb volume within the error docs/performance.md states, rebuilt
// exactly when what it depends on changes, and the same through bricks and the inverse crop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

#include "gl_test_support.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/volume/synthetic.h"

using namespace tfs;
using namespace tfs::test;

namespace {

std::string samples() {
  if (const char* d = std::getenv("TFS_SAMPLES_DIR"); d != nullptr && *d != '\0') {
    return d;
  }
  const char* home = std::getenv("HOME");
  return std::string(home ? home : "") + "/.cache/tfstudio/samples";
}

RenderSettings lit(const char* light, ShadowMode mode) {
  RenderSettings s;
  s.shadows.enabled = true;
  s.shadows.mode = mode;
  s.shadows.light = *parseLight(light);
  return s;
}

/// The error of `b` against `a` over the pixels either covers (alpha > 0.02): the mean and the
/// largest |difference| of the colour channels.
struct ImageError {
  double mean = 0.0;
  double max = 0.0;
};
ImageError coveredError(const Image& a, const Image& b) {
  ImageError e;
  std::size_t n = 0;
  for (int j = 0; j < a.height; ++j) {
    for (int i = 0; i < a.width; ++i) {
      if (std::max(a.at(i, j, 3), b.at(i, j, 3)) <= 0.02f) {
        continue;
      }
      for (int c = 0; c < 3; ++c) {
        const double d = std::abs(static_cast<double>(a.at(i, j, c)) - b.at(i, j, c));
        e.mean += d;
        e.max = std::max(e.max, d);
        ++n;
      }
    }
  }
  e.mean /= static_cast<double>(std::max<std::size_t>(n, 1));
  return e;
}

class ShadowVolume : public GlTest {
 protected:
  /// The volume mode against the exact mode at `size`², both shaded as `shading` says; prints
  /// the error and returns it.
  static ImageError against(const Volume& v, const TransferFunction& tf, const char* light,
                            bool shading, const Camera& cam, int size, const char* what) {
    RenderSettings exact = lit(light, ShadowMode::Exact);
    RenderSettings fast = lit(light, ShadowMode::Volume);
    exact.shading.enabled = shading;
    fast.shading.enabled = shading;
    const ImageError e =
        coveredError(render(v, tf, exact, cam, size, size), render(v, tf, fast, cam, size, size));
    std::cout << what << ", light " << light << ": light volume "
              << caster_->lightVolume().grid()[0] << "x" << caster_->lightVolume().grid()[1] << "x"
              << caster_->lightVolume().grid()[2] << ", mean |volume - exact| " << e.mean
              << ", max " << e.max << "\n";
    return e;
  }
};

}  // namespace

TEST_F(ShadowVolume, TheHeadCtIsWithinItsStatedErrorOfTheExactMode) {
  const Volume head = loadVolume(samples() + "/cranium");
  const TransferFunction tf = loadPreset(TFS_SOURCE_DIR "/resources/presets/ct-bone.json");
  Camera front;
  front.azimuth = 0.0;
  front.elevation = 0.0;
  for (const char* light : {"camera:-50,35", "camera:60,-20"}) {
    const ImageError e = against(head, tf, light, true, front, 128, "head CT, shaded");
    // Measured: mean 0.0065, max 0.15 (a shadow's edge across a texel).
    EXPECT_LE(e.mean, 0.009) << light;
    EXPECT_LE(e.max, 0.2) << light;
  }
}

TEST_F(ShadowVolume, ATfByValueAndGradientIsWithinItsStatedErrorOfTheExactMode) {
  // The light pass classifies by value and gradient as the camera's samples do (GRADIENT_TF).
  const Volume head = loadVolume(samples() + "/cranium");
  const TransferFunction tf = loadPreset(TFS_SOURCE_DIR "/resources/presets/ct-bone-2d.json");
  ASSERT_TRUE(tf.usesGradient());
  Camera front;
  front.azimuth = 0.0;
  front.elevation = 0.0;
  const ImageError e =
      against(head, tf, "camera:-50,35", false, front, 96, "head CT, CT bone (2D)");
  // Measured: mean 0.049, max 0.35. The gradient's shells are a voxel or two thick, thinner than
  // the light volume's texels, so the exact mode's self-shadowing speckles where the volume's
  // is smooth: the larger error of the two classifications, stated in docs/performance.md.
  EXPECT_LE(e.mean, 0.07);
  EXPECT_LE(e.max, 0.45);
}

TEST_F(ShadowVolume, TheMarschnerLobbVolumeIsWithinItsStatedErrorOfTheExactMode) {
  const Volume ml = makeSynthetic("synthetic:marschner-lobb:48");
  const TransferFunction tf = marschnerLobbBand();
  for (const bool shading : {false, true}) {
    const ImageError e = against(ml, tf, "camera:-60,40", shading, Camera{}, 64,
                                 shading ? "Marschner-Lobb 48, shaded" : "Marschner-Lobb 48");
    // Measured: mean 0.0037 and 0.0017, max 0.047 and 0.022.
    EXPECT_LE(e.mean, 0.006);
    EXPECT_LE(e.max, 0.07);
  }
}

TEST_F(ShadowVolume, ItIsRebuiltWhenTheTfTheLightOrTheCropChangesAndOnlyThen) {
  const Volume ml = makeSynthetic("synthetic:marschner-lobb:24");
  TransferFunction tf = marschnerLobbBand();
  RenderSettings s = lit("world:1,2,3", ShadowMode::Volume);
  Camera cam;
  const auto builds = [] { return caster_->lightVolume().builds(); };
  const Image first = render(ml, tf, s, cam, 24, 24);
  std::uint64_t n = builds();
  render(ml, tf, s, cam, 24, 24);
  EXPECT_EQ(builds(), n) << "nothing changed";
  cam.azimuth += 20.0;
  s.shadows.ambient = 0.5;
  s.shadows.anisotropy = 0.4;
  render(ml, tf, s, cam, 24, 24);
  EXPECT_EQ(builds(), n) << "a world light stays put as the camera turns; k_a and G act later";
  s.step = 0.75;
  render(ml, tf, s, cam, 24, 24);
  EXPECT_EQ(builds(), n) << "with opacity correction a new step keeps every κ";
  caster_->setPreviewLight(true);
  render(ml, tf, s, cam, 24, 24);
  EXPECT_EQ(builds(), ++n) << "a preview's coarser grid";
  caster_->setPreviewLight(false);
  s.step = 0.5;
  s.shadows.light = *parseLight("camera:30,10");
  render(ml, tf, s, cam, 24, 24);
  EXPECT_EQ(builds(), ++n) << "a new light";
  cam.azimuth += 20.0;
  render(ml, tf, s, cam, 24, 24);
  EXPECT_EQ(builds(), ++n) << "a camera light turns with the camera";
  tf.opacity[1].alpha *= 0.5;
  tf.markChanged();
  const Image edited = render(ml, tf, s, cam, 24, 24);
  EXPECT_EQ(builds(), ++n) << "a TF edit";
  s.crop = std::array<double, 6>{2, 2, 2, 20, 20, 20};
  render(ml, tf, s, cam, 24, 24);
  EXPECT_EQ(builds(), ++n) << "a crop";
  s.cropInverse = true;
  render(ml, tf, s, cam, 24, 24);
  EXPECT_EQ(builds(), ++n) << "the crop inverted";
  // What a rebuild made is what a build from nothing makes.
  s.crop.reset();
  s.cropInverse = false;
  const Image again = render(ml, tf, s, cam, 24, 24);
  caster_->invalidateLightVolume();
  EXPECT_EQ(maxAbsDiff(again, render(ml, tf, s, cam, 24, 24)), 0.0);
  EXPECT_GT(maxAbsDiff(edited, first), 1e-3) << "the edit shows";
}

TEST_F(ShadowVolume, BricksAndTheInverseCropLightAsTheExactModeDoes) {
  const Volume ml = makeSynthetic("synthetic:marschner-lobb:32");
  const TransferFunction tf = marschnerLobbBand();
  RenderSettings s = lit("camera:-40,30", ShadowMode::Volume);
  s.crop = std::array<double, 6>{0, 0, 10, 32, 20, 32};
  s.cropInverse = true;
  const Image whole = render(ml, tf, s, Camera{}, 40, 40);
  caster_->setVolume(ml, {}, 8);
  ASSERT_TRUE(caster_->bricks().bricked);
  uploaded_ = ml.id.value();
  const Image bricked = render(ml, tf, s, Camera{}, 40, 40);
  uploaded_ = 0;
  EXPECT_LE(maxAbsDiff(whole, bricked), 1e-4) << "bricks";
  RenderSettings exact = s;
  exact.shadows.mode = ShadowMode::Exact;
  const ImageError e = coveredError(render(ml, tf, exact, Camera{}, 40, 40), whole);
  std::cout << "Marschner-Lobb 32, inverse crop: mean |volume - exact| " << e.mean << ", max "
            << e.max << "\n";
  EXPECT_LE(e.mean, 0.006);
  EXPECT_LE(e.max, 0.07);
}
