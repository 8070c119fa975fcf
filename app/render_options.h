// Command-line options shared by `tfstudio render`, `tfstudio bench` and the GUI (docs/contract.md
// §4).
#pragma once

#include <CLI/CLI.hpp>

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "renderer/core/checked_number.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/volume/time_series.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/render/render_settings.h"
#include "renderer/tf/transfer_function.h"
#include "renderer/volume/labels.h"
#include "renderer/volume/volume.h"

namespace tfs::app {

/// The options as typed. The settings' flags are the field tables' (setting_fields.h): their
/// text is kept by flag, and only those given on the command line are applied, over the
/// defaults of RenderSettings and Camera (or the scene's, with --scene).
struct RenderOptions {
  std::string volume;
  std::string tfPath;
  std::string size = "512x512";
  /// The text of each settings flag given ("--step" -> "0.25"), checked when it was parsed.
  std::map<std::string, std::string> fieldTexts;
  std::string view;  ///< a named view; overrides azimuth/elevation
  int maxBrick = 0;  ///< --max-brick: cells per brick edge; 0 = brick only when needed
  std::string rawDims;
  std::string rawType;
  std::string rawSpacing = "1,1,1";
  bool rawBigEndian = false;
  bool opaque = false;
  std::string spacing;  ///< --spacing X,Y,Z (mm) over the file's own; empty: the file's
  /// --tf-range: "data" (a ParaView map stretched to the data, as ParaView applies a preset) or
  /// "preset" (its points at the values its file gives: ParaView's "use preset range").
  std::string tfRange = "data";
  bool allowOutsideData = false;  ///< headers may name data files outside their folder
  std::string scenePath;   ///< --scene: the scene's values, with the flags given overriding them
  std::string labelsPath;  ///< --labels: a label map on VOLUME's grid
  std::string labelTablePath;  ///< --label-table: Slicer's colour table or ITK-SNAP's label file
  std::string labelMode;       ///< --label-mode: mask or off (empty: the scene's, else mask)
  /// --channel SPEC[=PRESET], in order: the channels rendered (empty: all of VOLUME's).
  std::vector<std::string> channelSpecs;
  std::vector<std::string> channelVisible;  ///< --channel-visible K=on|off
  double time = 0.0;              ///< --time: the step of a series (docs/contract.md §13)
  std::string timeInterpolation;  ///< --time-interpolation (empty: the scene's, else nearest)

