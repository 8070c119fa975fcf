// Bricked volumes (docs/contract.md §4 --max-brick): forcing small bricks on volumes that fit
// one texture must not change the image, for every switch the closed-form tests use, and a volume
// wider than the GL's texture limit renders as the CPU reference does.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "gl_test_support.h"
#include "renderer/gpu/gl.h"
#include "renderer/volume/synthetic.h"
#include "tests/support/cpu_reference.h"

namespace tfs::test {
namespace {

class Bricks : public GlTest {
 protected:
  /// Renders `v` uploaded in bricks of at most maxBrick cells per edge; the next render() uploads
  /// it again as one texture.
  static Image renderBricked(const Volume& v, int maxBrick, const TransferFunction& tf,
                             const RenderSettings& s, const Camera& cam, int w, int h) {
    caster_->setVolume(v, {}, maxBrick);
    EXPECT_TRUE(caster_->bricks().bricked);
    uploaded_ = v.id.value();
    Image img = render(v, tf, s, cam, w, h);
    uploaded_ = 0;
    return img;
  }
};

struct Case {
  std::string what;
  RenderSettings s;
};

std::vector<Case> toggleCases() {
  std::vector<Case> cases;
  const RenderSettings base;
  cases.push_back({"default (front-to-back, early termination, skipping)", base});
  RenderSettings s = base;
  s.compositing = Compositing::BackToFront;
  cases.push_back({"back-to-front", s});
  s = base;
  s.earlyTermination = false;
  s.emptySpaceSkipping = false;
  s.step = 0.3;
  cases.push_back({"no early termination, no skipping, step 0.3", s});
  s = base;
  s.opacityCorrection = false;
  s.referenceStep = 2.0;
  s.step = 1.3;
  cases.push_back({"no opacity correction, reference step 2, step 1.3", s});
  s = base;
  s.associated = false;
  cases.push_back({"non-associated", s});
  s = base;
  s.shading.enabled = true;
  cases.push_back({"shading", s});
  s = base;
  s.mode = RenderMode::MaximumIntensity;
  cases.push_back({"maximum intensity projection", s});
  s = base;
  s.crop = std::array<double, 6>{3.0, 20.5, 0.0, 17.0, 6.0, 25.0};
  s.jitter = true;
  cases.push_back({"crop and jitter", s});
  s = base;
  s.ertThreshold = 0.6;
  cases.push_back({"early termination at 0.6", s});
  s = base;
  s.classification = Classification::PreIntegrated;
  s.step = 1.7;
  s.shading.enabled = true;
  cases.push_back({"pre-integrated, shading, step 1.7", s});
  return cases;
}

std::vector<std::pair<std::string, Camera>> cameras() {
  Camera oblique;  // perspective, azimuth 30, elevation 20
  Camera diagonal;
  diagonal.projection = Projection::Orthographic;
  diagonal.azimuth = 45.0;
  diagonal.elevation = 35.26438968;  // the box diagonal: the centre ray runs through brick corners
  diagonal.zoom = 1.4;
  Camera diagonalPerspective = diagonal;
  diagonalPerspective.projection = Projection::Perspective;
  return {{"perspective", oblique},
          {"orthographic along the diagonal", diagonal},
          {"perspective along the diagonal", diagonalPerspective},
          {"orthographic down z (rays along brick edges)", axisCamera()}};
}

}  // namespace

TEST_F(Bricks, SmallBricksRenderTheUnbrickedImageForEveryToggle) {
  // 25 voxels: the centre voxel coordinate 12 is a brick border for bricks of 6 (and 4), so with
  // an odd image the centre ray grazes brick corners and edges; 7 does not divide 24 cells.
  const Volume ml = makeSynthetic("synthetic:marschner-lobb:25");
  const Volume sphere = makeSynthetic("synthetic:sphere:25");
  TransferFunction sphereTf;
  sphereTf.color = {{-0.5, {1.0, 0.9, 0.8}}, {0.0, {0.9, 0.3, 0.1}}, {0.6, {0.1, 0.2, 0.9}}};
  sphereTf.opacity = {{-0.5, 0.4}, {0.0, 0.15}, {0.3, 0.0}};
  struct Subject {
    const Volume* v;
    TransferFunction tf;
    int brick;
  };
  const std::vector<Subject> subjects = {
      {&ml, marschnerLobbBand(), 6}, {&ml, marschnerLobbBand(), 7}, {&sphere, sphereTf, 4}};
  double worst = 0.0;
  for (const Subject& subject : subjects) {
    for (const auto& [camName, cam] : cameras()) {
      for (const Case& c : toggleCases()) {
        const std::string what = subject.v->source + " bricks of " + std::to_string(subject.brick) +
                                 ", " + camName + ", " + c.what;
        const Image one = render(*subject.v, subject.tf, c.s, cam, 33, 33);
        const Image bricked =
            renderBricked(*subject.v, subject.brick, subject.tf, c.s, cam, 33, 33);
        // Relative to the value: non-associated colours add up past 1.
        double d = 0.0;
        for (std::size_t k = 0; k < one.rgba.size(); ++k) {
          d = std::max(d, std::abs(static_cast<double>(one.rgba[k]) - bricked.rgba[k]) /
                              std::max(1.0, std::abs(static_cast<double>(one.rgba[k]))));
        }
        worst = std::max(worst, d);
        EXPECT_LE(d, 1e-5) << what;
        // The same rays take the same samples: the marching does not know about bricks.
        EXPECT_EQ(one.stats.samples, bricked.stats.samples) << what;
        EXPECT_EQ(one.stats.samplesSkipped, bricked.stats.samplesSkipped) << what;
        EXPECT_EQ(one.stats.raysTerminated, bricked.stats.raysTerminated) << what;
      }
    }
  }
  std::cout << "bricked vs one texture: max relative difference " << worst << "\n";
  RecordProperty("bricked_max_difference", std::to_string(worst));
}

TEST_F(Bricks, WithTheShadersFilterOnBothSidesTheImageIsTheSameBitForBit) {
  // Bricks are always filtered in the shader; where one texture is filtered by the texture unit
  // (llvmpipe) the two differ by the unit's float rounding only. With the shader's filter for
  // both, the bricked image is the unbricked one exactly.
  ::setenv("TFS_TEXTURE_FILTERING", "shader", 1);  // also R8 for the unbricked uint8 texture
  struct Unset {
    Unset() = default;
    Unset(const Unset&) = delete;
    Unset& operator=(const Unset&) = delete;
    ~Unset() { ::unsetenv("TFS_TEXTURE_FILTERING"); }
  } unset;
  RayCaster shaderFiltered;
  const Volume ml = makeSynthetic("synthetic:marschner-lobb:25");
  const TransferFunction tf = marschnerLobbBand();
  gl::OffscreenTarget target(33, 33);
  const Viewport vp{target.framebuffer(), 0, 0, 33, 33};
  for (const auto& [camName, cam] : cameras()) {
    for (const Case& c : toggleCases()) {
      shaderFiltered.setVolume(ml);
      shaderFiltered.render(tf, c.s, cam, vp);
      const std::vector<float> one = target.readPixels();
      shaderFiltered.setVolume(ml, {}, 6);
      shaderFiltered.render(tf, c.s, cam, vp);
      const std::vector<float> bricked = target.readPixels();
      EXPECT_EQ(one, bricked) << camName << ", " << c.what;
    }
  }
}

TEST_F(Bricks, AVolumeWiderThanTheTextureLimitRendersAsTheCpuReference) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
  Volume wide;
  wide.source = "synthetic wide volume";
  wide.dims = {maxSize + 256, 96, 96};
  wide.type = VoxelType::UInt8;
  wide.data.resize(wide.byteSize());
  std::size_t i = 0;
  for (int z = 0; z < wide.dims[2]; ++z) {
    for (int y = 0; y < wide.dims[1]; ++y) {
      for (int x = 0; x < wide.dims[0]; ++x) {
        // Waves along x (so that every brick differs) inside a tube about the x axis.
        const double r = std::hypot(y - 47.5, z - 47.5) / 47.5;
        const double v = (1.0 - r) * (0.6 + 0.4 * std::sin(x * 0.013) * std::cos(y * 0.21));
        wide.data[i++] = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
      }
    }
  }
  wide.updateRange();
  TransferFunction tf;
  tf.color = {{0.0, {0.2, 0.4, 1.0}}, {128.0, {1.0, 0.6, 0.2}}, {255.0, {1.0, 1.0, 1.0}}};
  tf.opacity = {{0.0, 0.0}, {60.0, 0.0}, {140.0, 0.05}, {255.0, 0.3}};
  RenderSettings s;
  s.step = 1.0;
  s.emptySpaceSkipping = false;  // the reference takes every sample
  s.earlyTermination = false;
  Camera cam;
  cam.azimuth = 20.0;
  cam.elevation = 25.0;
  cam.zoom = 2.5;
  const int w = 48;
  const int h = 24;
  caster_->setVolume(wide);
  ASSERT_TRUE(caster_->bricks().bricked) << "a volume wider than the texture limit is bricked";
  uploaded_ = wide.id.value();
  const Image gpu = render(wide, tf, s, cam, w, h);
  uploaded_ = 0;
  double worst = 0.0;
  double maxAlpha = 0.0;
  for (int j = 0; j < h; ++j) {
    for (int x = 0; x < w; ++x) {
      const ReferenceResult r = referencePixel(wide, tf, s, cam, w, h, x, j);
      for (int c = 0; c < 4; ++c) {
        worst = std::max(worst, std::abs(r.rgba[c] - gpu.at(x, j, c)));
      }
      maxAlpha = std::max(maxAlpha, static_cast<double>(gpu.at(x, j, 3)));
    }
  }
  std::cout << wide.dims[0] << "x96x96 in " << caster_->bricks().brickCount() << " bricks, "
            << caster_->bricks().atlases << " atlas(es): max |GPU - CPU| = " << worst << "\n";
  EXPECT_GT(maxAlpha, 0.3) << "the tube shows";
  EXPECT_LE(worst, 2e-3);
}

