// RenderSettings: the one place where the optical model's switches live (DESIGN.md §1).
#pragma once

#include <optional>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace tfs {

enum class Compositing { FrontToBack, BackToFront };
enum class RenderMode { Composite, MaximumIntensity };
enum class Projection { Perspective, Orthographic };

struct Shading {
  bool enabled = false;
  double ambient = 0.3;
  double diffuse = 0.7;
  double specular = 0.3;
  double shininess = 32.0;
  bool operator==(const Shading&) const = default;
};

struct RenderSettings {
  RenderMode mode = RenderMode::Composite;
  double step = 0.5;                    ///< Δt̃ in voxels
  std::optional<double> referenceStep;  ///< overrides the TF's Δt_ref when set
  Compositing compositing = Compositing::FrontToBack;
  bool earlyTermination = true;  ///< front-to-back only
  double ertThreshold = 0.99;    ///< (0, 1]; 1 = never terminate
  bool opacityCorrection = true;
  bool associated = true;  ///< off = the error the equations warn against
  bool jitter = false;
  /// Trilinear interpolation in float in the shader (exact) instead of the texture unit's
  /// fixed-point filtering (faster on GPUs, errors up to ~1/512 of a neighbour step).
  bool exactFiltering = true;
  /// Skip blocks where every sample classifies to opacity 0 (front-to-back, associated colours):
  /// the same image, fewer samples.
  bool emptySpaceSkipping = true;
  glm::dvec3 background{0.0, 0.0, 0.0};
  Shading shading;
  int tableSize = 4096;  ///< entries of the baked TF table (>= 1024)
  bool operator==(const RenderSettings&) const = default;
};

struct Camera {
  Projection projection = Projection::Perspective;
  double azimuth = 30.0;    ///< degrees about +y; 0 puts the eye on +z
  double elevation = 20.0;  ///< degrees about the camera's x axis; 90 looks down from +y
  double zoom = 1.0;        ///< 1: the bounding sphere just fits the image height
  /// Orbit centre offset in the view plane, in units of the box diagonal.
  glm::dvec2 pan{0.0, 0.0};
  bool operator==(const Camera&) const = default;
};

}  // namespace tfs
