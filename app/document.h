// The document the GUI shows and edits: the volume and where it came from, its histogram, the
// transfer function, the render settings and the camera, and the scene file's own keys. The
// controllers (loading, views, inspector, session store, soak) act on it; it knows nothing of
// windows or GL, so tests drive it without a display.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/render/render_settings.h"
#include "renderer/tf/transfer_function.h"
#include "renderer/volume/labels.h"
#include "renderer/volume/volume.h"

namespace tfs::app {

/// True when `tf` suits data like `next`: a normalized TF always; a TF in data units when the
/// modality did not change (where both volumes say) and at least a quarter of its visible span
/// (the points with an opacity above zero and their neighbours) lies within `next`'s value range
/// (CT bone's 150..3000 on an MRI's 0..130 does not).
bool tfSuits(const TransferFunction& tf, const Volume* previous, const Volume& next);

/// What a newly opened volume (another source than the one on show) starts with.
enum class TfOnOpen {
  Keep,        ///< the TF on show suits it
  Remembered,  ///< the TF it had earlier in this session (`Document::tf` holds it now)
  Default,     ///< the default for its modality (the caller picks it)
};

struct Document {
  std::shared_ptr<Volume> volume;    ///< null until the first volume lands
  Histogram histogram;               ///< of `volume`, for the editor
  JointHistogram joint;              ///< of `volume` over value and gradient, for the 2D editor
  double gradientMax = 1.0;          ///< `volume`'s largest gradient (per mm)
  std::string volumeSpec;            ///< what the volume on show was loaded from
  std::optional<RawSpec> volumeRaw;  ///< its raw layout, when it is a raw file
  std::optional<glm::dvec3> volumeSpacing;  ///< the spacing given over the file's own, if any
  /// The step of a series on show (docs/contract.md §13); a scene saves it as volume.time.
  int timeStep = 0;
  TransferFunction tf;
  bool tfIsDefault = true;    ///< the TF was chosen for the volume, not by the user
  std::string defaultReason;  ///< why that default was chosen (shown on load)
  RenderSettings settings;
  Camera camera;
  /// The label map on the volume's grid (docs/contract.md §9), its table as edited, and the mode;
  /// null without one. A volume of another source drops it.
  std::shared_ptr<const LabelMap> labels;
  LabelTable labelTable;
  LabelMode labelMode = LabelMode::Mask;
  std::string labelsSpec;        ///< the file the map was opened from
  std::string labelTablePath;    ///< the table file opened for it (empty: distinct colours)
  nlohmann::json sceneDocument;  ///< the last scene opened (its unknown keys are kept)
  /// The TF each volume of this session had when another replaced it (by source): each volume
  /// keeps its own, as in 3D Slicer.
  std::map<std::string, TransferFunction> tfByVolume;
  /// The user's TF that a newly opened volume did not suit: "Keep the previous TF" brings it back.
  std::optional<TransferFunction> previousTf;

  /// Called before `next` (another source) replaces the volume on show: remembers the TF of the
  /// one on show, and says what `next` opens with (Remembered: `tf` is already its own again).
  /// The first volume keeps a TF the user chose before it landed.
  TfOnOpen openVolume(const Volume& next);

  /// The document as a scene to be saved at `sceneFile` (the volume's path relative to it when
  /// it lies beside or below), rendering `width` x `height` as the view does.
  Scene toScene(const std::string& sceneFile, int width, int height) const;
  /// Takes the scene's settings, camera and keys, and its TF when it has one (then true; the
  /// caller commits it to the editor's history). Without one the TF stays as it is.
  bool apply(const Scene& scene);
};

}  // namespace tfs::app
