#include "renderer/tf/tf_blend.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/common.hpp>

namespace tfs {

namespace {

double lerp(double a, double b, double u) { return a + (b - a) * u; }

/// The sorted union of two sets of knots (equal positions once).
template <typename P, typename X>
std::vector<double> unionOfKnots(const std::vector<P>& a, const std::vector<P>& b, X x) {
  std::vector<double> knots;
  knots.reserve(a.size() + b.size());
  for (const auto& p : a) {
    knots.push_back(x(p));
  }
  for (const auto& p : b) {
    knots.push_back(x(p));
  }
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
  return knots;
}

/// A piecewise-linear curve's value at `x`, end values held (the TF's own rule).
template <typename P, typename X, typename V>
auto curveAt(const std::vector<P>& points, double x, X px, V pv) {
  if (x <= px(points.front())) {
    return pv(points.front());
  }
  if (x >= px(points.back())) {
    return pv(points.back());
  }
  const auto hi = std::upper_bound(points.begin(), points.end(), x,
                                   [&](double v, const P& p) { return v < px(p); });
  const auto lo = hi - 1;
  const double t = (x - px(*lo)) / (px(*hi) - px(*lo));
  return pv(*lo) + (pv(*hi) - pv(*lo)) * t;
}

/// b moved to a's space and a's reference step.
TransferFunction alignedTo(const TransferFunction& a, TransferFunction b, double rangeLo,
                           double rangeHi) {
  if (b.space != a.space) {
    const auto toA = [&](double x) {
      return a.toTfX(b.toDataX(x, rangeLo, rangeHi), rangeLo, rangeHi);
    };
    const double scale = toA(1.0) - toA(0.0);
    if (scale > 0.0) {
      mapPositions(b, 0.0, toA(0.0), scale);
    }
    b.space = a.space;
  }
  if (b.referenceStep != a.referenceStep) {
    const auto convert = [&](double alpha) {
      return convertOpacity(alpha, b.referenceStep, a.referenceStep);
    };
    for (auto& p : b.opacity) {
      p.alpha = convert(p.alpha);
    }
    for (auto& g : b.gaussians) {
      g.height = convert(std::min(g.height, 1.0));
    }
    for (auto& w : b.widgets) {
      w.alpha = convert(w.alpha);
    }
    b.referenceStep = a.referenceStep;
  }
  return b;
}

std::vector<ColorPoint> blendColor(const TransferFunction& a, const TransferFunction& b, double u) {
  if (a.color.empty() && b.color.empty()) {
    return {};
  }
  std::vector<ColorPoint> out;
  for (const double x : unionOfKnots(a.color, b.color, [](const ColorPoint& p) { return p.x; })) {
    out.push_back({x, glm::mix(a.sampleColor(x), b.sampleColor(x), u)});
  }
  return out;
}

std::vector<OpacityPoint> blendOpacity(const TransferFunction& a, const TransferFunction& b,
                                       double u) {
  const auto px = [](const OpacityPoint& p) { return p.x; };
  const auto pa = [](const OpacityPoint& p) { return p.alpha; };
  const auto at = [&](const TransferFunction& tf, double x) {
    return tf.opacity.empty() ? 0.0 : curveAt(tf.opacity, x, px, pa);
  };
  std::vector<OpacityPoint> out;
  for (const double x : unionOfKnots(a.opacity, b.opacity, px)) {
    out.push_back({x, std::clamp(lerp(at(a, x), at(b, x), u), 0.0, 1.0)});
  }
  return out;
}

std::vector<GradientOpacityPoint> blendGradientOpacity(const TransferFunction& a,
                                                       const TransferFunction& b, double u) {
  if (a.gradientOpacity.empty() && b.gradientOpacity.empty()) {
    return {};
  }
  const auto pg = [](const GradientOpacityPoint& p) { return p.g; };
  std::vector<GradientOpacityPoint> out;
  for (const double g : unionOfKnots(a.gradientOpacity, b.gradientOpacity, pg)) {
    out.push_back({g, std::clamp(lerp(a.gradientFactor(g), b.gradientFactor(g), u), 0.0, 1.0)});
  }
  return out;
}

/// a's and b's items paired by index: a pair blended, one without a partner faded (`fade` scales
/// its opacity: by 1 − u for a's, by u for b's).
template <typename T, typename Blend, typename Fade>
std::vector<T> pairByIndex(const std::vector<T>& a, const std::vector<T>& b, double u, Blend blend,
                           Fade fade) {
  std::vector<T> out;
  const std::size_t n = std::max(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (i >= b.size()) {
      out.push_back(fade(a[i], 1.0 - u));
    } else if (i >= a.size()) {
      out.push_back(fade(b[i], u));
    } else {
      out.push_back(blend(a[i], b[i], u));
    }
  }
  return out;
}

TfWidget blendWidget(const TfWidget& a, const TfWidget& b, double u) {
  TfWidget w = a;
  double* const wa[] = {&w.v0, &w.v1, &w.g0, &w.g1, &w.c, &w.w, &w.cv, &w.cg, &w.sv, &w.sg};
  const double vb[] = {b.v0, b.v1, b.g0, b.g1, b.c, b.w, b.cv, b.cg, b.sv, b.sg};
  for (std::size_t i = 0; i < std::size(vb); ++i) {
    *wa[i] = lerp(*wa[i], vb[i], u);
  }
  w.rgb = glm::mix(a.rgb, b.rgb, u);
  w.alpha = lerp(a.alpha, b.alpha, u);
  return w;
}

}  // namespace

double convertOpacity(double alpha, double fromStep, double toStep) {
  if (alpha >= 1.0) {
    return 1.0;
  }
  return 1.0 - std::pow(1.0 - alpha, toStep / fromStep);
}

TransferFunction blendTransferFunctions(const TransferFunction& a, const TransferFunction& b,
                                        double u, double rangeLo, double rangeHi) {
  if (u <= 0.0) {
    return a;
  }
  if (u >= 1.0) {
    return b;
  }
  const TransferFunction bb = alignedTo(a, b, rangeLo, rangeHi);
  TransferFunction out = a;
  out.color = blendColor(a, bb, u);
  out.opacity = blendOpacity(a, bb, u);
  out.gradientOpacity = blendGradientOpacity(a, bb, u);
  out.gaussians = pairByIndex(
      a.gaussians, bb.gaussians, u,
      [](const GaussianBump& ga, const GaussianBump& gb, double t) {
        return GaussianBump{lerp(ga.center, gb.center, t), lerp(ga.width, gb.width, t),
                            lerp(ga.height, gb.height, t)};
      },
      [](GaussianBump g, double f) {
        g.height *= f;
        return g;
      });
  out.widgets = pairByIndex(a.widgets, bb.widgets, u, blendWidget, [](TfWidget w, double f) {
    w.alpha *= f;
    return w;
  });
  out.markChanged();
  return out;
}

}  // namespace tfs
