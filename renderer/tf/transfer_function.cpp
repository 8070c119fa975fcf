// Transfer-function evaluation and baking (docs/contract.md §1: opacity correction, association).
#include "renderer/tf/transfer_function.h"

#include <glm/common.hpp>

#include <sstream>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>

#include "renderer/core/error.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/core/text_util.h"

namespace tfs {

namespace {
template <typename Point, typename Get>
auto piecewiseLinear(const std::vector<Point>& pts, double x, Get get) {
  using Value = decltype(get(pts.front()));
  if (x <= pts.front().x) {
    return get(pts.front());
  }
  if (x >= pts.back().x) {
    return get(pts.back());
  }
  auto hi = std::upper_bound(pts.begin(), pts.end(), x,
                             [](double value, const Point& p) { return value < p.x; });
  auto lo = hi - 1;
  const double t = (x - lo->x) / (hi->x - lo->x);
  return Value(get(*lo) + (get(*hi) - get(*lo)) * t);
}
}  // namespace

std::uint64_t TransferFunction::nextVersion() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

glm::dvec3 TransferFunction::sampleColor(double x) const {
  if (color.empty()) {
    return glm::dvec3(1.0);
  }
  return piecewiseLinear(color, x, [](const ColorPoint& p) { return p.rgb; });
}

double TransferFunction::sampleOpacity(double x) const {
  double a = opacity.empty()
                 ? 0.0
                 : piecewiseLinear(opacity, x, [](const OpacityPoint& p) { return p.alpha; });
  for (const auto& g : gaussians) {
    const double d = (x - g.center) / g.width;
    a += g.height * std::exp(-0.5 * d * d);
  }
  return std::clamp(a, 0.0, 1.0);
}

double TransferFunction::toTfX(double dataValue, double rangeLo, double rangeHi) const {
  if (space == TfSpace::Data) {
    return dataValue;
  }
  const double span = rangeHi - rangeLo;
  return span > 0.0 ? (dataValue - rangeLo) / span : 0.0;
}

double TransferFunction::toDataX(double x, double rangeLo, double rangeHi) const {
  return space == TfSpace::Data ? x : rangeLo + x * (rangeHi - rangeLo);
}

std::pair<double, double> pointSpan(const TransferFunction& tf) {
  double lo = 0.0;
  double hi = 1.0;
  bool first = true;
  auto extend = [&](double x) {
    lo = first ? x : std::min(lo, x);
    hi = first ? x : std::max(hi, x);
    first = false;
  };
  for (const auto& p : tf.color) {
    extend(p.x);
  }
  for (const auto& p : tf.opacity) {
    extend(p.x);
  }
  return {lo, hi};
}

void mapPositions(TransferFunction& tf, double from, double to, double scale) {
  for (auto& p : tf.color) {
    p.x = to + (p.x - from) * scale;
  }
  for (auto& p : tf.opacity) {
    p.x = to + (p.x - from) * scale;
  }
  for (auto& g : tf.gaussians) {
    g.center = to + (g.center - from) * scale;
    g.width *= scale;
  }
  // Widgets lie over (v, g): their values move with the points, their gradients stay.
  auto map = [&](double& x) { x = to + (x - from) * scale; };
  for (auto& w : tf.widgets) {
    map(w.v0);
    map(w.v1);
    map(w.c);
    map(w.cv);
    w.w *= scale;
    w.sv *= scale;
  }
  tf.markChanged();
}

TfCoverage coverage(const TransferFunction& tf, double rangeLo, double rangeHi) {
  TfCoverage c;
  const auto [lo, hi] = pointSpan(tf);
  const double a = tf.toDataX(lo, rangeLo, rangeHi);
  const double b = tf.toDataX(hi, rangeLo, rangeHi);
  c.lo = std::min(a, b);
  c.hi = std::max(a, b);
  for (const auto& p : tf.opacity) {
    c.anyOpacity |= p.alpha > 0.0;
  }
  for (const auto& g : tf.gaussians) {
    c.anyOpacity |= g.height > 0.0;
  }
  for (const auto& w : tf.widgets) {
    c.anyOpacity |= w.alpha > 0.0;
  }
  const double x0 =
      std::min(tf.toTfX(rangeLo, rangeLo, rangeHi), tf.toTfX(rangeHi, rangeLo, rangeHi));
  const double x1 =
      std::max(tf.toTfX(rangeLo, rangeLo, rangeHi), tf.toTfX(rangeHi, rangeLo, rangeHi));
  for (const auto& w : tf.widgets) {
    const auto box = w.bounds();
    c.reachesData |= w.alpha > 0.0 && box[1] >= x0 && box[0] <= x1;
  }
  constexpr int kSamples = 4096;
  for (int i = 0; i <= kSamples && !c.reachesData; ++i) {
    const double v = rangeLo + (rangeHi - rangeLo) * i / kSamples;
    c.reachesData = tf.sampleOpacity(tf.toTfX(v, rangeLo, rangeHi)) > 0.0;
  }
  return c;
}

void rescaleToData(TransferFunction& tf, double rangeLo, double rangeHi) {
  const TfCoverage c = coverage(tf, rangeLo, rangeHi);
  if (!(c.hi > c.lo) || !(rangeHi > rangeLo)) {
    return;
  }
  // In the TF's own space: data units, or [0, 1] over the volume's range.
  const double from0 = tf.toTfX(c.lo, rangeLo, rangeHi);
  const double from1 = tf.toTfX(c.hi, rangeLo, rangeHi);
  const double to0 = tf.toTfX(rangeLo, rangeLo, rangeHi);
  const double to1 = tf.toTfX(rangeHi, rangeLo, rangeHi);
  const double scale = (to1 - to0) / (from1 - from0);
  mapPositions(tf, from0, to0, scale);
}

std::pair<double, double> visibleSpan(const TransferFunction& tf) {
  double lo = 0.0;
  double hi = 0.0;
  bool any = false;
  const auto include = [&](double a, double b) {
    lo = any ? std::min(lo, a) : a;
    hi = any ? std::max(hi, b) : b;
    any = true;
  };
  const std::size_t n = tf.opacity.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (tf.opacity[i].alpha > 0.0) {
      include(tf.opacity[i == 0 ? 0 : i - 1].x, tf.opacity[i + 1 < n ? i + 1 : i].x);
    }
  }
  for (const GaussianBump& g : tf.gaussians) {
    if (g.height > 0.0) {
      include(g.center - 2.0 * g.width, g.center + 2.0 * g.width);
    }
  }
  return any ? std::pair{lo, hi} : pointSpan(tf);
}

