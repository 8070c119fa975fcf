// The TF editor's keyboard handling, colour picker and inspector of the selected point.
#include <cstdio>

#include "ui/key_bindings.h"
#include "ui/tf_editor_frame.h"

namespace tfs::ui::editor {

void handleKeyboard(EditorFrame& frame) {
  TransferFunction& tf = frame.tf;
  TfEditorState& st = frame.st;
  const TfEditorInput& in = frame.in;
  ImGuiIO& io = frame.io;
  const double gap = frame.gap;
  bool& changed = frame.changed;
  bool& commitNow = frame.commitNow;
  // ---- keyboard ----
  // Undo and redo work wherever the focus is (a click in the view must not disable them), but
  // not while typing, nor while the colour picker is open (its keys cancel its own change).
  if (undoRedoKeys(tf, st.history, st.pickerOpen)) {
    changed = true;
    st.kind = Selection::None;
  }
  const bool focused = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows);
  if (focused && !io.WantTextInput) {
    const bool shift = io.KeyShift;
    const bool del = actionPressed(Action::DeletePoint);
    const double dxUnit = dataToTf(tf, screenXToData(st, st.canvasMin.x + 1.0f), in) -
                          dataToTf(tf, screenXToData(st, st.canvasMin.x), in);
    const double factor = shift ? 10.0 : 1.0;
    double nudgeX = 0.0;
    double nudgeY = 0.0;
    if (actionPressed(Action::NudgeLeft)) {
      nudgeX = -dxUnit * factor;
    }
    if (actionPressed(Action::NudgeRight)) {
      nudgeX = dxUnit * factor;
    }
    if (actionPressed(Action::NudgeUp)) {
      nudgeY = 0.01 * factor;
    }
    if (actionPressed(Action::NudgeDown)) {
      nudgeY = -0.01 * factor;
    }
    if (st.kind == Selection::Opacity && st.index >= 0 &&
        st.index < static_cast<int>(tf.opacity.size())) {
      auto& p = tf.opacity[static_cast<std::size_t>(st.index)];
      if (del && tf.opacity.size() > 1) {
        tf.opacity.erase(tf.opacity.begin() + st.index);
        st.kind = Selection::None;
        changed = commitNow = true;
      } else if (nudgeX != 0.0 || nudgeY != 0.0) {
        p.x = clampX(tf.opacity, st.index, p.x + nudgeX, gap);
        p.alpha = std::clamp(p.alpha + nudgeY, 0.0, 1.0);
        changed = commitNow = true;
      }
    } else if (st.kind == Selection::Color && st.index >= 0 &&
               st.index < static_cast<int>(tf.color.size())) {
      auto& c = tf.color[static_cast<std::size_t>(st.index)];
      if (del && tf.color.size() > 1) {
        tf.color.erase(tf.color.begin() + st.index);
        st.kind = Selection::None;
        changed = commitNow = true;
      } else if (nudgeX != 0.0) {
        c.x = clampX(tf.color, st.index, c.x + nudgeX, gap);
        changed = commitNow = true;
      } else if (actionPressed(Action::ColourPicker)) {
        st.openPicker = true;
      }
    } else if (st.kind == Selection::Gaussian && st.index >= 0 &&
               st.index < static_cast<int>(tf.gaussians.size())) {
      auto& g = tf.gaussians[static_cast<std::size_t>(st.index)];
      if (del) {
        tf.gaussians.erase(tf.gaussians.begin() + st.index);
        st.kind = Selection::None;
        changed = commitNow = true;
      } else if (nudgeX != 0.0 || nudgeY != 0.0) {
        g.center += nudgeX;
        g.height = std::clamp(g.height + nudgeY, 0.0, 1.0);
        changed = commitNow = true;
      }
    }
  }
}

/// The colour picker popup of the selected stop.
void drawColorPicker(EditorFrame& frame) {
  TransferFunction& tf = frame.tf;
  TfEditorState& st = frame.st;
  bool& changed = frame.changed;
  bool& commitNow = frame.commitNow;
  // ---- colour picker popup ----
  // The picker's edit is one undo step: committed when the picker closes, or dropped whole by
  // Escape or Ctrl+Z (which then undo nothing else).
  const bool validStop =
      st.kind == Selection::Color && st.index >= 0 && st.index < static_cast<int>(tf.color.size());
  if (st.openPicker && validStop) {
    ImGui::OpenPopup("tf-colour-picker");
    st.openPicker = false;
    st.pickerOpen = true;
    st.pickerBefore = tf.color[static_cast<std::size_t>(st.index)].rgb;
  }
  if (ImGui::BeginPopup("tf-colour-picker")) {
    if (validStop) {
      auto& c = tf.color[static_cast<std::size_t>(st.index)];
      float rgb[3] = {static_cast<float>(c.rgb.r), static_cast<float>(c.rgb.g),
                      static_cast<float>(c.rgb.b)};
      if (ImGui::ColorPicker3("##picker", rgb)) {
        c.rgb = {rgb[0], rgb[1], rgb[2]};
        changed = true;
      }
      if (actionPressed(Action::Cancel) || actionPressed(Action::Undo)) {
        if (c.rgb != st.pickerBefore) {
          c.rgb = st.pickerBefore;
          changed = true;
        }
        st.pickerOpen = false;
        ImGui::CloseCurrentPopup();
      }
    }
    ImGui::EndPopup();
  } else if (st.pickerOpen) {
    st.pickerOpen = false;
    commitNow = true;
  }
}

