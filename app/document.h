// The document the GUI shows and edits: the volume and where it came from, its histogram, the
// transfer function, the render settings and the camera, and the scene file's own keys. The
// controllers (loading, views, inspector, session store, soak) act on it; it knows nothing of
// windows or GL, so tests drive it without a display.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/render/render_settings.h"
#include "renderer/tf/transfer_function.h"
#include "renderer/volume/volume.h"

namespace tfs::app {

struct Document {
  std::shared_ptr<Volume> volume;    ///< null until the first volume lands
  Histogram histogram;               ///< of `volume`, for the editor
  std::string volumeSpec;            ///< what the volume on show was loaded from
  std::optional<RawSpec> volumeRaw;  ///< its raw layout, when it is a raw file
  TransferFunction tf;
  bool tfIsDefault = true;    ///< the TF was chosen for the volume, not by the user
  std::string defaultReason;  ///< why that default was chosen (shown on load)
  RenderSettings settings;
  Camera camera;
  nlohmann::json sceneDocument;  ///< the last scene opened (its unknown keys are kept)

  /// The document as a scene to be saved at `sceneFile` (the volume's path relative to it when
  /// it lies beside or below), rendering `width` x `height` as the view does.
  Scene toScene(const std::string& sceneFile, int width, int height) const;
  /// Takes the scene's settings, camera and keys, and its TF when it has one (then true; the
  /// caller commits it to the editor's history). Without one the TF stays as it is.
  bool apply(const Scene& scene);
};

}  // namespace tfs::app
