// Shadows and single scattering (docs/contract.md §7) on the GPU: the three closed forms of a
// homogeneous slab (exact mode, and the light volume within its error), the phase factor, the
// light's two frames, shadows off as before, and the CPU reference on a sphere over a plane and on
// the Marschner–Lobb volume. The light volume against the exact mode: test_shadow_volume.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>

#include "gl_test_support.h"
#include "renderer/core/error.h"
#include "renderer/volume/synthetic.h"
#include "tests/support/cpu_reference.h"

using namespace tfs;
using namespace tfs::test;

namespace {

// A slab of 9 x 9 x 8 voxels of one value seen down z: the centre ray crosses D = 8 voxels, and
// every sample on it lies h = 4.5 voxels from the faces along x and y.
constexpr int kSide = 9;
constexpr int kDepth = 8;
constexpr int kPixels = 17;  // odd: the centre pixel's ray is the slab's axis
constexpr double kAlpha = 0.1;
const glm::dvec3 kColour{1.0, 0.5, 0.25};

/// A float volume of `dims`, each voxel `value(x, y, z)`.
template <typename F>
Volume floatVolume(std::array<int, 3> dims, F value, const char* name) {
  Volume v;
  v.dims = dims;
  v.type = VoxelType::Float32;
  v.data.resize(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2] * sizeof(float));
  std::size_t at = 0;
  for (int z = 0; z < dims[2]; ++z) {
    for (int y = 0; y < dims[1]; ++y) {
      for (int x = 0; x < dims[0]; ++x) {
        const auto f = static_cast<float>(value(x, y, z));
        std::memcpy(v.data.data() + at, &f, sizeof f);
        at += sizeof f;
      }
    }
  }
  v.updateRange();
  v.source = name;
  return v;
}

const Volume& slab() {
  static const Volume v = floatVolume(
      {kSide, kSide, kDepth}, [](int, int, int) { return 1.0; }, "slab");
  return v;
}

TransferFunction flat(double alpha, glm::dvec3 rgb) {
  TransferFunction tf;
  tf.name = "flat";
  tf.color = {{0.0, rgb}};
  tf.opacity = {{0.0, alpha}};
  tf.markChanged();
  return tf;
}

RenderSettings shadowed(const char* light, double step, Compositing order) {
  RenderSettings s;
  s.step = step;
  s.compositing = order;
  s.shadows.enabled = true;
  s.shadows.mode = ShadowMode::Exact;
  s.shadows.light = *parseLight(light);
  return s;
}

const char* orderName(Compositing c) {
  return c == Compositing::FrontToBack ? "front-to-back" : "back-to-front";
}

class ShadowTest : public GlTest {
 protected:
  /// The centre pixel in both orders at steps 0.5 and 0.25 against the continuous `expected`
  /// brightness (times Ĉ) within `tolerance`, and (exact mode) against the CPU model of the same
  /// discrete march within 1e-5.
  void expectCentre(const char* light, double anisotropy, double expected,
                    ShadowMode mode = ShadowMode::Exact, double tolerance = 2e-3) {
    const double kappa = -std::log1p(-kAlpha);
    const double alpha = 1.0 - std::exp(-kappa * kDepth);
    const TransferFunction tf = flat(kAlpha, kColour);
    for (Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
      for (double step : {0.5, 0.25}) {
        RenderSettings s = shadowed(light, step, order);
        s.shadows.anisotropy = anisotropy;
        s.shadows.mode = mode;
        const Image img = render(slab(), tf, s, axisCamera(), kPixels, kPixels);
        const int c = kPixels / 2;
        const ReferenceResult cpu =
            referencePixel(slab(), tf, s, axisCamera(), kPixels, kPixels, c, c);
        const std::string at = std::string(light) + ", G " + std::to_string(anisotropy) + ", " +
                               orderName(order) + ", step " + std::to_string(step) + ", " +
                               nameOf(kShadowModeNames, mode);
        for (int ch = 0; ch < 3; ++ch) {
          EXPECT_NEAR(img.at(c, c, ch), kColour[ch] * expected, tolerance)
              << at << " channel " << ch;
          if (mode == ShadowMode::Exact) {
            EXPECT_NEAR(img.at(c, c, ch), cpu.rgba[ch], 1e-5)
                << at << " channel " << ch << " (CPU)";
          }
        }
        worst_ = std::max(worst_, std::abs(img.at(c, c, 0) - kColour[0] * expected));
        EXPECT_NEAR(img.at(c, c, 3), alpha, 2e-3) << at << " alpha";
      }
    }
  }
  double worst_ = 0.0;  ///< the largest error of expectCentre's red channel so far
};

}  // namespace

