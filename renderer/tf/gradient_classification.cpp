// Classification by value and gradient magnitude (docs/contract.md §6): the gradient-opacity curve,
// the 2D widgets, their union with the 1D curves, and the 2D table baked from them.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/core/text_util.h"
#include "renderer/tf/transfer_function.h"

namespace tfs {

const char* widgetShapeName(WidgetShape shape) {
  switch (shape) {
    case WidgetShape::Rectangle:
      return "rectangle";
    case WidgetShape::Triangle:
      return "triangle";
    case WidgetShape::Gaussian:
      return "gaussian";
  }
  return "rectangle";
}

double TfWidget::opacityAt(double v, double g) const {
  switch (shape) {
    case WidgetShape::Rectangle:
      return v >= v0 && v <= v1 && g >= g0 && g <= g1 ? alpha : 0.0;
    case WidgetShape::Triangle: {
      if (!(g >= g0 && g <= g1)) {
        return 0.0;
      }
      // The half width grows linearly with g, from 0 at g = 0 to w at g1 (Kniss et al. 2002).
      const double half = w * g / g1;
      const double d = std::abs(v - c);
      return half > 0.0 && d <= half ? alpha * (1.0 - d / half) : 0.0;
    }
    case WidgetShape::Gaussian: {
      const double dv = (v - cv) / sv;
      const double dg = (g - cg) / sg;
      return alpha * std::exp(-0.5 * (dv * dv + dg * dg));
    }
  }
  return 0.0;
}

std::array<double, 4> TfWidget::bounds() const {
  switch (shape) {
    case WidgetShape::Rectangle:
      return {v0, v1, g0, g1};
    case WidgetShape::Triangle:
      return {c - w, c + w, g0, g1};
    case WidgetShape::Gaussian:
      return {cv - 4.0 * sv, cv + 4.0 * sv, cg - 4.0 * sg, cg + 4.0 * sg};
  }
  return {v0, v1, g0, g1};
}

void TfWidget::translate(double dv, double dg) {
  v0 += dv;
  v1 += dv;
  c += dv;
  cv += dv;
  g0 += dg;
  g1 += dg;
  cg += dg;
}

double TransferFunction::gradientFactor(double g) const {
  if (gradientOpacity.empty()) {
    return 1.0;
  }
  if (g <= gradientOpacity.front().g) {
    return gradientOpacity.front().factor;
  }
  if (g >= gradientOpacity.back().g) {
    return gradientOpacity.back().factor;
  }
  auto hi =
      std::upper_bound(gradientOpacity.begin(), gradientOpacity.end(), g,
                       [](double value, const GradientOpacityPoint& p) { return value < p.g; });
  auto lo = hi - 1;
  const double t = (g - lo->g) / (hi->g - lo->g);
  return lo->factor + (hi->factor - lo->factor) * t;
}

glm::dvec4 TransferFunction::sample2D(double x, double g) const {
  const glm::dvec3 c1 = sampleColor(x);
  if (!usesGradient()) {
    return {c1, sampleOpacity(x)};
  }
  const double a1 = sampleOpacity(x) * gradientFactor(g);
  double transmit = 1.0 - a1;
  double weight = a1;
  glm::dvec3 colour = c1 * a1;
  for (const TfWidget& w : widgets) {
    const double aw = std::clamp(w.opacityAt(x, g), 0.0, 1.0);
    transmit *= 1.0 - aw;
    weight += aw;
    colour += w.rgb * aw;
  }
  return {weight > 0.0 ? colour / weight : c1, std::clamp(1.0 - transmit, 0.0, 1.0)};
}

namespace {

/// The columns [first, last] of the increasing positions `xs` that may lie in [lo, hi], one more
/// each side (the test inside is the widget's own, so a superset is enough); first > last when
/// none.
std::pair<std::size_t, std::size_t> coveredColumns(const std::vector<double>& xs, double lo,
                                                   double hi) {
  const auto a = std::lower_bound(xs.begin(), xs.end(), lo);
  const auto b = std::upper_bound(xs.begin(), xs.end(), hi);
  const auto first = static_cast<std::size_t>(std::max<std::ptrdiff_t>(a - xs.begin() - 1, 0));
  const auto last = static_cast<std::size_t>(
      std::min<std::ptrdiff_t>(b - xs.begin(), static_cast<std::ptrdiff_t>(xs.size()) - 1));
  return {first, b == xs.begin() ? 0 : last};
}

/// Where a widget's opacity may be above 0 (a Gaussian's beyond 9σ is below 3e-18 of its α).
std::array<double, 4> widgetSupport(const TfWidget& w) {
  if (w.shape == WidgetShape::Gaussian) {
    return {w.cv - 9.0 * w.sv, w.cv + 9.0 * w.sv, w.cg - 9.0 * w.sg, w.cg + 9.0 * w.sg};
  }
  return w.bounds();
}

}  // namespace

BakedTable2D TransferFunction::bake2D(int nv, int ng, double lo, double hi, double gHi,
                                      const BakeSettings& settings, double rangeLo,
                                      double rangeHi) const {
  BakedTable2D table;
  table.nv = std::max(nv, 2);
  table.ng = std::max(ng, 2);
  table.lo = lo;
  table.hi = hi;
  table.gHi = gHi;
  const auto cols = static_cast<std::size_t>(table.nv);
  const auto rows = static_cast<std::size_t>(table.ng);
  table.rgba.assign(cols * rows * 4, 0.0f);
  const double exponent = settings.step / settings.referenceStep;
  // The 1D curves once per column and γ once per row.
  std::vector<double> xs(cols);
  std::vector<glm::dvec4> column(cols);
  for (std::size_t i = 0; i < cols; ++i) {
    const double v = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(cols - 1);
    xs[i] = toTfX(v, rangeLo, rangeHi);
    column[i] = sample(xs[i]);
  }
  std::vector<double> gs(rows);
  for (std::size_t j = 0; j < rows; ++j) {
    gs[j] = gHi * static_cast<double>(j) / static_cast<double>(rows - 1);
  }
  // Each entry's union (sample2D's terms, in its order): the 1D term first, then each widget
  // over the entries it covers only, so that a bake costs per covered entry, not per entry ×
  // widget (a thousand small widgets cost what their areas add up to).
  std::vector<double> transmit(cols * rows);
  std::vector<double> weight(cols * rows);
  std::vector<glm::dvec3> colour(cols * rows);
  for (std::size_t j = 0; j < rows; ++j) {
    const double gamma = gradientFactor(gs[j]);
    for (std::size_t i = 0; i < cols; ++i) {
      const double a1 = column[i].a * gamma;
      transmit[j * cols + i] = 1.0 - a1;
      weight[j * cols + i] = a1;
      colour[j * cols + i] = glm::dvec3(column[i]) * a1;
    }
  }
  const bool sorted = std::is_sorted(xs.begin(), xs.end());
  std::vector<double> gaussColumn(cols);
  for (const TfWidget& w : widgets) {
    const std::array<double, 4> b = widgetSupport(w);
    const auto [i0, i1] =
        sorted ? coveredColumns(xs, b[0], b[1]) : std::pair<std::size_t, std::size_t>{0, cols - 1};
    const auto [j0, j1] = coveredColumns(gs, b[2], b[3]);
    const bool gaussian = w.shape == WidgetShape::Gaussian;
    if (gaussian) {
      // Separable: exp over v once per column and over g once per row, not one per entry.
      for (std::size_t i = i0; i <= i1; ++i) {
        const double d = (xs[i] - w.cv) / w.sv;
        gaussColumn[i] = std::exp(-0.5 * d * d);
      }
    }
    for (std::size_t j = j0; j <= j1; ++j) {
      const double dg = (gs[j] - w.cg) / w.sg;
      const double gaussRow = gaussian ? w.alpha * std::exp(-0.5 * dg * dg) : 0.0;
      for (std::size_t i = i0; i <= i1; ++i) {
        const double raw = gaussian ? gaussRow * gaussColumn[i] : w.opacityAt(xs[i], gs[j]);
        const double aw = std::clamp(raw, 0.0, 1.0);
        const std::size_t e = j * cols + i;
        transmit[e] *= 1.0 - aw;
        weight[e] += aw;
        colour[e] += w.rgb * aw;
      }
    }
  }
  for (std::size_t e = 0; e < cols * rows; ++e) {
    double a = std::clamp(1.0 - transmit[e], 0.0, 1.0);
    if (a <= 0.0) {
      continue;  // the entry stays (0, 0, 0, 0), associated or not, as bake() writes it
    }
    if (settings.opacityCorrection) {
      a = a >= 1.0 ? 1.0 : -std::expm1(exponent * std::log1p(-a));
    }
    const glm::dvec3 hat = weight[e] > 0.0 ? colour[e] / weight[e] : glm::dvec3(column[e % cols]);
    const glm::dvec3 c = settings.associated ? hat * a : hat;
    float* out = table.rgba.data() + e * 4;
    out[0] = static_cast<float>(c.r);
    out[1] = static_cast<float>(c.g);
    out[2] = static_cast<float>(c.b);
    out[3] = static_cast<float>(a);
  }
  return table;
}

namespace {
[[noreturn]] void fail(const std::string& where, const std::string& at, const std::string& what) {
  throw InputError(where + ": " + at + ": " + what);
}

void checkFinite(double v, const std::string& where, const std::string& at) {
  if (!std::isfinite(v)) {
    fail(where, at, "expected a finite number");
  }
}

void checkUnit(double v, const std::string& where, const std::string& at) {
  if (!std::isfinite(v) || v < 0.0 || v > 1.0) {
    fail(where, at, "expected a number in [0, 1], got " + detail::numberText(v));
  }
}

void checkOrdered(double a, double b, const std::string& where, const std::string& at,
                  const char* lowName) {
  checkFinite(a, where, at + "." + lowName);
  checkFinite(b, where, at);
  if (!(b > a)) {
    fail(where, at,
         "expected more than " + std::string(lowName) + " = " + detail::numberText(a) + ", got " +
             detail::numberText(b));
  }
}

void checkPositive(double v, const std::string& where, const std::string& at) {
  if (!std::isfinite(v) || !(v > 0.0)) {
    fail(where, at, "expected a positive number, got " + detail::numberText(v));
  }
}

void validateWidget(const TfWidget& w, const std::string& where, const std::string& at) {
  switch (w.shape) {
    case WidgetShape::Rectangle:
      checkOrdered(w.v0, w.v1, where, at + ".v1", "v0");
      checkOrdered(w.g0, w.g1, where, at + ".g1", "g0");
      break;
    case WidgetShape::Triangle:
      checkFinite(w.c, where, at + ".c");
      checkPositive(w.w, where, at + ".w");
      checkPositive(w.g1, where, at + ".g1");
      checkFinite(w.g0, where, at + ".g0");
      if (!(w.g0 >= 0.0 && w.g0 < w.g1)) {
        fail(where, at + ".g0",
             "expected a number in [0, g1 = " + detail::numberText(w.g1) + "), got " +
                 detail::numberText(w.g0));
      }
      break;
    case WidgetShape::Gaussian:
      checkFinite(w.cv, where, at + ".cv");
      checkFinite(w.cg, where, at + ".cg");
      checkPositive(w.sv, where, at + ".sv");
      checkPositive(w.sg, where, at + ".sg");
      break;
  }
  for (int k = 0; k < 3; ++k) {
    checkUnit(w.rgb[k], where, at + ".rgb[" + std::to_string(k) + "]");
  }
  checkUnit(w.alpha, where, at + ".alpha");
}
}  // namespace

void validateGradientParts(const TransferFunction& tf, const std::string& where) {
  for (std::size_t i = 0; i < tf.gradientOpacity.size(); ++i) {
    const std::string at = "gradientOpacity[" + std::to_string(i) + "]";
    const GradientOpacityPoint& p = tf.gradientOpacity[i];
    checkFinite(p.g, where, at + ".g");
    if (i > 0 && !(p.g > tf.gradientOpacity[i - 1].g)) {
      fail(where, at + ".g",
           detail::numberText(p.g) + " is not more than gradientOpacity[" + std::to_string(i - 1) +
               "].g = " + detail::numberText(tf.gradientOpacity[i - 1].g) +
               "; g must be strictly increasing");
    }
    checkUnit(p.factor, where, at + ".factor");
  }
  if (tf.widgets.size() > kMaxWidgets) {
    fail(where, "widgets",
         std::to_string(tf.widgets.size()) + " widgets; a TF holds at most " +
             std::to_string(kMaxWidgets));
  }
  for (std::size_t i = 0; i < tf.widgets.size(); ++i) {
    validateWidget(tf.widgets[i], where, "widgets[" + std::to_string(i) + "]");
  }
}

}  // namespace tfs
