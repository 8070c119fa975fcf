// Keyframes and movies (docs/contract.md §8, §10): a keyframe is a scene with a time; between two
// keyframes the scene is interpolated by one rule that the movie command, the GUI's animation
// panel and the tests share; animation files ("tfstudio.animation", version 1) hold the keyframes
// with the movie's fps, orbit and size.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/formats/scene/scene_io.h"

namespace tfs {

inline constexpr const char* kAnimationFormat = "tfstudio.animation";
inline constexpr int kAnimationVersion = 1;
/// Seconds per segment between evenly spaced keyframes when no duration is given (and the length
/// of a movie of one keyframe, such as a turntable).
inline constexpr double kSecondsPerSegment = 2.0;

struct Keyframe {
  double time = 0.0;  ///< seconds from the movie's start
  Scene scene;        ///< volume.path as loadVolume takes it (resolved against its file)
  /// The scene file it was read from ("" for one embedded in an animation or made in the GUI).
  std::string source;
};

// The check reads the implicit move's path through nlohmann::json (whose move is noexcept) as one
// that throws.
struct Animation {                  // NOLINT(bugprone-exception-escape)
  std::vector<Keyframe> keyframes;  ///< times strictly increasing
  double fps = 30.0;
  double orbit = 0.0;  ///< degrees of azimuth added over the whole movie (docs/contract.md §8)
  /// The movie's length; unset: the last keyframe's time, or kSecondsPerSegment for one keyframe.
  std::optional<double> duration;
  std::optional<std::array<int, 2>> size;  ///< the frames' size; unset: the first keyframe's
  /// The document as loaded: keys this version does not know survive a save.
  nlohmann::json document;
};

/// The camera between a and b at u ∈ [0, 1]: azimuth along the shorter arc, elevation, roll and
/// pan linear, zoom linear in log(zoom); the projection a's until u = 1.
Camera blendCameras(const Camera& a, const Camera& b, double u);
/// The render settings between a and b: every number of the field table linear (colours, crop
/// boxes and steps too; a light's direction along the shorter arc in the same frame), every
/// switch and choice a's until u = 1, and an optional number set in only one of them a's.
RenderSettings blendRenderSettings(const RenderSettings& a, const RenderSettings& b, double u);
/// The scene between a and b (both with a TF) on a volume whose values span [rangeLo, rangeHi]:
/// the settings, the camera and the TF (renderer/tf/tf_blend.h) blended; the volume, the image
/// size and the unknown keys a's, but for volume.time, linear (0 where one leaves it out).
/// u = 0 gives a, u = 1 gives b.
Scene blendScenes(const Scene& a, const Scene& b, double u, double rangeLo, double rangeHi);

/// The movie's length in seconds (Animation::duration's rule).
double animationDuration(const Animation& animation);
/// N = round(duration·fps) + 1: both ends are frames.
int frameCount(const Animation& animation);
/// The scene at `time` seconds: the keyframes' blend (held before the first and after the last),
/// with the orbit's orbit·time/duration added to the azimuth. Every keyframe needs a TF.
Scene sceneAt(const Animation& animation, double time, double rangeLo, double rangeHi);
/// Frame k's scene (time k / fps).
Scene frameScene(const Animation& animation, int k, double rangeLo, double rangeHi);

/// Editing the keyframes (the GUI's animation panel): times stay strictly increasing.
/// The smallest gap between two keyframes' times.
inline constexpr double kMinKeyframeGap = 1e-3;
/// Inserts `key` at its time, replacing a keyframe within kMinKeyframeGap of it; returns where.
std::size_t insertKeyframe(Animation& animation, Keyframe key);
/// Moves keyframe i to `time`, kept at least kMinKeyframeGap from its neighbours and >= 0.
void retimeKeyframe(Animation& animation, std::size_t i, double time);
/// Swaps the views of keyframes i and j; their times stay (the order of what is shown changes).
void swapKeyframes(Animation& animation, std::size_t i, std::size_t j);

/// The label map the first keyframe with labels names, or null when none has labels.
const std::string* animationLabelMap(const Animation& animation);

/// Throws InputError "WHERE: problem" unless there is a keyframe, times are finite, at least 0
/// and strictly increasing, fps and the duration are positive, every keyframe names the same
/// volume, and the keyframes with labels name one label map (docs/contract.md §8).
void checkAnimation(const Animation& animation, const std::string& where);

/// Parses an animation document; a keyframe's "scene" is an object or a scene file's path
/// (relative to the animation file). Throws InputError "FILE: JSON.PATH: problem".
Animation animationFromJson(const nlohmann::json& doc, const std::string& file);
/// The document saved at `file`: scenes embedded, their volume paths relative to it.
nlohmann::json animationToJson(const Animation& animation, const std::string& file);
Animation loadAnimation(const std::string& path);
/// Saves atomically. Throws Error.
void saveAnimation(const Animation& animation, const std::string& path);

}  // namespace tfs
