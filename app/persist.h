// What the GUI remembers between runs: window geometry, panel sizes, render settings, camera,
// compare choice and the last volume. Stored as JSON in configDir()/settings.json.
#pragma once

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>

#include "renderer/render/compare_choice.h"
#include "renderer/render/render_settings.h"

namespace tfs::app {

struct Persisted {
  /// The window's position on the virtual desktop; negative is a real position (a monitor left of
  /// or above the primary one). kUnsetPosition: never saved, the window manager places it.
  static constexpr int kUnsetPosition = -(1 << 30);
  int windowX = kUnsetPosition;
  int windowY = kUnsetPosition;
  int windowWidth = 1280;
  int windowHeight = 800;
  float leftPanelWidth = 370.0f;
  float editorHeight = 290.0f;
  bool fourViews = false;  ///< the layout: the 3D view and the three slices (else 3D alone)
  bool sliceWindow = false;
  double labelFill = 0.5;  ///< a label map's fill over the slices, [0, 1]
  bool labelOutline =
      true;  ///< and its outline  ///< the slices in grey through a window (else the TF's colours)
  RenderSettings settings;
  Camera camera;
  CompareState compare;
  std::string lastVolume;
  std::vector<std::string> recentScenes;   ///< newest first, at most kMaxRecentScenes
  std::vector<std::string> recentVolumes;  ///< newest first, likewise
  /// Files of many presets loaded into the preset browser (Slicer's presets.xml, a ParaView
  /// colour-map file), listed again at the next start; newest first, likewise.
  std::vector<std::string> importedPresets;
  /// ParaView maps at their preset range (the Presets tab's switch), not stretched to the data.
  bool presetRange = false;
  /// The voxel spacing (mm) the user gave each file whose own was missing or wrong, by path;
  /// at most kMaxRememberedSpacings, the newest kept.
  std::vector<std::pair<std::string, std::array<double, 3>>> spacings;
  /// The folder each kind of file dialog showed last ("volume", "preset", "scene", "export").
  std::map<std::string, std::string> folders;
  /// The working TF (a preset object), restored with lastVolume on the next launch.
  nlohmann::json tf;
  /// The label map on lastVolume as a scene's volume.labels holds it (path, the table as edited,
  /// mode), and the keyframes as an animation file holds them; null when there were none. Both
  /// come back with lastVolume (a file that has gone is reported, not fatal).
  nlohmann::json labels;
  nlohmann::json keyframes;
  /// Not saved: what loading the file said (a bad settings.json moved aside), for the window.
  std::string startupNote;
};
/// The window's size fitted into a monitor's work area of workW x workH (the screen less its
/// panels): each side larger than the work area's shrinks to it; a size that fits is kept (and
/// a work area of no size, a monitor that says nothing, changes nothing).
void fitWindowToWorkArea(int& width, int& height, int workW, int workH);
inline constexpr std::size_t kMaxRecentScenes = 8;
inline constexpr std::size_t kMaxRememberedSpacings = 64;
/// The spacing remembered for `path`, if any.
std::optional<std::array<double, 3>> rememberedSpacing(const Persisted& p, const std::string& path);
/// Remembers `spacing` for `path` (none: forgets it), newest first.
void rememberSpacing(Persisted& p, const std::string& path,
                     const std::optional<std::array<double, 3>>& spacing);
/// Puts `path` first in `recent` (once), keeping at most kMaxRecentScenes.
void rememberRecent(std::vector<std::string>& recent, const std::string& path);

nlohmann::json toJson(const Persisted& p);
/// Reads what it understands and keeps defaults for the rest (an old or hand-edited file
/// never stops the app).
Persisted persistedFromJson(const nlohmann::json& j);

/// Every file of the configuration folder is read through this: a regular file (never a FIFO
/// or device, which would block), at most kMaxConfigBytes, JSON. A file that is none of these is
/// moved aside to NAME.bad and `note` says so (the caller shows it and starts with defaults).
/// Nothing there: nullopt and no note.
inline constexpr std::uintmax_t kMaxConfigBytes = std::uintmax_t{64} << 20;
std::optional<nlohmann::json> readConfigJson(const std::filesystem::path& path, std::string& note);

/// Loads configDir()/settings.json; defaults when it is missing or unreadable (the problem is
/// reported in `warning`).
Persisted loadPersisted(std::string& warning);
/// Saves atomically; returns false with `error` set on failure.
bool savePersisted(const Persisted& p, std::string& error);

}  // namespace tfs::app
