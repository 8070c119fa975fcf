// RenderSettings and Camera: the one place where the optical model's switches, the camera and
// their defaults live (docs/contract.md §1, §2, §4), with the names the CLI and settings files use
// for each enum value. Everything else (CLI defaults, GUI, persistence) reads them from here.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "renderer/render/light.h"
#include "renderer/tf/shading.h"

namespace tfs {

enum class Compositing { FrontToBack, BackToFront };
enum class RenderMode { Composite, MaximumIntensity };
enum class Projection { Perspective, Orthographic };
/// How a sample becomes colour and opacity: post-classification looks the interpolated value up in
/// the 1D table (docs/contract.md §1); pre-integrated classification looks up each segment's
/// (front, back) values in a 2D table integrated through the TF (renderer/tf/preintegration.h).
enum class Classification { Post, PreIntegrated };
/// How the visible channels of a multi-channel volume meet in a pixel (docs/model.md, Channels):
/// physical (media in one space: extinctions and emissions add; exact), additive (each channel
/// composited alone, the images summed: napari's) or max (each channel's MIP, summed).
enum class ChannelMix { Physical, Additive, Max };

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
  /// Shadows and single scattering from one directional light (docs/contract.md §7); off: §1
  /// exactly.
  Shadows shadows;
  /// Crop planes x0, x1, y0, y1, z0, z1 in voxel units from the box's low corner (0..nx is the
  /// whole box along x): rays enter and leave at them. None: the whole box.
  std::optional<std::array<double, 6>> crop;
  /// Crop away the inside of the crop box instead: rays cross the whole box but not the crop box,
  /// entering and leaving its faces exactly as they do the planes. No effect without a crop box.
  bool cropInverse = false;
  int tableSize = 4096;  ///< entries of the baked TF table (>= 1024)
  Classification classification = Classification::Post;
  ChannelMix mix = ChannelMix::Physical;  ///< channels only; a scalar volume ignores it
  bool operator==(const RenderSettings&) const = default;
};

struct Camera {
  /// The range the GUI's zoom and elevation controls keep to.
  static constexpr double kMinZoom = 0.05;
  static constexpr double kMaxZoom = 50.0;
  static constexpr double kMaxElevation = 90.0;
  Projection projection = Projection::Perspective;
  double azimuth = 30.0;    ///< degrees about +y; 0 puts the eye on +z
  double elevation = 20.0;  ///< degrees about the camera's x axis; 90 looks down from +y
  /// Degrees about the line of sight, applied last; positive turns the picture clockwise.
  double roll = 0.0;
  double zoom = 1.0;  ///< 1: the bounding sphere just fits the image height
  /// Orbit centre offset in the view plane, in units of the box diagonal.
  glm::dvec2 pan{0.0, 0.0};
  bool operator==(const Camera&) const = default;
};

/// A named view (docs/contract.md §2): the camera angles that look at a patient from that side.
/// Volumes without orientation use the same angles on their voxel frame. The superior view is
/// rolled 180 degrees so that anterior is at the top of both it and the inferior view (3D Slicer's
/// convention).
struct NamedView {
  const char* name;
  double azimuth;
  double elevation;
  double roll;
};
inline constexpr std::array<NamedView, 6> kNamedViews{{{"anterior", 0.0, 0.0, 0.0},
                                                       {"posterior", 180.0, 0.0, 0.0},
                                                       {"left", 90.0, 0.0, 0.0},
                                                       {"right", -90.0, 0.0, 0.0},
                                                       {"superior", 0.0, 90.0, 180.0},
                                                       {"inferior", 0.0, -90.0, 0.0}}};

/// Points `cam` along `view`, upright and centred; projection and zoom stay.
inline void lookFrom(Camera& cam, const NamedView& view) {
  cam.azimuth = view.azimuth;
  cam.elevation = view.elevation;
  cam.roll = view.roll;
  cam.pan = {0.0, 0.0};
}

/// An enum value and its name on the command line and in settings and scene files.
template <typename E>
struct EnumName {
  E value;
  const char* name;
};
inline constexpr std::array<EnumName<Compositing>, 2> kCompositingNames{
    {{Compositing::FrontToBack, "front-to-back"}, {Compositing::BackToFront, "back-to-front"}}};
inline constexpr std::array<EnumName<RenderMode>, 2> kRenderModeNames{
    {{RenderMode::Composite, "composite"}, {RenderMode::MaximumIntensity, "mip"}}};
inline constexpr std::array<EnumName<Classification>, 2> kClassificationNames{
    {{Classification::Post, "post"}, {Classification::PreIntegrated, "pre-integrated"}}};
inline constexpr std::array<EnumName<ChannelMix>, 3> kChannelMixNames{
    {{ChannelMix::Physical, "physical"},
     {ChannelMix::Additive, "additive"},
     {ChannelMix::Max, "max"}}};
inline constexpr std::array<EnumName<Projection>, 2> kProjectionNames{
    {{Projection::Perspective, "perspective"}, {Projection::Orthographic, "orthographic"}}};
inline constexpr std::array<EnumName<ShadowMode>, 2> kShadowModeNames{
    {{ShadowMode::Exact, "exact"}, {ShadowMode::Volume, "volume"}}};

/// The name of `value` in `table` ("?" when missing, which a test rules out).
template <typename E, std::size_t N>
constexpr const char* nameOf(const std::array<EnumName<E>, N>& table, E value) {
  for (const auto& e : table) {
    if (e.value == value) {
      return e.name;
    }
  }
  return "?";
}
/// The value called `name` in `table`, if any.
template <typename E, std::size_t N>
constexpr std::optional<E> valueOf(const std::array<EnumName<E>, N>& table, std::string_view name) {
  for (const auto& e : table) {
    if (name == e.name) {
      return e.value;
    }
  }
  return std::nullopt;
}
/// All names of `table`, for CLI choices.
template <typename E, std::size_t N>
std::vector<std::string> namesOf(const std::array<EnumName<E>, N>& table) {
  std::vector<std::string> out;
  out.reserve(N);
  for (const auto& e : table) {
    out.emplace_back(e.name);
  }
  return out;
}

}  // namespace tfs