TEST_F(ShadowTest, AHeadlightDimsEachSampleByTheWayBackOut) {
  // I = Ĉ·[k_a·(1 − e^(−κD)) + k_d·(1 − e^(−2κD))/2].
  const double k = -std::log1p(-kAlpha);
  const double ka = 0.3;
  expectCentre(
      "camera:0,0", 0.0,
      ka * (1.0 - std::exp(-k * kDepth)) + (1.0 - ka) * (1.0 - std::exp(-2.0 * k * kDepth)) / 2.0);
}

TEST_F(ShadowTest, ALightStraightBehindLightsEverySampleThroughTheWholeSlab) {
  // I = Ĉ·[k_a·(1 − e^(−κD)) + k_d·κD·e^(−κD)].
  const double k = -std::log1p(-kAlpha);
  const double ka = 0.3;
  expectCentre(
      "camera:180,0", 0.0,
      ka * (1.0 - std::exp(-k * kDepth)) + (1.0 - ka) * k * kDepth * std::exp(-k * kDepth));
}

TEST_F(ShadowTest, ALightFromTheSideDimsTheAxisByItsDistanceFromTheFace) {
  // I = Ĉ·(1 − e^(−κD))·(k_a + k_d·e^(−κh)), h = 4.5 voxels, whichever side.
  const double k = -std::log1p(-kAlpha);
  const double ka = 0.3;
  const double lit = ka + (1.0 - ka) * std::exp(-k * kSide / 2.0);
  expectCentre("camera:90,0", 0.0, (1.0 - std::exp(-k * kDepth)) * lit);
  expectCentre("camera:0,90", 0.0, (1.0 - std::exp(-k * kDepth)) * lit);
}

TEST_F(ShadowTest, TheLightVolumeMeetsTheThreeClosedFormsWithinItsError) {
  // The light volume holds T_L at the voxel centres of this small slab (the grid is the voxel
  // grid), exactly for lights along an axis; between them it interpolates e^(−κu) linearly, and
  // the samples within half a voxel of the face the light enters take the edge texel's value:
  // measured 1e-3 at most, so the exact mode's 2e-3 holds.
  const double k = -std::log1p(-kAlpha);
  const double ka = 0.3;
  const double d = kDepth;
  const double tol = 2e-3;
  expectCentre("camera:0,0", 0.0,
               ka * (1.0 - std::exp(-k * d)) + (1.0 - ka) * (1.0 - std::exp(-2.0 * k * d)) / 2.0,
               ShadowMode::Volume, tol);
  expectCentre("camera:180,0", 0.0,
               ka * (1.0 - std::exp(-k * d)) + (1.0 - ka) * k * d * std::exp(-k * d),
               ShadowMode::Volume, tol);
  const double lit = ka + (1.0 - ka) * std::exp(-k * kSide / 2.0);
  expectCentre("camera:90,0", 0.0, (1.0 - std::exp(-k * d)) * lit, ShadowMode::Volume, tol);
  expectCentre("camera:0,90", 0.0, (1.0 - std::exp(-k * d)) * lit, ShadowMode::Volume, tol);
  std::cout << "light volume, slab closed forms: largest error " << worst_ << "\n";
}

TEST_F(ShadowTest, AnisotropyScalesTheBacklitSlabByThePhaseFactor) {
  // G = 0.5 with the light straight behind: μ = 1, P = (1 + G)/(1 − G)² = 6.
  const double k = -std::log1p(-kAlpha);
  const double ka = 0.3;
  const double g = 0.5;
  const double p = (1.0 + g) / ((1.0 - g) * (1.0 - g));
  EXPECT_NEAR(phaseFactor(g, 1.0), p, 1e-12);
  EXPECT_NEAR(phaseFactor(g, -1.0), (1.0 - g) / ((1.0 + g) * (1.0 + g)), 1e-12);
  EXPECT_DOUBLE_EQ(phaseFactor(0.0, 0.3), 1.0);
  expectCentre(
      "camera:180,0", g,
      ka * (1.0 - std::exp(-k * kDepth)) + (1.0 - ka) * p * k * kDepth * std::exp(-k * kDepth));
}

TEST_F(ShadowTest, AWorldLightEqualsTheSameCameraLight) {
  const Volume ml = makeSynthetic("synthetic:marschner-lobb:24");
  const TransferFunction tf = marschnerLobbBand();
  // The axis camera looks down −z with x to the right: camera:90,0 is world +x, camera:0,0 +z.
  for (const auto& [camera, world] :
       {std::pair{"camera:90,0", "world:1,0,0"}, std::pair{"camera:0,0", "world:0,0,2"}}) {
    const RenderSettings a = shadowed(camera, 0.5, Compositing::FrontToBack);
    const RenderSettings b = shadowed(world, 0.5, Compositing::FrontToBack);
    EXPECT_LE(maxAbsDiff(render(ml, tf, a, axisCamera(), 32, 32),
                         render(ml, tf, b, axisCamera(), 32, 32)),
              1e-6)
        << camera << " against " << world;
  }
}

