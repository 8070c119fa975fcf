// The transfer-function model: separate piecewise-linear colour and opacity curves plus Gaussian
// opacity bumps, as in ParaView and Slicer. Plain data, no GL; the renderer bakes it into a table.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/tf/shading.h"

namespace tfs {

struct ColorPoint {
  double x = 0.0;
  glm::dvec3 rgb{0.0};
  bool operator==(const ColorPoint&) const = default;
};

struct OpacityPoint {
  double x = 0.0;
  double alpha = 0.0;
  bool operator==(const OpacityPoint&) const = default;
};

/// A Gaussian added to the opacity curve: height * exp(-((x - center) / width)^2 / 2).
struct GaussianBump {
  double center = 0.0;
  double width = 1.0;  ///< standard deviation, in the TF's x units
  double height = 0.5;
  bool operator==(const GaussianBump&) const = default;
};

/// A point of the gradient-opacity curve γ(g) (3D Slicer's): g in data units per millimetre.
struct GradientOpacityPoint {
  double g = 0.0;
  double factor = 1.0;  ///< in [0, 1]
  bool operator==(const GradientOpacityPoint&) const = default;
};

/// A 2D widget over (value, gradient magnitude) (docs/contract.md §6). Values v are in the TF's
/// space (as its points' x), gradients g in data units per millimetre. Which members count depends
/// on the shape: rectangle v0..v1 × g0..g1; triangle (Kniss) centre c, half width w at g1, g0..g1;
/// gaussian centre (cv, cg), standard deviations (sv, sg).
enum class WidgetShape { Rectangle, Triangle, Gaussian };
struct TfWidget {
  WidgetShape shape = WidgetShape::Rectangle;
  double v0 = 0.0;
  double v1 = 1.0;
  double g0 = 0.0;
  double g1 = 1.0;
  double c = 0.0;
  double w = 1.0;
  double cv = 0.0;
  double cg = 0.0;
  double sv = 1.0;
  double sg = 1.0;
  glm::dvec3 rgb{1.0};
  double alpha = 0.5;  ///< peak opacity, one sample at the reference step
  bool operator==(const TfWidget&) const = default;

