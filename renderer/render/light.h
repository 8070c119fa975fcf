// The light of docs/contract.md §7: one directional light given in the camera or the display frame,
// the shadow settings, and the Henyey–Greenstein phase factor. GL-free: the caster, the CPU
// reference and the probe share it.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace tfs {

/// Where the light's direction is given: the camera frame (azimuth and elevation in degrees from
/// the line of sight, camera:0,0 the headlight) or the display frame of §2 (a vector toward the
/// light).
enum class LightFrame { Camera, World };

struct Light {
  LightFrame frame = LightFrame::Camera;
  /// Camera: (azimuth, elevation, 0) in degrees; world: (x, y, z), not zero.
  glm::dvec3 value{0.0};
  bool operator==(const Light&) const = default;
};

/// `v` scaled to length 1 without overflow or underflow (divided by its largest component first,
/// so (1e308, 1e308, 0) and (1e-310, 0, 0) have directions too), or nullopt for a zero or
/// non-finite vector.
std::optional<glm::dvec3> unitVector(const glm::dvec3& v);

/// "camera:AZ,EL" or "world:X,Y,Z" (numbers finite, a world vector not zero), else nullopt.
std::optional<Light> parseLight(std::string_view text);
/// The text parseLight reads back.
std::string lightText(const Light& light);

/// How T_L is found: each sample's shadow ray marched (the reference), or looked up in a light
/// volume built once per change of TF, light or crop (the interactive mode; its error against
/// the exact mode is in docs/performance.md and bounded by ShadowVolume tests).
enum class ShadowMode { Exact, Volume };

struct Shadows {
  bool enabled = false;
  ShadowMode mode = ShadowMode::Volume;
  Light light;
  double ambient = 0.3;     ///< k_a: the part of the light that no shadow takes
  double anisotropy = 0.0;  ///< G of the Henyey–Greenstein phase function, in (-1, 1)
  bool operator==(const Shadows&) const = default;
};

/// ℓ, the unit vector toward the light, in the box frame, given the camera's axes in that frame
/// and the box-to-display rotation (world lights are given in the display frame).
glm::dvec3 lightDirection(const Light& light, const glm::dvec3& forward, const glm::dvec3& right,
                          const glm::dvec3& up, const glm::dmat3& boxToDisplay);

/// `light` turned by a drag in the view: dAzimuth degrees to the right and dElevation up, as seen
/// by a camera whose right and up axes (display frame) are given. A camera light's azimuth wraps
/// to [-180, 180] and its elevation stops at ±90; a world light's vector turns about the view's
/// up and right axes, keeping its length (1 where the length overflows a double).
Light turnLight(const Light& light, double dAzimuth, double dElevation, const glm::dvec3& right,
                const glm::dvec3& up);

/// P = 4π·p_HG(μ) with anisotropy g: 1 for g = 0; μ the cosine between the light's direction of
/// travel and the direction toward the eye.
double phaseFactor(double g, double mu);

}  // namespace tfs
