// The Animation panel (docs/contract.md §8): the keyframes with their times (dragged to retime,
// reordered, deleted, replaced by the current view), a time slider that shows the interpolated
// view, play, and the movie's export settings with its progress. Edits the Animation directly;
// what needs the app (taking a snapshot of the view, showing a time, starting or cancelling an
// export, files) comes back as actions.
#pragma once

#include <imgui.h>

#include <string>

#include "renderer/formats/scene/animation.h"

namespace tfs::ui {

/// What Export movie writes: an H.264 MP4, or an image sequence.
enum class MovieFormat { Mp4, PngSequence, ExrSequence };
inline constexpr const char* kMovieFormatNames[] = {"MP4 (H.264)", "PNG sequence",
                                                    "EXR sequence (float)"};

struct AnimationPanelState {
  double time = 0.0;  ///< seconds: the view shows the animation here while it is scrubbed or played
  bool playing = false;
  bool loop = true;
  int exportWidth = 1280;
  int exportHeight = 720;
  MovieFormat format = MovieFormat::Mp4;
  /// Where the controls were drawn last (screen coordinates: min x, min y, max x, max y), for
  /// tests that click them.
  struct Rects {
    ImVec4 add{0, 0, 0, 0};
    ImVec4 timeline{0, 0, 0, 0};
    ImVec4 firstDelete{0, 0, 0, 0};
    ImVec4 exportMovie{0, 0, 0, 0};
  } rects;
};

/// The export running on its thread, as the panel shows it.
struct MovieExportView {
  bool running = false;
  int done = 0;
  int total = 0;
  double elapsed = 0.0;
  std::string last;     ///< the last export's outcome ("wrote ...", "cancelled", an error)
  bool failed = false;  ///< the last export ended in an error
};

struct AnimationPanelActions {
  bool addKeyframe = false;  ///< the view now, at state.time (replacing a keyframe there)
  int replaceKeyframe = -1;  ///< this keyframe takes the view now
  bool showTime = false;     ///< state.time changed (scrubbed, a keyframe picked, edited)
  bool edited = false;       ///< keyframes or movie settings changed
  bool exportMovie = false;
  bool cancelExport = false;
  bool open = false;
  bool save = false;
};

/// Draws the panel into the current ImGui window.
AnimationPanelActions drawAnimationPanel(Animation& animation, AnimationPanelState& state,
                                         const MovieExportView& exporting);

/// Advances a playing animation by `seconds` (looping or stopping at the end); true when the
/// time moved.
bool advancePlayback(const Animation& animation, AnimationPanelState& state, double seconds);

}  // namespace tfs::ui