  const CLI::App* command = nullptr;  ///< the command parsed into these options (which were given)
  /// Whether `flag` was given on the command line.
  bool given(const char* flag) const { return command != nullptr && command->count(flag) > 0; }
};

/// A numeric flag read through the one checked parser (renderer/core/checked_number.h): no junk,
/// finite, in the setting's range; a bad value is a parse error (exit 2) naming the flag.
/// A CLI11 validator that runs `check` (which throws InputError) on the flag's text.
CLI::Validator checkedValidator(std::function<void(const std::string&)> check,
                                const std::string& kind);
template <typename T>
CLI::Option* addNumber(CLI::App& cmd, const std::string& flag, T& value, const SettingRange& s,
                       const std::string& help) {
  const NumberRange range = s.range;
  return cmd.add_option(flag, value, help + " " + rangeText(range))
      ->check(checkedValidator(
          [flag, range](const std::string& in) { parseNumber(in, flag, range); }, "NUMBER"))
      ->capture_default_str();
}
/// An integer flag in [lo, hi] through the checked parser (no wrap-around, no junk).
CLI::Option* addInteger(CLI::App& cmd, const std::string& flag, int& value, long long lo,
                        long long hi, const std::string& help);

/// Adds how VOLUME is read: the raw layout (--raw-*) and --allow-outside-data.
void addVolumeReadOptions(CLI::App& cmd, RenderOptions& o);
/// Adds the render options to `cmd` (VOLUME may be left out when --scene names one).
void addRenderOptions(CLI::App& cmd, RenderOptions& o);

/// The time a command shows (docs/contract.md §13): --time and --time-interpolation over a
/// scene's volume.time and volume.timeInterpolation; `where` names what gave the time.
struct TimeChoice {
  double time = 0.0;
  TimeInterpolation mode = TimeInterpolation::Nearest;
  std::string where = "--time";
};
TimeChoice resolveTime(const RenderOptions& o, const SceneVolume* scene = nullptr,
                       const std::string& sceneFile = "");
/// loadVolume at that time: the step (or the blend) of a series; a single volume at time 0.
Volume loadVolumeAtTime(const std::string& spec, const std::optional<RawSpec>& raw,
                        const LoadOptions& options, const TimeChoice& time);

/// Resolved inputs of a render. Throws InputError on a bad value (naming the option).
struct ResolvedRender {
  Volume volume;
  TransferFunction tf;
  RenderSettings settings;
  Camera camera;
  int width = 512;
  int height = 512;
  /// The label map (checked against the volume), its table completed for every id it holds, and
  /// the mode; `labelsScene` is what a scene saves of them.
  std::optional<LabelMap> labels;
  LabelTable labelTable;
  LabelMode labelMode = LabelMode::Mask;
  std::optional<SceneLabels> labelsScene;
  /// The channels rendered, in order (docs/model.md, Channels): one, channel 0 with `tf`, for a
  /// scalar volume.
  struct Channel {
    int channel = 0;
    TransferFunction tf;
    bool visible = true;
  };
  std::vector<Channel> channels;
  /// A scene's `volume.channels` (empty: none, or no scene), which resolveChannels follows when
  /// no --channel is given.
  std::vector<SceneChannel> sceneChannels;
  TimeChoice time;  ///< the time shown, as the flags and the scene gave it
};
RenderSettings resolveSettings(const RenderOptions& o);
Camera cameraFromOptions(const RenderOptions& o);
void parseSize(const std::string& text, int& width, int& height);
/// "X,Y" with 0 <= X < width and 0 <= Y < height, through the checked integer parser; false on
/// anything else (the caller names the flag in its message).
bool parsePixel(const std::string& text, int width, int height, int& x, int& y);
std::optional<RawSpec> resolveRaw(const RenderOptions& o);
/// --tf-range preset|data, beside --tf.
void addTfRangeOption(CLI::App& cmd, RenderOptions& o);
/// What loadVolume is told: --allow-outside-data, and --spacing (else `sceneSpacing`, a scene's
/// volume.spacing). Throws InputError naming --spacing when it is not three numbers in range.
LoadOptions resolveLoadOptions(const RenderOptions& o,
                               const std::optional<glm::dvec3>& sceneSpacing = std::nullopt);
/// --spacing X,Y,Z as millimetres: three numbers, each in [1e-9, 1e9].
glm::dvec3 parseSpacing(const std::string& text, const std::string& flag);
/// Loads --tf (or makes the default ramp over the volume's range).
TransferFunction resolveTransferFunction(const RenderOptions& o, const Volume& volume);
/// The flags given on the command line over a scene's settings, camera and size, as `render
/// --scene` applies them (a named view sets the azimuth and elevation).
void applyGivenFlags(const RenderOptions& o, RenderSettings& settings, Camera& camera, int& width,
                     int& height);
/// Throws InputError "WHERE: ..." when the crop box reaches beyond the volume.
void checkCrop(const RenderSettings& s, const Volume& v, const std::string& where);
/// Adds --labels, --label-table and --label-mode.
void addLabelOptions(CLI::App& cmd, RenderOptions& o);
/// --labels, --label-table and --label-mode over a scene's labels `l`: --labels names a new map
/// (the scene's table and mode go with its map), the other two replace the table and the mode.
/// None when neither --labels nor `l` gives a map.
std::optional<SceneLabels> labelsWithFlags(const RenderOptions& o, std::optional<SceneLabels> l);
/// Loads the labels of `r.volume`: --labels (its table and mode from the flags), else the scene's
/// `volume.labels` (`scene`, resolved against `scenePath`) with the flags given overriding them.
/// Throws InputError naming the file and the problem.
void resolveLabels(const RenderOptions& o, const std::optional<SceneLabels>& scene,
                   const std::string& scenePath, ResolvedRender& r);
/// Hands the resolved labels to a caster (nothing when there are none).
template <typename Caster>
void applyLabels(const ResolvedRender& r, Caster& caster) {
  if (r.labels) {
    caster.setLabels(*r.labels);
    caster.setLabelTable(r.labelTable, r.labelMode);
  }
}
/// The render the options describe: from the flags alone, or (--scene) from the scene file with
/// every flag given on the command line overriding the scene's value (docs/contract.md §4, §5).
ResolvedRender resolveRender(const RenderOptions& o);

}  // namespace tfs::app
