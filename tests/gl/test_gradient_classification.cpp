// Classification by value and gradient magnitude (docs/contract.md §6) on the GPU: closed forms on
// a linear ramp, skipping, MIP, a version-1 preset against its version-2 twin, the CPU reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>

#include "gl_test_support.h"
#include "renderer/core/error.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/volume/synthetic.h"
#include "tests/support/cpu_reference.h"

using namespace tfs;
using namespace tfs::test;

namespace {

// The ramp v = a·i + b along x (i the voxel index), constant along y and z, with anisotropic
// spacing. Its g is exactly a / s_x wherever p ± one voxel along x stays inside the box, and a
// ray down z keeps one (v, g) all along: each pixel is a homogeneous slab.
constexpr int kNx = 40;
constexpr int kNy = 6;
constexpr int kNz = 12;
constexpr double kA = 5.0;
constexpr double kB = -50.0;
const glm::dvec3 kSpacing{0.5, 1.0, 2.0};
constexpr double kG = kA / 0.5;              // a / s_x, per mm
constexpr double kLength = kNz * 2.0 / 0.5;  // the slab in voxels (the smallest spacing)
constexpr int kSize = 64;                    // image width and height

const Volume& ramp() {
  static const Volume v = [] {
    Volume r;
    r.dims = {kNx, kNy, kNz};
    r.spacing = kSpacing;
    r.type = VoxelType::Float32;
    r.data.resize(static_cast<std::size_t>(kNx) * kNy * kNz * sizeof(float));
    for (int z = 0; z < kNz; ++z) {
      for (int y = 0; y < kNy; ++y) {
        for (int x = 0; x < kNx; ++x) {
          const auto f = static_cast<float>(kA * x + kB);
          std::memcpy(r.data.data() + ((static_cast<std::size_t>(z) * kNy + y) * kNx + x) * 4, &f,
                      4);
        }
      }
    }
    r.updateRange();
    r.source = "ramp";
    return r;
  }();
  return v;
}

/// Where pixel (i, j) of the axis camera sees the ramp: its value, and whether its ray lies where
/// g = a / s_x (p ± one voxel along x inside the box, a voxel of margin besides) and inside y.
struct RampPixel {
  double v = 0.0;
  bool interior = false;
};
RampPixel rampPixel(int i, int j) {
  const CameraFrame f = resolveCamera(axisCamera(), ramp().extent(), kSize, kSize);
  const Ray ray = f.ray(i + 0.5, j + 0.5);
  const double u = ray.origin.x / kSpacing.x + kNx / 2.0;  // voxel coordinate, centres at i + 0.5
  const double uy = ray.origin.y / kSpacing.y + kNy / 2.0;
  RampPixel p;
  p.v = kA * (std::clamp(u, 0.5, kNx - 0.5) - 0.5) + kB;
  p.interior = u > 2.6 && u < kNx - 2.6 && uy > 0.5 && uy < kNy - 0.5;
  return p;
}

/// A TF whose 1D part is transparent (or `alpha1` flat, colour `c1`), plus `widgets`.
TransferFunction tfWith(std::vector<TfWidget> widgets, double alpha1 = 0.0,
                        glm::dvec3 c1 = glm::dvec3(0.2, 0.4, 0.9)) {
  TransferFunction tf;
  tf.name = "ramp test";
  tf.color = {{kB, c1}};
  tf.opacity = {{kB, alpha1}};
  tf.widgets = std::move(widgets);
  tf.markChanged();
  return tf;
}

TfWidget rectangle(double v0, double v1, double g0, double g1, glm::dvec3 rgb, double alpha) {
  TfWidget w;
  w.shape = WidgetShape::Rectangle;
  w.v0 = v0;
  w.v1 = v1;
  w.g0 = g0;
  w.g1 = g1;
  w.rgb = rgb;
  w.alpha = alpha;
  return w;
}

const char* orderName(Compositing c) {
  return c == Compositing::FrontToBack ? "front-to-back" : "back-to-front";
}

class GradientTf : public GlTest {
 protected:
  /// Renders the ramp in both orders at steps 0.3, 0.5 and 1.7 and checks every interior pixel
  /// against expected(v) = (Ĉ(v, g), α(v, g)), the classification of one sample at the
  /// reference step: the pixel is then Ĉ·(1 − (1 − α)^L). `tolerance`: the table's
  /// interpolation where the TF is not linear between its entries. Returns the pixels checked.
  int expectSlabs(const TransferFunction& tf, const std::function<glm::dvec4(double)>& expected,
                  double tolerance, const std::string& what) {
    int checked = 0;
    for (Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
      for (double step : {0.3, 0.5, 1.7}) {
        RenderSettings s;
        s.step = step;
        s.compositing = order;
        s.earlyTermination = false;
        const Image img = render(ramp(), tf, s, axisCamera(), kSize, kSize);
        for (int j = 0; j < kSize; ++j) {
          for (int i = 0; i < kSize; ++i) {
            const RampPixel p = rampPixel(i, j);
            if (!p.interior) {
              continue;
            }
            const glm::dvec4 e = expected(p.v);
            if (std::isnan(e.a)) {
              continue;  // where `expected` has no closed form
            }
            const double a = 1.0 - std::pow(1.0 - e.a, kLength);
            const std::string at = what + ", " + orderName(order) + ", step " +
                                   std::to_string(step) + ", v = " + std::to_string(p.v);
            bool ok = true;
            for (int c = 0; c < 3; ++c) {
              ok &= std::abs(img.at(i, j, c) - e[c] * a) <= tolerance;
              EXPECT_NEAR(img.at(i, j, c), e[c] * a, tolerance) << at << " channel " << c;
            }
            ok &= std::abs(img.at(i, j, 3) - a) <= tolerance;
            EXPECT_NEAR(img.at(i, j, 3), a, tolerance) << at << " alpha";
            if (!ok) {
              return checked;  // the first wrong pixel says enough
            }
            ++checked;
          }
        }
      }
    }
    EXPECT_GT(checked, 6 * 200) << what << ": too few interior pixels to mean anything";
    return checked;
  }
};

}  // namespace

