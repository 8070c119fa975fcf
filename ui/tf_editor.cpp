// Transfer-function editor canvas: histogram, opacity points and Gaussians, colour bar and stops.
#include "ui/tf_editor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tfs::ui {

namespace {

constexpr float kHitRadius = 7.0f;
constexpr float kBarHeight = 22.0f;
constexpr float kStopHeight = 12.0f;

ImU32 rgbU32(const glm::dvec3& c, float a = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(
      ImVec4(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b), a));
}

// TF x (its own space) <-> data value.
double tfToData(const TransferFunction& tf, double x, const TfEditorInput& in) {
  return tf.space == TfSpace::Normalized ? in.rangeLo + x * (in.rangeHi - in.rangeLo) : x;
}
double dataToTf(const TransferFunction& tf, double v, const TfEditorInput& in) {
  return tf.toTfX(v, in.rangeLo, in.rangeHi);
}

double dist2(ImVec2 a, ImVec2 b) {
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  return dx * dx + dy * dy;
}

/// Smallest x gap between neighbouring points, in TF units: one thousandth of the visible span.
double minGap(const TfEditorState& st, const TransferFunction& tf, const TfEditorInput& in) {
  const double span = st.viewHi - st.viewLo;
  const double scale = tf.space == TfSpace::Normalized && in.rangeHi > in.rangeLo
                           ? 1.0 / (in.rangeHi - in.rangeLo)
                           : 1.0;
  return std::max(span * 1e-3 * scale, 1e-12);
}

template <typename Point>
double clampX(const std::vector<Point>& pts, int i, double x, double gap) {
  // End points keep their x; inner points stay strictly between their neighbours.
  if (i == 0 || i + 1 == static_cast<int>(pts.size())) {
    return pts[static_cast<std::size_t>(i)].x;
  }
  return std::clamp(x, pts[static_cast<std::size_t>(i) - 1].x + gap,
                    pts[static_cast<std::size_t>(i) + 1].x - gap);
}

template <typename Point>
int insertSorted(std::vector<Point>& pts, const Point& p, double gap) {
  auto it = std::lower_bound(pts.begin(), pts.end(), p.x,
                             [](const Point& a, double x) { return a.x < x; });
  if (it != pts.end() && std::abs(it->x - p.x) < gap) {
    return -1;  // too close to an existing point
  }
  if (it != pts.begin() && std::abs((it - 1)->x - p.x) < gap) {
    return -1;
  }
  it = pts.insert(it, p);
  return static_cast<int>(it - pts.begin());
}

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

void fitView(TfEditorState& st, const TransferFunction& tf, const TfEditorInput& in) {
  double lo = in.rangeLo;
  double hi = in.rangeHi;
  // Include the TF's own points, so nothing is out of sight.
  for (const auto& p : tf.opacity) {
    lo = std::min(lo, tfToData(tf, p.x, in));
    hi = std::max(hi, tfToData(tf, p.x, in));
  }
  if (!(hi > lo)) {
    hi = lo + 1.0;
  }
  st.viewLo = lo;
  st.viewHi = hi;
  st.viewSet = true;
}

}  // namespace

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
constexpr float kPadY = 6.0f;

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

float alphaToScreenY(const TfEditorState& st, double alpha) {
  return st.canvasMax.y - kPadY -
         static_cast<float>(alpha) * (st.canvasMax.y - st.canvasMin.y - 2 * kPadY);
}