TEST_F(ShadowTest, OffTheyChangeNothing) {
  const Volume ml = makeSynthetic("synthetic:marschner-lobb:24");
  const TransferFunction tf = marschnerLobbBand();
  RenderSettings plain;
  RenderSettings idle = plain;
  idle.shadows.light = *parseLight("world:1,2,3");
  idle.shadows.ambient = 0.9;
  idle.shadows.anisotropy = 0.7;
  for (bool shading : {false, true}) {
    plain.shading.enabled = shading;
    idle.shading.enabled = shading;
    EXPECT_EQ(
        maxAbsDiff(render(ml, tf, plain, Camera{}, 40, 40), render(ml, tf, idle, Camera{}, 40, 40)),
        0.0)
        << "shading " << shading;
  }
}

TEST_F(ShadowTest, ASphereShadowsThePlaneBelowItAsTheCpuReferenceDoes) {
  // A sphere of radius 5 above a plate three voxels thick, lit obliquely from above (x up 1 in
  // 2): the box spans the middle 18 pixels of the 32.
  const Volume scene = floatVolume(
      {32, 32, 32},
      [](int x, int y, int z) {
        const double dx = x - 15.5;
        const double dy = y - 15.5;
        const double dz = z - 20.0;
        return (dx * dx + dy * dy + dz * dz <= 25.0 || (z >= 4 && z <= 6)) ? 1.0 : 0.0;
      },
      "sphere over a plate");
  TransferFunction tf;
  tf.name = "solid";
  tf.color = {{0.0, glm::dvec3(1.0)}};
  tf.opacity = {{0.0, 0.0}, {0.5, 0.0}, {1.0, 0.4}};
  tf.markChanged();
  const int size = 32;
  for (Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
    const RenderSettings s = shadowed("world:1,0,2", 0.5, order);
    const Image gpu = render(scene, tf, s, axisCamera(), size, size);
    double worst = 0.0;
    for (int j = 0; j < size; j += 3) {
      for (int i = 0; i < size; i += 3) {
        const ReferenceResult r = referencePixel(scene, tf, s, axisCamera(), size, size, i, j);
        for (int c = 0; c < 4; ++c) {
          worst = std::max(worst, std::abs(r.rgba[c] - gpu.at(i, j, c)));
        }
      }
    }
    std::cout << "sphere over a plate, " << orderName(order) << ": max |GPU - CPU| = " << worst
              << "\n";
    EXPECT_LE(worst, 2e-3);
    if (order == Compositing::FrontToBack) {
      // The shadow falls on the plate 7.5 voxels from the sphere's foot away from the light
      // (toward −x: 4 pixels to the left), not as far to the right.
      const double shadowed = gpu.at(size / 2 - 4, size / 2, 0);
      const double open = gpu.at(size / 2 + 4, size / 2, 0);
      EXPECT_LT(shadowed, 0.8 * open) << "in the shadow " << shadowed << ", in the open " << open;
    }
  }
}

TEST_F(ShadowTest, TheMarschnerLobbVolumeMatchesTheCpuReference) {
  const Volume ml = makeSynthetic("synthetic:marschner-lobb:24");
  const TransferFunction tf = marschnerLobbBand();
  const RenderSettings s = shadowed("camera:-60,40", 0.5, Compositing::FrontToBack);
  const int size = 24;
  const Image gpu = render(ml, tf, s, Camera{}, size, size);
  double worst = 0.0;
  for (int j = 0; j < size; j += 2) {
    for (int i = 0; i < size; i += 2) {
      const ReferenceResult r = referencePixel(ml, tf, s, Camera{}, size, size, i, j);
      for (int c = 0; c < 4; ++c) {
        worst = std::max(worst, std::abs(r.rgba[c] - gpu.at(i, j, c)));
      }
    }
  }
  std::cout << "Marschner-Lobb, light camera:-60,40: max |GPU - CPU| = " << worst << "\n";
  EXPECT_LE(worst, 2e-3);
}

TEST_F(ShadowTest, PreIntegrationAndTooFineAStepAreRefusedClearly) {
  const TransferFunction tf = flat(kAlpha, kColour);
  RenderSettings pre = shadowed("camera:0,0", 0.5, Compositing::FrontToBack);
  pre.classification = Classification::PreIntegrated;
  try {
    render(slab(), tf, pre, axisCamera(), 8, 8);
    FAIL() << "pre-integration with shadows rendered";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shadows take post-classification"), std::string::npos)
        << e.what();
  }
  const Volume big = makeSynthetic("synthetic:constant:60,60,60:1");
  try {
    render(big, tf, shadowed("camera:0,0", 0.05, Compositing::FrontToBack), axisCamera(), 4, 4);
    FAIL() << "a step too fine for the shadow loops rendered";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exact shadows march a shadow ray"), std::string::npos)
        << e.what();
  }
}
