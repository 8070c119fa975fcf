// Transfer-function editor: the colour bar under the canvas, its stops, and a colour map (more
// stops than the bar can show one by one) moved and stretched as one object.
#include "ui/draw_util.h"
#include "ui/tf_editor_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tfs::ui::editor {

namespace {

/// A colour map shown as one object (colourMapMode): dragged inside, it moves as a whole; dragged
/// by an end (a bracket), it stretches with the other end fixed. Each drag is one undo step.
void dragColourMap(EditorFrame& frame, bool barHovered, float firstX, float lastX) {
  TransferFunction& tf = frame.tf;
  TfEditorState& st = frame.st;
  const TfEditorInput& in = frame.in;
  const float mouse = frame.io.MousePos.x;
  const float top = st.barMin.y;
  const float bottom = st.barMin.y + kBarHeight + kStopHeight;
  for (const float x : {firstX, lastX}) {
    const float inward = x == firstX ? 5.0f : -5.0f;
    frame.dl->AddLine(ImVec2(x, top), ImVec2(x, bottom), IM_COL32(240, 240, 240, 255), 2.0f);
    frame.dl->AddLine(ImVec2(x, bottom), ImVec2(x + inward, bottom), IM_COL32(240, 240, 240, 255),
                      2.0f);
  }
  if (!st.dragging) {
    st.mapDrag = MapDrag::None;
  }
  if (barHovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    const float toFirst = std::abs(mouse - firstX);
    const float toLast = std::abs(mouse - lastX);
    if (toFirst <= kHitRadius && toFirst <= toLast) {
      st.mapDrag = MapDrag::StretchLow;
    } else if (toLast <= kHitRadius) {
      st.mapDrag = MapDrag::StretchHigh;
    } else if (mouse > firstX && mouse < lastX) {
      st.mapDrag = MapDrag::Move;
    }
    if (st.mapDrag != MapDrag::None) {
      st.kind = Selection::None;  // the canvas's drag moves nothing of its own meanwhile
      st.dragging = true;
      st.mapBase = tf.color;
      st.mapPressX = dataToTf(tf, screenXToData(st, mouse), in);
    }
  }
  if (st.dragging && st.mapDrag != MapDrag::None && ImGui::IsMouseDown(ImGuiMouseButton_Left) &&
      frame.io.MouseDelta.x != 0.0f && st.mapBase.size() >= 2) {
    const double d = dataToTf(tf, screenXToData(st, mouse), in) - st.mapPressX;
    const double lo = st.mapBase.front().x;
    const double hi = st.mapBase.back().x;
    // The map keeps at least a hundredth of its span: its stops stay in order and apart.
    const double least = 0.01 * (hi - lo);
    double newLo = lo;
    double newHi = hi;
    if (st.mapDrag == MapDrag::Move) {
      newLo += d;
      newHi += d;
    } else if (st.mapDrag == MapDrag::StretchLow) {
      newLo = std::min(lo + d, hi - least);
    } else {
      newHi = std::max(hi + d, lo + least);
    }
    for (std::size_t i = 0; i < tf.color.size() && i < st.mapBase.size(); ++i) {
      const double u = (st.mapBase[i].x - lo) / (hi - lo);
      tf.color[i].x = i + 1 == st.mapBase.size() ? newHi : newLo + u * (newHi - newLo);
    }
    frame.changed = true;
    st.dragChanged = true;
  }
  if (barHovered && !st.dragging) {
    ImGui::SetTooltip(
        "A colour map of %zu stops, edited as one: drag it to move it, drag an end to "
        "stretch it; tick \"Edit stops\" above to change them one by one",
        tf.color.size());
  }
}

}  // namespace

