// ImageVis3D's 2D transfer function (.2dt), as its own reader and writer define it (Tuvok's
// TransferFunction2D and TFPolygon): the canvas size "W H"; the 1D TF ("n" then n lines "r g b
// a", drawn over every gradient); the swatch count; per swatch, in the newer layout a radial flag
// first, then the polygon (count, then x y per point), the brush's two gradient points, and its
// stops (count, then "t r g b a"). Coordinates are normalized: x over the value range, y over
// 0 … the volume's largest gradient magnitude. A swatch is a polygon painted with a Qt gradient;
// ours are rectangles, Kniss triangles and Gaussians, so each swatch becomes the closest of ours
// and every approximation is reported.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <optional>

#include "renderer/core/error.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/tf/import_util.h"

namespace tfs::detail {
namespace {

struct Stop {
  double t = 0.0;
  glm::dvec4 rgba{0.0};
};

struct Swatch {
  bool radial = false;
  std::vector<glm::dvec2> points;
  glm::dvec2 from{0.0};
  glm::dvec2 to{0.0};
  std::vector<Stop> stops;
};

struct File2dt {
  glm::dvec2 size{0.0};
  std::vector<glm::dvec4> oneD;
  std::vector<Swatch> swatches;
};

/// Reads the numbers one by one; each read names what it expected, for the error.
class Tokens {
 public:
  Tokens(const std::vector<double>& v, std::string path) : v_(v), path_(std::move(path)) {}
  double number(const std::string& what) {
    if (at_ >= v_.size()) {
      throw InputError(path_ + ": the file ends where " + what + " was expected");
    }
    const double x = v_[at_++];
    if (!std::isfinite(x)) {
      throw InputError(path_ + ": " + what + ": " + numberText(x) + " is not a finite number");
    }
    return x;
  }
  /// A count of items `each` numbers long that must fit in what is left of the file.
  std::size_t count(const std::string& what, std::size_t each) {
    const double n = number(what);
    const double left = static_cast<double>(v_.size() - at_);
    if (!(n >= 0.0) || n != std::floor(n) || n * static_cast<double>(each) > left) {
      throw InputError(path_ + ": " + what + " " + numberText(n) +
                       " is not a count the rest of the file holds");
    }
    return static_cast<std::size_t>(n);
  }
  bool done() const { return at_ == v_.size(); }

