// The rows above the transfer-function canvas: the toolbar, the opacity axis and window/level
// row, and the warning for a TF that reaches none of the data.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/draw_util.h"
#include "ui/key_bindings.h"
#include "ui/tf_editor.h"
#include "ui/tf_editor_frame.h"

namespace tfs::ui::editor {

namespace {
/// A field's width on a row: `ems` font sizes, or what the row has left beside its label when
/// that is less (a narrow window cuts neither).
float fieldWidth(const char* label, float ems) {
  const float left = ImGui::GetContentRegionAvail().x -
                     ImGui::CalcTextSize(label, nullptr, true).x -
                     ImGui::GetStyle().ItemInnerSpacing.x;
  return std::max(ImGui::GetFontSize() * 4.0f, std::min(ImGui::GetFontSize() * ems, left));
}
}  // namespace

/// Undo, redo, add Gaussian, fit, histogram scale, typed view range.
void drawToolbar(EditorFrame& frame) {
  TransferFunction& tf = frame.tf;
  TfEditorState& st = frame.st;
  const TfEditorInput& in = frame.in;
  bool& changed = frame.changed;
  bool& commitNow = frame.commitNow;
  // ---- toolbar ----
  if (undoRedoButtons(tf, st.history)) {
    changed = true;
    st.kind = Selection::None;
  }
  ImGui::BeginDisabled(tf.gaussians.size() >= kMaxGaussians);
  const bool addGaussian = ImGui::Button("Add Gaussian");
  ImGui::EndDisabled();
  if (addGaussian) {
    const double centre = dataToTf(tf, 0.5 * (st.viewLo + st.viewHi), in);
    const double sigma = (dataToTf(tf, st.viewHi, in) - dataToTf(tf, st.viewLo, in)) / 20.0;
    tf.gaussians.push_back({centre, std::max(sigma, 1e-9), 0.3});
    st.kind = Selection::Gaussian;
    st.index = static_cast<int>(tf.gaussians.size()) - 1;
    changed = true;
    commitNow = true;
  }
  tooltip("Add a Gaussian bump to the opacity: drag its diamond to move it, set its width below");
  ImGui::SameLine();
  if (ImGui::Button("Fit")) {
    fitView(st, tf, in);
  }
  tooltip("Show the whole data range (and every point)");
  ImGui::SameLine();
  ImGui::BeginDisabled(tf.color.size() <= kColourMapStops);
  ImGui::Checkbox("Edit stops", &st.editStops);
  ImGui::EndDisabled();
  tooltip(
      "A colour map of many stops (ParaView's Turbo has 256) is edited as one; tick this to "
      "show and change its stops one by one");
  ImGui::SameLine();
  ImGui::Checkbox("Log histogram", &st.logHistogram);
  tooltip("Histogram bar heights: log(1 + count) (on) or count (off)");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(fieldWidth("View range", 14.0f));
  double range[2] = {st.viewLo, st.viewHi};
  if (ImGui::InputScalarN("View range", ImGuiDataType_Double, range, 2, nullptr, nullptr, "%.4g",
                          ImGuiInputTextFlags_EnterReturnsTrue)) {
    if (range[1] > range[0]) {
      st.viewLo = range[0];
      st.viewHi = range[1];
    }
  }
  tooltip("Visible x range in data units. Mouse wheel over the canvas zooms, middle-drag pans");
}

namespace {
/// The largest opacity of the TF: of its points and its Gaussians' heights.
double peakOpacity(const TransferFunction& tf) {
  double peak = 0.0;
  for (const auto& p : tf.opacity) {
    peak = std::max(peak, p.alpha);
  }
  for (const auto& g : tf.gaussians) {
    peak = std::max(peak, g.height);
  }
  return peak;
}
}  // namespace

/// The opacity axis, the peak opacity and the window/level of the whole TF, in data units (HU on
/// a CT). Each shows the TF's current value; a drag works on a copy taken when it starts, so a
/// drag is one undo step and never compounds.
void drawAdjustRow(EditorFrame& frame) {
  TransferFunction& tf = frame.tf;
  TfEditorState& st = frame.st;
  const TfEditorInput& in = frame.in;
  const char* axes[] = {"linear", "square root", "log (1e-4 .. 1)"};
  int axis = static_cast<int>(st.opacityAxis);
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 9.0f);
  if (ImGui::Combo("Opacity axis", &axis, axes, 3)) {
    st.opacityAxis = static_cast<OpacityAxis>(axis);
  }
  tooltip(
      "How opacity maps to the canvas height: square root and log spread the low opacities "
      "that thin tissue needs");
  const TransferFunction& ref = st.adjustBase ? *st.adjustBase : tf;
  ImGui::SameLine();
  const double peakBase = peakOpacity(ref);
  auto peak = static_cast<float>(peakOpacity(tf));
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  ImGui::BeginDisabled(peakBase <= 0.0);
  const bool scaled = ImGui::SliderFloat("Peak opacity", &peak, 0.0f, 1.0f, "%.3f");
  ImGui::EndDisabled();
  const bool scaleActive = ImGui::IsItemActive();
  tooltip(
      "The largest opacity of the TF: dragging it scales every opacity by the same factor "
      "(one undo step per drag). Also Ctrl+drag up or down in the view");
  ImGui::SameLine();
  // The window in data units: the level is the centre of the part of the TF that is seen, the
  // width its extent.
  const TfWindow base = windowOf(ref);
  const TfWindow now = windowOf(tf);
  const double toData = tf.space == TfSpace::Normalized ? in.rangeHi - in.rangeLo : 1.0;
  double lw[2] = {tfToData(tf, now.level, in), now.width * toData};
  char label[64];
  std::snprintf(label, sizeof label, "Level, width%s%s%s", *in.unit != '\0' ? " (" : "", in.unit,
                *in.unit != '\0' ? ")" : "");
  ImGui::SetNextItemWidth(fieldWidth(label, 13.0f));
  const float speed = static_cast<float>(std::max(base.width * toData, 1e-9) * 0.002);
  const bool moved =
      ImGui::DragScalarN(label, ImGuiDataType_Double, lw, 2, speed, nullptr, nullptr, "%.5g");
  const bool wlActive = ImGui::IsItemActive();
  st.windowFieldMin = ImGui::GetItemRectMin();
  st.windowFieldMax = ImGui::GetItemRectMax();
  tooltip(
      "Window/level of the whole TF in data units: the level is the centre of the part that is "
      "seen (opacity above zero), the width its extent; every point moves with them. Drag, or "
      "double-click to type. Also Shift+drag in the view (horizontal: level, vertical: width)");
  if ((scaled || moved) && !st.adjustBase) {
    st.adjustBase = tf;
  }
  if (scaled && peakBase > 0.0) {
    st.opacityFactor = std::max(peak, 0.0f) / static_cast<float>(peakBase);
  }
  if (moved) {
    st.levelShift = dataToTf(tf, lw[0], in) - base.level;
    st.windowWidth = base.width > 0.0 ? std::max(lw[1] / toData, 1e-9) / base.width : 1.0;
  }
  if (st.adjustBase && (scaled || moved)) {
    applyAdjustment(st, tf);
    frame.changed = true;
  }
  if (st.adjustBase && !scaleActive && !wlActive && !st.viewAdjusting) {
    st.adjustBase.reset();
    st.opacityFactor = 1.0f;
    st.levelShift = 0.0;
    st.windowWidth = 1.0;
    frame.commitNow = true;
  }
}

