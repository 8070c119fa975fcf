// The 2D transfer-function editor: joint histogram, widgets and their handles, the γ strip.
#include "ui/tf_editor_2d.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ui/draw_util.h"
#include "ui/tf_editor.h"
#include "ui/tf_editor_frame.h"

namespace tfs::ui {
namespace {

constexpr float kHandle = 5.0f;  ///< half the side of a handle's square, pixels
constexpr float kGammaHeight = 56.0f;

using editor::rgbU32;  // the curves editor's colour conversion

/// One frame of the editor: the model, the canvas's place and its (v, g) mapping.
struct Frame2D {
  TransferFunction& tf;
  Tf2DEditorState& st;
  TfHistory& history;
  const Tf2DEditorInput& in;
  ImVec2 p0{0, 0};  ///< canvas, top left
  ImVec2 p1{0, 0};  ///< bottom right
  double gHi = 1.0;
  bool changed = false;
  bool commit = false;

  float xOf(double v) const {
    return p0.x + static_cast<float>((v - in.viewLo) / (in.viewHi - in.viewLo)) * (p1.x - p0.x);
  }
  float yOf(double g) const { return p1.y - static_cast<float>(g / gHi) * (p1.y - p0.y); }
  double vAt(float x) const {
    return in.viewLo + (x - p0.x) / (p1.x - p0.x) * (in.viewHi - in.viewLo);
  }
  double gAt(float y) const { return (p1.y - y) / (p1.y - p0.y) * gHi; }
  ImVec2 at(double v, double g) const { return {xOf(v), yOf(g)}; }
  /// Widget values are in the TF's space: data units here.
  double data(double x) const { return tf.toDataX(x, in.rangeLo, in.rangeHi); }
  double own(double v) const { return tf.toTfX(v, in.rangeLo, in.rangeHi); }
};

/// The handles of a widget, in (v data units, g): what each moves is applyHandle's.
std::vector<glm::dvec2> handlesOf(const Frame2D& f, const TfWidget& w) {
  switch (w.shape) {
    case WidgetShape::Rectangle:
      return {
          {f.data(w.v0), w.g0}, {f.data(w.v1), w.g0}, {f.data(w.v0), w.g1}, {f.data(w.v1), w.g1}};
    case WidgetShape::Triangle:
      return {{f.data(w.c - w.w), w.g1}, {f.data(w.c + w.w), w.g1}, {f.data(w.c), w.g0}};
    case WidgetShape::Gaussian:
      return {{f.data(w.cv + w.sv), w.cg}, {f.data(w.cv), w.cg + w.sg}};
  }
  return {};
}

/// Handle `h` of `base` dragged to (v, g) (v in the TF's space): the widget it makes. Sizes stay
/// positive and ordered.
TfWidget applyHandle(const TfWidget& base, int h, double v, double g, double minV, double minG) {
  TfWidget w = base;
  switch (w.shape) {
    case WidgetShape::Rectangle:
      if (h == 0 || h == 2) {
        w.v0 = std::min(v, w.v1 - minV);
      } else {
        w.v1 = std::max(v, w.v0 + minV);
      }
      if (h < 2) {
        w.g0 = std::min(std::max(g, 0.0), w.g1 - minG);
      } else {
        w.g1 = std::max(g, w.g0 + minG);
      }
      break;
    case WidgetShape::Triangle:
      if (h < 2) {
        w.w = std::max(std::abs(v - w.c), minV);
        w.g1 = std::max(g, w.g0 + minG);
      } else {
        w.g0 = std::clamp(g, 0.0, w.g1 - minG);
      }
      break;
    case WidgetShape::Gaussian:
      if (h == 0) {
        w.sv = std::max(std::abs(v - w.cv), minV);
      } else {
        w.sg = std::max(std::abs(g - w.cg), minG);
      }
      break;
  }
  return w;
}

/// The widget's outline on the canvas, filled with its colour at its opacity.
void drawWidget(const Frame2D& f, ImDrawList* dl, const TfWidget& w, bool selected) {
  const ImU32 fill = rgbU32(w.rgb, 0.15f + 0.5f * static_cast<float>(w.alpha));
  const ImU32 line = selected ? IM_COL32(255, 255, 255, 255) : rgbU32(w.rgb, 1.0f);
  const float thick = selected ? 2.0f : 1.2f;
  switch (w.shape) {
    case WidgetShape::Rectangle: {
      const ImVec2 a = f.at(f.data(w.v0), w.g1);
      const ImVec2 b = f.at(f.data(w.v1), w.g0);
      dl->AddRectFilled(a, b, fill);
      dl->AddRect(a, b, line, 0.0f, 0, thick);
      break;
    }
    case WidgetShape::Triangle: {
      // The trapezoid g0..g1 of the triangle whose apex is at (c, 0).
      const double lo = w.w * w.g0 / w.g1;
      const ImVec2 pts[4] = {f.at(f.data(w.c - lo), w.g0), f.at(f.data(w.c + lo), w.g0),
                             f.at(f.data(w.c + w.w), w.g1), f.at(f.data(w.c - w.w), w.g1)};
      dl->AddConvexPolyFilled(pts, 4, fill);
      dl->AddPolyline(pts, 4, line, ImDrawFlags_Closed, thick);
      dl->AddLine(f.at(f.data(w.c), 0.0), f.at(f.data(w.c), w.g0), rgbU32(w.rgb, 0.4f));
      break;
    }
    case WidgetShape::Gaussian: {
      const ImVec2 c = f.at(f.data(w.cv), w.cg);
      for (int k = 1; k <= 2; ++k) {
        const float rx = std::abs(f.xOf(f.data(w.cv + k * w.sv)) - c.x);
        const float ry = std::abs(f.yOf(w.cg + k * w.sg) - c.y);
        constexpr int kSegments = 40;
        ImVec2 pts[kSegments];
        for (int i = 0; i < kSegments; ++i) {
          const float t = 6.2831853f * static_cast<float>(i) / kSegments;
          pts[i] = ImVec2(c.x + rx * std::cos(t), c.y + ry * std::sin(t));
        }
        if (k == 1) {
          dl->AddConvexPolyFilled(pts, kSegments, fill);
        }
        dl->AddPolyline(pts, kSegments, k == 1 ? line : rgbU32(w.rgb, 0.6f), ImDrawFlags_Closed,
                        k == 1 ? thick : 1.0f);
      }
      break;
    }
  }
  if (selected) {
    for (const glm::dvec2& h : handlesOf(f, w)) {
      const ImVec2 p = f.at(h.x, h.y);
      dl->AddRectFilled(ImVec2(p.x - kHandle, p.y - kHandle), ImVec2(p.x + kHandle, p.y + kHandle),
                        IM_COL32(255, 255, 255, 255));
      dl->AddRect(ImVec2(p.x - kHandle, p.y - kHandle), ImVec2(p.x + kHandle, p.y + kHandle),
                  IM_COL32(0, 0, 0, 255));
    }
  }
}

/// The joint histogram, log counts, as grey cells under the widgets.
void drawHistogram(const Frame2D& f, ImDrawList* dl) {
  dl->AddRectFilled(f.p0, f.p1, IM_COL32(18, 18, 22, 255));
  const JointHistogram* h = f.in.histogram;
  if (h == nullptr || h->counts.empty()) {
    return;
  }
  const double top = std::log1p(static_cast<double>(h->maxCount()));
  for (int j = 0; j < h->ng; ++j) {
    const double g0 = h->gHi * j / h->ng;
    if (g0 > f.gHi) {
      break;
    }
    for (int i = 0; i < h->nv; ++i) {
      const std::uint64_t c =
          h->counts[static_cast<std::size_t>(j) * static_cast<std::size_t>(h->nv) +
                    static_cast<std::size_t>(i)];
      if (c == 0) {
        continue;
      }
      const double v0 = h->lo + (h->hi - h->lo) * i / h->nv;
      const double v1 = h->lo + (h->hi - h->lo) * (i + 1) / h->nv;
      const auto level = static_cast<int>(40 + 215 * std::log1p(static_cast<double>(c)) / top);
      const ImVec2 a(std::max(f.xOf(v0), f.p0.x),
                     std::max(f.yOf(h->gHi * (j + 1) / h->ng), f.p0.y));
      const ImVec2 b(std::min(f.xOf(v1), f.p1.x), f.yOf(g0));
      if (b.x > a.x && b.y > a.y) {
        dl->AddRectFilled(a, b, IM_COL32(level, level, level, 255));
      }
    }
  }
}

/// Which widget the pointer is over (the topmost, drawn last), -1 for none.
int widgetUnder(const Frame2D& f, ImVec2 mouse) {
  const double v = f.own(f.vAt(mouse.x));
  const double g = f.gAt(mouse.y);
  for (int i = static_cast<int>(f.tf.widgets.size()) - 1; i >= 0; --i) {
    const TfWidget& w = f.tf.widgets[static_cast<std::size_t>(i)];
    const auto b = w.bounds();
    const bool inside = w.shape == WidgetShape::Gaussian
                            ? std::pow((v - w.cv) / w.sv, 2) + std::pow((g - w.cg) / w.sg, 2) <= 1.0
                        : w.shape == WidgetShape::Triangle
                            ? g >= w.g0 && g <= w.g1 && std::abs(v - w.c) <= w.w * g / w.g1
                            : v >= b[0] && v <= b[1] && g >= b[2] && g <= b[3];
    if (inside) {
      return i;
    }
  }
  return -1;
}

/// Presses, drags and releases on the canvas; wheel zooms the gradient axis.
void handleCanvas(Frame2D& f, bool hovered) {
  Tf2DEditorState& st = f.st;
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 m = io.MousePos;
  const double minV = std::abs(f.own(f.vAt(f.p0.x + 4.0f)) - f.own(f.vAt(f.p0.x)));
  const double minG = f.gHi * 4.0 / std::max(1.0f, f.p1.y - f.p0.y);
  if (hovered && io.MouseWheel != 0.0f) {
    const double top = st.gViewHi > 0.0 ? st.gViewHi : f.in.gradientMax;
    st.gViewHi =
        std::clamp(top * std::pow(0.85, io.MouseWheel), f.in.gradientMax * 1e-3, f.in.gradientMax);
  }
  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && widgetUnder(f, m) < 0 &&
      f.tf.widgets.size() < kMaxWidgets) {
    f.tf.widgets.push_back(triangleAt(f.tf, f.vAt(m.x), f.gAt(m.y), f.in.rangeLo, f.in.rangeHi));
    st.selected = static_cast<int>(f.tf.widgets.size()) - 1;
    f.changed = f.commit = true;
    return;
  }
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    st.drag = Tf2DEditorState::Drag::None;
    st.pressAt = {f.vAt(m.x), f.gAt(m.y)};
    if (st.selected >= 0 && st.selected < static_cast<int>(f.tf.widgets.size())) {
      const auto handles = handlesOf(f, f.tf.widgets[static_cast<std::size_t>(st.selected)]);
      for (std::size_t h = 0; h < handles.size(); ++h) {
        const ImVec2 p = f.at(handles[h].x, handles[h].y);
        if (std::abs(p.x - m.x) <= kHandle + 2 && std::abs(p.y - m.y) <= kHandle + 2) {
          st.drag = Tf2DEditorState::Drag::Handle;
          st.handle = static_cast<int>(h);
        }
      }
    }
    if (st.drag == Tf2DEditorState::Drag::None) {
      st.selected = widgetUnder(f, m);
      st.drag = st.selected >= 0 ? Tf2DEditorState::Drag::Move : Tf2DEditorState::Drag::None;
    }
    if (st.selected >= 0) {
      st.dragBase = f.tf.widgets[static_cast<std::size_t>(st.selected)];
    }
    st.dragChanged = false;
  }
  const bool dragging =
      st.drag == Tf2DEditorState::Drag::Move || st.drag == Tf2DEditorState::Drag::Handle;
  if (dragging && st.selected >= 0 && st.selected < static_cast<int>(f.tf.widgets.size()) &&
      ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    TfWidget& w = f.tf.widgets[static_cast<std::size_t>(st.selected)];
    const double v = f.vAt(m.x);
    const double g = std::max(0.0, f.gAt(m.y));
    TfWidget next = st.dragBase;
    if (st.drag == Tf2DEditorState::Drag::Move) {
      const double dv = f.own(v) - f.own(st.pressAt.x);
      // Kept at g >= 0: a widget's gradients are magnitudes.
      const auto b = st.dragBase.bounds();
      const double dg = std::max(
          g - st.pressAt.y,
          -std::max(0.0, st.dragBase.shape == WidgetShape::Gaussian ? st.dragBase.cg : b[2]));
      next.translate(dv, dg);
    } else {
      next = applyHandle(st.dragBase, st.handle, f.own(v), g, minV, minG);
    }
    if (!(next == w)) {
      w = next;
      f.changed = true;
      st.dragChanged = true;
    }
  }
  if (dragging && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    f.commit = st.dragChanged;
    st.drag = Tf2DEditorState::Drag::None;
  }
}

