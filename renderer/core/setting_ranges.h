// The range of every numeric render, shading, camera and image setting: the one table that the
// CLI, the scene reader, the preset importers, the GUI's remembered settings and its widgets
// check against, so that the same value is refused (or clamped to) the same way everywhere.
// The ranges keep every rendered pixel finite: shading terms of 1e300 would make Inf colours.
#pragma once

#include <array>

#include "renderer/core/checked_number.h"

namespace tfs {

struct SettingRange {
  const char* name;  ///< as in scene files (render.step, render.shading.ambient, camera.zoom)
  const char* flag;  ///< the CLI flag, or "" where there is none
  NumberRange range;
  double fallback;  ///< the default (RenderSettings, Camera, docs/contract.md §4)
  /// The span a GUI slider offers, inside `range` (typing a value reaches the rest of it); lo =
  /// hi where the GUI has no slider. `logarithmic`: the slider moves in ratios.
  NumberRange slider{0.0, 0.0};
  bool logarithmic = false;
};

namespace ranges {
inline constexpr SettingRange kStep{"render.step", "--step",    {0.0, 1e4, true},
                                    0.5,           {0.05, 4.0}, true};
inline constexpr SettingRange kReferenceStep{
    "render.referenceStep", "--reference-step", {0.0, 1e4, true}, 1.0, {0.05, 4.0}, true};
inline constexpr SettingRange kErtThreshold{
    "render.ertThreshold", "--ert-threshold", {0.0, 1.0, true}, 0.99, {0.5, 1.0}};
inline constexpr SettingRange kBackground{"render.background", "--background", {0.0, 1.0}, 0.0};
inline constexpr SettingRange kAmbient{
    "render.shading.ambient", "--ambient", {0.0, 100.0}, 0.3, {0.0, 1.0}};
inline constexpr SettingRange kDiffuse{
    "render.shading.diffuse", "--diffuse", {0.0, 100.0}, 0.7, {0.0, 1.0}};
inline constexpr SettingRange kSpecular{
    "render.shading.specular", "--specular", {0.0, 100.0}, 0.3, {0.0, 1.0}};
inline constexpr SettingRange kShininess{
    "render.shading.shininess", "--shininess", {0.0, 1e4, true}, 32.0, {1.0, 128.0}, true};
inline constexpr SettingRange kShadowAmbient{
    "render.shadows.ambient", "--shadow-ambient", {0.0, 1.0}, 0.3, {0.0, 1.0}};
inline constexpr SettingRange kAnisotropy{
    "render.shadows.anisotropy", "--anisotropy", {-1.0, 1.0, true, true}, 0.0, {-0.99, 0.99}};
inline constexpr SettingRange kCrop{"render.crop", "--crop", {0.0, 1e9}, 0.0};
inline constexpr SettingRange kAzimuth{"camera.azimuth", "--azimuth", {-1e6, 1e6}, 30.0};
inline constexpr SettingRange kElevation{"camera.elevation", "--elevation", {-90.0, 90.0}, 20.0};
inline constexpr SettingRange kRoll{"camera.roll", "--roll", {-1e6, 1e6}, 0.0};
inline constexpr SettingRange kZoom{"camera.zoom", "--zoom", {0.0, 1e6, true}, 1.0};
inline constexpr SettingRange kPan{"camera.pan", "", {-1e6, 1e6}, 0.0};
inline constexpr SettingRange kTableSize{"render.tableSize", "", {1024, 16384}, 4096};
inline constexpr SettingRange kAzimuthStep{
    "bench.azimuthStep", "--azimuth-step", {-360.0, 360.0}, 1.0};
inline constexpr SettingRange kRawSpacing{"volume.raw.spacing", "--raw-spacing", {1e-9, 1e9}, 1.0};
// Movies (docs/contract.md §8): the animation file's keys and the movie command's flags.
inline constexpr SettingRange kMovieDuration{"duration", "--duration", {0.0, 1e6, true}, 2.0};
// An MP4's time base is 1/fps: below a hundredth of a frame per second the encoder refuses it.
inline constexpr SettingRange kMovieFps{"fps", "--fps", {0.01, 1000.0}, 30.0};
inline constexpr SettingRange kMovieTime{"time", "--animation-time", {0.0, 1e6}, 0.0};
inline constexpr SettingRange kMovieOrbit{"orbit", "--orbit", {-36000.0, 36000.0}, 0.0};
// Time series (docs/contract.md §13): the step shown, from 0 (a series says how many it holds).
inline constexpr SettingRange kTime{"volume.time", "--time", {0.0, 100000.0}, 0.0};
inline constexpr SettingRange kPlayRate{"playback.rate", "--rate", {0.0, 1000.0}, 0.0};
// Label maps over slices (docs/contract.md §9): how strongly a label's colour fills its voxels.
inline constexpr SettingRange kLabelFill{"slice.labelFill", "--label-fill", {0.0, 1.0}, 0.5};

/// Every entry, for the tests and the documentation.
inline constexpr std::array<SettingRange, 26> kAll{
    kStep,      kReferenceStep, kErtThreshold, kBackground,  kAmbient,    kDiffuse,       kSpecular,
    kShininess, kShadowAmbient, kAnisotropy,   kCrop,        kAzimuth,    kElevation,     kRoll,
    kZoom,      kPan,           kTableSize,    kAzimuthStep, kRawSpacing, kMovieDuration, kMovieFps,
    kMovieTime, kMovieOrbit,    kLabelFill,    kTime,        kPlayRate};

/// Integer limits: image sizes, bench frame counts.
inline constexpr long long kMaxImageSide = 16384;
inline constexpr long long kMaxBenchFrames = 100000;
inline constexpr long long kMaxBenchWarmup = 10000;
}  // namespace ranges

/// Throws InputError "WHERE: expected a number in RANGE, got V" unless `v` is in `s`'s range.
inline void checkSetting(double v, const SettingRange& s, const std::string& where) {
  checkNumber(v, where, s.range);
}

/// `v` when in range, else the setting's default: for remembered state, which is never an error.
inline double settingOrDefault(double v, const SettingRange& s) {
  return s.range.contains(v) ? v : s.fallback;
}

}  // namespace tfs