TEST_F(GradientTf, TheRampsGradientIsAOverTheSpacingAndBoundsTheTable) {
  const BlockRanges blocks = computeBlockRanges(ramp());
  // Interior voxels have |D| = a / s_x exactly; the faces' half of it.
  EXPECT_DOUBLE_EQ(blocks.gradientMax, kG);
  const glm::dvec3 g = sampleGradient(ramp(), glm::dvec3(0.5, 0.5, 0.5));
  EXPECT_NEAR(g.x, kG, 1e-9);
  EXPECT_NEAR(g.y, 0.0, 1e-12);
  EXPECT_NEAR(g.z, 0.0, 1e-12);
}

TEST_F(GradientTf, ARectangleThatHoldsTheGradientIsAHomogeneousSlab) {
  const glm::dvec3 rgb(0.9, 0.6, 0.3);
  const TransferFunction holds = tfWith({rectangle(-1e4, 1e4, 0.5 * kG, 2.0 * kG, rgb, 0.05)});
  expectSlabs(
      holds, [&](double) { return glm::dvec4(rgb, 0.05); }, 1e-5, "holds g");
  // The same rectangle below g, and above it: nothing.
  const TransferFunction below = tfWith({rectangle(-1e4, 1e4, 0.0, 0.8 * kG, rgb, 0.05)});
  expectSlabs(
      below, [&](double) { return glm::dvec4(rgb, 0.0); }, 1e-6, "below g");
  const TransferFunction above = tfWith({rectangle(-1e4, 1e4, 1.2 * kG, 3.0 * kG, rgb, 0.05)});
  expectSlabs(
      above, [&](double) { return glm::dvec4(rgb, 0.0); }, 1e-6, "above g");
}

TEST_F(GradientTf, AGradientOpacityFactorScalesTheOneDimensionalOpacity) {
  const glm::dvec3 c1(0.3, 0.8, 0.5);
  TransferFunction tf = tfWith({}, 0.08, c1);
  // γ(g) linear from 0 at g = 0 to 1 at 4g: γ = 1/4 at the ramp's g.
  tf.gradientOpacity = {{0.0, 0.0}, {4.0 * kG, 1.0}};
  tf.markChanged();
  expectSlabs(
      tf, [&](double) { return glm::dvec4(c1, 0.08 * 0.25); }, 1e-5, "gamma 1/4");
}

TEST_F(GradientTf, AGaussianAtAKnownValueAndGradient) {
  const glm::dvec3 rgb(1.0, 0.5, 0.1);
  TfWidget w;
  w.shape = WidgetShape::Gaussian;
  w.cv = 40.0;
  w.cg = kG;
  w.sv = 25.0;
  w.sg = 0.3 * kG;
  w.rgb = rgb;
  w.alpha = 0.1;
  const TransferFunction tf = tfWith({w});
  // The table interpolates the Gaussian linearly between entries 0.19 data units apart: an
  // error below h²/8 · α/σv² = 6e-6 of an opacity.
  expectSlabs(
      tf,
      [&](double v) {
        const double d = (v - w.cv) / w.sv;
        return glm::dvec4(rgb, w.alpha * std::exp(-0.5 * d * d));
      },
      1e-4, "gaussian");
}

