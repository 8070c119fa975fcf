// Classification by value and gradient magnitude (DESIGN.md §6): the gradient-opacity curve, the
// 2D widgets, their union with the 1D curves, and the 2D table baked from them.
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

BakedTable2D TransferFunction::bake2D(int nv, int ng, double lo, double hi, double gHi,
                                      const BakeSettings& settings, double rangeLo,
                                      double rangeHi) const {
  BakedTable2D table;
  table.nv = std::max(nv, 2);
  table.ng = std::max(ng, 2);
  table.lo = lo;
  table.hi = hi;
  table.gHi = gHi;
  table.rgba.assign(static_cast<std::size_t>(table.nv) * static_cast<std::size_t>(table.ng) * 4,
                    0.0f);
  const double exponent = settings.step / settings.referenceStep;
  // The 1D curves once per column and γ once per row; only the widgets per entry.
  std::vector<double> xs(static_cast<std::size_t>(table.nv));
  std::vector<glm::dvec4> column(xs.size());
  for (int i = 0; i < table.nv; ++i) {
    const double v = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(table.nv - 1);
    xs[static_cast<std::size_t>(i)] = toTfX(v, rangeLo, rangeHi);
    column[static_cast<std::size_t>(i)] = sample(xs[static_cast<std::size_t>(i)]);
  }
  // A Gaussian widget is separable: exp over v once per column and over g once per row, not an
  // exp per entry (a quarter of a million of them).
  std::vector<std::vector<double>> gaussColumns(widgets.size());
  for (std::size_t k = 0; k < widgets.size(); ++k) {
    if (widgets[k].shape == WidgetShape::Gaussian) {
      gaussColumns[k].resize(xs.size());
      for (std::size_t i = 0; i < xs.size(); ++i) {
        const double d = (xs[i] - widgets[k].cv) / widgets[k].sv;
        gaussColumns[k][i] = std::exp(-0.5 * d * d);
      }
    }
  }
  std::vector<double> gaussRow(widgets.size(), 0.0);
  for (int j = 0; j < table.ng; ++j) {
    const double g = gHi * static_cast<double>(j) / static_cast<double>(table.ng - 1);
    const double gamma = gradientFactor(g);
    for (std::size_t k = 0; k < widgets.size(); ++k) {
      const double d = (g - widgets[k].cg) / widgets[k].sg;
      gaussRow[k] = widgets[k].alpha * std::exp(-0.5 * d * d);
    }
    float* row = table.rgba.data() + static_cast<std::size_t>(j) * table.nv * 4;
    for (int i = 0; i < table.nv; ++i) {
      const glm::dvec4& s1 = column[static_cast<std::size_t>(i)];
      const double a1 = s1.a * gamma;
      double transmit = 1.0 - a1;
      double weight = a1;
      glm::dvec3 colour = glm::dvec3(s1) * a1;
      for (std::size_t k = 0; k < widgets.size(); ++k) {
        const TfWidget& w = widgets[k];
        const double raw = w.shape == WidgetShape::Gaussian
                               ? gaussRow[k] * gaussColumns[k][static_cast<std::size_t>(i)]
                               : w.opacityAt(xs[static_cast<std::size_t>(i)], g);
        const double aw = std::clamp(raw, 0.0, 1.0);
        transmit *= 1.0 - aw;
        weight += aw;
        colour += w.rgb * aw;
      }
      double a = std::clamp(1.0 - transmit, 0.0, 1.0);
      if (a <= 0.0) {
        continue;  // the entry stays (0, 0, 0, 0), associated or not, as bake() writes it
      }
      if (settings.opacityCorrection) {
        a = a >= 1.0 ? 1.0 : -std::expm1(exponent * std::log1p(-a));
      }
      const glm::dvec3 hat = weight > 0.0 ? colour / weight : glm::dvec3(s1);
      const glm::dvec3 c = settings.associated ? hat * a : hat;
      float* e = row + static_cast<std::size_t>(i) * 4;
      e[0] = static_cast<float>(c.r);
      e[1] = static_cast<float>(c.g);
      e[2] = static_cast<float>(c.b);
      e[3] = static_cast<float>(a);
    }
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
  for (std::size_t i = 0; i < tf.widgets.size(); ++i) {
    validateWidget(tf.widgets[i], where, "widgets[" + std::to_string(i) + "]");
  }
}

}  // namespace tfs
