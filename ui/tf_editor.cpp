// Transfer-function editor canvas: histogram, opacity points and Gaussians, colour bar and stops.
#include "ui/tf_editor.h"

#include "ui/draw_util.h"
#include "ui/tf_editor_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tfs::ui {

void tooltip(const char* text) {
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

// Points at the ends of the range and at opacity 0 or 1 sit this far inside the canvas, so they
// can be grabbed.
constexpr float kPadX = 8.0f;
using editor::kPadY;

double niceStep(double span, int targetTicks) {
  const double raw = span / std::max(targetTicks, 1);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) {
      return m * p;
    }
  }
  return 10.0 * p;
}

void drawValueAxis(ImDrawList* dl, const ValueAxis& a) {
  const float width = a.x1 - a.x0;
  if (!(a.hi > a.lo) || width < 40.0f) {
    return;
  }
  const double step = niceStep(a.hi - a.lo, static_cast<int>(width / 90.0f));
  for (double v = std::ceil(a.lo / step) * step; v <= a.hi; v += step) {
    const float x = a.x0 + static_cast<float>((v - a.lo) / (a.hi - a.lo)) * width;
    char label[32];
    std::snprintf(label, sizeof label, "%g", std::abs(v) < step * 1e-6 ? 0.0 : v);
    dl->AddLine(ImVec2(x, a.baseY - a.tick), ImVec2(x, a.baseY), a.tickColour);
    const float w = ImGui::CalcTextSize(label).x;
    const float left = std::clamp(x - 0.5f * w, a.x0 + a.inset, std::max(a.x0, a.x1 - w - a.inset));
    dl->AddText(ImVec2(left, a.labelY), a.labelColour, label);
  }
}

float dataToScreenX(const TfEditorState& st, double value) {
  const double t = (value - st.viewLo) / (st.viewHi - st.viewLo);
  return st.canvasMin.x + kPadX +
         static_cast<float>(t * (st.canvasMax.x - st.canvasMin.x - 2 * kPadX));
}

double screenXToData(const TfEditorState& st, float x) {
  const double t =
      (x - st.canvasMin.x - kPadX) / std::max(1.0f, st.canvasMax.x - st.canvasMin.x - 2 * kPadX);
  return st.viewLo + t * (st.viewHi - st.viewLo);
}

double opacityToAxis(OpacityAxis axis, double alpha) {
  alpha = std::clamp(alpha, 0.0, 1.0);
  switch (axis) {
    case OpacityAxis::Sqrt:
      return std::sqrt(alpha);
    case OpacityAxis::Log:
      return alpha <= kLogAxisFloor
                 ? 0.0
                 : std::log10(alpha / kLogAxisFloor) / -std::log10(kLogAxisFloor);
    case OpacityAxis::Linear:
      break;
  }
  return alpha;
}

double axisToOpacity(OpacityAxis axis, double y) {
  y = std::clamp(y, 0.0, 1.0);
  switch (axis) {
    case OpacityAxis::Sqrt:
      return y * y;
    case OpacityAxis::Log:
      return y <= 0.0 ? 0.0 : kLogAxisFloor * std::pow(10.0, -std::log10(kLogAxisFloor) * y);
    case OpacityAxis::Linear:
      break;
  }
  return y;
}

float alphaToScreenY(const TfEditorState& st, double alpha) {
  return st.canvasMax.y - kPadY -
         static_cast<float>(opacityToAxis(st.opacityAxis, alpha)) *
             (st.canvasMax.y - st.canvasMin.y - 2 * kPadY);
}

double screenYToAlpha(const TfEditorState& st, float y) {
  return axisToOpacity(st.opacityAxis, static_cast<double>(st.canvasMax.y - kPadY - y) /
                                           (st.canvasMax.y - st.canvasMin.y - 2 * kPadY));
}

bool colourMapMode(const TfEditorState& st, const TransferFunction& tf) {
  return tf.color.size() > kColourMapStops && !st.editStops;
}

