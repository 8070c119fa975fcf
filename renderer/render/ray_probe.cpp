// The ray probe: the GPU's discrete model along one pixel's ray, sample by sample (ray_probe.h).
// Every step below mirrors the ray caster's shader (resources/shaders/raycast/); where the shader
// works in float, this works in double, so the two agree to float rounding.
#include "renderer/render/ray_probe.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>

#include <glm/geometric.hpp>

#include "renderer/core/error.h"
#include "renderer/render/camera.h"
#include "renderer/render/classification.h"
#include "renderer/render/probe_classifier.h"
#include "renderer/render/probe_light.h"
#include "renderer/render/table_lookup.h"
#include "renderer/tf/preintegration.h"

namespace tfs {

namespace {

using probe::Classifier;
using probe::noteLabel;
using probe::volumeGradientMax;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The shader's per-pixel jitter hash of framebuffer pixel (x, y), in [0, 1).
double jitterHash(std::uint32_t x, std::uint32_t y) {
  std::uint32_t h = x * 1664525u + y * 1013904223u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return static_cast<double>(static_cast<float>(h) * (1.0f / 4294967296.0f));
}

/// Everything a sample needs that is the same along the ray.
struct RayGeometry {
  const Volume& volume;
  glm::dvec3 extent;
  glm::dvec3 tcO;  ///< texture coordinate along the ray: tc(t) = tcO + tcD * t
  glm::dvec3 tcD;
  glm::dvec3 dir;      ///< unit ray direction, box frame
  double t0 = 0.0;     ///< where this span of the ray starts
  double dt = 0.0;     ///< world units
  double entry = 0.0;  ///< where the ray enters (its first span's start): samples' t count from it
  std::optional<LightPath> lit;  ///< with shadows (docs/contract.md §7): the light this ray meets
};

/// The shader's shade(): two-sided Phong with the sample's gradient `gradient` (sampleGradient's,
/// per mm, which the 2D classification takes too), lit by the headlight, or with shadows by
/// their light, its diffuse and specular terms times `lit`.
glm::dvec3 shade(const RayGeometry& g, const Shading& s, bool associated,
                 const glm::dvec3& gradient, const glm::dvec3& c, double a, double lit = 1.0) {
  // The shader's differences over two voxels per world unit: twice the per-mm gradient (its
  // threshold below is on that length).
  const glm::dvec3 grad = 2.0 * gradient;
  const double len = glm::length(grad);
  if (!(len >= 1e-8) || std::isinf(len)) {
    return c * s.ambient;
  }
  const glm::dvec3 n = -grad / len;
  const glm::dvec3 l = g.lit ? g.lit->light : -g.dir;
  const double ndl = std::abs(glm::dot(n, l));
  const glm::dvec3 h = glm::normalize(l - g.dir);
  const double spec = std::pow(std::abs(glm::dot(n, h)), s.shininess) * s.specular;
  const double w = associated ? a : 1.0;
  return c * (s.ambient + s.diffuse * ndl * lit) + glm::dvec3(spec * w * lit);
}

/// Composited opacity and colour of a segment of fraction `len` whose table entry is `e`.
void segmentColor(const glm::dvec4& e, double len, bool associated, double& a, glm::dvec3& c) {
  a = e.a;
  c = glm::dvec3(e);
  if (len < 1.0) {
    const double af = 1.0 - std::pow(1.0 - a, len);
    if (associated) {
      c *= a > 1e-6 ? af / a : len;
    }
    a = af;
  }
}

/// The fine-step integral of one span with the exact TF, opacity correction and associated
/// colours, front to back without termination: the continuous model to within the fine step's
/// error. (C, A), without the background.
glm::dvec4 fineIntegral(const RayGeometry& g, const TransferFunction& tf,
                        const RenderSettings& settings, double lengthWorld, double fineVoxels) {
  const double voxel = g.volume.voxelLength();
  const double dt = fineVoxels * voxel;
  const double segments = lengthWorld / dt;
  const int n = std::max(static_cast<int>(std::ceil(segments - 1e-9)), 1);
  const double last = std::clamp(segments - (n - 1), 1e-12, 1.0);
  const double ref = effectiveReferenceStep(tf, settings);
  const auto& range = g.volume.range;
  glm::dvec3 C(0.0);
  double A = 0.0;
  for (int k = 0; k < n; ++k) {
    const double len = k == n - 1 ? last : 1.0;
    const glm::dvec3 tc = g.tcO + g.tcD * (g.t0 + (k + 0.5 * len) * dt);
    const double v = sampleTrilinear(g.volume, tc);
    if (!std::isfinite(v)) {
      continue;
    }
    const double x = tf.toTfX(v, range[0], range[1]);
    // The gradient once, for the 2D classification and the shading.
    const glm::dvec3 grad = tf.usesGradient() || settings.shading.enabled
                                ? sampleGradient(g.volume, tc)
                                : glm::dvec3(0.0);
    const glm::dvec4 s = tf.usesGradient() ? tf.sample2D(x, glm::length(grad)) : tf.sample(x);
    if (!std::isfinite(s.a)) {
      continue;  // a gradient that is not a number: transparent, as on the GPU
    }
    const double a = s.a >= 1.0 ? 1.0 : -std::expm1(len * fineVoxels / ref * std::log1p(-s.a));
    glm::dvec3 c = glm::dvec3(s) * a;
    if (settings.shading.enabled) {
      c = shade(g, settings.shading, true, grad, c, a);
    }
    C += (1.0 - A) * c;
    A += (1.0 - A) * a;
  }
  return {C, A};
}

/// Whether the sample at texture coordinate tc lies in a block the caster leaps over.
class EmptyBlocks {
 public:
  EmptyBlocks(const Volume& volume, const BlockRanges& blocks, const Classifier& table)
      : blocks_(blocks),
        leaps_(table.two ? leapsFor(blocks, *table.two) : leapsFor(blocks, table.one)),
        texToBlock_(glm::dvec3(volume.dims[0], volume.dims[1], volume.dims[2]) /
                    double(BlockRanges::kBlock)) {}
  bool empty(const glm::dvec3& tc) const { return leap(block(tc)) != 0; }
  /// The ray parameter t (world units) at which the ray tc(t) = tcO + tcD·t leaves the cube of
  /// empty blocks around the block that holds tc (blockLeaps): the exit the shader computes (it
  /// takes the face ahead and multiplies by reciprocals in float; here both faces, in double).
  double exit(const glm::dvec3& tc, const glm::dvec3& tcO, const glm::dvec3& tcD) const {
    const std::array<std::size_t, 3> b = block(tc);
    const double reach = leap(b) - 1.0;
    double t = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      const double d = tcD[a] == 0.0 ? 1e-30 : tcD[a];
      const auto i = static_cast<double>(b[static_cast<std::size_t>(a)]);
      const double lo = (i - reach) / texToBlock_[a];
      const double hi = (i + 1.0 + reach) / texToBlock_[a];
      t = std::min(t, std::max((lo - tcO[a]) / d, (hi - tcO[a]) / d));
    }
    return t;
  }