/// A TF made for other data (Voreen's walnut TF on a CT) leaves the view black: say so, and offer
/// to fit its points onto the data range.
void drawCoverageWarning(EditorFrame& frame) {
  TransferFunction& tf = frame.tf;
  TfEditorState& st = frame.st;
  const TfEditorInput& in = frame.in;
  // Sampled once per TF version and data range, not every frame.
  if (st.coverageStamp != tf.version() || st.coverageRange[0] != in.rangeLo ||
      st.coverageRange[1] != in.rangeHi) {
    st.coverage = coverage(tf, in.rangeLo, in.rangeHi);
    st.coverageStamp = tf.version();
    st.coverageRange = {in.rangeLo, in.rangeHi};
  }
  const TfCoverage& c = st.coverage;
  st.outOfRange = c.anyOpacity && !c.reachesData;
  if (!st.outOfRange) {
    // The row stays, empty: the warning coming or going must not move the canvas.
    ImGui::Dummy(ImVec2(1.0f, ImGui::GetFrameHeight()));
    return;
  }
  ImGui::AlignTextToFramePadding();
  ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f),
                     "This TF covers %.5g .. %.5g; the data %.5g .. %.5g: no value is visible.",
                     c.lo, c.hi, in.rangeLo, in.rangeHi);
  ImGui::SameLine();
  if (ImGui::Button("Rescale to the data") || st.rescaleRequested) {
    st.rescaleRequested = false;
    rescaleToData(tf, in.rangeLo, in.rangeHi);
    fitView(st, tf, in);
    frame.changed = true;
    frame.commitNow = true;
  }
  tooltip("Map the TF's points linearly from their span onto the data's value range (undoable)");
}

}  // namespace tfs::ui::editor

namespace tfs::ui {

bool undoRedoButtons(TransferFunction& tf, TfHistory& history) {
  bool changed = false;
  ImGui::BeginDisabled(!history.canUndo());
  if (ImGui::Button("Undo")) {
    changed |= history.undo(tf);
  }
  ImGui::EndDisabled();
  tooltip("Undo the last TF edit, in either editor (Ctrl+Z)");
  ImGui::SameLine();
  ImGui::BeginDisabled(!history.canRedo());
  if (ImGui::Button("Redo")) {
    changed |= history.redo(tf);
  }
  ImGui::EndDisabled();
  tooltip("Redo (Ctrl+Shift+Z or Ctrl+Y)");
  ImGui::SameLine();
  return changed;
}

bool undoRedoKeys(TransferFunction& tf, TfHistory& history, bool pickerOpen) {
  if (ImGui::GetIO().WantTextInput || pickerOpen) {
    return false;
  }
  if (actionPressed(Action::Undo)) {
    return history.undo(tf);
  }
  if (actionPressed(Action::Redo)) {
    return history.redo(tf);
  }
  return false;
}

}  // namespace tfs::ui