TfWindow windowOf(const TransferFunction& tf) {
  const auto [lo, hi] = visibleSpan(tf);
  return {0.5 * (lo + hi), hi - lo};
}

TransferFunction scaleOpacity(const TransferFunction& base, double factor) {
  TransferFunction tf = base;
  const double f = std::max(factor, 0.0);
  for (auto& p : tf.opacity) {
    p.alpha = std::clamp(p.alpha * f, 0.0, 1.0);
  }
  for (auto& g : tf.gaussians) {
    g.height = std::clamp(g.height * f, 0.0, 1.0);
  }
  tf.markChanged();
  return tf;
}

namespace {

/// Replaces the points of `pts` strictly between lo and hi (and any at their x) with `added`
/// (sorted, inside [lo, hi]).
template <typename Point>
void replaceSpan(std::vector<Point>& pts, double lo, double hi, const std::vector<Point>& added) {
  std::erase_if(pts, [&](const Point& p) { return p.x >= lo && p.x <= hi; });
  auto at = std::lower_bound(pts.begin(), pts.end(), lo,
                             [](const Point& p, double x) { return p.x < x; });
  pts.insert(at, added.begin(), added.end());
}

}  // namespace

TransferFunction withBump(const TransferFunction& base, const Bump& bump, double rangeLo,
                          double rangeHi) {
  TransferFunction tf = base;
  const double c = tf.toTfX(bump.centre, rangeLo, rangeHi);
  const double w =
      std::abs(tf.toTfX(bump.centre + std::max(std::abs(bump.width), 1e-9), rangeLo, rangeHi) - c);
  const double height = std::clamp(bump.height, 0.0, 1.0);
  if (bump.shape == BumpShape::Gaussian) {
    tf.gaussians.push_back({c, w, height});
  } else {
    // The curve's own opacity at the tent's feet, so that it stays as it was outside them.
    TransferFunction curve = base;
    curve.gaussians.clear();
    replaceSpan(
        tf.opacity, c - w, c + w,
        {{c - w, curve.sampleOpacity(c - w)}, {c, height}, {c + w, curve.sampleOpacity(c + w)}});
  }
  const glm::dvec3 rgb = glm::clamp(bump.color, 0.0, 1.0);
  replaceSpan(tf.color, c - 2.0 * w, c + 2.0 * w,
              {{c - 2.0 * w, base.sampleColor(c - 2.0 * w)},
               {c, rgb},
               {c + 2.0 * w, base.sampleColor(c + 2.0 * w)}});
  tf.markChanged();
  return tf;
}

