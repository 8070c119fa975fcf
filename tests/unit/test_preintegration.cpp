// Pre-integrated classification tables: closed forms (homogeneous segments, opacity correction
// off), the incremental build against the direct sum of the same model, and convergence to the
// integral of the piecewise-linear TF along a linear segment.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/tf/preintegration.h"
#include "renderer/tf/transfer_function.h"

using namespace tfs;

namespace {

BakeSettings rawBake() {
  BakeSettings b;
  b.opacityCorrection = false;
  b.associated = false;
  return b;
}

// A high-frequency TF: thin opacity spikes and a colour ramp, over values 0..255.
TransferFunction spikes() {
  TransferFunction tf;
  tf.color = {{0.0, {0.1, 0.2, 0.9}}, {128.0, {0.9, 0.8, 0.2}}, {255.0, {1.0, 0.1, 0.1}}};
  tf.opacity = {{0.0, 0.0},   {60.0, 0.0},  {62.0, 0.9},   {64.0, 0.0}, {120.0, 0.0},
                {121.0, 0.6}, {123.0, 0.0}, {200.0, 0.05}, {255.0, 0.3}};
  return tf;
}

std::array<double, 4> entry(const PreIntegratedTable& t, int front, int back) {
  const float* p = &t.rgba[(static_cast<std::size_t>(back) * t.size + front) * 4];
  return {p[0], p[1], p[2], p[3]};
}

// The model the table holds, summed directly: cells from `front` toward `back`, each constant
// (σ the mean of its ends, colour σ-weighted), of length L/Δ, composited front to back.
std::array<double, 4> directSum(const BakedTable& raw, int front, int back, double length,
                                bool associated) {
  auto sigma = [&](int i) { return -std::log1p(-static_cast<double>(raw.rgba[i * 4 + 3])); };
  std::array<double, 4> out{0, 0, 0, 0};
  if (front == back) {
    const double a = 1.0 - std::exp(-sigma(front) * length);
    for (int c = 0; c < 3; ++c) {
      out[c] = raw.rgba[front * 4 + c] * (associated ? a : 1.0);
    }
    out[3] = a;
    return out;
  }
  const int delta = std::abs(back - front);
  const int dir = back > front ? 1 : -1;
  const double l = length / delta;
  double trans = 1.0;
  for (int s = 0; s < delta; ++s) {
    const int a = front + s * dir;
    const int b = a + dir;
    const double sa = sigma(a);
    const double sb = sigma(b);
    const double cellSigma = 0.5 * (sa + sb);
    const double e = std::exp(-cellSigma * l);
    for (int c = 0; c < 3; ++c) {
      const double ca = raw.rgba[a * 4 + c];
      const double cb = raw.rgba[b * 4 + c];
      const double cellColour =
          associated && sa + sb > 0.0 ? (ca * sa + cb * sb) / (sa + sb) : 0.5 * (ca + cb);
      out[c] += associated ? trans * cellColour * (1.0 - e) : cellColour / delta;
    }
    trans *= e;
  }
  out[3] = 1.0 - trans;
  return out;
}

}  // namespace

TEST(PreIntegration, HomogeneousSegmentsAreExactAtAnyLength) {
  TransferFunction tf;
  tf.color = {{0.0, {0.2, 0.5, 0.9}}};
  tf.opacity = {{0.0, 0.3}};
  const BakedTable raw = tf.bake(32, 0.0, 1.0, rawBake(), 0.0, 1.0);
  for (const double length : {0.25, 1.0, 2.0, 7.5}) {
    const PreIntegratedTable t = preIntegrate(raw, length, true);
    const double a = 1.0 - std::pow(0.7, length);
    for (const auto& [i, j] : {std::pair{0, 0}, {3, 17}, {31, 0}, {12, 13}, {31, 31}}) {
      const auto e = entry(t, i, j);
      EXPECT_NEAR(e[3], a, 1e-6) << i << "," << j << " L " << length;
      EXPECT_NEAR(e[0], 0.2 * a, 1e-6);
      EXPECT_NEAR(e[2], 0.9 * a, 1e-6);
    }
  }
}

