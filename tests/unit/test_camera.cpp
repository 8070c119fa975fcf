// Camera conventions of docs/contract.md §2.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

#include "renderer/render/camera.h"

using namespace tfs;

namespace {
void expectVec(const glm::dvec3& a, const glm::dvec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}
}  // namespace

TEST(Camera, AzimuthAndElevationPlaceTheEye) {
  const glm::dvec3 extent(2.0, 2.0, 2.0);
  const double d = std::sqrt(12.0);
  const double dist = (d / 2.0) / std::sin(15.0 * M_PI / 180.0);
  Camera c;
  c.azimuth = 0;
  c.elevation = 0;
  CameraFrame f = resolveCamera(c, extent, 64, 64);
  expectVec(f.eye, {0, 0, dist});
  expectVec(f.forward, {0, 0, -1});
  expectVec(f.up, {0, 1, 0});
  expectVec(f.right, {1, 0, 0});
  c.azimuth = 90;
  f = resolveCamera(c, extent, 64, 64);
  expectVec(f.eye, {dist, 0, 0});
  c.azimuth = 0;
  c.elevation = 90;
  f = resolveCamera(c, extent, 64, 64);
  expectVec(f.eye, {0, dist, 0});
  expectVec(f.forward, {0, -1, 0});
  c.elevation = 0;
  c.zoom = 2.0;
  expectVec(resolveCamera(c, extent, 64, 64).eye, {0, 0, dist / 2.0});
}

TEST(Camera, BoundingSphereFitsTheImageHeight) {
  const glm::dvec3 extent(2.0, 4.0, 6.0);
  const double radius = 0.5 * std::sqrt(4.0 + 16.0 + 36.0);
  Camera c;
  c.azimuth = 0;
  c.elevation = 0;
  for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
    c.projection = p;
    const CameraFrame f = resolveCamera(c, extent, 100, 50);
    // The ray through the top edge's centre is tangent to the bounding sphere.
    const Ray top = f.ray(50.0, 50.0);
    const glm::dvec3 toCentre = -top.origin;
    const double along = glm::dot(toCentre, top.dir);
    const double distance = std::sqrt(glm::dot(toCentre, toCentre) - along * along);
    EXPECT_NEAR(distance, radius, 1e-9) << (p == Projection::Perspective ? "perspective" : "ortho");
  }
}

TEST(Camera, PixelCentresAndBoxClipping) {
  const glm::dvec3 extent(8.0, 8.0, 40.0);
  Camera c;
  c.azimuth = 0;
  c.elevation = 0;
  c.projection = Projection::Orthographic;
  const CameraFrame f = resolveCamera(c, extent, 16, 16);
  const Ray r = f.ray(8.5, 8.5);
  double t0 = 0;
  double t1 = 0;
  ASSERT_TRUE(intersectBox(r, extent, t0, t1));
  EXPECT_NEAR(t1 - t0, 40.0, 1e-9);
  EXPECT_FALSE(intersectBox(f.ray(0.5, 0.5), extent, t0, t1));
}

// project() undoes ray(): any point on the ray through (px, py) shows at (px, py), in both
// projections, rolled and panned; a point behind the eye does not show.
TEST(Camera, APointOnAPixelsRayProjectsToThatPixel) {
  const glm::dvec3 extent(8.0, 12.0, 40.0);
  for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
    Camera c;
    c.projection = p;
    c.azimuth = 37.0;
    c.elevation = -21.0;
    c.roll = 15.0;
    c.zoom = 1.7;
    c.pan = {0.1, -0.05};
    const CameraFrame f = resolveCamera(c, extent, 320, 200);
    for (const auto& [px, py] : {std::pair{10.5, 20.25}, {160.0, 100.0}, {300.0, 190.5}}) {
      const Ray r = f.ray(px, py);
      for (double t : {1.0, 30.0, 80.0}) {
        double qx = 0;
        double qy = 0;
        ASSERT_TRUE(f.project(r.origin + r.dir * t, qx, qy));
        EXPECT_NEAR(qx, px, 1e-9);
        EXPECT_NEAR(qy, py, 1e-9);
      }
    }
    double qx = 0;
    double qy = 0;
    if (p == Projection::Perspective) {
      EXPECT_FALSE(f.project(f.eye - f.forward, qx, qy));
    }
  }
}

TEST(Camera, RollTurnsThePictureAboutTheLineOfSight) {
  const glm::dvec3 extent(2.0, 3.0, 4.0);
  Camera c;
  c.azimuth = 25.0;
  c.elevation = -10.0;
  c.pan = {0.1, 0.05};
  const CameraFrame still = resolveCamera(c, extent, 64, 48);
  c.roll = 90.0;
  const CameraFrame rolled = resolveCamera(c, extent, 64, 48);
  // Positive roll turns the picture clockwise: the world's up now points to the image's right.
  EXPECT_NEAR(glm::dot(rolled.right, still.up), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(rolled.up, still.right), -1.0, 1e-12);
  EXPECT_NEAR(glm::length(rolled.forward - still.forward), 0.0, 1e-12);
  // Half a turn maps pixel (x, y) to (W - x, H - y) when the view is not panned.
  c.pan = {0.0, 0.0};
  c.roll = 0.0;
  const CameraFrame a = resolveCamera(c, extent, 64, 48);
  c.roll = 180.0;
  const CameraFrame b = resolveCamera(c, extent, 64, 48);
  const Ray ra = a.ray(10.5, 7.5);
  const Ray rb = b.ray(64.0 - 10.5, 48.0 - 7.5);
  EXPECT_NEAR(glm::length(ra.dir - rb.dir), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(ra.origin - rb.origin), 0.0, 1e-9);
}