BakedTable TransferFunction::bake(int n, double lo, double hi, const BakeSettings& settings,
                                  double rangeLo, double rangeHi) const {
  BakedTable table;
  table.size = std::max(n, 2);
  table.lo = lo;
  table.hi = hi;
  table.rgba.resize(static_cast<std::size_t>(table.size) * 4);
  const double exponent = settings.step / settings.referenceStep;
  for (int i = 0; i < table.size; ++i) {
    const double v = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(table.size - 1);
    const glm::dvec4 s = sample(toTfX(v, rangeLo, rangeHi));
    double a = s.a;
    if (settings.opacityCorrection) {
      // Ã = 1 − (1 − α)^(Δt̃/Δt_ref); written with log1p/expm1 to stay exact for small α.
      a = a >= 1.0 ? 1.0 : -std::expm1(exponent * std::log1p(-a));
    }
    const glm::dvec3 c = settings.associated ? glm::dvec3(s) * a : glm::dvec3(s);
    float* e = table.rgba.data() + static_cast<std::size_t>(i) * 4;
    e[0] = static_cast<float>(c.r);
    e[1] = static_cast<float>(c.g);
    e[2] = static_cast<float>(c.b);
    e[3] = static_cast<float>(a);
  }
  return table;
}

void TransferFunction::sortPoints() {
  std::stable_sort(color.begin(), color.end(),
                   [](const ColorPoint& a, const ColorPoint& b) { return a.x < b.x; });
  std::stable_sort(opacity.begin(), opacity.end(),
                   [](const OpacityPoint& a, const OpacityPoint& b) { return a.x < b.x; });
}

std::optional<CurveProblem> curveOrderProblem(const std::vector<double>& xs, const char* curve) {
  if (xs.empty()) {
    return CurveProblem{curve, "expected at least one point, the curve is empty"};
  }
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const std::string at = std::string(curve) + "[" + std::to_string(i) + "].x";
    if (!std::isfinite(xs[i])) {
      return CurveProblem{at, "expected a finite number"};
    }
    if (i == 0 || xs[i] > xs[i - 1]) {
      continue;
    }
    const std::string prev = std::string(curve) + "[" + std::to_string(i - 1) + "].x";
    std::ostringstream m;
    if (xs[i] == xs[i - 1]) {
      m << "duplicate x = " << xs[i] << " (same as " << prev << "); x must be strictly increasing";
    } else {
      m << xs[i] << " is less than " << prev << " = " << xs[i - 1]
        << " (unsorted); x must be strictly increasing";
    }
    return CurveProblem{at, m.str()};
  }
  return std::nullopt;
}

namespace {
template <typename Point>
void checkIncreasing(const std::vector<Point>& pts, const std::string& where, const char* curve) {
  std::vector<double> xs;
  xs.reserve(pts.size());
  for (const auto& p : pts) {
    xs.push_back(p.x);
  }
  if (const auto problem = curveOrderProblem(xs, curve)) {
    throw InputError(where + ": " + problem->path + ": " + problem->message);
  }
}
}  // namespace

namespace {
/// Every position (points and Gaussian centres) must lie within a span a double holds: points
/// at -9e307 and 9e307 are 1.8e308 apart, which is infinity, and every interpolation between
/// them would be 0 (a blank image).
void checkSpan(const TransferFunction& tf, const std::string& where) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  auto take = [&](double x) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  };
  for (const auto& p : tf.color) {
    take(p.x);
  }
  for (const auto& p : tf.opacity) {
    take(p.x);
  }
  for (const auto& g : tf.gaussians) {
    take(g.center - g.width);
    take(g.center + g.width);
  }
  for (const auto& w : tf.widgets) {
    const auto b = w.bounds();
    take(b[0]);
    take(b[1]);
  }
  if (lo <= hi && !(std::isfinite(hi - lo) && hi - lo <= 1e300)) {
    throw InputError(where + ": the positions span " + detail::numberText(lo) + " .. " +
                     detail::numberText(hi) +
                     ", more than TF Studio can interpolate across (at most 1e300 apart)");
  }
}
}  // namespace