  /// α_w(v, g) of §6.
  double opacityAt(double v, double g) const;
  /// The widget's extent over (v, g): [vLo, vHi] × [gLo, gHi] outside which its opacity is 0
  /// (a Gaussian's: four standard deviations, beyond which it is below 3.4e-4 of its peak; only
  /// for drawing and hit tests, never for classification).
  std::array<double, 4> bounds() const;
  /// Moves the widget by (dv, dg) in (v, g).
  void translate(double dv, double dg);
};
/// "rectangle", "triangle", "gaussian".
const char* widgetShapeName(WidgetShape shape);

/// "data": x in data units; "normalized": x in [0,1] over the volume's value range.
enum class TfSpace { Data, Normalized };

/// How a table is baked from the TF (docs/contract.md §1).
struct BakeSettings {
  double step = 0.5;           ///< Δt̃ in voxels
  double referenceStep = 1.0;  ///< Δt_ref in voxels
  bool opacityCorrection = true;
  bool associated = true;
};

/// A baked lookup table: `size` RGBA entries; entry i holds the classification of data value
/// lo + i * (hi - lo) / (size - 1). RGB is Ĉ·Ã when associated, Ĉ otherwise; A is Ã.
struct BakedTable {
  int size = 0;
  double lo = 0.0;
  double hi = 1.0;
  std::vector<float> rgba;
};

/// A table baked over (value, gradient magnitude): `nv` × `ng` RGBA entries, v fastest; entry
/// (i, j) holds the classification of data value lo + i·(hi − lo)/(nv − 1) at gradient
/// j·gHi/(ng − 1) (data units per mm), with opacity correction and association as BakedTable.
struct BakedTable2D {
  int nv = 0;
  int ng = 0;
  double lo = 0.0;
  double hi = 1.0;
  double gHi = 1.0;
  std::vector<float> rgba;
};

/// What is wrong with the order of a curve's points: the JSON path of the bad x
/// ("opacity[3].x") and why ("duplicate x = 5 (same as opacity[2].x); x must be strictly
/// increasing"). The one check both preset loading and TransferFunction::validate use.
struct CurveProblem {
  std::string path;
  std::string message;
};
/// The first problem of `xs` (the curve's x in order) named `curve`: empty, not finite, equal or
/// decreasing x. None when the curve is fine.
std::optional<CurveProblem> curveOrderProblem(const std::vector<double>& xs, const char* curve);

class TransferFunction;

/// Where a TF's points lie against the data (for the editor's "this TF misses the data" line).
struct TfCoverage {
  double lo = 0.0;  ///< the span of the TF's points (colour and opacity), in data units
  double hi = 0.0;
  /// Some data value in [rangeLo, rangeHi] gets an opacity above zero (sampled at 4096 values).
  bool reachesData = false;
  bool anyOpacity = false;  ///< some point or Gaussian has an opacity above zero
};
TfCoverage coverage(const TransferFunction& tf, double rangeLo, double rangeHi);
/// The most 2D widgets and Gaussian bumps one TF holds: more than an editor's user makes, few
/// enough that a table bake stays well under a second even when every one covers the table.
/// A file with more is refused, naming the count.
inline constexpr std::size_t kMaxWidgets = 256;
inline constexpr std::size_t kMaxGaussians = 256;

/// Throws InputError (prefixed by `where`, naming the JSON path) when the gradient-opacity curve
/// or a widget is malformed: g not increasing, a factor, colour or opacity outside [0, 1], an
/// empty rectangle, a width that is not positive. Part of TransferFunction::validate.
void validateGradientParts(const TransferFunction& tf, const std::string& where);

/// The smallest and largest x of the colour and opacity points, in the TF's own space ({0, 1}
/// for a TF without points).
std::pair<double, double> pointSpan(const TransferFunction& tf);
/// Every point's x (and each Gaussian's centre) becomes to + (x - from)·scale; Gaussian widths
/// are multiplied by scale (> 0). The one place the TF's positions are moved as a whole.
void mapPositions(TransferFunction& tf, double from, double to, double scale);

/// Maps every point (and Gaussian) linearly so that the span of the TF's points becomes
/// [rangeLo, rangeHi] in data units: a TF made for other data, fitted to this volume.
void rescaleToData(TransferFunction& tf, double rangeLo, double rangeHi);

/// The part of the TF that is seen, in its own space: from the left neighbour of the first opacity
/// point above zero to the right neighbour of the last (the opacity is linear in between), and
/// two widths about each Gaussian of height above zero; the points' span when nothing is seen.
std::pair<double, double> visibleSpan(const TransferFunction& tf);

/// A TF's window as window/level controls show it: the centre (level) and width of its visible
/// span, in the TF's own space.
struct TfWindow {
  double level = 0.0;
  double width = 0.0;
};
TfWindow windowOf(const TransferFunction& tf);
/// Every opacity (points and Gaussian heights) times `factor` (>= 0), clamped to [0, 1].
TransferFunction scaleOpacity(const TransferFunction& base, double factor);

/// A structure picked by its value (the ray inspector): an opacity bump at `centre` of half-width
/// `width` (data units; a Gaussian's standard deviation, a tent's half base) and `height`, and
/// its colour there.
enum class BumpShape { Gaussian, Tent };
struct Bump {
  BumpShape shape = BumpShape::Gaussian;
  double centre = 0.0;
  double width = 1.0;
  double height = 0.5;
  glm::dvec3 color{1.0, 1.0, 1.0};
};
/// `base` with the bump added: a Gaussian, or a tent of three opacity points (the opacity points
/// inside its base are replaced); the colour curve gets `bump.color` at the centre, and keeps its
/// own colours from two widths away (the stops in between are replaced), so that only values near
/// the bump change colour. `rangeLo/Hi`: the volume's range, for normalized TFs.
TransferFunction withBump(const TransferFunction& base, const Bump& bump, double rangeLo,
                          double rangeHi);

class TransferFunction {
 public:
  std::string name = "untitled";
  TfSpace space = TfSpace::Data;
  double referenceStep = 1.0;  ///< voxels; alpha is the opacity of one sample at this step
  std::vector<ColorPoint> color;
  std::vector<OpacityPoint> opacity;
  std::vector<GaussianBump> gaussians;
  /// γ(g) (docs/contract.md §6), piecewise linear over g, end values held; empty = 1 everywhere.
  std::vector<GradientOpacityPoint> gradientOpacity;
  /// 2D widgets over (v, g), united with the 1D curves (docs/contract.md §6).
  std::vector<TfWidget> widgets;
  /// The shading the preset was made with (Slicer's presets carry one); applied with the preset
  /// when set. Not part of the TF proper: sampling and baking ignore it.
  std::optional<Shading> shading;
  /// Top-level keys of a loaded preset that this version does not know, each with its value as
  /// JSON text; written back on save. (Text, so that this header needs no JSON library.)
  std::map<std::string, std::string> extra;