/// The selected colour stop's row: its x, the swatch that opens the picker, its RGB.
void drawColourStopRow(EditorFrame& frame) {
  TransferFunction& tf = frame.tf;
  TfEditorState& st = frame.st;
  const TfEditorInput& in = frame.in;
  const double gap = frame.gap;
  bool& changed = frame.changed;
  auto editDone = [&] { frame.commitNow |= ImGui::IsItemDeactivatedAfterEdit(); };
  auto& c = tf.color[static_cast<std::size_t>(st.index)];
  double x = tfToData(tf, c.x, in);
  ImGui::Text("Colour stop %d", st.index);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
  if (ImGui::InputDouble("x##col", &x, 0.0, 0.0, "%.6g")) {
    c.x = clampX(tf.color, st.index, dataToTf(tf, x, in), gap);
    changed = true;
  }
  editDone();
  tooltip("Data value of the colour stop");
  ImGui::SameLine();
  float rgb[3] = {static_cast<float>(c.rgb.r), static_cast<float>(c.rgb.g),
                  static_cast<float>(c.rgb.b)};
  // The swatch opens the editor's own picker, the one a double-click or Enter opens: one
  // picker, whose change is one undo step and which Escape drops (ImGui's own ignored Escape).
  if (ImGui::ColorButton("##swatch", ImVec4(rgb[0], rgb[1], rgb[2], 1.0f),
                         ImGuiColorEditFlags_NoTooltip)) {
    st.openPicker = true;
  }
  st.swatchMin = ImGui::GetItemRectMin();
  st.swatchMax = ImGui::GetItemRectMax();
  tooltip("Pick the colour (as a double-click on the stop or Enter does; Escape drops it)");
  ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
  if (ImGui::ColorEdit3("colour##col", rgb,
                        ImGuiColorEditFlags_NoPicker | ImGuiColorEditFlags_NoSmallPreview)) {
    c.rgb = {rgb[0], rgb[1], rgb[2]};
    changed = true;
  }
  editDone();
  tooltip("Non-associated colour Ĉ at this value");
}

/// Typed values of the selected point.
void drawInspector(EditorFrame& frame) {
  TransferFunction& tf = frame.tf;
  TfEditorState& st = frame.st;
  const TfEditorInput& in = frame.in;
  const double gap = frame.gap;
  bool& changed = frame.changed;
  bool& commitNow = frame.commitNow;
  // ---- inspector of the selected point ----
  ImGui::Spacing();
  // Every branch is one row of frame height, so that selecting a point moves nothing below or
  // above (the text rows too: aligned to the frame padding).
  ImGui::AlignTextToFramePadding();
  auto editDone = [&] { commitNow |= ImGui::IsItemDeactivatedAfterEdit(); };
  if (st.kind == Selection::Opacity && st.index >= 0 &&
      st.index < static_cast<int>(tf.opacity.size())) {
    auto& p = tf.opacity[static_cast<std::size_t>(st.index)];
    double x = tfToData(tf, p.x, in);
    ImGui::Text("Opacity point %d", st.index);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
    if (ImGui::InputDouble("x##op", &x, 0.0, 0.0, "%.6g")) {
      p.x = clampX(tf.opacity, st.index, dataToTf(tf, x, in), gap);
      changed = true;
    }
    editDone();
    tooltip("Data value of the point (end points keep theirs)");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
    float a = static_cast<float>(p.alpha);
    if (ImGui::SliderFloat("opacity##op", &a, 0.0f, 1.0f, "%.4f")) {
      p.alpha = a;
      changed = true;
    }
    editDone();
    tooltip("Opacity of one sample at the reference step");
  } else if (st.kind == Selection::Color && st.index >= 0 &&
             st.index < static_cast<int>(tf.color.size())) {
    drawColourStopRow(frame);
  } else if (st.kind == Selection::Gaussian && st.index >= 0 &&
             st.index < static_cast<int>(tf.gaussians.size())) {
    auto& g = tf.gaussians[static_cast<std::size_t>(st.index)];
    ImGui::Text("Gaussian %d", st.index);
    double centre = tfToData(tf, g.center, in);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.0f);
    if (ImGui::InputDouble("centre##g", &centre, 0.0, 0.0, "%.6g")) {
      g.center = dataToTf(tf, centre, in);
      changed = true;
    }
    editDone();
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.0f);
    double w = g.width;
    if (ImGui::InputDouble("width##g", &w, 0.0, 0.0, "%.6g") && w > 0.0) {
      g.width = w;
      changed = true;
    }
    editDone();
    tooltip("Standard deviation, in the TF's x units");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.0f);
    float hgt = static_cast<float>(g.height);
    if (ImGui::SliderFloat("height##g", &hgt, 0.0f, 1.0f, "%.3f")) {
      g.height = hgt;
      changed = true;
    }
    editDone();
  } else if (colourMapMode(st, tf)) {
    ImGui::TextDisabled(
        "Click the canvas to add an opacity point; drag the colour map to move it, an end to "
        "stretch it.");
  } else {
    ImGui::TextDisabled(
        "Click the canvas to add an opacity point, the colour bar to add a colour stop.");
  }
}

}  // namespace tfs::ui::editor