/// The row above the canvas: add a widget, and the selected widget's colour, opacity, delete.
void drawToolbar(Frame2D& f) {
  Tf2DEditorState& st = f.st;
  // The curves tab's Undo and Redo, on the same history: one for the whole TF.
  if (undoRedoButtons(f.tf, f.history) || undoRedoKeys(f.tf, f.history, false)) {
    f.changed = true;
    if (st.selected >= static_cast<int>(f.tf.widgets.size())) {
      st.selected = -1;  // the step took the selected widget away
    }
  }
  ImGui::TextUnformatted("Add:");
  const std::pair<const char*, WidgetShape> shapes[] = {{"Rectangle", WidgetShape::Rectangle},
                                                        {"Triangle", WidgetShape::Triangle},
                                                        {"Gaussian", WidgetShape::Gaussian}};
  // A TF holds at most kMaxWidgets (a file with more is refused): the buttons stop there.
  ImGui::BeginDisabled(f.tf.widgets.size() >= kMaxWidgets);
  for (const auto& [label, shape] : shapes) {
    ImGui::SameLine();
    if (ImGui::SmallButton(label)) {
      const WidgetPlace at = placeNewWidget(f.tf, f.in.histogram, f.in.viewLo, f.in.viewHi, f.gHi,
                                            f.in.rangeLo, f.in.rangeHi);
      const double v = at.v;
      const double span = 0.05 * (f.in.viewHi - f.in.viewLo);
      TfWidget w = triangleAt(f.tf, v, at.g, f.in.rangeLo, f.in.rangeHi);
      w.shape = shape;
      w.v0 = f.own(v - span);
      w.v1 = f.own(v + span);
      w.g0 = 0.5 * at.g;
      w.g1 = std::min(1.5 * at.g, f.gHi);
      w.cv = f.own(v);
      w.cg = at.g;
      w.sv = std::abs(f.own(v + 0.5 * span) - f.own(v));
      w.sg = 0.25 * at.g;
      f.tf.widgets.push_back(w);
      st.selected = static_cast<int>(f.tf.widgets.size()) - 1;
      f.changed = f.commit = true;
    }
    tooltip(
        "Adds one where the histogram has boundary voxels and no widget stands yet; or "
        "double-click the canvas to add a triangle over the boundary there");
  }
  ImGui::EndDisabled();
  if (st.selected < 0 || st.selected >= static_cast<int>(f.tf.widgets.size())) {
    st.selected = -1;
    ImGui::SameLine();
    ImGui::TextDisabled("click a widget to select it; drag it or its handles");
    return;
  }
  TfWidget& w = f.tf.widgets[static_cast<std::size_t>(st.selected)];
  ImGui::SameLine();
  float rgb[3] = {static_cast<float>(w.rgb.r), static_cast<float>(w.rgb.g),
                  static_cast<float>(w.rgb.b)};
  if (ImGui::ColorEdit3("##widgetColour", rgb, ImGuiColorEditFlags_NoInputs)) {
    w.rgb = glm::dvec3(rgb[0], rgb[1], rgb[2]);
    f.changed = true;
  }
  f.commit |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.0f);
  float alpha = static_cast<float>(w.alpha);
  if (ImGui::SliderFloat("opacity##widget", &alpha, 0.0f, 1.0f, "%.3f")) {
    w.alpha = std::clamp(static_cast<double>(alpha), 0.0, 1.0);
    f.changed = true;
  }
  f.commit |= ImGui::IsItemDeactivatedAfterEdit();
  tooltip("The widget's peak opacity: of one sample at the reference step, as the 1D curve's");
  ImGui::SameLine();
  if (ImGui::SmallButton("Delete") ||
      (ImGui::IsWindowFocused() && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete)))) {
    f.tf.widgets.erase(f.tf.widgets.begin() + st.selected);
    st.selected = -1;
    f.changed = f.commit = true;
  }
}