 private:
  std::array<std::size_t, 3> block(const glm::dvec3& tc) const {
    std::array<std::size_t, 3> b{};
    for (int a = 0; a < 3; ++a) {
      const auto i = static_cast<std::size_t>(a);
      b[i] = static_cast<std::size_t>(std::clamp(
          static_cast<int>(std::floor(tc[a] * texToBlock_[a])), 0, blocks_.blocks[i] - 1));
    }
    return b;
  }

  int leap(const std::array<std::size_t, 3>& b) const {
    const auto nx = static_cast<std::size_t>(blocks_.blocks[0]);
    const auto ny = static_cast<std::size_t>(blocks_.blocks[1]);
    return (*leaps_)[(b[2] * ny + b[1]) * nx + b[0]];
  }

  // The leaps as the caster uploads them, kept between probes (a probe per frame while the
  // pointer moves over the view) until the ranges or the table's visible entries change. Each
  // EmptyBlocks shares its own: a later probe on this thread that rebuilds leaves them as they are.
  template <typename Table>
  static LeapCache::Leaps leapsFor(const BlockRanges& blocks, const Table& table) {
    thread_local LeapCache cache;
    return cache.leaps(blocks, table);
  }

  const BlockRanges& blocks_;
  LeapCache::Leaps leaps_;
  glm::dvec3 texToBlock_;
};

/// The switches as the caster resolves them (RayCaster::render's program key).
struct Switches {
  bool mip;
  bool btf;
  bool associated;
  bool ert;
  bool skipping;
};
Switches resolveSwitches(const RenderSettings& settings, bool haveBlocks) {
  Switches w{};
  w.mip = settings.mode == RenderMode::MaximumIntensity;
  w.btf = settings.compositing == Compositing::BackToFront && !w.mip;
  w.associated = settings.associated && !w.mip;
  w.ert = settings.earlyTermination && !w.btf && !w.mip && settings.ertThreshold < 1.0;
  w.skipping = settings.emptySpaceSkipping && settings.associated && !w.btf && !w.mip && haveBlocks;
  return w;
}

/// Every segment's sample, classified as the shader does, in eye order.
void classifySamples(ProbeResult& r, const RayGeometry& g, const TransferFunction& tf,
                     const RenderSettings& settings, const Classifier& table, const Switches& w,
                     const EmptyBlocks* empty, int n, double lastFraction, double offset) {
  const Volume& volume = g.volume;
  const double voxel = volume.voxelLength();
  const std::size_t base = r.samples.size();
  r.samples.resize(base + static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    ProbeSample& s = r.samples[base + static_cast<std::size_t>(k)];
    const double len = k == n - 1 ? lastFraction : 1.0;
    const double t = g.t0 + (k + offset * len) * g.dt;
    const glm::dvec3 tc = g.tcO + g.tcD * t;
    s.segment = static_cast<int>(base) + k;
    s.spanEnd = k == n - 1;
    s.t = (t - g.entry) / voxel;
    s.length = len * settings.step;
    s.value = sampleTrilinear(volume, tc);
    glm::dvec3 grad = sampleGradient(volume, tc);
    s.gradient = glm::length(grad);
    if (std::isfinite(s.value)) {
      const double x = tf.toTfX(s.value, volume.range[0], volume.range[1]);
      const glm::dvec4 own = tf.usesGradient() ? tf.sample2D(x, s.gradient) : tf.sample(x);
      s.tfColor = glm::dvec3(own);
      s.tfAlpha = std::isfinite(own.a) ? own.a : 0.0;
    }
    noteLabel(s, table, tc);
    glm::dvec4 e = table.at(s.value, s.gradient);
    if (!table.mix.empty() && !w.mip) {
      int strongest = 0;
      e = table.mixed(e, s.value, tc, w.associated, settings.step, s, strongest);
      grad = strongest == 0
                 ? grad
                 : sampleGradient(*table.mix[static_cast<std::size_t>(strongest - 1)].volume, tc);
    }
    e = table.labelled(e, tc, w.mip || w.associated);
    if (w.mip) {
      s.alpha = e.a;
      s.color = glm::dvec3(e);
      continue;
    }
    segmentColor(e, len, w.associated, s.alpha, s.color);
    double lit = 1.0;
    if (g.lit) {
      const auto alphaAt = [&](const glm::dvec3& q) {
        return table
            .labelled(table.at(sampleTrilinear(volume, q), glm::length(sampleGradient(volume, q))),
                      q, w.associated)
            .a;
      };
      s.light = s.alpha > 0.0 ? lightTransmittance(*g.lit, (tc - 0.5) * g.extent, alphaAt) : 0.0;
      lit = s.light * g.lit->phase;
    }
    if (settings.shading.enabled) {
      s.color = shade(g, settings.shading, w.associated, grad, s.color, s.alpha, lit);
    } else if (g.lit) {
      s.color *= g.lit->ambient + (1.0 - g.lit->ambient) * lit;
    }
    // The shader checks every segment but the last for an empty block.
    if (empty != nullptr && k < n - 1 && empty->empty(tc)) {
      s.fate = SampleFate::Skipped;
    }
  }
}

/// The 2D table for `raw` (the TF's own table), kept for the next probe of the same TF version and
/// bake: building it costs more than the probe itself, and the inspector probes on every camera
/// change.
const PreIntegratedTable& preIntegratedFor(const TransferFunction& tf, const BakeSettings& bake,
                                           const BakedTable& raw) {
  struct Cached {
    std::uint64_t version = 0;
    BakeSettings bake;
    double lo = 0.0;
    double hi = 0.0;
    int size = 0;
    PreIntegratedTable table;
  };
  thread_local Cached cache;
  const bool same = cache.size == raw.size && cache.version == tf.version() && cache.lo == raw.lo &&
                    cache.hi == raw.hi && cache.bake.step == bake.step &&
                    cache.bake.referenceStep == bake.referenceStep &&
                    cache.bake.opacityCorrection == bake.opacityCorrection &&
                    cache.bake.associated == bake.associated;
  if (!same) {
    cache.table = preIntegrate(raw, preIntegrationLength(bake), bake.associated);
    cache.version = tf.version();
    cache.bake = bake;
    cache.lo = raw.lo;
    cache.hi = raw.hi;
    cache.size = raw.size;
  }
  return cache.table;
}

/// Pre-integrated classification, as the shader marches it: segment k from its front value (at
/// t0 + k·dt) to its back value, looked up in the 2D table; skipping tests a segment's front and
/// leaps over the segments that end inside the empty block. `value` is the front value.
void classifySegments(ProbeResult& r, const RayGeometry& g, const TransferFunction& tf,
                      const RenderSettings& settings, const PreIntegratedTable& table,
                      const Classifier& labels, const Switches& w, const EmptyBlocks* empty, int n,
                      double lastFraction) {
  const Volume& volume = g.volume;
  const double voxel = volume.voxelLength();
  const std::size_t base = r.samples.size();
  r.samples.resize(base + static_cast<std::size_t>(n));
  auto at = [&](double t) { return sampleTrilinear(volume, g.tcO + g.tcD * t); };
  int skipUntil = -1;  // segments below this index are leapt over
  for (int k = 0; k < n; ++k) {
    ProbeSample& s = r.samples[base + static_cast<std::size_t>(k)];
    const double len = k == n - 1 ? lastFraction : 1.0;
    const double tFront = g.t0 + k * g.dt;
    const double tBack = g.t0 + (k + len) * g.dt;
    s.segment = static_cast<int>(base) + k;
    s.spanEnd = k == n - 1;
    s.t = (tFront - g.entry) / voxel;
    s.length = len * settings.step;
    s.value = at(tFront);
    const double back = at(tBack);
    if (std::isfinite(s.value)) {
      const double x = tf.toTfX(s.value, volume.range[0], volume.range[1]);
      s.tfColor = tf.sampleColor(x);
      s.tfAlpha = tf.sampleOpacity(x);
    }
    glm::dvec4 e(0.0);
    if (std::isfinite(s.value) && std::isfinite(back)) {
      const auto v = lookupPreIntegrated(table, s.value, back);
      e = glm::dvec4(v[0], v[1], v[2], v[3]);
    }
    const glm::dvec3 mid = g.tcO + g.tcD * (g.t0 + (k + 0.5 * len) * g.dt);
    noteLabel(s, labels, mid);
    e = labels.labelled(e, mid, w.associated);
    segmentColor(e, len, w.associated, s.alpha, s.color);
    if (settings.shading.enabled) {
      s.color =
          shade(g, settings.shading, w.associated, sampleGradient(g.volume, mid), s.color, s.alpha);
    }
    if (empty != nullptr && k < n - 1 && k >= skipUntil) {
      const glm::dvec3 tc = g.tcO + g.tcD * tFront;
      if (empty->empty(tc)) {
        const int next = std::min(
            static_cast<int>(std::floor((empty->exit(tc, g.tcO, g.tcD) - g.t0) / g.dt)), n - 1);
        skipUntil = std::max(skipUntil, next);
      }
    }
    if (k < skipUntil) {
      s.fate = SampleFate::Skipped;
    }
  }
}

/// Composites the samples in the switches' order; returns (C', A').
glm::dvec4 compositeSamples(ProbeResult& r, const Classifier& table, const RenderSettings& settings,
                            const Switches& w) {
  glm::dvec3 C(0.0);
  double A = 0.0;
  const int n = static_cast<int>(r.samples.size());
  if (w.mip) {
    // The first largest value, with its gradient (the caster keeps the first maximum too).
    double best = -std::numeric_limits<double>::infinity();
    double bestGradient = 0.0;
    glm::dvec4 bestLabelled(0.0);  // with labels: the largest shown sample's own classification
    for (ProbeSample& s : r.samples) {
      if (std::isfinite(s.value) && s.value > best && s.labelShown) {
        best = s.value;
        bestGradient = s.gradient;
        bestLabelled = glm::dvec4(s.color, s.alpha);
      }
      s.accumulated = !std::isfinite(best)      ? glm::dvec4(0.0)
                      : table.labels == nullptr ? table.at(best, bestGradient)
                                                : bestLabelled;
    }
    r.maximum = std::isfinite(best) ? best : kNaN;
    return r.samples.back().accumulated;
  }
  if (w.btf) {
    for (int k = n - 1; k >= 0; --k) {
      ProbeSample& s = r.samples[static_cast<std::size_t>(k)];
      C = s.color + (1.0 - s.alpha) * C;
      A = s.alpha + (1.0 - s.alpha) * A;
      s.accumulated = glm::dvec4(C, A);
    }
    return {C, A};
  }
  // The shader compares with the threshold as a float.
  const double threshold = static_cast<float>(settings.ertThreshold);
  for (int k = 0; k < n; ++k) {
    ProbeSample& s = r.samples[static_cast<std::size_t>(k)];
    if (r.terminatedAt >= 0) {
      s.fate = SampleFate::AfterTermination;
    } else if (s.fate == SampleFate::Composited) {
      C += (1.0 - A) * s.color;
      A += (1.0 - A) * s.alpha;
      // Not after the last segment of a span: the shader checks only the full ones.
      if (w.ert && !s.spanEnd && A >= threshold) {
        r.terminatedAt = k;
      }
    }
    s.accumulated = glm::dvec4(C, A);
  }
  return {C, A};
}

/// Each composited sample's share of the pixel (its colour times the transmittance in front), and
/// the runs of skipped samples.
void markContributionsAndLeaps(ProbeResult& r, bool mip) {
  double transmittance = 1.0;
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    ProbeSample& s = r.samples[k];
    if (!mip && s.fate == SampleFate::Composited) {
      s.contribution = transmittance * s.color;
      transmittance *= 1.0 - s.alpha;
    }
    if (s.fate != SampleFate::Skipped) {
      continue;
    }
    const int i = static_cast<int>(k);
    if (!r.leaps.empty() && r.leaps.back()[1] == i - 1) {
      r.leaps.back()[1] = i;
    } else {
      r.leaps.push_back({i, i});
    }
  }
}