void TransferFunction::validate(const std::string& where) const {
  checkIncreasing(color, where, "color");
  checkIncreasing(opacity, where, "opacity");
  for (std::size_t i = 0; i < color.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const double v = color[i].rgb[c];
      if (!std::isfinite(v) || v < 0.0 || v > 1.0) {
        throw InputError(where + ": color[" + std::to_string(i) + "].rgb[" + std::to_string(c) +
                         "]: expected a number in [0, 1], got " + std::to_string(v));
      }
    }
  }
  for (std::size_t i = 0; i < opacity.size(); ++i) {
    const double a = opacity[i].alpha;
    if (!std::isfinite(a) || a < 0.0 || a > 1.0) {
      throw InputError(where + ": opacity[" + std::to_string(i) +
                       "].alpha: expected a number in [0, 1], got " + std::to_string(a));
    }
  }
  if (!std::isfinite(referenceStep) || !(referenceStep > 0.0)) {
    throw InputError(where + ": referenceStep: expected a positive number");
  }
  checkSpan(*this, where);
  validateGradientParts(*this, where);
  if (shading) {
    // The ranges of setting_ranges.h, as the CLI and scene files check them: shading terms of
    // 1e300 or NaN from any importer would make Inf or NaN pixels.
    const std::pair<const char*, std::pair<double, const SettingRange*>> terms[] = {
        {"ambient", {shading->ambient, &ranges::kAmbient}},
        {"diffuse", {shading->diffuse, &ranges::kDiffuse}},
        {"specular", {shading->specular, &ranges::kSpecular}},
        {"shininess", {shading->shininess, &ranges::kShininess}}};
    for (const auto& [key, term] : terms) {
      checkSetting(term.first, *term.second, where + ": shading." + key);
    }
  }
  if (gaussians.size() > kMaxGaussians) {
    throw InputError(where + ": gaussians: " + std::to_string(gaussians.size()) +
                     " bumps; a TF holds at most " + std::to_string(kMaxGaussians));
  }
  for (std::size_t i = 0; i < gaussians.size(); ++i) {
    const auto& g = gaussians[i];
    const std::string at = "gaussians[" + std::to_string(i) + "]";
    if (!std::isfinite(g.center)) {
      throw InputError(where + ": " + at + ".center: expected a finite number");
    }
    if (!std::isfinite(g.width) || !(g.width > 0.0)) {
      throw InputError(where + ": " + at + ".width: expected a positive number");
    }
    if (!std::isfinite(g.height) || g.height < 0.0 || g.height > 1.0) {
      throw InputError(where + ": " + at + ".height: expected a number in [0, 1]");
    }
  }
}

bool TransferFunction::sameContent(const TransferFunction& o) const {
  return name == o.name && space == o.space && referenceStep == o.referenceStep &&
         color == o.color && opacity == o.opacity && gaussians == o.gaussians && extra == o.extra &&
         shading == o.shading && gradientOpacity == o.gradientOpacity && widgets == o.widgets;
}

TransferFunction TransferFunction::defaultRamp(double lo, double hi) {
  TransferFunction tf;
  tf.name = "default ramp";
  if (!(hi > lo)) {
    hi = lo + 1.0;
  }
  tf.color = {{lo, glm::dvec3(0.0)}, {hi, glm::dvec3(1.0)}};
  tf.opacity = {{lo, 0.0}, {hi, 0.5}};
  return tf;
}

const TransferFunction& TransferFunction::transparent() {
  static const TransferFunction tf = [] {
    TransferFunction t;
    t.name = "transparent";
    t.color = {{0.0, glm::dvec3(0.0)}};
    t.opacity = {{0.0, 0.0}};
    return t;
  }();
  return tf;
}

TransferFunction TransferFunction::channelRamp(int k, double lo, double hi) {
  struct Dye {
    const char* name;
    glm::dvec3 rgb;
  };
  static constexpr std::array<Dye, 4> kDyes{{{"green", {0.0, 1.0, 0.0}},
                                             {"magenta", {1.0, 0.0, 1.0}},
                                             {"cyan", {0.0, 1.0, 1.0}},
                                             {"yellow", {1.0, 1.0, 0.0}}}};
  const Dye& dye = kDyes[static_cast<std::size_t>(std::clamp(k, 0, 3))];
  TransferFunction tf = defaultRamp(lo, hi);
  tf.name = std::string("channel ") + std::to_string(k) + " ramp (" + dye.name + ")";
  for (ColorPoint& p : tf.color) {
    p.rgb = dye.rgb;
  }
  return tf;
}

}  // namespace tfs