TEST_F(GradientTf, ARectangleUnitesWithTheOneDimensionalCurve) {
  const glm::dvec3 c1(0.2, 0.4, 0.9);
  const glm::dvec3 cw(1.0, 0.9, 0.2);
  TransferFunction tf = tfWith({rectangle(20.0, 80.0, 0.5 * kG, 2.0 * kG, cw, 0.06)}, 0.0, c1);
  // A 1D opacity linear over the ramp's range (so that its table is exact).
  tf.opacity = {{kB, 0.0}, {kA * (kNx - 1) + kB, 0.04}};
  tf.markChanged();
  const double entry = (ramp().range[1] - ramp().range[0]) / (kGradientTableValues - 1);
  const int checked = expectSlabs(
      tf,
      [&](double v) {
        const double a1 = 0.04 * (v - kB) / (kA * (kNx - 1));
        // Next to the rectangle's edges the table blends across one entry: not a closed form.
        if (std::abs(v - 20.0) < 2 * entry || std::abs(v - 80.0) < 2 * entry) {
          return glm::dvec4(std::nan(""));
        }
        const double aw = v >= 20.0 && v <= 80.0 ? 0.06 : 0.0;
        const double a = 1.0 - (1.0 - a1) * (1.0 - aw);
        const glm::dvec3 c = a1 + aw > 0.0 ? (a1 * c1 + aw * cw) / (a1 + aw) : c1;
        return glm::dvec4(c, a);
      },
      1e-5, "union");
  EXPECT_GT(checked, 0);
}

TEST_F(GradientTf, AKnissTriangleNarrowsTowardLowGradients) {
  const glm::dvec3 rgb(0.7, 0.2, 0.9);
  TfWidget w;
  w.shape = WidgetShape::Triangle;
  w.c = 50.0;
  w.w = 60.0;  // half width 60 at g1 = 2g: 30 at the ramp's g
  w.g0 = 0.0;
  w.g1 = 2.0 * kG;
  w.rgb = rgb;
  w.alpha = 0.08;
  const TransferFunction tf = tfWith({w});
  const double entry = (ramp().range[1] - ramp().range[0]) / (kGradientTableValues - 1);
  expectSlabs(
      tf,
      [&](double v) {
        const double d = std::abs(v - w.c);
        // The apex and the feet are kinks the table blends over one entry.
        if (d < 2 * entry || std::abs(d - 30.0) < 2 * entry) {
          return glm::dvec4(std::nan(""));
        }
        return glm::dvec4(rgb, d <= 30.0 ? w.alpha * (1.0 - d / 30.0) : 0.0);
      },
      1e-5, "triangle");
}