/// The ray's spans in eye order as the shader clips it, each [start, end] in world units (empty
/// where end <= start): the box, or what the crop planes keep, in the first; with the inverse crop,
/// the parts in front of and behind the crop box. Behind the eye nothing counts in perspective.
using Spans = std::array<std::array<double, 2>, 2>;
Spans raySpans(const Ray& ray, const Volume& volume, const RenderSettings& settings,
               bool orthographic) {
  const glm::dvec3 extent = volume.extent();
  glm::dvec3 lo;
  glm::dvec3 hi;
  clipBounds(extent, volume.dims, settings.crop, lo, hi);
  const bool inverse = settings.cropInverse && settings.crop.has_value();
  const glm::dvec3 cutLo = lo;
  const glm::dvec3 cutHi = hi;
  if (inverse) {
    clipBounds(extent, volume.dims, std::nullopt, lo, hi);
  }
  double t0 = 0.0;
  double t1 = 0.0;
  if (!intersectBounds(ray, lo, hi, t0, t1)) {
    return {};
  }
  if (!orthographic) {
    t0 = std::max(t0, 0.0);
  }
  double c0 = 0.0;
  double c1 = 0.0;
  if (inverse && intersectBounds(ray, cutLo, cutHi, c0, c1) && c1 > t0 && c0 < t1) {
    return {{{t0, std::max(c0, t0)}, {std::min(c1, t1), t1}}};
  }
  return {{{t0, t1}, {t1, t1}}};
}