/// The gradient-opacity curve γ(g) over the same g as the canvas's vertical axis, laid on its
/// side: click to add a point, drag it, right-click to delete it.
void drawGammaStrip(Frame2D& f) {
  Tf2DEditorState& st = f.st;
  auto& pts = f.tf.gradientOpacity;
  ImGui::TextUnformatted("Gradient opacity");
  ImGui::SameLine();
  ImGui::TextDisabled(pts.empty() ? "(none: 1 at every gradient; click below to add a point)"
                                  : "(the 1D opacity times this; right-click a point to delete)");
  if (!pts.empty()) {
    ImGui::SameLine();
    if (ImGui::SmallButton("Clear##gamma")) {
      pts.clear();
      f.changed = f.commit = true;
    }
  }
  const float width = ImGui::GetContentRegionAvail().x;
  const ImVec2 a = ImGui::GetCursorScreenPos();
  const ImVec2 b(a.x + width, a.y + kGammaHeight);
  st.gammaMin = a;
  st.gammaMax = b;
  ImGui::InvisibleButton("##gamma", ImVec2(width, kGammaHeight),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(a, b, IM_COL32(24, 24, 28, 255));
  auto sx = [&](double g) { return a.x + static_cast<float>(g / f.gHi) * width; };
  auto sy = [&](double factor) { return b.y - static_cast<float>(factor) * kGammaHeight; };
  const ImVec2 m = ImGui::GetIO().MousePos;
  int near = -1;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (std::abs(sx(pts[i].g) - m.x) < 7 && std::abs(sy(pts[i].factor) - m.y) < 7) {
      near = static_cast<int>(i);
    }
  }
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    if (near < 0) {
      const GradientOpacityPoint p{
          std::max(0.0, (m.x - a.x) / width * f.gHi),
          std::clamp(static_cast<double>((b.y - m.y) / kGammaHeight), 0.0, 1.0)};
      auto it = std::lower_bound(pts.begin(), pts.end(), p.g,
                                 [](const GradientOpacityPoint& q, double g) { return q.g < g; });
      if (it == pts.end() || it->g != p.g) {
        const auto index = it - pts.begin();  // before the insert moves the points
        pts.insert(it, p);
        near = static_cast<int>(index);
        f.changed = true;
      }
    }
    st.drag = Tf2DEditorState::Drag::GammaPoint;
    st.handle = near;
    st.dragChanged = f.changed;
  }
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && near >= 0) {
    pts.erase(pts.begin() + near);
    f.changed = f.commit = true;
  }
  if (st.drag == Tf2DEditorState::Drag::GammaPoint && st.handle >= 0 &&
      st.handle < static_cast<int>(pts.size())) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      const auto i = static_cast<std::size_t>(st.handle);
      const double gap = f.gHi * 1e-4;
      const double lo = i > 0 ? pts[i - 1].g + gap : 0.0;
      const double hi = i + 1 < pts.size() ? pts[i + 1].g - gap : 1e300;
      const GradientOpacityPoint p{
          std::clamp((m.x - a.x) / width * f.gHi, lo, std::max(lo, hi)),
          std::clamp(static_cast<double>((b.y - m.y) / kGammaHeight), 0.0, 1.0)};
      if (!(p == pts[i])) {
        pts[i] = p;
        f.changed = st.dragChanged = true;
      }
    } else {
      f.commit |= st.dragChanged;
      st.drag = Tf2DEditorState::Drag::None;
    }
  }
  // The curve, 1 where there is none; its end values hold.
  const ImU32 col = IM_COL32(120, 220, 140, 255);
  if (pts.empty()) {
    dl->AddLine(ImVec2(a.x, sy(1.0)), ImVec2(b.x, sy(1.0)), IM_COL32(120, 220, 140, 120));
  } else {
    dl->AddLine(ImVec2(a.x, sy(pts.front().factor)),
                ImVec2(sx(pts.front().g), sy(pts.front().factor)), col);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      dl->AddLine(ImVec2(sx(pts[i].g), sy(pts[i].factor)),
                  ImVec2(sx(pts[i + 1].g), sy(pts[i + 1].factor)), col, 1.5f);
    }
    dl->AddLine(ImVec2(sx(pts.back().g), sy(pts.back().factor)), ImVec2(b.x, sy(pts.back().factor)),
                col);
    for (const auto& p : pts) {
      dl->AddCircleFilled(ImVec2(sx(p.g), sy(p.factor)), 4.0f, col);
    }
  }
  if (hovered) {
    ImGui::SetTooltip("g = %.4g per mm: factor %.3f", (m.x - a.x) / width * f.gHi,
                      f.tf.gradientFactor((m.x - a.x) / width * f.gHi));
  }
}

}  // namespace

