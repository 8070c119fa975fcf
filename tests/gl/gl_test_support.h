// GL test fixture: one headless context and ray caster per test suite, float renders, metrics.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "renderer/gpu/headless_context.h"
#include "renderer/gpu/ray_caster.h"
#include "renderer/volume/volume.h"

namespace tfs::test {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;  ///< bottom row first
  RenderStats stats;
  /// Pixel (i, j), j upward from the bottom row, channel c.
  float at(int i, int j, int c) const {
    return rgba[(static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(i)) *
                    4 +
                static_cast<std::size_t>(c)];
  }
};

double maxAbsDiff(const Image& a, const Image& b, bool withAlpha = true);
double rmse(const Image& a, const Image& b);

class GlTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite();
  static void TearDownTestSuite();
  void TearDown() override;

  /// Renders `volume` (uploaded when it changes) into a float target; asserts no GL error.
  static Image render(const Volume& volume, const TransferFunction& tf,
                      const RenderSettings& settings, const Camera& camera, int width, int height);

  static std::unique_ptr<HeadlessContext> context_;
  static std::unique_ptr<RayCaster> caster_;
  /// The id (Volume::id) of the volume the caster holds; 0: none, or not as render() uploads it.
  static std::uint64_t uploaded_;
};

/// The band TF, the VTK peer's default too, in data units 0..255 of the ML volume, read from
/// resources/presets/marschner-lobb-band.json.
TransferFunction marschnerLobbBand();
/// Camera straight down the z axis, orthographic.
Camera axisCamera();

}  // namespace tfs::test
