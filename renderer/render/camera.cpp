// Orbit camera of docs/contract.md §2 and analytic ray-box clipping.
#include "renderer/render/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace tfs {

CameraFrame resolveCamera(const Camera& camera, const glm::dvec3& extent, int width, int height) {
  const double az = camera.azimuth * std::numbers::pi / 180.0;
  const double el = camera.elevation * std::numbers::pi / 180.0;
  const double diameter = std::sqrt(glm::dot(extent, extent));
  const double zoom = camera.zoom > 0.0 ? camera.zoom : 1.0;
  const double halfFov = kFovYDegrees * 0.5 * std::numbers::pi / 180.0;

  CameraFrame f{};
  // Azimuth rotates about +y, elevation about the camera's x axis (the rotated +x).
  const glm::dvec3 toEye{std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)};
  f.right = {std::cos(az), 0.0, -std::sin(az)};
  f.up = {-std::sin(el) * std::sin(az), std::cos(el), -std::sin(el) * std::cos(az)};
  if (camera.roll != 0.0) {
    // The view's axes turn about the line of sight: the picture turns the other way (clockwise
    // for a positive roll).
    const double r = camera.roll * std::numbers::pi / 180.0;
    const glm::dvec3 right = f.right;
    f.right = std::cos(r) * right + std::sin(r) * f.up;
    f.up = -std::sin(r) * right + std::cos(r) * f.up;
  }
  f.forward = -toEye;
  const glm::dvec3 target = (f.right * camera.pan.x + f.up * camera.pan.y) * diameter;
  f.orthographic = camera.projection == Projection::Orthographic;
  f.width = width;
  f.height = height;
  f.aspect = static_cast<double>(width) / static_cast<double>(height);
  if (f.orthographic) {
    f.halfHeight = 0.5 * diameter / zoom;
    f.eye = target + toEye * diameter;  // any point outside the bounding sphere will do
  } else {
    f.halfHeight = std::tan(halfFov);
    f.eye = target + toEye * ((diameter / 2.0) / std::sin(halfFov) / zoom);
  }
  return f;
}

CameraFrame inBoxFrame(const CameraFrame& frame, const glm::dmat3& boxToDisplay) {
  const glm::dmat3 toBox = glm::transpose(boxToDisplay);
  CameraFrame f = frame;
  f.eye = toBox * frame.eye;
  f.right = toBox * frame.right;
  f.up = toBox * frame.up;
  f.forward = toBox * frame.forward;
  return f;
}

Ray CameraFrame::ray(double px, double py) const {
  const double sx = (2.0 * px / width - 1.0) * aspect * halfHeight;
  const double sy = (2.0 * py / height - 1.0) * halfHeight;
  if (orthographic) {
    return {eye + right * sx + up * sy, forward};
  }
  return {eye, glm::normalize(forward + right * sx + up * sy)};
}

bool CameraFrame::project(const glm::dvec3& p, double& px, double& py) const {
  const glm::dvec3 d = p - eye;
  double sx = glm::dot(d, right);
  double sy = glm::dot(d, up);
  if (!orthographic) {
    const double z = glm::dot(d, forward);
    if (!(z > 1e-12)) {
      return false;
    }
    sx /= z;
    sy /= z;
  }
  px = (sx / (aspect * halfHeight) + 1.0) * 0.5 * width;
  py = (sy / halfHeight + 1.0) * 0.5 * height;
  return true;
}

bool intersectBounds(const Ray& ray, const glm::dvec3& lo, const glm::dvec3& hi, double& t0,
                     double& t1) {
  t0 = -std::numeric_limits<double>::infinity();
  t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (ray.dir[a] == 0.0) {
      if (ray.origin[a] < lo[a] || ray.origin[a] > hi[a]) {
        return false;
      }
      continue;
    }
    double ta = (lo[a] - ray.origin[a]) / ray.dir[a];
    double tb = (hi[a] - ray.origin[a]) / ray.dir[a];
    if (ta > tb) {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 > t0;
}

bool intersectBox(const Ray& ray, const glm::dvec3& extent, double& t0, double& t1) {
  return intersectBounds(ray, -0.5 * extent, 0.5 * extent, t0, t1);
}

void clipBounds(const glm::dvec3& extent, const std::array<int, 3>& dims,
                const std::optional<std::array<double, 6>>& crop, glm::dvec3& lo, glm::dvec3& hi) {
  lo = -0.5 * extent;
  hi = 0.5 * extent;
  if (!crop) {
    return;
  }
  for (std::size_t a = 0; a < 3; ++a) {
    const double voxels = dims[a];
    const auto i = static_cast<glm::length_t>(a);
    const double perVoxel = extent[i] / voxels;
    lo[i] = -0.5 * extent[i] + std::clamp((*crop)[2 * a], 0.0, voxels) * perVoxel;
    hi[i] = -0.5 * extent[i] + std::clamp((*crop)[2 * a + 1], 0.0, voxels) * perVoxel;
  }
}

}  // namespace tfs
