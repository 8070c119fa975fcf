// The ray probe's light (docs/contract.md §7): where the shadow rays of one camera ray go and leave
// the box, and T_L marched as the shader's light.glsl marches it. GL-free.
#pragma once

#include <functional>
#include <optional>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "renderer/render/camera.h"
#include "renderer/render/render_settings.h"
#include "renderer/volume/volume.h"

namespace tfs {

/// The light as one camera ray meets it, in the box frame.
struct LightPath {
  glm::dvec3 light{0.0};  ///< unit, toward the light
  double phase = 1.0;     ///< the phase factor P along the camera ray
  double ambient = 0.3;   ///< k_a
  double dt = 1.0;        ///< the shadow rays' step, world units (the camera ray's)
  glm::dvec3 extent{1.0};
  glm::dvec3 clipLo{0.0};  ///< the box the shadow rays leave (the crop planes')
  glm::dvec3 clipHi{0.0};
  bool inverse = false;  ///< the inverse crop: the crop box below holds nothing
  glm::dvec3 cutLo{0.0};
  glm::dvec3 cutHi{0.0};
};

/// The light path of the camera ray along `rayDir` (box frame), or nullopt where nothing is lit
/// (shadows off, or MIP).
std::optional<LightPath> lightPathFor(const Volume& volume, const RenderSettings& settings,
                                      const CameraFrame& frame, const glm::dvec3& rayDir);

/// T_L at p (box frame): the shader's lightTransmittance(), each segment's opacity the corrected
/// table alpha `alphaAt(tc)` at its midpoint's texture coordinate.
double lightTransmittance(const LightPath& path, const glm::dvec3& p,
                          const std::function<double(const glm::dvec3&)>& alphaAt);

}  // namespace tfs