/// The colour bar and its stops, with their gestures.
void drawColorBar(EditorFrame& frame) {
  TransferFunction& tf = frame.tf;
  TfEditorState& st = frame.st;
  const TfEditorInput& in = frame.in;
  ImGuiIO& io = frame.io;
  const double gap = frame.gap;
  bool& changed = frame.changed;
  bool& commitNow = frame.commitNow;
  float& width = frame.width;
  ImDrawList*& dl = frame.dl;
  // ---- colour bar ----
  const ImVec2 mouse = io.MousePos;
  const ImVec2 barOrigin = ImGui::GetCursorScreenPos();
  st.barMin = barOrigin;
  st.barMax = ImVec2(barOrigin.x + width, barOrigin.y + kBarHeight + kStopHeight);
  ImGui::InvisibleButton("color-bar", ImVec2(width, kBarHeight + kStopHeight),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  const bool barHovered = ImGui::IsItemHovered();
  auto stopX = [&](std::size_t i) { return dataToScreenX(st, tfToData(tf, tf.color[i].x, in)); };
  // The colour is linear in x between its stops: one gradient quad per piece.
  std::vector<float> stops;
  for (std::size_t i = 0; i < tf.color.size(); ++i) {
    stops.push_back(stopX(i));
  }
  addGradient(dl, st.barMin, ImVec2(st.barMax.x, st.barMin.y + kBarHeight),
              breakpoints(st.barMin.x, st.barMax.x, stops), [&](float x) {
                return rgbU32(tf.sampleColor(dataToTf(tf, screenXToData(st, x), in)));
              });
  // A colour map of many stops (ParaView's Turbo has 256) is one object: no handle per stop
  // until the user asks to edit them.
  const bool asMap = colourMapMode(st, tf);
  for (std::size_t i = 0; i < tf.color.size() && !asMap; ++i) {
    const float x = stopX(i);
    const float y = st.barMin.y + kBarHeight;
    const bool sel = st.kind == Selection::Color && st.index == static_cast<int>(i);
    dl->AddTriangleFilled(ImVec2(x, y), ImVec2(x - 5.0f, y + kStopHeight),
                          ImVec2(x + 5.0f, y + kStopHeight),
                          sel ? IM_COL32(255, 200, 40, 255) : IM_COL32(230, 230, 230, 255));
    dl->AddRectFilled(ImVec2(x - 3.0f, y + 4.0f), ImVec2(x + 3.0f, y + kStopHeight - 1.0f),
                      rgbU32(tf.color[i].rgb));
  }
  int hitStop = -1;
  if (asMap) {
    dragColourMap(frame, barHovered, stopX(0), stopX(tf.color.size() - 1));
    return;
  }
  if (barHovered) {
    float bestDx = kHitRadius;
    for (std::size_t i = 0; i < tf.color.size(); ++i) {
      const float dx = std::abs(mouse.x - stopX(i));
      if (dx <= bestDx) {
        bestDx = dx;
        hitStop = static_cast<int>(i);
      }
    }
  }
  if (barHovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    if (hitStop >= 0) {
      st.kind = Selection::Color;
      st.index = hitStop;
    } else {
      const double x = dataToTf(tf, screenXToData(st, mouse.x), in);
      const int at = insertSorted(tf.color, ColorPoint{x, tf.sampleColor(x)}, gap);
      if (at >= 0) {
        st.kind = Selection::Color;
        st.index = at;
        changed = true;
        st.dragChanged = true;
      }
    }
    st.dragging = st.kind == Selection::Color;
  }
  if (barHovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && hitStop >= 0) {
    st.openPicker = true;
  }
  if (st.dragging && st.kind == Selection::Color && ImGui::IsMouseDown(ImGuiMouseButton_Left) &&
      io.MouseDelta.x != 0.0f && st.index >= 0 && st.index < static_cast<int>(tf.color.size())) {
    auto& c = tf.color[static_cast<std::size_t>(st.index)];
    c.x = clampX(tf.color, st.index, dataToTf(tf, screenXToData(st, mouse.x), in), gap);
    changed = true;
    st.dragChanged = true;
  }
  if (barHovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && hitStop >= 0 &&
      tf.color.size() > 1) {
    tf.color.erase(tf.color.begin() + hitStop);
    st.kind = Selection::None;
    changed = commitNow = true;
  }
  if (barHovered && !st.dragging) {
    ImGui::SetTooltip(
        "click: add colour stop  drag: move  double-click/Enter: pick colour  right-click: delete");
  }
}

}  // namespace tfs::ui::editor