TfWidget triangleAt(const TransferFunction& tf, double v, double g, double rangeLo,
                    double rangeHi) {
  TfWidget w;
  w.shape = WidgetShape::Triangle;
  const double c = tf.toTfX(v, rangeLo, rangeHi);
  const double span =
      std::abs(tf.toTfX(rangeHi, rangeLo, rangeHi) - tf.toTfX(rangeLo, rangeLo, rangeHi));
  g = std::max(g, 1e-9);
  w.c = c;
  w.g0 = 0.5 * g;
  w.g1 = 1.5 * g;
  w.w = std::max(span / 20.0, 1e-12);
  w.rgb = tf.sampleColor(c);
  w.alpha = 0.5;
  return w;
}

namespace {
/// The value axis's ticks along the canvas's foot, inside it (a row below would move what lies
/// under the pointer), at the 1D editor's spacing.
void drawValueTicks(const Frame2D& f, ImDrawList* dl) {
  // Inside the canvas, along its bottom: the canvas has no row below it for labels.
  ValueAxis axis;
  axis.lo = f.in.viewLo;
  axis.hi = f.in.viewHi;
  axis.x0 = f.p0.x;
  axis.x1 = f.p1.x;
  axis.baseY = f.p1.y;
  axis.tick = 5.0f;
  axis.labelY = f.p1.y - 5.0f - ImGui::GetTextLineHeight();
  axis.inset = 2.0f;
  axis.tickColour = IM_COL32(220, 220, 220, 200);
  axis.labelColour = IM_COL32(220, 220, 220, 170);
  drawValueAxis(dl, axis);
}

/// The value span of widget `w` in data units (a Gaussian's to two widths).
std::pair<double, double> valueSpanOf(const TransferFunction& tf, const TfWidget& w, double lo,
                                      double hi) {
  double a = w.v0;
  double b = w.v1;
  if (w.shape == WidgetShape::Triangle) {
    a = w.c - w.w;
    b = w.c + w.w;
  } else if (w.shape == WidgetShape::Gaussian) {
    a = w.cv - 2.0 * w.sv;
    b = w.cv + 2.0 * w.sv;
  }
  const double da = tf.toDataX(a, lo, hi);
  const double db = tf.toDataX(b, lo, hi);
  return {std::min(da, db), std::max(da, db)};
}
}  // namespace