/// The caster's tables for this render (docs/contract.md §1, §6, §9, §11), as the GPU bakes them.
Classifier classifierFor(const Volume& volume, const TransferFunction& tf,
                         const RenderSettings& settings, const ProbeRequest& request,
                         const BlockRanges& blocks) {
  const auto domain = tableDomainFor(volume.range);
  const bool pre = preIntegrated(settings);
  // Pre-integrated: the TF's own table (no correction, not associated) at the 2D table's size,
  // from which the caster builds the 2D table and its occupancy.
  checkClassification(tf, settings);
  const BakeSettings bake = tableBakeSettings(tf, settings);
  Classifier table;
  if (tf.usesGradient()) {
    table.two = tf.bake2D(kGradientTableValues, kGradientTableGradients, domain[0], domain[1],
                          gradientDomainFor(volumeGradientMax(volume, blocks)), bake,
                          volume.range[0], volume.range[1]);
  } else {
    table.one = tf.bake(pre ? kPreIntegratedEntries : tableEntries(settings), domain[0], domain[1],
                        pre ? preIntegrationRawBake(bake) : bake, volume.range[0], volume.range[1]);
  }
  for (const ProbeRequest::MixChannel& m : request.mix) {
    // Each channel's table as its caster bakes it (the caster refuses what the mix cannot carry).
    if (pre || tf.usesGradient() || m.tf->usesGradient() || settings.shadows.enabled) {
      throw InputError(
          "channels: the physical mix of several visible channels does not yet "
          "carry pre-integrated classification, 2D TFs or shadows");
    }
    const auto d = tableDomainFor(m.volume->range);
    table.mix.push_back(
        {m.volume,
         m.tf->bake(tableEntries(settings), d[0], d[1], tableBakeSettings(*m.tf, settings),
                    m.volume->range[0], m.volume->range[1]),
         m.fused, m.toChannel});
  }
  if (request.labels != nullptr && request.labelTable != nullptr) {
    table.labels = request.labels;
    table.labelTable = request.labelTable;
    table.labelRatio = bake.opacityCorrection ? bake.step / bake.referenceStep : 1.0;
  }
  return table;
}

}  // namespace

