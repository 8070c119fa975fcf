// The transfer-function editor: one canvas with the opacity curve over the data histogram, the
// colour curve as a gradient bar under it, x in data units, a movable visible range.
// Edits a TransferFunction& and says whether it changed (Dear ImGui's canvas pattern:
// InvisibleButton + ImDrawList + IsItemActive).
#pragma once

#include <imgui.h>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "renderer/tf/transfer_function.h"
#include "renderer/volume/volume.h"
#include "ui/tf_history.h"

namespace tfs::ui {

enum class Selection { None, Opacity, Color, Gaussian };
/// A drag of a colour map shown as one object: moving it, or stretching it by one end.
enum class MapDrag { None, Move, StretchLow, StretchHigh };
/// How opacity maps to the canvas height.
enum class OpacityAxis { Linear, Sqrt, Log };
inline constexpr double kLogAxisFloor = 1e-4;  ///< the log axis's bottom

/// Editor state kept between frames (selection, drag, view range, history).
struct TfEditorState {
  Selection kind = Selection::None;
  int index = -1;
  bool dragging = false;
  bool dragChanged = false;
  bool panning = false;
  double viewLo = 0.0;  ///< visible x range in data units
  double viewHi = 1.0;
  bool viewSet = false;
  bool logHistogram = true;
  bool openPicker = false;
  bool pickerOpen = false;
  OpacityAxis opacityAxis = OpacityAxis::Linear;
  /// A drag of the opacity scale or the window/level (in the editor or Shift+drag in the view)
  /// works on this copy, taken when it starts; the drag's values below apply to it.
  std::optional<TransferFunction> adjustBase;
  float opacityFactor = 1.0f;  ///< every opacity of the copy times this
  double levelShift = 0.0;     ///< the copy's level (windowOf) moved by this, in TF units
  double windowWidth = 1.0;    ///< the copy's window width times this
  bool viewAdjusting = false;  ///< a Shift+drag or Ctrl+drag in the view is under way
  bool outOfRange = false;
  TfCoverage coverage;  ///< of the TF version and data range below (computed when they change)
  std::uint64_t coverageStamp = 0;
  std::array<double, 2> coverageRange{
      0.0, 0.0};  ///< no data value gets any opacity (the warning is shown)
  /// Show a handle per colour stop even for a colour map of many stops (colourMapMode).
  bool editStops = false;
  MapDrag mapDrag = MapDrag::None;
  std::vector<ColorPoint> mapBase;  ///< the map's stops when its drag began
  double mapPressX = 0.0;           ///< TF x under the pointer when it began
  bool rescaleRequested = false;    ///< press "Rescale to the data" (for tests and menus)
  glm::dvec3 pickerBefore{0.0};  ///< the stop's colour when the picker opened (Escape restores it)
  TfHistory history;
  /// Marks from the ray inspector, in data units: the value under its cursor (a line) and the
  /// value interval it selected (a band). Set by the app each frame.
  std::optional<double> probeMarker;
  std::optional<std::array<double, 2>> highlight;
  // Where the canvas was drawn last frame (screen coordinates), for input mapping and tests.
  ImVec2 canvasMin{0, 0}, canvasMax{0, 0}, barMin{0, 0}, barMax{0, 0};
  ImVec2 windowFieldMin{0, 0}, windowFieldMax{0, 0};  ///< the level, width field with its label
  ImVec2 readoutMin{0, 0}, readoutMax{0, 0};
  ImVec2 swatchMin{0, 0}, swatchMax{0, 0};  ///< the selected stop's swatch in the inspector  ///<
                                            ///< the hover readout in the canvas (0 when none)
};

/// What the editor needs to know of the volume.
struct TfEditorInput {
  const Histogram* histogram = nullptr;  ///< may be null
  double rangeLo = 0.0;                  ///< the volume's data range (for normalized TFs, "Fit")
  double rangeHi = 1.0;
  float canvasHeight = 150.0f;
  const char* unit = "";  ///< the data's unit where known ("HU" on a CT), for labels
};

/// One history for the whole TF, the same in both editors (curves and value x gradient): Ctrl+Z,
/// Ctrl+Shift+Z and Ctrl+Y step through it wherever the pointer and the focus are, except while
/// typing or while a colour picker is open (its keys cancel its own change). True when `tf`
/// changed.
bool undoRedoKeys(TransferFunction& tf, TfHistory& history, bool pickerOpen);
/// The Undo and Redo buttons, on the current row (the next item follows on the same line); true
/// when `tf` changed.
bool undoRedoButtons(TransferFunction& tf, TfHistory& history);

/// Draws the editor into the current ImGui window. Returns true when `tf` changed this frame (it
/// also calls tf.markChanged()). Finished edits are committed to state.history.
bool drawTfEditor(TransferFunction& tf, TfEditorState& state, const TfEditorInput& input);

/// Opacity <-> [0, 1] of the canvas height on `axis`.
double opacityToAxis(OpacityAxis axis, double alpha);
double axisToOpacity(OpacityAxis axis, double y);
/// A colour curve of more stops than this is a colour map, edited as one object by default.
inline constexpr std::size_t kColourMapStops = 32;
/// True when the colour bar shows `tf`'s colour curve as one map: no handle per stop, no stop
/// added by a click (more than kColourMapStops stops, and state.editStops off).
bool colourMapMode(const TfEditorState& state, const TransferFunction& tf);
/// Applies the opacity factor and window/level to `tf`, from the copy state.adjustBase: the copy's
/// window (windowOf) moved by levelShift and spread by windowWidth about its level.
void applyAdjustment(TfEditorState& state, TransferFunction& tf);

/// Data value <-> screen x of the canvas drawn last (exposed for tests).
float dataToScreenX(const TfEditorState& state, double value);
double screenXToData(const TfEditorState& state, float x);
/// Opacity <-> screen y of the opacity canvas.
float alphaToScreenY(const TfEditorState& state, double alpha);
double screenYToAlpha(const TfEditorState& state, float y);

/// One-line tooltip for the last item, shown on hover.
void tooltip(const char* text);
/// An axis tick spacing of 1, 2 or 5 times a power of ten giving about `targetTicks` ticks over
/// `span` (the TF editor's axis, the ray inspector's).
double niceStep(double span, int targetTicks);

/// A value axis drawn on a canvas: values lo..hi over the screen's x0..x1, a tick of `tick`
/// pixels up from `baseY` at each nice step (about one per 90 pixels), its label's top at
/// `labelY`, centred on the tick but kept `inset` pixels inside x0..x1 (the end labels, "-1000"
/// and "3000", stay whole). Both editors draw theirs with it.
struct ValueAxis {
  double lo = 0.0;
  double hi = 1.0;
  float x0 = 0.0f;
  float x1 = 1.0f;
  float baseY = 0.0f;
  float tick = 4.0f;
  float labelY = 0.0f;
  float inset = 0.0f;
  ImU32 tickColour = IM_COL32(200, 200, 200, 160);
  ImU32 labelColour = IM_COL32(200, 200, 200, 255);
};
void drawValueAxis(ImDrawList* dl, const ValueAxis& axis);

}  // namespace tfs::ui