bool drawTfEditor(TransferFunction& tf, TfEditorState& st, const TfEditorInput& in) {
  bool changed = false;
  bool commitNow = false;
  ImGuiIO& io = ImGui::GetIO();
  if (!st.viewSet) {
    fitView(st, tf, in);
    st.history.reset(tf);
  }
  if (st.history.size() == 0) {
    st.history.reset(tf);
  }
  const double gap = minGap(st, tf, in);

  // ---- toolbar ----
  ImGui::BeginDisabled(!st.history.canUndo());
  if (ImGui::Button("Undo")) {
    changed |= st.history.undo(tf);
    st.kind = Selection::None;
  }
  ImGui::EndDisabled();
  tooltip("Undo the last TF edit (Ctrl+Z)");
  ImGui::SameLine();
  ImGui::BeginDisabled(!st.history.canRedo());
  if (ImGui::Button("Redo")) {
    changed |= st.history.redo(tf);
    st.kind = Selection::None;
  }
  ImGui::EndDisabled();
  tooltip("Redo (Ctrl+Shift+Z or Ctrl+Y)");
  ImGui::SameLine();
  if (ImGui::Button("Add Gaussian")) {
    const double centre = dataToTf(tf, 0.5 * (st.viewLo + st.viewHi), in);
    const double width = (dataToTf(tf, st.viewHi, in) - dataToTf(tf, st.viewLo, in)) / 20.0;
    tf.gaussians.push_back({centre, std::max(width, 1e-9), 0.3});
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
  ImGui::Checkbox("Log histogram", &st.logHistogram);
  tooltip("Histogram bar heights: log(1 + count) (on) or count (off)");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 14.0f);
  double range[2] = {st.viewLo, st.viewHi};
  if (ImGui::InputScalarN("View range", ImGuiDataType_Double, range, 2, nullptr, nullptr, "%.4g",
                          ImGuiInputTextFlags_EnterReturnsTrue)) {
    if (range[1] > range[0]) {
      st.viewLo = range[0];
      st.viewHi = range[1];
    }
  }
  tooltip("Visible x range in data units. Mouse wheel over the canvas zooms, middle-drag pans");

  // ---- opacity canvas ----
  const float width = std::max(ImGui::GetContentRegionAvail().x, 64.0f);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  st.canvasMin = origin;
  st.canvasMax = ImVec2(origin.x + width, origin.y + in.canvasHeight);
  ImGui::InvisibleButton("opacity-canvas", ImVec2(width, in.canvasHeight),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const bool canvasHovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(st.canvasMin, st.canvasMax, IM_COL32(28, 28, 32, 255));

  // Histogram: per pixel column, the largest bin it covers.
  if (in.histogram != nullptr && !in.histogram->counts.empty()) {
    const Histogram& h = *in.histogram;
    const double maxCount = static_cast<double>(h.maxCount());
    const double norm = st.logHistogram ? std::log1p(maxCount) : maxCount;
    const auto bins = static_cast<double>(h.counts.size());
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
      if (c == 0 || norm <= 0.0) {
        continue;
      }
      const double f =
          (st.logHistogram ? std::log1p(static_cast<double>(c)) : static_cast<double>(c)) / norm;
      dl->AddLine(ImVec2(x + 0.5f, st.canvasMax.y),
                  ImVec2(x + 0.5f, st.canvasMax.y -
                                       static_cast<float>(f) * (st.canvasMax.y - st.canvasMin.y)),
                  IM_COL32(90, 90, 100, 255));
    }
  }
  // Opacity curve (with Gaussians), filled with the TF colour.
  {
    ImVec2 prev;
    bool first = true;
    for (float x = st.canvasMin.x; x <= st.canvasMax.x; x += 2.0f) {
      const double v = dataToTf(tf, screenXToData(st, x), in);
      const double a = tf.sampleOpacity(v);
      const ImVec2 p(x, alphaToScreenY(st, a));
      dl->AddLine(ImVec2(x, st.canvasMax.y), p, rgbU32(tf.sampleColor(v), 0.35f), 2.0f);
      if (!first) {
        dl->AddLine(prev, p, IM_COL32(240, 240, 240, 255), 1.5f);
      }
      prev = p;
      first = false;
    }
  }
  auto opacityScreen = [&](std::size_t i) {
    return ImVec2(dataToScreenX(st, tfToData(tf, tf.opacity[i].x, in)),
                  alphaToScreenY(st, tf.opacity[i].alpha));
  };
  auto gaussianScreen = [&](std::size_t i) {
    const auto& g = tf.gaussians[i];
    return ImVec2(dataToScreenX(st, tfToData(tf, g.center, in)),
                  alphaToScreenY(st, std::min(1.0, tf.sampleOpacity(g.center))));
  };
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
  auto mouseAlpha = [&] {
    return std::clamp(static_cast<double>(st.canvasMax.y - kPadY - mouse.y) /
                          (st.canvasMax.y - st.canvasMin.y - 2 * kPadY),
                      0.0, 1.0);
  };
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
  // Zoom about the mouse, pan with the middle button.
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
  if (canvasHovered && !st.dragging) {
    const double v = screenXToData(st, mouse.x);
    ImGui::BeginTooltip();
    ImGui::Text("x = %.4g, opacity %.3f", v, tf.sampleOpacity(dataToTf(tf, v, in)));
    ImGui::TextDisabled("click: add point  drag: move  right-click: delete  wheel: zoom");
    ImGui::EndTooltip();
  }

  // ---- colour bar ----
  const ImVec2 barOrigin = ImGui::GetCursorScreenPos();
  st.barMin = barOrigin;
  st.barMax = ImVec2(barOrigin.x + width, barOrigin.y + kBarHeight + kStopHeight);
  ImGui::InvisibleButton("color-bar", ImVec2(width, kBarHeight + kStopHeight),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  const bool barHovered = ImGui::IsItemHovered();
  for (float x = st.barMin.x; x < st.barMax.x; x += 1.0f) {
    const double v = dataToTf(tf, screenXToData(st, x), in);
    dl->AddRectFilled(ImVec2(x, st.barMin.y), ImVec2(x + 1.0f, st.barMin.y + kBarHeight),
                      rgbU32(tf.sampleColor(v)));
  }
  auto stopX = [&](std::size_t i) { return dataToScreenX(st, tfToData(tf, tf.color[i].x, in)); };
  for (std::size_t i = 0; i < tf.color.size(); ++i) {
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

  // Axis ticks in data units.
  {
    const double step = niceStep(st.viewHi - st.viewLo, static_cast<int>(width / 90.0f));
    const ImVec2 textPos = ImGui::GetCursorScreenPos();
    for (double v = std::ceil(st.viewLo / step) * step; v <= st.viewHi; v += step) {
      const float x = dataToScreenX(st, v);
      char label[32];
      std::snprintf(label, sizeof label, "%g", std::abs(v) < step * 1e-6 ? 0.0 : v);
      dl->AddLine(ImVec2(x, st.canvasMax.y - 4.0f), ImVec2(x, st.canvasMax.y),
                  IM_COL32(200, 200, 200, 160));
      dl->AddText(ImVec2(x - ImGui::CalcTextSize(label).x * 0.5f, textPos.y),
                  IM_COL32(200, 200, 200, 255), label);
    }
    ImGui::Dummy(ImVec2(width, ImGui::GetTextLineHeight()));
  }

  // ---- keyboard ----
  const bool focused = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows);
  if (focused && !io.WantTextInput) {
    const bool shift = io.KeyShift;
    if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z))) {
      changed |= shift ? st.history.redo(tf) : st.history.undo(tf);
      st.kind = Selection::None;
    } else if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y))) {
      changed |= st.history.redo(tf);
      st.kind = Selection::None;
    }
    const bool del = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete)) ||
                     ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Backspace));
    const double dxUnit = dataToTf(tf, screenXToData(st, st.canvasMin.x + 1.0f), in) -
                          dataToTf(tf, screenXToData(st, st.canvasMin.x), in);
    const double factor = shift ? 10.0 : 1.0;
    double nudgeX = 0.0;
    double nudgeY = 0.0;
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow))) {
      nudgeX = -dxUnit * factor;
    }
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow))) {
      nudgeX = dxUnit * factor;
    }
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_UpArrow))) {
      nudgeY = 0.01 * factor;
    }
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_DownArrow))) {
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
      } else if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter))) {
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

  // ---- colour picker popup ----
  if (st.openPicker && st.kind == Selection::Color) {
    ImGui::OpenPopup("tf-colour-picker");
    st.openPicker = false;
    st.pickerOpen = true;
  }
  if (ImGui::BeginPopup("tf-colour-picker")) {
    if (st.kind == Selection::Color && st.index >= 0 &&
        st.index < static_cast<int>(tf.color.size())) {
      auto& c = tf.color[static_cast<std::size_t>(st.index)];
      float rgb[3] = {static_cast<float>(c.rgb.r), static_cast<float>(c.rgb.g),
                      static_cast<float>(c.rgb.b)};
      if (ImGui::ColorPicker3("##picker", rgb)) {
        c.rgb = {rgb[0], rgb[1], rgb[2]};
        changed = true;
      }
    }
    ImGui::EndPopup();
  } else if (st.pickerOpen) {
    st.pickerOpen = false;
    commitNow = true;
  }

  // ---- inspector of the selected point ----
  ImGui::Spacing();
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
    if (ImGui::ColorEdit3("colour##col", rgb)) {
      c.rgb = {rgb[0], rgb[1], rgb[2]};
      changed = true;
    }
    editDone();
    tooltip("Non-associated colour Ĉ at this value (click the swatch for a picker)");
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
  } else {
    ImGui::TextDisabled(
        "Click the canvas to add an opacity point, the colour bar to add a colour stop.");
  }

  if (changed) {
    tf.markChanged();
  }
  if (commitNow) {
    st.history.commit(tf);
  }
  return changed;
}

}  // namespace tfs::ui
