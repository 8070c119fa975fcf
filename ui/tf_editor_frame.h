// Private to the TF editor (ui/tf_editor*.cpp): the state its sections share during one frame,
// its geometry constants and helpers, and the sections themselves (canvas and axis in
// tf_editor.cpp; colour bar in tf_editor_colour_bar.cpp; keyboard, colour picker and inspector in
// tf_editor_inspector.cpp).
#pragma once

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ui/tf_editor.h"

namespace tfs::ui::editor {

constexpr float kHitRadius = 7.0f;
constexpr float kBarHeight = 22.0f;
constexpr float kStopHeight = 12.0f;

inline ImU32 rgbU32(const glm::dvec3& c, float a = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(
      ImVec4(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b), a));
}

// TF x (its own space) <-> data value.
inline double tfToData(const TransferFunction& tf, double x, const TfEditorInput& in) {
  return tf.toDataX(x, in.rangeLo, in.rangeHi);
}
inline double dataToTf(const TransferFunction& tf, double v, const TfEditorInput& in) {
  return tf.toTfX(v, in.rangeLo, in.rangeHi);
}

inline double dist2(ImVec2 a, ImVec2 b) {
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  return dx * dx + dy * dy;
}

/// Smallest x gap between neighbouring points, in TF units: one thousandth of the visible span.
inline double minGap(const TfEditorState& st, const TransferFunction& tf, const TfEditorInput& in) {
  const double span = st.viewHi - st.viewLo;
  const double scale = tf.space == TfSpace::Normalized && in.rangeHi > in.rangeLo
                           ? 1.0 / (in.rangeHi - in.rangeLo)
                           : 1.0;
  return std::max(span * 1e-3 * scale, 1e-12);
}

template <typename Point>
inline double clampX(const std::vector<Point>& pts, int i, double x, double gap) {
  // End points keep their x; inner points stay strictly between their neighbours.
  if (i == 0 || i + 1 == static_cast<int>(pts.size())) {
    return pts[static_cast<std::size_t>(i)].x;
  }
  return std::clamp(x, pts[static_cast<std::size_t>(i) - 1].x + gap,
                    pts[static_cast<std::size_t>(i) + 1].x - gap);
}

template <typename Point>
inline int insertSorted(std::vector<Point>& pts, const Point& p, double gap) {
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

inline void fitView(TfEditorState& st, const TransferFunction& tf, const TfEditorInput& in) {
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

constexpr float kPadY = 6.0f;

/// What the editor's sections share during one frame.
struct EditorFrame {
  TransferFunction& tf;
  TfEditorState& st;
  const TfEditorInput& in;
  ImGuiIO& io;
  double gap;              ///< smallest x gap between points, TF units
  bool changed = false;    ///< the TF changed this frame
  bool commitNow = false;  ///< an edit finished: record an undo step
  float width = 0.0f;      ///< of the canvas and the colour bar
  bool canvasHovered = false;
  ImDrawList* dl = nullptr;
};

inline ImVec2 opacityPointScreen(const EditorFrame& f, std::size_t i) {
  return ImVec2(dataToScreenX(f.st, tfToData(f.tf, f.tf.opacity[i].x, f.in)),
                alphaToScreenY(f.st, f.tf.opacity[i].alpha));
}

inline ImVec2 gaussianPointScreen(const EditorFrame& f, std::size_t i) {
  const auto& g = f.tf.gaussians[i];
  return ImVec2(dataToScreenX(f.st, tfToData(f.tf, g.center, f.in)),
                alphaToScreenY(f.st, std::min(1.0, f.tf.sampleOpacity(g.center))));
}

void drawToolbar(EditorFrame& frame);
void drawAdjustRow(EditorFrame& frame);
void drawCoverageWarning(EditorFrame& frame);
void drawOpacityCanvas(EditorFrame& frame);
void handleCanvasGestures(EditorFrame& frame);
void drawColorBar(EditorFrame& frame);
void drawAxis(EditorFrame& frame);
void handleKeyboard(EditorFrame& frame);
void drawColorPicker(EditorFrame& frame);
void drawInspector(EditorFrame& frame);

}  // namespace tfs::ui::editor
