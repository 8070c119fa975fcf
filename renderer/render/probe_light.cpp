// The ray probe's light: the shadow rays of light.glsl, in double precision.
#include "renderer/render/probe_light.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "renderer/render/light.h"

namespace tfs {

namespace {

/// The shader's shadowSpan(): the transmittance of [a, b] along p + ℓu in segments of dt, each
/// sampled at its midpoint, the last one cut at b.
double shadowSpan(const LightPath& path, const glm::dvec3& p, double a, double b,
                  const std::function<double(const glm::dvec3&)>& alphaAt) {
  const double segments = (b - a) / path.dt;
  if (!(segments > 0.0)) {
    return 1.0;
  }
  const int n = std::max(static_cast<int>(std::ceil(segments - 1e-4)), 1);
  const double last = std::clamp(segments - (n - 1), 1e-6, 1.0);
  double T = 1.0;
  for (int k = 0; k < n; ++k) {
    const double len = k == n - 1 ? last : 1.0;
    const glm::dvec3 tc = (p + path.light * (a + (k + 0.5 * len) * path.dt)) / path.extent + 0.5;
    T *= std::pow(1.0 - alphaAt(tc), len);
    if (k % 16 == 15 && T < 1e-7) {
      return 0.0;  // as the shader: what is left would change no pixel
    }
  }
  return T;
}

}  // namespace

std::optional<LightPath> lightPathFor(const Volume& volume, const RenderSettings& settings,
                                      const CameraFrame& frame, const glm::dvec3& rayDir) {
  if (!settings.shadows.enabled || settings.mode != RenderMode::Composite) {
    return std::nullopt;
  }
  const Shadows& sh = settings.shadows;
  LightPath path;
  path.light =
      lightDirection(sh.light, frame.forward, frame.right, frame.up, volume.boxToDisplay());
  path.phase = phaseFactor(sh.anisotropy, glm::dot(path.light, rayDir));
  path.ambient = sh.ambient;
  path.dt = settings.step * volume.voxelLength();
  path.extent = volume.extent();
  clipBounds(path.extent, volume.dims, settings.crop, path.clipLo, path.clipHi);
  path.inverse = settings.cropInverse && settings.crop.has_value();
  if (path.inverse) {
    path.cutLo = path.clipLo;
    path.cutHi = path.clipHi;
    clipBounds(path.extent, volume.dims, std::nullopt, path.clipLo, path.clipHi);
  }
  return path;
}

double lightTransmittance(const LightPath& path, const glm::dvec3& p,
                          const std::function<double(const glm::dvec3&)>& alphaAt) {
  const glm::dvec3& l = path.light;
  double u1 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    u1 = std::min(u1, std::max((path.clipLo[i] - p[i]) / l[i], (path.clipHi[i] - p[i]) / l[i]));
  }
  if (path.inverse) {
    double c0 = -std::numeric_limits<double>::infinity();
    double c1 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      const double ta = (path.cutLo[i] - p[i]) / l[i];
      const double tb = (path.cutHi[i] - p[i]) / l[i];
      c0 = std::max(c0, std::min(ta, tb));
      c1 = std::min(c1, std::max(ta, tb));
    }
    if (c1 > c0 && c1 > 0.0 && c0 < u1) {
      return shadowSpan(path, p, 0.0, std::max(c0, 0.0), alphaAt) *
             shadowSpan(path, p, std::min(c1, u1), u1, alphaAt);
    }
  }
  return shadowSpan(path, p, 0.0, u1, alphaAt);
}

}  // namespace tfs
