// Scene files, format "tfstudio.scene", version 1 (docs/contract.md §5): one view complete enough
// to be rendered again anywhere (the volume reference, the transfer function, every render setting,
// the camera and the image size). The GUI saves and opens them; `tfstudio render --scene` renders
// them.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "renderer/formats/volume/time_series.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/render/render_settings.h"
#include "renderer/tf/transfer_function.h"
#include "renderer/volume/labels.h"

namespace tfs {

inline constexpr const char* kSceneFormat = "tfstudio.scene";
inline constexpr int kSceneVersion = 1;

/// `volume.labels` (docs/contract.md §10): the label map, its table and the mode.
struct SceneLabels {
  std::string path;       ///< as the file writes it (resolved as the volume's path is)
  std::string tablePath;  ///< "table" given as a path; empty when embedded or absent
  /// "table" given as an object (what the GUI saves: the table as edited); none: tablePath's
  /// file, else the distinct colours.
  std::optional<LabelTable> table;
  LabelMode mode = LabelMode::Mask;
};

/// One channel of `volume.channels` (docs/contract.md §11): which channel of the volume, its TF
/// (none: the default ramp in its dye's colour), whether it shows, and a name.
struct SceneChannel {
  int source = 0;
  /// "source" as a path: a volume joined from another file (relative to the scene's folder, as
  /// volume.path), on its own grid in the same space.
  std::string path;
  std::optional<TransferFunction> tf;
  bool visible = true;
  std::string name;
};

struct SceneVolume {
  /// As the file writes it: relative to the scene file's folder, absolute, or synthetic:...
  std::string path;
  std::optional<RawSpec> raw;  ///< a raw volume's layout ("raw" beside "path")
  /// "spacing": [x, y, z] mm over the file's own (--spacing); none: the file's.
  std::optional<glm::dvec3> spacing;
  std::optional<SceneLabels> labels;
  /// The channels rendered, in order; empty: every channel of the volume (a scalar volume's scene
  /// has none).
  std::vector<SceneChannel> channels;
  /// "time": the step shown of a series (docs/contract.md §13), a number in [0, steps - 1];
  /// none: step 0. A render number, so keyframes interpolate it.
  std::optional<double> time;
  /// "timeInterpolation": "nearest" (default) or "linear".
  std::optional<TimeInterpolation> timeInterpolation;
};

struct Scene {
  SceneVolume volume;
  /// Embedded, so that the scene stands alone; absent: the command line's --tf or the default.
  std::optional<TransferFunction> tf;
  RenderSettings settings;
  Camera camera;
  int width = 512;
  int height = 512;
  /// The document as loaded (an object, or null for a new scene). Saving starts from it, so the
  /// keys this version does not know, at any level, survive a load and a save.
  nlohmann::json document;
};

/// Parses a scene document. Missing keys take the CLI's defaults (docs/contract.md §4; a missing
/// render.shading takes the TF's shading, else off). Throws InputError "FILE: JSON.PATH: problem".
Scene sceneFromJson(const nlohmann::json& doc, const std::string& file);
/// The scene's document: scene.document with every key this version knows written over.
nlohmann::json sceneToJson(const Scene& scene);

/// A JSON value as the errors of scene and animation files quote it (its text, cut at 40
/// characters).
std::string describeJson(const nlohmann::json& j);

/// Loads a scene file (errors name the file and the JSON path).
Scene loadScene(const std::string& path);
/// Saves atomically (temporary file in the same folder, then rename). Throws Error.
void saveScene(const Scene& scene, const std::string& path);

/// The volume the scene at `sceneFile` names, as loadVolume takes it: synthetic and absolute
/// paths as written; a relative path against the scene's folder, or, when nothing is there, against
/// $TFS_SAMPLES_DIR (where scripts/fetch-samples puts the sample scans the repository's scenes
/// use).
std::string resolveSceneVolume(const std::string& volumePath, const std::string& sceneFile);
/// The path to write for `volumePath` in a scene saved at `sceneFile`: relative to the scene's
/// folder when the volume lies in it or below it, else absolute (synthetic specs as they are).
std::string sceneRelativeVolume(const std::string& volumePath, const std::string& sceneFile);
/// A scene's label map and table paths (volume.labels) resolved against the scene file `base`
/// as its volume's path is, and made relative to the file `file` for saving.
void resolveSceneLabels(std::optional<SceneLabels>& labels, const std::string& base);
void relativeSceneLabels(std::optional<SceneLabels>& labels, const std::string& file);

/// The "render" object of a scene (also what the GUI remembers between runs).
nlohmann::json renderSettingsToJson(const RenderSettings& s);
/// The "camera" object of a scene.
nlohmann::json cameraToJson(const Camera& c);
/// A "render" object read as a scene's is (the field table, setting_fields.h) over `base`: the
/// keys it holds replace base's. Throws InputError "FILE: render.KEY: problem"; lenient (the
/// GUI's remembered settings): a bad value keeps base's and the rest is read.
RenderSettings renderSettingsFromJson(const nlohmann::json& render, const std::string& file,
                                      const RenderSettings& base, bool lenient = false);
/// A "camera" object read as a scene's is, over `base`.
Camera cameraFromJson(const nlohmann::json& camera, const std::string& file, const Camera& base,
                      bool lenient = false);

}  // namespace tfs
