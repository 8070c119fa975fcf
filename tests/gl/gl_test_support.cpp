// GL test fixture implementation.
#include "gl_test_support.h"

#include "renderer/formats/tf/preset_io.h"

#include <algorithm>
#include <cmath>

#include "renderer/gpu/gl.h"

namespace tfs::test {

std::unique_ptr<HeadlessContext> GlTest::context_;
std::unique_ptr<RayCaster> GlTest::caster_;
std::uint64_t GlTest::uploaded_ = 0;

void GlTest::SetUpTestSuite() {
  context_ = std::make_unique<HeadlessContext>();
  caster_ = std::make_unique<RayCaster>();
  uploaded_ = 0;
}

void GlTest::TearDownTestSuite() {
  caster_.reset();
  context_.reset();
}

void GlTest::TearDown() { EXPECT_EQ(gl::pendingErrors(), ""); }

Image GlTest::render(const Volume& volume, const TransferFunction& tf,
                     const RenderSettings& settings, const Camera& camera, int width, int height) {
  if (uploaded_ != volume.id.value()) {
    caster_->setVolume(volume);
    uploaded_ = volume.id.value();
  }
  gl::OffscreenTarget target(width, height);
  Image img;
  img.width = width;
  img.height = height;
  img.stats =
      caster_->render(tf, settings, camera, {target.framebuffer(), 0, 0, width, height}, true);
  img.rgba = target.readPixels();
  EXPECT_EQ(gl::pendingErrors(), "");
  // No setting, however extreme, may give a pixel that is not a number (docs/robustness.md).
  std::size_t notFinite = 0;
  for (const float v : img.rgba) {
    notFinite += std::isfinite(v) ? 0 : 1;
  }
  EXPECT_EQ(notFinite, 0u) << "values that are NaN or infinite in a " << width << "x" << height
                           << " render of " << volume.source;
  return img;
}

double maxAbsDiff(const Image& a, const Image& b, bool withAlpha) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    if (!withAlpha && i % 4 == 3) {
      continue;
    }
    m = std::max(m, static_cast<double>(std::abs(a.rgba[i] - b.rgba[i])));
  }
  return m;
}

double rmse(const Image& a, const Image& b) {
  double s = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    if (i % 4 == 3) {
      continue;
    }
    const double d = a.rgba[i] - b.rgba[i];
    s += d * d;
    ++n;
  }
  return std::sqrt(s / static_cast<double>(n));
}

TransferFunction marschnerLobbBand() {
  // The preset file it stands for, so the tests and the app mean the same band.
  return loadPreset(TFS_SOURCE_DIR "/resources/presets/marschner-lobb-band.json");
}

Camera axisCamera() {
  Camera c;
  c.azimuth = 0.0;
  c.elevation = 0.0;
  c.projection = Projection::Orthographic;
  return c;
}

}  // namespace tfs::test
