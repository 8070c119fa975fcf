// CPU oracles in double precision: the GPU's discrete model along one ray, and the continuous
// integral for piecewise-constant media.
#include "tests/support/cpu_reference.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <glm/geometric.hpp>

namespace tfs {

namespace {

/// Composites the discrete model given a classifier of segment k (returns Ĉ and the table's Ã).
template <typename Classify>
ReferenceResult composite(int n, double lastFraction, const RenderSettings& settings,
                          Classify classify) {
  ReferenceResult r;
  glm::dvec3 C(0.0);
  double A = 0.0;
  const bool btf = settings.compositing == Compositing::BackToFront;
  const bool ert = settings.earlyTermination && !btf && settings.ertThreshold < 1.0;
  for (int i = 0; i < n; ++i) {
    const int k = btf ? n - 1 - i : i;
    const double len = k == n - 1 ? lastFraction : 1.0;
    const glm::dvec4 e = classify(k, len);  // (Ĉ, Ã) for a full segment
    ++r.samples;
    double a = e.a;
    if (len < 1.0) {
      a = a >= 1.0 ? 1.0 : -std::expm1(len * std::log1p(-a));
    }
    const glm::dvec3 c = settings.associated ? glm::dvec3(e) * a : glm::dvec3(e);
    if (btf) {
      C = c + (1.0 - a) * C;
      A = a + (1.0 - a) * A;
    } else {
      C += (1.0 - A) * c;
      A += (1.0 - A) * a;
      if (ert && A >= settings.ertThreshold) {
        break;
      }
    }
  }
  r.rgba = glm::dvec4(C + (1.0 - A) * settings.background, A);
  return r;
}

double correctedAlpha(double alpha, const RenderSettings& settings, double referenceStep) {
  if (!settings.opacityCorrection) {
    return alpha;
  }
  return alpha >= 1.0 ? 1.0 : -std::expm1((settings.step / referenceStep) * std::log1p(-alpha));
}

/// (Ĉ, α) of one sample at tc, the TF classified exactly (docs/contract.md §1, §6), α at the
/// reference step.
glm::dvec4 classifyAt(const Volume& volume, const TransferFunction& tf, const glm::dvec3& tc) {
  const double lo = volume.range[0];
  const double hi = volume.range[1];
  const double v = sampleTrilinear(volume, tc);
  if (!tf.usesGradient()) {
    return tf.sample(tf.toTfX(v, lo, hi));
  }
  // A sample whose g is not a number is transparent.
  const double g = glm::length(sampleGradient(volume, tc));
  return std::isfinite(g) && std::isfinite(v) ? tf.sample2D(tf.toTfX(v, lo, hi), g)
                                              : glm::dvec4(0.0);
}

/// classifyAt under the labels (when given): α·m, the label's colour where it has one.
glm::dvec4 labelledAt(const Volume& volume, const TransferFunction& tf, const glm::dvec3& tc,
                      const ReferenceLabels& labels) {
  const glm::dvec4 s = classifyAt(volume, tf, tc);
  if (labels.map == nullptr) {
    return s;
  }
  const glm::vec4 l = labelLookup(*labels.table, labelAt(*labels.map, tc));
  if (!(l.a > 0.0f)) {
    return glm::dvec4(0.0);
  }
  const glm::dvec3 c = l.r >= 0.0f ? glm::dvec3(l.r, l.g, l.b) : glm::dvec3(s);
  return {c, s.a * static_cast<double>(l.a)};
}

/// T_L at p (box frame) toward `ell` (docs/contract.md §7): segments of dt from p to the box's
/// face, the last one cut there, each sampled at its midpoint with the corrected opacity.
double lightTransmittance(const Volume& volume, const TransferFunction& tf,
                          const RenderSettings& settings, const glm::dvec3& p,
                          const glm::dvec3& ell, double dt, double ref,
                          const ReferenceLabels& labels) {
  const glm::dvec3 half = volume.extent() * 0.5;
  double u1 = 1e300;
  for (int a = 0; a < 3; ++a) {
    if (ell[a] != 0.0) {
      u1 = std::min(u1, std::max((-half[a] - p[a]) / ell[a], (half[a] - p[a]) / ell[a]));
    }
  }
  const double segments = u1 / dt;
  if (!(segments > 0.0)) {
    return 1.0;
  }
  const int n = std::max(static_cast<int>(std::ceil(segments - 1e-4)), 1);
  const double last = std::clamp(segments - (n - 1), 1e-6, 1.0);
  double T = 1.0;
  for (int k = 0; k < n; ++k) {
    const double len = k == n - 1 ? last : 1.0;
    const glm::dvec3 q = p + ell * ((k + 0.5 * len) * dt);
    const double a =
        correctedAlpha(labelledAt(volume, tf, q / volume.extent() + 0.5, labels).a, settings, ref);
    T *= a >= 1.0 ? 0.0 : std::exp(len * std::log1p(-a));
  }
  return T;
}

}  // namespace

ReferenceResult referencePixel(const Volume& volume, const TransferFunction& tf,
                               const RenderSettings& settings, const Camera& camera, int width,
                               int height, int i, int j, ReferenceLabels labels) {
  assert(!settings.jitter && settings.mode == RenderMode::Composite && !settings.shading.enabled &&
         !settings.crop);
  const glm::dvec3 extent = volume.extent();
  const CameraFrame frame =
      inBoxFrame(resolveCamera(camera, extent, width, height), volume.boxToDisplay());
  const Ray ray = frame.ray(i + 0.5, j + 0.5);
  double t0 = 0.0;
  double t1 = 0.0;
  ReferenceResult r;
  if (!intersectBox(ray, extent, t0, t1) || (!frame.orthographic && t1 <= 0.0)) {
    r.rgba = glm::dvec4(settings.background, 0.0);
    return r;
  }
  if (!frame.orthographic) {
    t0 = std::max(t0, 0.0);
  }
  const double dt = settings.step * volume.voxelLength();
  const double segments = (t1 - t0) / dt;
  const int n = std::max(static_cast<int>(std::ceil(segments - 1e-4)), 1);
  const double last = std::clamp(segments - (n - 1), 1e-6, 1.0);
  const double ref = settings.referenceStep.value_or(tf.referenceStep);
  const Shadows& sh = settings.shadows;
  const glm::dvec3 ell =
      lightDirection(sh.light, frame.forward, frame.right, frame.up, volume.boxToDisplay());
  const double phase = phaseFactor(sh.anisotropy, glm::dot(ell, ray.dir));
  return composite(n, last, settings, [&](int k, double len) {
    const double t = t0 + (k + 0.5 * len) * dt;
    const glm::dvec3 p = ray.origin + ray.dir * t;
    const glm::dvec4 s = labelledAt(volume, tf, p / extent + 0.5, labels);
    glm::dvec3 c(s);
    if (sh.enabled) {
      // docs/contract.md §7: q = κ·Ĉ·(k_a + k_d·T_L·P).
      const double lit =
          s.a > 0.0 ? lightTransmittance(volume, tf, settings, p, ell, dt, ref, labels) * phase
                    : 0.0;
      c *= sh.ambient + (1.0 - sh.ambient) * lit;
    }
    return glm::dvec4(c, correctedAlpha(s.a, settings, ref));
  });
}

glm::dvec4 continuousIntegral(const std::vector<MediumSegment>& segments,
                              const glm::dvec3& background) {
  glm::dvec3 C(0.0);
  double transmittance = 1.0;
  for (const auto& s : segments) {
    const double t = std::exp(-s.kappa * s.length);
    C += transmittance * s.color * (1.0 - t);
    transmittance *= t;
  }
  return glm::dvec4(C + transmittance * background, 1.0 - transmittance);
}

glm::dvec4 discreteIntegral(const std::vector<MediumSegment>& segments, double step,
                            double referenceStep, const RenderSettings& settings) {
  double total = 0.0;
  for (const auto& s : segments) {
    total += s.length;
  }
  const double count = total / step;
  const int n = std::max(static_cast<int>(std::ceil(count - 1e-9)), 1);
  const double last = std::clamp(count - (n - 1), 1e-12, 1.0);
  RenderSettings local = settings;
  local.step = step;
  const ReferenceResult r = composite(n, last, local, [&](int k, double len) {
    const double t = (k + 0.5 * len) * step;
    double start = 0.0;
    const MediumSegment* m = &segments.back();
    for (const auto& s : segments) {
      if (t < start + s.length) {
        m = &s;
        break;
      }
      start += s.length;
    }
    const double alpha = -std::expm1(-m->kappa * referenceStep);  // α at the reference step
    return glm::dvec4(m->color, correctedAlpha(alpha, local, referenceStep));
  });
  return r.rgba;
}

}  // namespace tfs
