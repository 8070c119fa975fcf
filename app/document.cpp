// The document's scene mapping: what a saved scene holds of it, and what an opened one changes.
#include "app/document.h"

#include <algorithm>

namespace tfs::app {

Scene Document::toScene(const std::string& sceneFile, int width, int height) const {
  Scene s;
  s.document = sceneDocument;
  s.volume.path = sceneRelativeVolume(volumeSpec, sceneFile);
  s.volume.raw = volumeRaw;
  s.tf = tf;
  s.settings = settings;
  s.camera = camera;
  s.width = std::max(1, width);
  s.height = std::max(1, height);
  return s;
}

bool Document::apply(const Scene& scene) {
  settings = scene.settings;
  camera = scene.camera;
  sceneDocument = scene.document;
  if (!scene.tf) {
    return false;
  }
  tf = *scene.tf;
  tf.markChanged();
  tfIsDefault = false;
  return true;
}

}  // namespace tfs::app
