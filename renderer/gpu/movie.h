// Renders an animation (docs/contract.md §8) frame by frame into an MP4 or an image sequence: the
// one loop that `tfstudio movie` and the GUI's Export movie run. Frame k is rendered from its
// interpolated scene read back from the scene document it would be saved as, so it is exactly
// what `tfstudio render --scene` makes of that document. A second thread encodes or writes frame
// k while frame k + 1 renders.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "renderer/formats/scene/animation.h"
#include "renderer/formats/volume/time_series.h"
#include "renderer/gpu/ray_caster.h"

namespace tfs {

struct MovieJob {       // NOLINT(bugprone-exception-escape): as Animation's
  Animation animation;  ///< checked; every keyframe has a TF
  /// The volume's value range (for normalized TFs) and the path frame scenes name.
  std::array<double, 2> range{0.0, 1.0};
  std::string volumePath;
  std::string output;  ///< *.mp4, or a pattern with one %04d
  /// Where each frame's scene is saved (a pattern with one %04d), or "" for none.
  std::string scenesPattern;
  int width = 0;
  int height = 0;
  bool opaque = false;  ///< alpha = 1 in every frame (render's --opaque; an MP4 has no alpha)
  /// Applied to every frame's scene after the blend (the command line's flags), or empty.
  std::function<void(Scene&)> adjust;
  /// The label map the keyframes with labels name (animationLabelMap), loaded on the volume's
  /// grid; null when none has labels. A frame takes its table and mode from its scene's
  /// volume.labels (those of the keyframe before it: labels do not blend); a frame without them
  /// shows the TF alone.
  std::shared_ptr<const LabelMap> labels;
  /// The series the volume is a step of (docs/contract.md §13), or null: each frame shows its
  /// scene's volume.time of it, read when the step (or the blend) changes from the last frame's.
  std::shared_ptr<const TimeSeries> series;
  /// `movie --play T0,T1`: volume.time swept from T0 at the first frame to T1 at the last,
  /// over the keyframes' own; none: the keyframes' volume.time.
  std::optional<std::array<double, 2>> play;
  /// Files the job reads besides those the keyframes name (an animation file, a TF file): no
  /// output may overwrite one.
  std::vector<std::string> inputs;
};

/// The label tables that the keyframes name by path, read once (so that a bad table stops the
/// movie before its first frame) and completed for every id of `map`. Throws InputError naming
/// the file.
std::map<std::string, LabelTable> movieLabelTables(const Animation& animation, const LabelMap& map);

/// Before any frame, every output of the whole job (the movie or each frame, each frame's
/// scene): its folder exists and can be written, it is not a folder, not a file the job reads
/// (the volume, labels, keyframe scenes, `inputs`), not another output of the job; a sequence's
/// pattern has one %04d, an MP4's size is even. Throws InputError naming the problem, having
/// written nothing.
void checkMovieOutput(const MovieJob& job);

struct MovieProgress {
  int done = 0;          ///< frames written
  int total = 0;         ///< N
  double elapsed = 0.0;  ///< seconds since the first frame began
};

struct MovieStats {
  int frames = 0;
  double renderSeconds = 0.0;  ///< rendering and reading back, summed over frames
  double encodeSeconds = 0.0;  ///< encoding or writing, summed (on the second thread)
  double waitSeconds = 0.0;    ///< the render thread waiting for the writer
  double totalSeconds = 0.0;
  bool cancelled = false;
  std::string encoder;               ///< "libx264", or "" for a sequence
  std::vector<std::string> written;  ///< the files made (none when cancelled)
};

/// The scene of frame k exactly as it is rendered and saved: the interpolated scene with
/// job.adjust applied, passed through its scene document.
Scene movieFrameScene(const MovieJob& job, int k);

/// Renders every frame with `caster` (which holds the volume; renderMovie gives it job.labels)
/// on the current GL context.
/// `progress` is called after each frame is written. Frames and scenes are written to
/// temporaries beside their targets and moved into place when all are done: when `cancel`
/// becomes true the loop stops after the frame in hand, and on a failed write it throws Error,
/// and either way only the temporaries go (no partial movie, no frames, no scenes; an earlier
/// run's files and any device stay as they were).
MovieStats renderMovie(const MovieJob& job, RayCaster& caster,
                       const std::function<void(const MovieProgress&)>& progress,
                       const std::atomic<bool>& cancel);

}  // namespace tfs