 private:
  const std::vector<double>& v_;
  std::string path_;
  std::size_t at_ = 0;
};

File2dt parse(const std::vector<double>& v, const std::string& path, bool radialFlag) {
  Tokens in(v, path);
  File2dt f;
  f.size.x = in.number("the canvas width");
  f.size.y = in.number("the canvas height");
  if (!(f.size.x >= 1.0 && f.size.y >= 1.0)) {
    throw InputError(path + ": line 1: expected the canvas size \"W H\" (both at least 1)");
  }
  const std::size_t n = in.count("the 1D TF's number of entries", 4);
  for (std::size_t i = 0; i < n; ++i) {
    glm::dvec4 e;
    for (int c = 0; c < 4; ++c) {
      e[c] = in.number("r g b a of 1D entry " + std::to_string(i));
    }
    f.oneD.push_back(e);
  }
  const std::size_t swatches = in.count("the swatch count", radialFlag ? 7 : 6);
  for (std::size_t s = 0; s < swatches; ++s) {
    const std::string at = "swatch " + std::to_string(s);
    Swatch w;
    if (radialFlag) {
      const double flag = in.number(at + "'s radial flag");
      if (flag != 0.0 && flag != 1.0) {
        throw InputError(path + ": " + at + ": radial flag " + numberText(flag) + " is not 0 or 1");
      }
      w.radial = flag == 1.0;
    }
    const std::size_t points = in.count(at + "'s point count", 2);
    if (!radialFlag && points < 3) {
      // Where the layouts differ: the older one's first number is a polygon's, never 0 or 1.
      throw InputError(path + ": " + at + ": a polygon of " + std::to_string(points) + " points");
    }
    for (std::size_t p = 0; p < points; ++p) {
      const double x = in.number(at + " point " + std::to_string(p));
      w.points.emplace_back(x, in.number(at + " point " + std::to_string(p)));
    }
    w.from.x = in.number(at + "'s gradient start");
    w.from.y = in.number(at + "'s gradient start");
    w.to.x = in.number(at + "'s gradient end");
    w.to.y = in.number(at + "'s gradient end");
    const std::size_t stops = in.count(at + "'s stop count", 5);
    for (std::size_t k = 0; k < stops; ++k) {
      Stop stop;
      stop.t = in.number(at + " stop " + std::to_string(k));
      for (int c = 0; c < 4; ++c) {
        stop.rgba[c] = in.number(at + " stop " + std::to_string(k));
      }
      w.stops.push_back(stop);
    }
    f.swatches.push_back(std::move(w));
  }
  if (!in.done()) {
    throw InputError(path + ": numbers left over after the last swatch");
  }
  return f;
}

/// The newer layout (a radial flag per swatch) where the file reads that way, else the older.
File2dt parseEitherLayout(const std::vector<double>& v, const std::string& path) {
  try {
    return parse(v, path, true);
  } catch (const InputError& newer) {
    try {
      return parse(v, path, false);
    } catch (const InputError&) {
      throw newer;  // the newer layout's complaint: it is what ImageVis3D writes today
    }
  }
}

/// One swatch as one of our widgets (normalized v; g per mm), or nothing when it shows nothing.
std::optional<TfWidget> toWidget(const Swatch& s, const glm::dvec2& canvas, double gradientMax,
                                 const std::string& name, std::size_t index,
                                 std::vector<std::string>& warnings) {
  const std::string at = name + ": swatch " + std::to_string(index);
  glm::dvec2 lo(1.0);
  glm::dvec2 hi(0.0);
  for (const glm::dvec2& p : s.points) {
    lo = glm::min(lo, glm::clamp(p, 0.0, 1.0));
    hi = glm::max(hi, glm::clamp(p, 0.0, 1.0));
  }
  double peak = 0.0;
  glm::dvec3 rgbSum(0.0);
  double weight = 0.0;
  bool even = true;
  for (const Stop& stop : s.stops) {
    const glm::dvec4 c = glm::clamp(stop.rgba, 0.0, 1.0);
    peak = std::max(peak, c.a);
    rgbSum += c.a * glm::dvec3(c);
    weight += c.a;
    even = even && c == glm::clamp(s.stops.front().rgba, 0.0, 1.0);
  }
  if (s.points.size() < 3 || !(hi.x > lo.x) || !(hi.y > lo.y) || peak <= 0.0) {
    warnings.push_back(at + ": left out (it covers no area or is transparent)");
    return std::nullopt;
  }
  TfWidget w;
  w.rgb = rgbSum / weight;
  w.alpha = peak;
  if (s.radial) {
    // Qt's radial brush runs its stops from the centre out to the radius, in canvas pixels.
    const glm::dvec2 d = (s.to - s.from) * canvas;
    const double radius = std::sqrt(glm::dot(d, d));
    w.shape = WidgetShape::Gaussian;
    w.cv = s.from.x;
    w.cg = s.from.y * gradientMax;
    w.sv = std::max(radius / canvas.x / 2.0, 1e-6);
    w.sg = std::max(radius / canvas.y / 2.0 * gradientMax, 1e-6 * gradientMax);
    warnings.push_back(at + ": a radial swatch, approximated by a Gaussian of half its radius");
    return w;
  }
  w.shape = WidgetShape::Rectangle;
  w.v0 = lo.x;
  w.v1 = hi.x;
  w.g0 = lo.y * gradientMax;
  w.g1 = hi.y * gradientMax;
  const bool box =
      s.points.size() == 4 && std::all_of(s.points.begin(), s.points.end(), [&](auto p) {
        const glm::dvec2 q = glm::clamp(p, 0.0, 1.0);
        return (q.x == lo.x || q.x == hi.x) && (q.y == lo.y || q.y == hi.y);
      });
  if (!box) {
    warnings.push_back(at + ": a polygon of " + std::to_string(s.points.size()) +
                       " points, approximated by its bounding rectangle");
  }
  if (!even) {
    warnings.push_back(at +
                       ": its colour gradient is approximated by one colour at its peak "
                       "opacity");
  }
  return w;
}

}  // namespace

TransferFunction from2dt(const std::string& text, const std::string& path, double gradientMax,
                         std::vector<std::string>& warnings) {
  const File2dt f = parseEitherLayout(parseNumbers(text, path), path);
  TransferFunction tf;
  tf.name = std::filesystem::path(path).stem().string();
  tf.space = TfSpace::Normalized;
  const std::size_t n = f.oneD.size();
  bool anyOneD = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
    tf.color.push_back({x, glm::dvec3(f.oneD[i])});
    tf.opacity.push_back({x, f.oneD[i].a});
    anyOneD = anyOneD || f.oneD[i].a > 0.0;
  }
  if (n == 0) {
    tf.opacity = {{0.0, 0.0}, {1.0, 0.0}};
  }
  if (!f.swatches.empty() && !(gradientMax > 0.0 && std::isfinite(gradientMax))) {
    throw InputError(path +
                     ": an ImageVis3D 2D TF's gradient axis runs over its volume's gradients: "
                     "open it with a volume loaded");
  }
  for (std::size_t i = 0; i < f.swatches.size(); ++i) {
    if (auto w = toWidget(f.swatches[i], f.size, gradientMax, tf.name, i, warnings)) {
      tf.widgets.push_back(*w);
    }
  }
  if (tf.widgets.size() > 1 || (anyOneD && !tf.widgets.empty())) {
    warnings.push_back(tf.name +
                       ": ImageVis3D paints its swatches over each other; here they are united "
                       "(1 - (1 - a1)(1 - a2)...), which differs where they overlap");
  }
  finishImportedTf(tf, path);
  return tf;
}

}  // namespace tfs::detail
