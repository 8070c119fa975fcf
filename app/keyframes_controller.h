// The keyframes' controller (docs/contract.md §8): the keyframes on show and the Movie tab's
// state, keyframes taken from the document's view (one volume per movie), the scene at the tab's
// time put back into the document, keyframes taken from a file, and the animation as it is saved.
// It knows nothing of windows, GL or the movie's thread: App draws the tab and runs the export,
// and tests drive it without a display.
#pragma once

#include <string>

#include "app/document.h"
#include "renderer/formats/scene/animation.h"
#include "ui/animation_panel.h"

namespace tfs::app {

/// The volume as keyframes name it: a path that loads from anywhere (synthetic specs as they are).
std::string keyframeVolumePath(const std::string& spec);

class KeyframesController {
 public:
  bool empty() const { return animation.keyframes.empty(); }
  /// The document's view as a keyframe at `time`, rendered at the tab's export size.
  Keyframe viewKeyframe(const Document& doc, double time) const;
  /// Adds the document's view at the tab's time (the next one then goes a segment later), or
  /// puts it in keyframe `replace` (>= 0). Returns the status line's word. Throws InputError
  /// without a volume, or when the keyframes show another volume; they then stay as they were.
  std::string addView(const Document& doc, int replace);
  /// Keyframes without a TF get the volume's default ramp (as the movie command gives them).
  void complete(const Document& doc);
  /// Puts the scene at the tab's time into the document (TF, settings, camera); true when the
  /// TF changed (the editor's selection may then name a point the blend lacks).
  bool showTime(Document& doc);
  /// Makes `anim` the keyframes on show (volume paths made absolute, the export size its own);
  /// playback stops. The view itself does not change.
  void take(Animation anim);
  /// The keyframes as a file keeps them, with the tab's export size.
  Animation saved() const;

  Animation animation;
  ui::AnimationPanelState panel;
  std::string pendingExport;  ///< --export-movie: starts once the volume has landed
  bool showOnLoad = false;    ///< the keyframes' volume is loading: show them when it lands
};

}  // namespace tfs::app