  /// Non-associated colour at x (in this TF's space); end values hold outside the points.
  glm::dvec3 sampleColor(double x) const;
  /// Opacity at x: the piecewise-linear curve plus the Gaussians, clamped to [0,1].
  double sampleOpacity(double x) const;
  /// (r, g, b, alpha) at x.
  glm::dvec4 sample(double x) const { return {sampleColor(x), sampleOpacity(x)}; }

  /// Whether classification needs the gradient: a gradient-opacity curve or a widget. Without
  /// either the TF is the 1D TF of §1, bit for bit.
  bool usesGradient() const { return !gradientOpacity.empty() || !widgets.empty(); }
  /// γ(g): 1 without a curve.
  double gradientFactor(double g) const;
  /// (r, g, b, alpha) at x (this TF's space) and gradient magnitude g (per mm): the 1D curves
  /// times γ, united with the widgets (docs/contract.md §6). sample(x) where usesGradient() is
  /// false.
  glm::dvec4 sample2D(double x, double g) const;

  /// Maps a data value to this TF's x, given the volume's value range (used for "normalized").
  double toTfX(double dataValue, double rangeLo, double rangeHi) const;
  /// The inverse: the data value of this TF's x. The one place the normalized <-> data mapping is
  /// written (the editor, export and import use these two).
  double toDataX(double x, double rangeLo, double rangeHi) const;

  /// Bakes `n` (>= 2) entries over data values [lo, hi]; `rangeLo/Hi` is the volume's value range,
  /// needed for normalized TFs. Applies opacity correction and association exactly as
  /// docs/contract.md §1.
  BakedTable bake(int n, double lo, double hi, const BakeSettings& settings, double rangeLo,
                  double rangeHi) const;

  /// bake() over (value, gradient): `nv` × `ng` entries (each >= 2), values [lo, hi] (data
  /// units), gradients [0, gHi] (per mm).
  BakedTable2D bake2D(int nv, int ng, double lo, double hi, double gHi,
                      const BakeSettings& settings, double rangeLo, double rangeHi) const;

  /// Sorts points by x; called by editors after moving a point.
  void sortPoints();
  /// Throws InputError (message prefixed by `where`) if a curve is empty, x is not strictly
  /// increasing, or a value is outside its range or not finite.
  void validate(const std::string& where) const;

  /// A process-wide unique stamp, renewed on every edit (markChanged); the renderer re-bakes when
  /// it differs from the stamp of its table. Copies share the stamp because they share the content.
  std::uint64_t version() const { return version_; }
  void markChanged() { version_ = nextVersion(); }

  /// Content equality (ignores the version counter).
  bool sameContent(const TransferFunction& other) const;

  /// The CLI's default: a grey ramp over [lo, hi], opacity rising from 0 to 0.5.
  static TransferFunction defaultRamp(double lo, double hi);
  /// A multi-channel volume's default for channel k: its dye's colour at every value (green,
  /// magenta, cyan, yellow for channels 0 to 3), opacity rising from 0 to 0.5 over [lo, hi].
  static TransferFunction channelRamp(int k, double lo, double hi);
  /// A TF that absorbs and emits nothing: a hidden channel that a mix still marches through.
  static const TransferFunction& transparent();

 private:
  static std::uint64_t nextVersion();
  std::uint64_t version_ = nextVersion();
};

}  // namespace tfs
