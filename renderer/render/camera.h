// Camera geometry of docs/contract.md §2, shared by the GPU ray caster (as uniforms) and the CPU
// reference.
#pragma once

#include <array>
#include <optional>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "renderer/render/render_settings.h"

namespace tfs {

struct Ray {
  glm::dvec3 origin;
  glm::dvec3 dir;  ///< unit length
};

/// A camera resolved for one box extent and image size.
struct CameraFrame {
  glm::dvec3 eye;      ///< perspective: the eye; orthographic: centre of the view plane
  glm::dvec3 right;    ///< unit
  glm::dvec3 up;       ///< unit
  glm::dvec3 forward;  ///< unit, from the eye toward the target
  double halfHeight;   ///< perspective: tan(fov/2); orthographic: half the view height (world)
  double aspect;       ///< width / height
  bool orthographic;
  int width;
  int height;

  /// The ray through pixel (i, j), i to the right, j upward from the bottom row; (i + 0.5, j + 0.5)
  /// is the pixel centre.
  Ray ray(double px, double py) const;
  /// The inverse of ray(): where the point p (the frame's coordinates) shows in the image, in the
  /// same pixel units. False for a point on or behind the eye's plane (perspective).
  bool project(const glm::dvec3& p, double& px, double& py) const;
};

inline constexpr double kFovYDegrees = 30.0;

/// The frame expressed in the volume box's own axes, for a box that the display frame sees
/// rotated by `boxToDisplay` (orthogonal: its transpose is its inverse). Rays then march and
/// sample in the box's frame, so clipping, steps and texture coordinates stay as for an
/// axis-aligned box.
CameraFrame inBoxFrame(const CameraFrame& frame, const glm::dmat3& boxToDisplay);

CameraFrame resolveCamera(const Camera& camera, const glm::dvec3& extent, int width, int height);

/// Intersects a ray with the box [-extent/2, extent/2]; returns false on a miss. t0 may be negative
/// when the origin is inside the box.
bool intersectBox(const Ray& ray, const glm::dvec3& extent, double& t0, double& t1);
/// The same against the axis-aligned bounds [lo, hi].
bool intersectBounds(const Ray& ray, const glm::dvec3& lo, const glm::dvec3& hi, double& t0,
                     double& t1);

/// The part of the box [-extent/2, extent/2] that rays enter and leave: the box, or what the crop
/// planes (voxel units from the low corner, each clamped to 0..dims) keep. The caster's clip
/// planes, and the probe's.
void clipBounds(const glm::dvec3& extent, const std::array<int, 3>& dims,
                const std::optional<std::array<double, 6>>& crop, glm::dvec3& lo, glm::dvec3& hi);

}  // namespace tfs