void applyAdjustment(TfEditorState& st, TransferFunction& tf) {
  if (!st.adjustBase) {
    return;
  }
  TransferFunction moved = *st.adjustBase;
  const TfWindow w = windowOf(moved);
  mapPositions(moved, w.level, w.level + st.levelShift,
               st.windowWidth > 0.0 ? st.windowWidth : 1.0);
  tf = scaleOpacity(moved, st.opacityFactor);
}

namespace editor {

namespace {

/// The histogram: per pixel column, the largest bin it covers.
void drawHistogram(ImDrawList* dl, const TfEditorState& st, const TfEditorInput& in) {
  if (in.histogram == nullptr || in.histogram->counts.empty()) {
    return;
  }
  const Histogram& h = *in.histogram;
  const double maxCount = static_cast<double>(h.maxCount());
  const double norm = st.logHistogram ? std::log1p(maxCount) : maxCount;
  const auto bins = static_cast<double>(h.counts.size());
  // One rectangle per run of columns of the same height (pixel rows), not a line per column.
  const ImU32 histColour = IM_COL32(90, 90, 100, 255);
  float runX = 0.0f;
  float runTop = st.canvasMax.y;
  const auto endRun = [&](float x) {
    if (runTop < st.canvasMax.y) {
      dl->AddRectFilled(ImVec2(runX, runTop), ImVec2(x, st.canvasMax.y), histColour);
    }
  };
  for (float x = st.canvasMin.x; x < st.canvasMax.x; x += 1.0f) {
    const double v0 = screenXToData(st, x);
    const double v1 = screenXToData(st, x + 1.0f);
    auto b0 = static_cast<long long>(std::floor((v0 - h.lo) / (h.hi - h.lo) * bins));
    auto b1 = static_cast<long long>(std::floor((v1 - h.lo) / (h.hi - h.lo) * bins));
    b0 = std::max(b0, 0LL);
    b1 = std::min(b1, static_cast<long long>(h.counts.size()) - 1);
    std::uint64_t c = 0;
    for (long long b = b0; b <= b1; ++b) {
      c = std::max(c, h.counts[static_cast<std::size_t>(b)]);
    }
    float top = st.canvasMax.y;
    if (c > 0 && norm > 0.0) {
      const double f =
          (st.logHistogram ? std::log1p(static_cast<double>(c)) : static_cast<double>(c)) / norm;
      top = std::round(st.canvasMax.y - static_cast<float>(f) * (st.canvasMax.y - st.canvasMin.y));
    }
    if (top != runTop) {
      endRun(x);
      runX = x;
      runTop = top;
    }
  }
  endRun(st.canvasMax.x);
}

/// The opacity curve (with Gaussians), filled with the TF colour.
void drawOpacityCurve(ImDrawList* dl, const TfEditorState& st, const TransferFunction& tf,
                      const TfEditorInput& in) {
  {
    // On a linear axis without Gaussians the curve is piecewise linear on screen: drawn through
    // its points (and the colour stops, for the fill's colour), exactly. Otherwise sampled.
    std::vector<float> xs;
    if (st.opacityAxis == OpacityAxis::Linear && tf.gaussians.empty()) {
      std::vector<float> at;
      for (const auto& p : tf.opacity) {
        at.push_back(dataToScreenX(st, tfToData(tf, p.x, in)));
      }
      for (const auto& p : tf.color) {
        at.push_back(dataToScreenX(st, tfToData(tf, p.x, in)));
      }
      xs = breakpoints(st.canvasMin.x, st.canvasMax.x, at);
    } else {
      for (float x = st.canvasMin.x; x <= st.canvasMax.x; x += 2.0f) {
        xs.push_back(x);
      }
    }
    std::vector<ImVec2> curve;
    std::vector<ImU32> colours;
    for (float x : xs) {
      const double v = dataToTf(tf, screenXToData(st, x), in);
      curve.emplace_back(x, alphaToScreenY(st, tf.sampleOpacity(v)));
      colours.push_back(rgbU32(tf.sampleColor(v), 0.35f));
    }
    addFilledUnder(dl, curve, colours, st.canvasMax.y);
    dl->AddPolyline(curve.data(), static_cast<int>(curve.size()), IM_COL32(240, 240, 240, 255),
                    ImDrawFlags_None, 1.5f);
  }
}

}  // namespace

/// The canvas: histogram, opacity curve filled with the TF colour, points and Gaussians.
void drawOpacityCanvas(EditorFrame& frame) {
  TransferFunction& tf = frame.tf;
  TfEditorState& st = frame.st;
  const TfEditorInput& in = frame.in;
  float& width = frame.width;
  bool& canvasHovered = frame.canvasHovered;
  ImDrawList*& dl = frame.dl;
  // ---- opacity canvas ----
  width = std::max(ImGui::GetContentRegionAvail().x, 64.0f);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  st.canvasMin = origin;
  st.canvasMax = ImVec2(origin.x + width, origin.y + in.canvasHeight);
  ImGui::InvisibleButton("opacity-canvas", ImVec2(width, in.canvasHeight),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  canvasHovered = ImGui::IsItemHovered();
  dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(st.canvasMin, st.canvasMax, IM_COL32(28, 28, 32, 255));

  drawHistogram(dl, st, in);
  // The ray inspector's selection and the value under its cursor.
  if (st.highlight) {
    const float x0 = std::max(dataToScreenX(st, (*st.highlight)[0]), st.canvasMin.x);
    const float x1 = std::min(dataToScreenX(st, (*st.highlight)[1]), st.canvasMax.x);
    if (x1 >= x0) {
      dl->AddRectFilled(ImVec2(x0, st.canvasMin.y), ImVec2(std::max(x1, x0 + 1.0f), st.canvasMax.y),
                        IM_COL32(255, 210, 60, 45));
    }
  }
  if (st.probeMarker) {
    const float x = dataToScreenX(st, *st.probeMarker);
    if (x >= st.canvasMin.x && x <= st.canvasMax.x) {
      dl->AddLine(ImVec2(x, st.canvasMin.y), ImVec2(x, st.canvasMax.y),
                  IM_COL32(120, 200, 255, 220), 1.5f);
    }
  }
  drawOpacityCurve(dl, st, tf, in);
  auto opacityScreen = [&](std::size_t i) { return opacityPointScreen(frame, i); };
  auto gaussianScreen = [&](std::size_t i) { return gaussianPointScreen(frame, i); };
  for (std::size_t i = 0; i < tf.opacity.size(); ++i) {
    const bool sel = st.kind == Selection::Opacity && st.index == static_cast<int>(i);
    dl->AddCircleFilled(opacityScreen(i), sel ? 6.0f : 4.5f,
                        sel ? IM_COL32(255, 200, 40, 255) : IM_COL32(250, 250, 250, 255));
  }
  for (std::size_t i = 0; i < tf.gaussians.size(); ++i) {
    const ImVec2 c = gaussianScreen(i);
    const bool sel = st.kind == Selection::Gaussian && st.index == static_cast<int>(i);
    const float r = sel ? 7.0f : 5.5f;
    dl->AddQuadFilled(ImVec2(c.x, c.y - r), ImVec2(c.x + r, c.y), ImVec2(c.x, c.y + r),
                      ImVec2(c.x - r, c.y),
                      sel ? IM_COL32(255, 200, 40, 255) : IM_COL32(120, 200, 255, 255));
  }
}

/// The canvas's view range: the wheel zooms about the mouse, the middle button pans.
void handleCanvasZoomPan(EditorFrame& frame) {
  TfEditorState& st = frame.st;
  const ImGuiIO& io = frame.io;
  const bool canvasHovered = frame.canvasHovered;
  const ImVec2 mouse = io.MousePos;
  if (canvasHovered && io.MouseWheel != 0.0f) {
    const double pivot = screenXToData(st, mouse.x);
    const double f = std::pow(0.85, static_cast<double>(io.MouseWheel));
    st.viewLo = pivot + (st.viewLo - pivot) * f;
    st.viewHi = pivot + (st.viewHi - pivot) * f;
  }
  if (canvasHovered && ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
    st.panning = true;
  }
  if (st.panning) {
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
      st.panning = false;
    } else if (io.MouseDelta.x != 0.0f) {
      const double d =
          io.MouseDelta.x / (st.canvasMax.x - st.canvasMin.x) * (st.viewHi - st.viewLo);
      st.viewLo -= d;
      st.viewHi -= d;
    }
  }
}

/// The value under the cursor and the canvas's gestures, in the canvas's top corner away from the
/// cursor: a tooltip at the cursor covered the curve being worked on.
void drawReadout(EditorFrame& frame, ImVec2 mouse) {
  const TransferFunction& tf = frame.tf;
  TfEditorState& st = frame.st;
  const double v = screenXToData(st, mouse.x);
  char line[128];
  std::snprintf(line, sizeof line, "x = %.5g, opacity %.3f", v,
                tf.sampleOpacity(dataToTf(tf, v, frame.in)));
  const char* hint = "click: add  drag: move  right-click: delete  wheel: zoom";
  const ImVec2 a = ImGui::CalcTextSize(line);
  const ImVec2 b = ImGui::CalcTextSize(hint);
  const float pad = 4.0f;
  const ImVec2 size(std::max(a.x, b.x) + 2 * pad, a.y + b.y + 2 * pad);
  const bool cursorLeft = mouse.x < 0.5f * (st.canvasMin.x + st.canvasMax.x);
  const float x = cursorLeft ? st.canvasMax.x - size.x - pad : st.canvasMin.x + pad;
  st.readoutMin = ImVec2(x, st.canvasMin.y + pad);
  st.readoutMax = ImVec2(x + size.x, st.canvasMin.y + pad + size.y);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(st.readoutMin, st.readoutMax, IM_COL32(20, 20, 20, 210), 3.0f);
  dl->AddText(ImVec2(x + pad, st.readoutMin.y + pad), ImGui::GetColorU32(ImGuiCol_Text), line);
  dl->AddText(ImVec2(x + pad, st.readoutMin.y + pad + a.y),
              ImGui::GetColorU32(ImGuiCol_TextDisabled), hint);
}

/// Clicks and drags on the canvas: select, add, move, delete; zoom and pan.
void handleCanvasGestures(EditorFrame& frame) {
  TransferFunction& tf = frame.tf;
  TfEditorState& st = frame.st;
  const TfEditorInput& in = frame.in;
  ImGuiIO& io = frame.io;
  const double gap = frame.gap;
  bool& changed = frame.changed;
  bool& commitNow = frame.commitNow;
  bool& canvasHovered = frame.canvasHovered;
  auto opacityScreen = [&](std::size_t i) { return opacityPointScreen(frame, i); };
  auto gaussianScreen = [&](std::size_t i) { return gaussianPointScreen(frame, i); };
  // Hit test and gestures.
  const ImVec2 mouse = io.MousePos;
  int hitPoint = -1;
  int hitGauss = -1;
  double best = kHitRadius * kHitRadius;
  for (std::size_t i = 0; i < tf.opacity.size(); ++i) {
    const double d = dist2(mouse, opacityScreen(i));
    if (d <= best) {
      best = d;
      hitPoint = static_cast<int>(i);
    }
  }
  for (std::size_t i = 0; i < tf.gaussians.size(); ++i) {
    const double d = dist2(mouse, gaussianScreen(i));
    if (d <= best) {
      best = d;
      hitGauss = static_cast<int>(i);
      hitPoint = -1;
    }
  }
  auto mouseAlpha = [&] { return screenYToAlpha(st, mouse.y); };
  if (canvasHovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    if (hitPoint >= 0) {
      st.kind = Selection::Opacity;
      st.index = hitPoint;
    } else if (hitGauss >= 0) {
      st.kind = Selection::Gaussian;
      st.index = hitGauss;
    } else {
      const int at = insertSorted(
          tf.opacity, OpacityPoint{dataToTf(tf, screenXToData(st, mouse.x), in), mouseAlpha()},
          gap);
      if (at >= 0) {
        st.kind = Selection::Opacity;
        st.index = at;
        changed = true;
        st.dragChanged = true;
      }
    }
    st.dragging = st.kind == Selection::Opacity || st.kind == Selection::Gaussian;
  }
  if (st.dragging && ImGui::IsMouseDown(ImGuiMouseButton_Left) &&
      (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
    const double x = dataToTf(tf, screenXToData(st, mouse.x), in);
    if (st.kind == Selection::Opacity && st.index >= 0 &&
        st.index < static_cast<int>(tf.opacity.size())) {
      auto& p = tf.opacity[static_cast<std::size_t>(st.index)];
      p.x = clampX(tf.opacity, st.index, x, gap);
      p.alpha = mouseAlpha();
      changed = true;
      st.dragChanged = true;
    } else if (st.kind == Selection::Gaussian && st.index >= 0 &&
               st.index < static_cast<int>(tf.gaussians.size())) {
      auto& g = tf.gaussians[static_cast<std::size_t>(st.index)];
      g.center = x;
      // The handle sits on the curve: make the curve there pass through the mouse.
      const double others = std::clamp(tf.sampleOpacity(g.center) - g.height, 0.0, 1.0);
      g.height = std::clamp(mouseAlpha() - others, 0.0, 1.0);
      changed = true;
      st.dragChanged = true;
    }
  }
  if (st.dragging && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    st.dragging = false;
    if (st.dragChanged) {
      commitNow = true;
    }
    st.dragChanged = false;
  }
  if (canvasHovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
    if (hitPoint >= 0 && tf.opacity.size() > 1) {
      tf.opacity.erase(tf.opacity.begin() + hitPoint);
      st.kind = Selection::None;
      changed = commitNow = true;
    } else if (hitGauss >= 0) {
      tf.gaussians.erase(tf.gaussians.begin() + hitGauss);
      st.kind = Selection::None;
      changed = commitNow = true;
    }
  }
  handleCanvasZoomPan(frame);
  st.readoutMin = st.readoutMax = ImVec2(0, 0);
  if (canvasHovered && !st.dragging) {
    drawReadout(frame, mouse);
  }
}

/// Axis ticks in data units under the colour bar.
void drawAxis(EditorFrame& frame) {
  TfEditorState& st = frame.st;
  float& width = frame.width;
  ImDrawList*& dl = frame.dl;
  // Axis ticks in data units, the labels on the row below the colour bar.
  ValueAxis axis;
  axis.lo = st.viewLo;
  axis.hi = st.viewHi;
  axis.x0 = st.canvasMin.x + kPadX;  // as dataToScreenX maps the view
  axis.x1 = st.canvasMax.x - kPadX;
  axis.inset = -kPadX;  // the labels may use the padding
  axis.baseY = st.canvasMax.y;
  axis.labelY = ImGui::GetCursorScreenPos().y;
  drawValueAxis(dl, axis);
  ImGui::Dummy(ImVec2(width, ImGui::GetTextLineHeight()));
}

/// Delete, nudges, Enter and undo/redo keys while the editor has focus.
}  // namespace editor

bool drawTfEditor(TransferFunction& tf, TfEditorState& st, const TfEditorInput& in) {
  using namespace editor;  // NOLINT(google-build-using-namespace): the editor's own sections
  if (!st.viewSet) {
    fitView(st, tf, in);  // a refit keeps the undo history (a new volume's TF is one step)
  }
  if (st.history.size() == 0) {
    st.history.reset(tf);
  }
  const double gap = minGap(st, tf, in);
  EditorFrame f{tf, st, in, ImGui::GetIO(), gap};
  drawToolbar(f);
  drawAdjustRow(f);
  drawCoverageWarning(f);
  drawOpacityCanvas(f);
  handleCanvasGestures(f);
  drawColorBar(f);
  drawAxis(f);
  handleKeyboard(f);
  drawColorPicker(f);
  drawInspector(f);
  if (f.changed) {
    tf.markChanged();
  }
  if (f.commitNow) {
    st.history.commit(tf);
  }
  return f.changed;
}

}  // namespace tfs::ui