TEST_F(GradientTf, MipClassifiesTheLargestValueWithItsGradient) {
  const glm::dvec3 rgb(0.9, 0.6, 0.3);
  const TransferFunction tf = tfWith({rectangle(-1e4, 1e4, 0.5 * kG, 2.0 * kG, rgb, 0.4)});
  RenderSettings s;
  s.mode = RenderMode::MaximumIntensity;
  const Image img = render(ramp(), tf, s, axisCamera(), kSize, kSize);
  int checked = 0;
  for (int j = 0; j < kSize; ++j) {
    for (int i = 0; i < kSize; ++i) {
      if (!rampPixel(i, j).interior) {
        continue;
      }
      for (int c = 0; c < 3; ++c) {
        ASSERT_NEAR(img.at(i, j, c), rgb[c] * 0.4, 1e-6);  // associated, no compositing
      }
      ASSERT_NEAR(img.at(i, j, 3), 0.4, 1e-6);
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
}

TEST_F(GradientTf, PreIntegrationWithWidgetsIsRefusedAndSaysWhy) {
  RenderSettings s;
  s.classification = Classification::PreIntegrated;
  const TransferFunction tf = tfWith({rectangle(0, 100, 0, 100, glm::dvec3(1.0), 0.5)});
  try {
    render(ramp(), tf, s, axisCamera(), 8, 8);
    FAIL() << "pre-integration with widgets rendered";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pre-integrated classification does not take"),
              std::string::npos)
        << e.what();
  }
}

namespace {
class GradientMarschner : public GlTest {
 protected:
  static const Volume& ml() {
    static const Volume v = makeSynthetic("synthetic:marschner-lobb:32");
    return v;
  }
  /// The band TF with a gradient-opacity curve and a triangle and a Gaussian over the arches.
  static TransferFunction widgetTf() {
    TransferFunction tf = marschnerLobbBand();
    tf.gradientOpacity = {{0.0, 0.2}, {4.0, 1.0}};
    TfWidget t;
    t.shape = WidgetShape::Triangle;
    // Continuous over every g a sample has (g0 = 0, g1 above the volume's largest): the table
    // then blends no step, and GPU and CPU agree to the table's interpolation.
    t.c = 180.0;
    t.g0 = 0.0;
    t.g1 = 1000.0;
    t.w = 40.0 * t.g1 / 12.0;
    t.rgb = {1.0, 0.3, 0.1};
    t.alpha = 0.3;
    TfWidget g;
    g.shape = WidgetShape::Gaussian;
    g.cv = 90.0;
    g.cg = 6.0;
    g.sv = 15.0;
    g.sg = 2.0;
    g.rgb = {0.1, 0.9, 0.4};
    g.alpha = 0.25;
    tf.widgets = {t, g};
    tf.markChanged();
    return tf;
  }
};
}  // namespace

TEST_F(GradientMarschner, SkippingOnAndOffGiveTheSameImage) {
  // The band with a rectangle and a triangle inside its values, and one rectangle over every value
  // but only the steepest gradients: blocks are then skipped by their gradient range alone.
  TransferFunction band = marschnerLobbBand();
  band.gradientOpacity = {{0.0, 0.2}, {4.0, 1.0}};
  band.widgets = {rectangle(130.0, 146.0, 3.0, 8.0, {0.2, 0.5, 1.0}, 0.2)};
  TfWidget t;
  t.shape = WidgetShape::Triangle;
  t.c = 120.0;
  t.w = 12.0;
  t.g0 = 2.0;
  t.g1 = 12.0;
  t.rgb = {1.0, 0.3, 0.1};
  t.alpha = 0.3;
  band.widgets.push_back(t);
  band.markChanged();
  const double gMax = computeBlockRanges(ml()).gradientMax;
  const TransferFunction steep =
      tfWith({rectangle(-1e4, 1e4, 0.8 * gMax, 2.0 * gMax, {1.0, 1.0, 1.0}, 0.5)});
  for (const auto& [tf, shading] :
       {std::pair{band, false}, std::pair{band, true}, std::pair{steep, false}}) {
    RenderSettings on;
    on.shading.enabled = shading;
    RenderSettings off = on;
    off.emptySpaceSkipping = false;
    const Image a = render(ml(), tf, on, Camera{}, 48, 48);
    const Image b = render(ml(), tf, off, Camera{}, 48, 48);
    EXPECT_EQ(maxAbsDiff(a, b), 0.0) << "shading " << shading;
    std::cout << tf.widgets.size() << " widgets, shading " << shading << ": "
              << a.stats.samplesSkipped << " samples skipped of "
              << a.stats.samples + a.stats.samplesSkipped << "\n";
    EXPECT_GT(a.stats.samplesSkipped, 0u);
  }
}

TEST_F(GradientMarschner, TheGpuMatchesTheCpuReference) {
  const TransferFunction tf = widgetTf();
  for (Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
    RenderSettings s;
    s.earlyTermination = false;
    s.emptySpaceSkipping = false;
    s.compositing = order;
    const Image gpu = render(ml(), tf, s, Camera{}, 40, 40);
    double worst = 0.0;
    for (int j = 0; j < 40; ++j) {
      for (int i = 0; i < 40; ++i) {
        const ReferenceResult r = referencePixel(ml(), tf, s, Camera{}, 40, 40, i, j);
        for (int c = 0; c < 4; ++c) {
          worst = std::max(worst, std::abs(r.rgba[c] - gpu.at(i, j, c)));
        }
      }
    }
    std::cout << "2D TF on Marschner-Lobb, " << orderName(order) << ": max |GPU - CPU| = " << worst
              << "\n";
    EXPECT_LE(worst, 2e-3);
  }
}

TEST_F(GradientMarschner, AVersionOnePresetAndItsVersionTwoTwinRenderIdentically) {
  nlohmann::json doc = presetToJson(marschnerLobbBand());
  ASSERT_EQ(doc["version"], 1);
  const TransferFunction one = presetFromJson(doc, "one.json");
  doc["version"] = 2;
  const TransferFunction two = presetFromJson(doc, "two.json");
  EXPECT_FALSE(two.usesGradient());
  RenderSettings s;
  s.shading.enabled = true;
  EXPECT_EQ(
      maxAbsDiff(render(ml(), one, s, Camera{}, 48, 48), render(ml(), two, s, Camera{}, 48, 48)),
      0.0);
}
