// ParaView's colour spaces; see color_space.h. The conversions are the standard sRGB (D65)
// <-> CIE XYZ <-> CIELAB ones with the constants VTK uses, so that the curves match ParaView's.
#include "renderer/formats/tf/color_space.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tfs {

namespace {
constexpr double kPi = std::numbers::pi;
// D65 reference white as VTK's vtkMath has it.
constexpr glm::dvec3 kWhite{0.9505, 1.000, 1.089};

double toLinear(double c) { return c > 0.04045 ? std::pow((c + 0.055) / 1.055, 2.4) : c / 12.92; }
double toGamma(double c) {
  return c > 0.0031308 ? 1.055 * std::pow(c, 1.0 / 2.4) - 0.055 : 12.92 * c;
}
double labF(double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; }
double labFInverse(double f) {
  const double cube = f * f * f;
  return cube > 0.008856 ? cube : (f - 16.0 / 116.0) / 7.787;
}

glm::dvec3 rgbToLab(const glm::dvec3& rgb) {
  const glm::dvec3 l{toLinear(rgb.r), toLinear(rgb.g), toLinear(rgb.b)};
  const glm::dvec3 xyz{0.4124 * l.r + 0.3576 * l.g + 0.1805 * l.b,
                       0.2126 * l.r + 0.7152 * l.g + 0.0722 * l.b,
                       0.0193 * l.r + 0.1192 * l.g + 0.9505 * l.b};
  const double fx = labF(xyz.x / kWhite.x);
  const double fy = labF(xyz.y / kWhite.y);
  const double fz = labF(xyz.z / kWhite.z);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

glm::dvec3 labToRgb(const glm::dvec3& lab) {
  const double fy = (lab.x + 16.0) / 116.0;
  const double fx = lab.y / 500.0 + fy;
  const double fz = fy - lab.z / 200.0;
  const glm::dvec3 xyz{kWhite.x * labFInverse(fx), kWhite.y * labFInverse(fy),
                       kWhite.z * labFInverse(fz)};
  glm::dvec3 rgb{3.2406 * xyz.x - 1.5372 * xyz.y - 0.4986 * xyz.z,
                 -0.9689 * xyz.x + 1.8758 * xyz.y + 0.0415 * xyz.z,
                 0.0557 * xyz.x - 0.2040 * xyz.y + 1.0570 * xyz.z};
  rgb = {toGamma(rgb.r), toGamma(rgb.g), toGamma(rgb.b)};
  // Outside the display's gamut: scaled back into it by the largest channel, negatives to 0 (as
  // VTK does).
  const double top = std::max({rgb.r, rgb.g, rgb.b});
  if (top > 1.0) {
    rgb /= top;
  }
  return glm::max(rgb, glm::dvec3(0.0));
}

// Moreland's Msh: magnitude, saturation (angle from the L* axis), hue.
glm::dvec3 labToMsh(const glm::dvec3& lab) {
  const double m = std::sqrt(lab.x * lab.x + lab.y * lab.y + lab.z * lab.z);
  const double s = m > 0.001 ? std::acos(lab.x / m) : 0.0;
  const double h = s > 0.001 ? std::atan2(lab.z, lab.y) : 0.0;
  return {m, s, h};
}
glm::dvec3 mshToLab(const glm::dvec3& msh) {
  return {msh.x * std::cos(msh.y), msh.x * std::sin(msh.y) * std::cos(msh.z),
          msh.x * std::sin(msh.y) * std::sin(msh.z)};
}

double hueDistance(double a, double b) {
  double d = std::fmod(std::abs(a - b), 2.0 * kPi);
  return d > kPi ? 2.0 * kPi - d : d;
}

/// The hue an unsaturated end (magnitude `m`) takes so that the hue turns as little as the
/// saturated end (`saturated`) needs.
double adjustHue(const glm::dvec3& saturated, double m) {
  if (saturated.x >= m - 0.1) {
    return saturated.z;
  }
  const double spin = saturated.y * std::sqrt(m * m - saturated.x * saturated.x) /
                      (saturated.x * std::sin(saturated.y));
  return saturated.z > -0.3 * kPi ? saturated.z + spin : saturated.z - spin;
}

glm::dvec3 diverging(const glm::dvec3& a, const glm::dvec3& b, double t) {
  glm::dvec3 m1 = labToMsh(rgbToLab(a));
  glm::dvec3 m2 = labToMsh(rgbToLab(b));
  // Two distinct saturated hues: white (at least M = 88) half way.
  if (m1.y > 0.05 && m2.y > 0.05 && hueDistance(m1.z, m2.z) > kPi / 3.0) {
    const double mid = std::max({m1.x, m2.x, 88.0});
    if (t < 0.5) {
      m2 = {mid, 0.0, 0.0};
      t *= 2.0;
    } else {
      m1 = {mid, 0.0, 0.0};
      t = 2.0 * t - 1.0;
    }
  }
  if (m1.y < 0.05 && m2.y > 0.05) {
    m1.z = adjustHue(m2, m1.x);
  } else if (m2.y < 0.05 && m1.y > 0.05) {
    m2.z = adjustHue(m1, m2.x);
  }
  return labToRgb(mshToLab((1.0 - t) * m1 + t * m2));
}
}  // namespace

glm::dvec3 interpolateColor(ColorSpace space, const glm::dvec3& a, const glm::dvec3& b, double t) {
  switch (space) {
    case ColorSpace::Lab:
      return labToRgb((1.0 - t) * rgbToLab(a) + t * rgbToLab(b));
    case ColorSpace::Diverging:
      return diverging(a, b, t);
    case ColorSpace::Rgb:
      break;
  }
  return (1.0 - t) * a + t * b;
}

namespace {
/// The largest deviation of linear RGB between the curve's colours at t0 and t1 from the curve.
double pieceError(ColorSpace space, const glm::dvec3& a, const glm::dvec3& b, double t0,
                  double t1) {
  const glm::dvec3 c0 = interpolateColor(space, a, b, t0);
  const glm::dvec3 c1 = interpolateColor(space, a, b, t1);
  double worst = 0.0;
  for (int k = 1; k < 8; ++k) {
    const double u = k / 8.0;
    const glm::dvec3 d =
        glm::abs(interpolateColor(space, a, b, t0 + u * (t1 - t0)) - ((1.0 - u) * c0 + u * c1));
    worst = std::max({worst, d.r, d.g, d.b});
  }
  return worst;
}

/// Splits [t0, t1] in halves until each piece is within `tolerance` (or 1/4096 of the segment),
/// appending the inner breakpoints to `ts` in order; returns the largest error left.
double subdivide(ColorSpace space, const glm::dvec3& a, const glm::dvec3& b, double t0, double t1,
                 double tolerance, int depth, std::vector<double>& ts, std::size_t& budget) {
  const double e = pieceError(space, a, b, t0, t1);
  if (e <= tolerance || depth >= 12 || budget == 0) {
    return e;
  }
  --budget;
  const double mid = 0.5 * (t0 + t1);
  const double left = subdivide(space, a, b, t0, mid, tolerance, depth + 1, ts, budget);
  ts.push_back(mid);
  return std::max(left, subdivide(space, a, b, mid, t1, tolerance, depth + 1, ts, budget));
}

bool finite(const ColorPoint& p) {
  return std::isfinite(p.x) && std::isfinite(p.rgb.r) && std::isfinite(p.rgb.g) &&
         std::isfinite(p.rgb.b);
}
}  // namespace

std::vector<ColorPoint> resampleColors(ColorSpace space, const std::vector<ColorPoint>& stops,
                                       double tolerance, double* error) {
  std::vector<ColorPoint> out;
  double worst = 0.0;
  // At most this many stops added in all, whatever a file holds (a hostile map of a million
  // segments must not cost a million subdivisions).
  std::size_t budget = 8192;
  for (std::size_t i = 0; i < stops.size(); ++i) {
    out.push_back(stops[i]);
    if (space == ColorSpace::Rgb || i + 1 == stops.size() || !finite(stops[i]) ||
        !finite(stops[i + 1])) {
      continue;  // what is not a colour is left to the importer's checks
    }
    const ColorPoint& a = stops[i];
    const ColorPoint& b = stops[i + 1];
    // The curve between the colours as they will be shown (the importer clamps them).
    const glm::dvec3 ca = glm::clamp(a.rgb, 0.0, 1.0);
    const glm::dvec3 cb = glm::clamp(b.rgb, 0.0, 1.0);
    std::vector<double> ts;
    worst = std::max(worst, subdivide(space, ca, cb, 0.0, 1.0, tolerance, 0, ts, budget));
    for (const double t : ts) {
      out.push_back({a.x + t * (b.x - a.x), interpolateColor(space, ca, cb, t)});
    }
  }
  if (error != nullptr) {
    *error = worst;
  }
  return out;
}

}  // namespace tfs