WidgetPlace placeNewWidget(const TransferFunction& tf, const JointHistogram* h, double viewLo,
                           double viewHi, double gHi, double rangeLo, double rangeHi) {
  WidgetPlace place{0.5 * (viewLo + viewHi), 0.4 * gHi};
  if (h == nullptr || h->nv <= 0 || h->ng <= 1 || h->counts.empty() || !(h->hi > h->lo)) {
    return place;
  }
  std::vector<std::pair<double, double>> taken;
  for (const TfWidget& w : tf.widgets) {
    taken.push_back(valueSpanOf(tf, w, rangeLo, rangeHi));
  }
  const auto nv = static_cast<std::size_t>(h->nv);
  const int rows = std::clamp(static_cast<int>(std::ceil(gHi / h->gHi * h->ng)), 1, h->ng);
  std::uint64_t best = 0;
  for (std::size_t i = 0; i < nv; ++i) {
    const double v = h->lo + (h->hi - h->lo) * (static_cast<double>(i) + 0.5) / h->nv;
    const bool covered = std::any_of(taken.begin(), taken.end(), [&](const auto& span) {
      return v >= span.first && v <= span.second;
    });
    if (v < viewLo || v > viewHi || covered) {
      continue;
    }
    std::uint64_t mass = 0;
    std::uint64_t peak = 0;
    int peakRow = 1;
    for (int j = 1; j < rows; ++j) {
      const std::uint64_t c = h->counts[static_cast<std::size_t>(j) * nv + i];
      mass += c;
      if (c > peak) {
        peak = c;
        peakRow = j;
      }
    }
    if (mass > best) {
      best = mass;
      place = {v, std::min(h->gHi * (peakRow + 0.5) / h->ng, 0.9 * gHi)};
    }
  }
  return place;
}

