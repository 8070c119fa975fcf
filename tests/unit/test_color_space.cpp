// ParaView's Lab and Diverging colour interpolation, against values ParaView 5.11's own
// vtkColorTransferFunction gives (pvpython: SetColorSpaceToLab / ToDiverging, AddRGBPoint,
// GetColor), and the resampling that reproduces them in TF Studio's linear-RGB colour curve.
#include <gtest/gtest.h>

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>

#include "renderer/formats/tf/color_space.h"

namespace tfs {
namespace {

struct Expected {
  double t;
  glm::dvec3 rgb;
};

void expectCurve(ColorSpace space, const glm::dvec3& a, const glm::dvec3& b,
                 std::initializer_list<Expected> values) {
  for (const Expected& e : values) {
    const glm::dvec3 got = interpolateColor(space, a, b, e.t);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(got[c], e.rgb[c], 0.5 / 255.0) << "t = " << e.t << " channel " << c;
    }
  }
}

// ParaView's cool-warm end colours.
constexpr glm::dvec3 kCool{0.23, 0.299, 0.754};
constexpr glm::dvec3 kWarm{0.706, 0.016, 0.15};

TEST(ColorSpace, LabFollowsParaView) {
  expectCurve(ColorSpace::Lab, kCool, kWarm,
              {{0.1, {0.355108, 0.281408, 0.690194}},
               {0.25, {0.466523, 0.253933, 0.596166}},
               {0.5, {0.580618, 0.203233, 0.443999}},
               {0.75, {0.653951, 0.139185, 0.29694}},
               {0.9, {0.687028, 0.082773, 0.20969}}});
  // Through a dark red, out of gamut on the way to a yellow (scaled back as VTK does).
  expectCurve(ColorSpace::Lab, {0.9, 0.1, 0.1}, {1.0, 1.0, 0.2},
              {{1.0 / 6.0, {0.93279, 0.337289, 0.111832}},
               {0.5, {0.980551, 0.623863, 0.141841}},
               {5.0 / 6.0, {1.0, 0.875212, 0.178909}}});
}

TEST(ColorSpace, DivergingFollowsParaViewWithWhiteBetweenTwoHues) {
  expectCurve(ColorSpace::Diverging, kCool, kWarm,
              {{0.1, {0.351025, 0.469244, 0.891082}},
               {0.25, {0.553194, 0.689038, 0.995441}},
               {0.5, {0.865395, 0.86541, 0.865396}},
               {0.75, {0.958269, 0.603014, 0.481926}},
               {0.9, {0.842222, 0.326598, 0.26729}}});
  // From black (no saturation: its hue is taken from the other end).
  expectCurve(ColorSpace::Diverging, {0.0, 0.0, 0.0}, {0.9, 0.1, 0.1},
              {{0.25, {0.270956, 0.218116, 0.206431}},
               {0.5, {0.565235, 0.353588, 0.309156}},
               {0.75, {0.809729, 0.360026, 0.282656}}});
}

// Resampled into linear-RGB stops, the curve stays within 1/255 of ParaView's everywhere, with
// few stops where the curve is nearly straight.
TEST(ColorSpace, ResampledStopsStayWithinOneLevel) {
  for (const ColorSpace space : {ColorSpace::Lab, ColorSpace::Diverging}) {
    const std::vector<ColorPoint> stops{{0.0, kCool}, {1.0, kWarm}};
    double error = 1.0;
    const std::vector<ColorPoint> out = resampleColors(space, stops, 0.5 / 255.0, &error);
    EXPECT_LE(error, 0.5 / 255.0);
    EXPECT_LE(out.size(), 80u) << "stops where the curve bends, not everywhere";
    EXPECT_EQ(out.front().rgb, kCool);
    EXPECT_EQ(out.back().rgb, kWarm);
    double worst = 0.0;
    for (int i = 0; i <= 1000; ++i) {
      const double x = i / 1000.0;
      const auto hi = std::upper_bound(out.begin(), out.end(), x,
                                       [](double v, const ColorPoint& p) { return v < p.x; });
      const auto b = hi == out.end() ? out.end() - 1 : hi;
      const auto a = b == out.begin() ? b : b - 1;
      const double u = b->x > a->x ? (x - a->x) / (b->x - a->x) : 0.0;
      const glm::dvec3 linear = (1.0 - u) * a->rgb + u * b->rgb;
      const glm::dvec3 d = glm::abs(linear - interpolateColor(space, kCool, kWarm, x));
      worst = std::max({worst, d.r, d.g, d.b});
    }
    EXPECT_LE(worst, 1.0 / 255.0) << "the largest deviation over 1001 values";
  }
  // A hostile map: many segments, colours far outside [0, 1], a NaN; bounded work and stops.
  std::vector<ColorPoint> many;
  for (int i = 0; i < 20000; ++i) {
    many.push_back(
        {static_cast<double>(i), {i % 2 == 0 ? 1e300 : -1e300, 0.5, i == 7 ? NAN : 0.1}});
  }
  const std::vector<ColorPoint> bounded = resampleColors(ColorSpace::Diverging, many, 0.5 / 255.0);
  EXPECT_LE(bounded.size(), many.size() + 8192u);
  // Linear RGB stays as it is.
  const std::vector<ColorPoint> rgb{{0.0, kCool}, {1.0, kWarm}};
  EXPECT_EQ(resampleColors(ColorSpace::Rgb, rgb, 0.5 / 255.0).size(), 2u);
}

}  // namespace
}  // namespace tfs