TEST(PreIntegration, WithoutOpacityCorrectionAHomogeneousSegmentHasTheTfOpacity) {
  TransferFunction tf;
  tf.color = {{0.0, {1.0, 1.0, 1.0}}};
  tf.opacity = {{0.0, 0.45}};
  const BakedTable raw = tf.bake(16, 0.0, 1.0, rawBake(), 0.0, 1.0);
  const PreIntegratedTable t = preIntegrate(raw, 1.0, true);  // L = 1: the "off" semantics
  EXPECT_NEAR(entry(t, 5, 9)[3], 0.45, 1e-6);
  EXPECT_NEAR(entry(t, 9, 5)[3], 0.45, 1e-6);
}

TEST(PreIntegration, IncrementalBuildEqualsTheDirectSum) {
  const BakedTable raw = spikes().bake(96, 0.0, 255.0, rawBake(), 0.0, 255.0);
  for (const bool associated : {true, false}) {
    for (const double length : {0.5, 2.0}) {
      const PreIntegratedTable t = preIntegrate(raw, length, associated);
      double worst = 0.0;
      for (int i = 0; i < raw.size; ++i) {
        for (int j = 0; j < raw.size; ++j) {
          const auto got = entry(t, i, j);
          const auto want = directSum(raw, i, j, length, associated);
          for (int c = 0; c < 4; ++c) {
            worst = std::max(worst, std::abs(got[c] - want[c]));
          }
        }
      }
      EXPECT_LT(worst, 2e-6) << "associated " << associated << " L " << length;
    }
  }
}

// The table converges to the emission-absorption integral of the piecewise-linear TF along a
// segment whose value runs linearly from front to back: integrated here with 20000 sub-steps.
TEST(PreIntegration, ConvergesToTheIntegralAlongALinearSegment) {
  const TransferFunction tf = spikes();
  const double length = 2.0;  // reference steps
  auto integral = [&](double f, double b) {
    constexpr int kSteps = 20000;
    const double h = length / kSteps;
    double trans = 1.0;
    std::array<double, 4> out{0, 0, 0, 0};
    for (int s = 0; s < kSteps; ++s) {
      const double v = f + (b - f) * (s + 0.5) / kSteps;
      const double sigma = -std::log1p(-tf.sampleOpacity(v));
      const double a = 1.0 - std::exp(-sigma * h);
      const glm::dvec3 c = tf.sampleColor(v);
      out[0] += trans * c.r * a;
      out[1] += trans * c.g * a;
      out[2] += trans * c.b * a;
      trans *= 1.0 - a;
    }
    out[3] = 1.0 - trans;
    return out;
  };
  double worst1024 = 0.0;
  double worst256 = 0.0;
  for (const int n : {256, 1024}) {
    const BakedTable raw = tf.bake(n, 0.0, 255.0, rawBake(), 0.0, 255.0);
    const PreIntegratedTable t = preIntegrate(raw, length, true);
    for (const auto& [f, b] : {std::pair{50.0, 70.0},
                               {70.0, 50.0},
                               {61.0, 62.5},
                               {10.0, 250.0},
                               {118.0, 125.0},
                               {200.0, 200.0},
                               {122.9, 40.0}}) {
      const auto got = lookupPreIntegrated(t, f, b);
      const auto want = integral(f, b);
      for (int c = 0; c < 4; ++c) {
        (n == 256 ? worst256 : worst1024) =
            std::max(n == 256 ? worst256 : worst1024, std::abs(got[c] - want[c]));
      }
    }
  }
  EXPECT_LT(worst1024, 5e-3);
  EXPECT_LT(worst1024, worst256) << "finer tables come closer";
}

TEST(PreIntegration, LookupAtEntriesReturnsThemAndInterpolatesBetween) {
  const BakedTable raw = spikes().bake(64, 0.0, 255.0, rawBake(), 0.0, 255.0);
  const PreIntegratedTable t = preIntegrate(raw, 1.0, true);
  const double du = 255.0 / 63.0;
  const auto e = lookupPreIntegrated(t, 10 * du, 20 * du);
  EXPECT_NEAR(e[3], entry(t, 10, 20)[3], 1e-6);
  const auto mid = lookupPreIntegrated(t, 10.5 * du, 20 * du);
  EXPECT_NEAR(mid[3], 0.5 * (entry(t, 10, 20)[3] + entry(t, 11, 20)[3]), 1e-6);
  // Outside the domain: clamped to the edge entries.
  EXPECT_NEAR(lookupPreIntegrated(t, -50.0, 400.0)[3], entry(t, 0, 63)[3], 1e-6);
}
