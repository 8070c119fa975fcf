// The document's scene mapping: what a saved scene holds of it, and what an opened one changes.
#include "app/document.h"

#include <algorithm>
#include <cmath>

namespace tfs::app {

Scene Document::toScene(const std::string& sceneFile, int width, int height) const {
  Scene s;
  s.document = sceneDocument;
  s.volume.path = sceneRelativeVolume(volumeSpec, sceneFile);
  s.volume.raw = volumeRaw;
  s.volume.spacing = volumeSpacing;
  if (timeStep > 0) {
    s.volume.time = timeStep;
  }
  s.tf = tf;
  s.settings = settings;
  s.camera = camera;
  if (labels) {
    // The table as edited, embedded: the scene stands alone.
    SceneLabels l;
    l.path = sceneRelativeVolume(labelsSpec, sceneFile);
    l.table = labelTable;
    l.mode = labelMode;
    s.volume.labels = l;
  }
  s.width = std::max(1, width);
  s.height = std::max(1, height);
  return s;
}

bool tfSuits(const TransferFunction& tf, const Volume* previous, const Volume& next) {
  if (tf.space == TfSpace::Normalized) {
    return true;
  }
  if (previous != nullptr && !previous->modality.empty() && !next.modality.empty() &&
      previous->modality != next.modality) {
    return false;
  }
  const auto [lo, hi] = visibleSpan(tf);
  const double dataLo = next.range[0];
  const double dataHi = next.range[1];
  const double overlap = std::min(hi, dataHi) - std::max(lo, dataLo);
  if (dataHi <= dataLo || hi <= lo) {  // a constant volume, or a single point
    return lo <= dataHi && hi >= dataLo;
  }
  return overlap >= 0.25 * (hi - lo);
}

TfOnOpen Document::openVolume(const Volume& next) {
  previousTf.reset();
  if (!volume) {  // the first volume: a TF chosen before it landed (--tf) was chosen for it
    return tfIsDefault ? TfOnOpen::Default : TfOnOpen::Keep;
  }
  if (volume && !tfIsDefault) {
    tfByVolume[volume->source] = tf;
  }
  if (const auto it = tfByVolume.find(next.source); it != tfByVolume.end()) {
    tf = it->second;
    tf.markChanged();
    tfIsDefault = false;
    return TfOnOpen::Remembered;
  }
  if (tfIsDefault) {
    return TfOnOpen::Default;
  }
  if (!tfSuits(tf, volume.get(), next)) {
    previousTf = tf;
    return TfOnOpen::Default;
  }
  return TfOnOpen::Keep;
}

bool Document::apply(const Scene& scene) {
  settings = scene.settings;
  camera = scene.camera;
  sceneDocument = scene.document;
  timeStep = static_cast<int>(std::floor(scene.volume.time.value_or(0.0) + 0.5));
  if (!scene.tf) {
    return false;
  }
  tf = *scene.tf;
  tf.markChanged();
  tfIsDefault = false;
  return true;
}

}  // namespace tfs::app