bool drawTf2DEditor(TransferFunction& tf, Tf2DEditorState& st, TfHistory& history,
                    const Tf2DEditorInput& in) {
  Frame2D f{tf, st, history, in};
  f.gHi = st.gViewHi > 0.0 ? st.gViewHi : std::max(in.gradientMax, 1e-12);
  if (history.size() == 0) {
    history.reset(tf);
  }
  // The toolbar's row keeps one height whatever it shows, so that the canvas below does not move
  // when a widget is selected (a drag's press and its moves must map alike).
  const float toolbarTop = ImGui::GetCursorPosY();
  drawToolbar(f);
  ImGui::SetCursorPosY(
      std::max(ImGui::GetCursorPosY(), toolbarTop + ImGui::GetFrameHeightWithSpacing() + 2.0f));
  const float width = ImGui::GetContentRegionAvail().x;
  f.p0 = ImGui::GetCursorScreenPos();
  f.p1 = ImVec2(f.p0.x + width, f.p0.y + in.canvasHeight);
  st.canvasMin = f.p0;
  st.canvasMax = f.p1;
  ImGui::InvisibleButton("##tf2d", ImVec2(width, in.canvasHeight));
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(f.p0, f.p1, true);
  drawHistogram(f, dl);
  handleCanvas(f, hovered);
  for (std::size_t i = 0; i < tf.widgets.size(); ++i) {
    drawWidget(f, dl, tf.widgets[i], static_cast<int>(i) == st.selected);
  }
  if (st.probePoint) {
    // A ring with a cross: seen over any widget colour.
    const ImVec2 c = f.at(st.probePoint->x, st.probePoint->y);
    dl->AddCircle(c, 6.0f, IM_COL32(0, 0, 0, 255), 12, 3.0f);
    dl->AddCircle(c, 6.0f, IM_COL32(255, 255, 0, 255), 12, 1.5f);
  }
  drawValueTicks(f, dl);
  char label[96];
  std::snprintf(label, sizeof label, "g up to %.4g %s/mm (wheel zooms)", f.gHi,
                in.unit[0] != 0 ? in.unit : "units");
  dl->AddText(ImVec2(f.p0.x + 4, f.p0.y + 2), IM_COL32(200, 200, 200, 200), label);
  dl->PopClipRect();
  if (hovered && st.drag == Tf2DEditorState::Drag::None) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    ImGui::SetTooltip("v = %.4g, g = %.4g per mm\n%s", f.vAt(m.x), f.gAt(m.y),
                      "drag a widget or its handles; double-click: a triangle here");
  }
  drawGammaStrip(f);
  if (f.changed) {
    tf.markChanged();
  }
  if (f.commit) {
    history.commit(tf);
  }
  return f.changed;
}

}  // namespace tfs::ui
