// The 2D transfer-function editor (docs/contract.md §6): a canvas over the joint histogram of value
// and gradient magnitude, where rectangles, Kniss triangles and Gaussians are added, moved, resized
// by handles, coloured and deleted, and a strip with the gradient-opacity curve γ(g). It edits
// the TransferFunction's widgets and gradientOpacity; every finished edit is one undo step.
#pragma once

#include <imgui.h>

#include <optional>

#include <glm/vec2.hpp>

#include "renderer/tf/transfer_function.h"
#include "renderer/volume/volume.h"
#include "ui/tf_history.h"

namespace tfs::ui {

struct Tf2DEditorState {
  int selected = -1;  ///< the widget selected, -1 for none
  enum class Drag { None, Move, Handle, GammaPoint };
  Drag drag = Drag::None;
  int handle = -1;          ///< the handle dragged (Drag::Handle), or the γ point
  TfWidget dragBase;        ///< the widget when its drag began
  glm::dvec2 pressAt{0.0};  ///< (v, g) under the pointer then (v in data units)
  bool dragChanged = false;
  double gViewHi = 0.0;  ///< top of the gradient axis; 0: the volume's largest gradient
  WidgetShape shapeToAdd = WidgetShape::Triangle;
  /// A point to mark on the canvas (v in data units, g per mm): the voxel under the pointer in a
  /// slice view. Set by the app each frame.
  std::optional<glm::dvec2> probePoint;
  /// Where the canvas and the γ strip were drawn last frame (screen coordinates), for tests.
  ImVec2 canvasMin{0, 0}, canvasMax{0, 0}, gammaMin{0, 0}, gammaMax{0, 0};
};

struct Tf2DEditorInput {
  const JointHistogram* histogram = nullptr;  ///< may be null
  double rangeLo = 0.0;                       ///< the volume's data range
  double rangeHi = 1.0;
  double gradientMax = 1.0;  ///< the volume's largest gradient (per mm)
  double viewLo = 0.0;       ///< the value axis, shared with the 1D editor (data units)
  double viewHi = 1.0;
  float canvasHeight = 160.0f;
  const char* unit = "";  ///< the data's unit ("HU"), for labels
};

/// Draws the 2D editor into the current window. Returns true when `tf` changed this frame (and
/// marks it changed); finished edits are committed to `history`.
bool drawTf2DEditor(TransferFunction& tf, Tf2DEditorState& st, TfHistory& history,
                    const Tf2DEditorInput& in);

/// A Kniss triangle for the boundary at (v, g) (data units, per mm): centred on v, reaching g at
/// 1.5 g, a half width there of a twentieth of the data range, from g/2 up. What the ray
/// inspector's click and a double-click on the canvas add.
TfWidget triangleAt(const TransferFunction& tf, double v, double g, double rangeLo, double rangeHi);

/// Where the Add buttons put a new widget (v in data units, g per mm): on the value column of the
/// joint histogram, within viewLo..viewHi, with the most voxels off its lowest gradient row (the
/// boundaries a 2D TF is for, not the flat interiors) whose value no widget of `tf` covers yet,
/// at that column's fullest gradient below gHi; the middle of the view at 0.4 gHi without a
/// histogram or where every column is empty.
struct WidgetPlace {
  double v = 0.0;
  double g = 0.0;
};
WidgetPlace placeNewWidget(const TransferFunction& tf, const JointHistogram* h, double viewLo,
                           double viewHi, double gHi, double rangeLo, double rangeHi);

}  // namespace tfs::ui