ProbeResult probeRay(const Volume& volume, const TransferFunction& tf,
                     const RenderSettings& settings, const Camera& camera,
                     const ProbeRequest& request, const BlockRanges& blocks) {
  ProbeResult r;
  r.pixel = glm::dvec4(settings.background, 0.0);
  r.integral = r.pixel;
  const glm::dvec3 extent = volume.extent();
  const glm::dmat3 boxToDisplay = volume.boxToDisplay();
  const CameraFrame frame =
      inBoxFrame(resolveCamera(camera, extent, request.width, request.height), boxToDisplay);
  const Ray ray = frame.ray(request.i + 0.5, request.j + 0.5);
  const Spans spans = raySpans(ray, volume, settings, frame.orthographic);
  const bool front = spans[0][1] > spans[0][0];
  const bool back = spans[1][1] > spans[1][0];
  if (!front && !back) {
    return r;
  }
  r.hit = true;
  const double voxel = volume.voxelLength();
  const double entry = front ? spans[0][0] : spans[1][0];
  const double exit = back ? spans[1][1] : spans[0][1];
  r.entry = boxToDisplay * (ray.origin + ray.dir * entry);
  r.exit = boxToDisplay * (ray.origin + ray.dir * exit);
  r.lengthVoxels = (spans[0][1] - spans[0][0] + spans[1][1] - spans[1][0]) / voxel;
  r.stepVoxels = settings.step;
  RayGeometry g{volume,
                extent,
                ray.origin / extent + 0.5,
                ray.dir / extent,
                ray.dir,
                entry,
                settings.step * voxel,
                entry,
                lightPathFor(volume, settings, frame, ray.dir)};

  const bool pre = preIntegrated(settings);
  const Classifier table = classifierFor(volume, tf, settings, request, blocks);
  const BakeSettings bake = tableBakeSettings(tf, settings);
  const auto fx = static_cast<std::uint32_t>(request.framebufferOrigin[0] + request.i);
  const auto fy = static_cast<std::uint32_t>(request.framebufferOrigin[1] + request.j);
  const double offset = settings.jitter ? jitterHash(fx, fy) : 0.5;
  const Switches w = resolveSwitches(settings, !blocks.empty());
  std::optional<EmptyBlocks> empty;
  // (With a mix the GPU leaps only where every channel is empty: its leaps are not marked here.)
  if (w.skipping && request.mix.empty()) {
    empty.emplace(volume, blocks, table);
  }
  for (const auto& span : spans) {
    if (!(span[1] > span[0])) {
      continue;
    }
    g.t0 = span[0];
    const double segments = (span[1] - span[0]) / g.dt;
    const int n = std::max(static_cast<int>(std::ceil(segments - 1e-4)), 1);
    const double lastFraction = std::clamp(segments - (n - 1), 1e-6, 1.0);
    if (pre) {
      const PreIntegratedTable& preTable = preIntegratedFor(tf, bake, table.one);
      classifySegments(r, g, tf, settings, preTable, table, w, empty ? &*empty : nullptr, n,
                       lastFraction);
    } else {
      classifySamples(r, g, tf, settings, table, w, empty ? &*empty : nullptr, n, lastFraction,
                      offset);
    }
  }
  const glm::dvec4 ca = compositeSamples(r, table, settings, w);
  markContributionsAndLeaps(r, w.mip);
  r.pixel = glm::dvec4(glm::dvec3(ca) + (1.0 - ca.a) * settings.background, ca.a);
  // The fine-step integral is of the emission-absorption model alone: with shadows it is left out
  // (integralStep stays 0), not shown against a pixel it does not model.
  if (!w.mip && !g.lit && request.integralStep > 0.0 && request.mix.empty()) {
    // No more than 2^18 fine samples a ray: a coarser fine step on very long rays.
    r.integralStep = std::max(request.integralStep, r.lengthVoxels / 262144.0);
    glm::dvec4 sum(0.0);
    for (const auto& span : spans) {
      if (span[1] > span[0]) {
        g.t0 = span[0];
        // Front to back: the span behind shows through the one in front.
        sum += (1.0 - sum.a) * fineIntegral(g, tf, settings, span[1] - span[0], r.integralStep);
      }
    }
    r.integral = glm::dvec4(glm::dvec3(sum) + (1.0 - sum.a) * settings.background, sum.a);
  }
  return r;
}

}  // namespace tfs
