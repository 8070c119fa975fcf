#include "app/keyframes_controller.h"

#include <array>
#include <filesystem>
#include <utility>

#include "renderer/core/error.h"

namespace tfs::app {
namespace fs = std::filesystem;

std::string keyframeVolumePath(const std::string& spec) {
  if (spec.rfind("synthetic:", 0) == 0 || spec.empty()) {
    return spec;
  }
  std::error_code ec;
  return fs::absolute(spec, ec).lexically_normal().string();
}

Keyframe KeyframesController::viewKeyframe(const Document& doc, double time) const {
  Keyframe k;
  k.time = time;
  k.scene = doc.toScene("", panel.exportWidth, panel.exportHeight);
  k.scene.volume.path = keyframeVolumePath(doc.volumeSpec);
  if (k.scene.volume.labels) {
    k.scene.volume.labels->path = keyframeVolumePath(doc.labelsSpec);
  }
  return k;
}

std::string KeyframesController::addView(const Document& doc, int replace) {
  if (!doc.volume) {
    throw InputError("Open a volume first: a keyframe is a view of it");
  }
  const std::string volume = keyframeVolumePath(doc.volumeSpec);
  if (!animation.keyframes.empty() && animation.keyframes.front().scene.volume.path != volume) {
    throw InputError("The keyframes show " + animation.keyframes.front().scene.volume.path +
                     ", and a movie shows one volume: delete them to animate " + volume);
  }
  if (replace >= 0 && replace < static_cast<int>(animation.keyframes.size())) {
    const auto i = static_cast<std::size_t>(replace);
    animation.keyframes[i] = viewKeyframe(doc, animation.keyframes[i].time);
    panel.time = animation.keyframes[i].time;
    return "keyframe " + std::to_string(i + 1) + " replaced by the view";
  }
  const std::size_t i = insertKeyframe(animation, viewKeyframe(doc, panel.time));
  // The next one goes a segment later, so that "add, change the view, add" makes a movie.
  if (i + 1 == animation.keyframes.size()) {
    panel.time = animation.keyframes[i].time + kSecondsPerSegment;
  }
  return "keyframe " + std::to_string(i + 1) + " at " +
         std::to_string(animation.keyframes[i].time).substr(0, 4) + " s";
}

void KeyframesController::complete(const Document& doc) {
  if (!doc.volume) {
    return;
  }
  for (Keyframe& k : animation.keyframes) {
    if (!k.scene.tf) {
      k.scene.tf = TransferFunction::defaultRamp(doc.volume->range[0], doc.volume->range[1]);
    }
  }
}

bool KeyframesController::showTime(Document& doc) {
  if (animation.keyframes.empty() || !doc.volume) {
    return false;
  }
  complete(doc);
  const Scene s = sceneAt(animation, panel.time, doc.volume->range[0], doc.volume->range[1]);
  bool tfChanged = false;
  if (!s.tf->sameContent(doc.tf)) {
    doc.tf = *s.tf;
    doc.tf.markChanged();
    doc.tfIsDefault = false;
    tfChanged = true;
  }
  doc.settings = s.settings;
  doc.camera = s.camera;
  return tfChanged;
}

void KeyframesController::take(Animation anim) {
  for (Keyframe& k : anim.keyframes) {
    k.scene.volume.path = keyframeVolumePath(k.scene.volume.path);
  }
  if (anim.size) {
    panel.exportWidth = (*anim.size)[0];
    panel.exportHeight = (*anim.size)[1];
  }
  animation = std::move(anim);
  panel.playing = false;
}

Animation KeyframesController::saved() const {
  Animation anim = animation;
  anim.size = std::array<int, 2>{panel.exportWidth, panel.exportHeight};
  return anim;
}

}  // namespace tfs::app