TEST_F(Bricks, AGradientTfRendersTheUnbrickedImage) {
  // The 2D classification's gradient takes its six neighbours across brick borders.
  const Volume ml = makeSynthetic("synthetic:marschner-lobb:25");
  TransferFunction tf = marschnerLobbBand();
  tf.gradientOpacity = {{0.0, 0.3}, {5.0, 1.0}};
  TfWidget w;
  w.shape = WidgetShape::Triangle;
  w.c = 180.0;
  w.w = 30.0;
  w.g0 = 1.0;
  w.g1 = 10.0;
  w.rgb = {1.0, 0.4, 0.1};
  w.alpha = 0.3;
  tf.widgets = {w};
  tf.markChanged();
  for (const auto& [camName, cam] : cameras()) {
    for (const Case& c : toggleCases()) {
      if (c.s.classification == Classification::PreIntegrated) {
        continue;  // refused with widgets (GradientTf.PreIntegrationWithWidgetsIsRefusedAndSaysWhy)
      }
      const std::string what = std::string("2D TF, bricks of 6, ") + camName + ", " + c.what;
      const Image one = render(ml, tf, c.s, cam, 33, 33);
      const Image bricked = renderBricked(ml, 6, tf, c.s, cam, 33, 33);
      double d = 0.0;
      for (std::size_t k = 0; k < one.rgba.size(); ++k) {
        d = std::max(d, std::abs(static_cast<double>(one.rgba[k]) - bricked.rgba[k]) /
                            std::max(1.0, std::abs(static_cast<double>(one.rgba[k]))));
      }
      // The gradient is a difference of two values, each as close as the 1D case's (1e-5):
      // its rounding, through the triangle's edges over g, may move an opacity ten times more.
      EXPECT_LE(d, 1e-4) << what;
      EXPECT_EQ(one.stats.samples, bricked.stats.samples) << what;
    }
  }
}

}  // namespace tfs::test
