#include "app/slice_views.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "renderer/render/slice.h"

namespace tfs::app {

ViewRect SliceViews::layout(const ViewRect& all) {
  const float w = std::floor(0.5f * all.w);
  const float h = std::floor(0.5f * all.h);
  panes[0] = {all.x + w + 1.0f, all.y, std::max(1.0f, all.w - w - 1.0f), h - 1.0f};
  panes[1] = {all.x, all.y + h + 1.0f, std::max(1.0f, w - 1.0f), all.h - h - 1.0f};
  panes[2] = {all.x + w + 1.0f, all.y + h + 1.0f, std::max(1.0f, all.w - w - 1.0f),
              all.h - h - 1.0f};
  return {all.x, all.y, std::max(1.0f, w - 1.0f), std::max(1.0f, h - 1.0f)};
}

void SliceViews::toggleGrey() {
  grey = !grey;
  windowSet_ = false;
}

void SliceViews::windowFromTf() {
  grey = true;
  windowSet_ = false;
}

void SliceViews::setWindow(double width, double level) {
  grey = true;
  windowSet_ = true;
  width_ = width;
  centre_ = level;
}

bool SliceViews::ensureWindow(const Document& doc) {
  if (!grey || windowSet_ || !doc.volume) {
    return false;
  }
  // The TF's visible span as the window: the values the TF shows, in grey.
  const Volume& v = *doc.volume;
  const auto [lo, hi] = visibleSpan(doc.tf);
  const double dlo = doc.tf.toDataX(lo, v.range[0], v.range[1]);
  const double dhi = doc.tf.toDataX(hi, v.range[0], v.range[1]);
  centre_ = 0.5 * (dlo + dhi);
  width_ = std::max(dhi - dlo, 1e-9);
  windowSet_ = true;
  return true;
}

void SliceViews::keepCursorInside(const std::array<int, 3>& dims) {
  for (std::size_t a = 0; a < 3; ++a) {
    if (cursor[a] < 0 || cursor[a] >= dims[a]) {
      cursor = {dims[0] / 2, dims[1] / 2, dims[2] / 2};
      return;
    }
  }
}

void SliceViews::stepCursor(int axis, int step, int count) {
  const auto n = static_cast<std::size_t>(axis);
  cursor[n] = std::clamp(cursor[n] + step, 0, std::max(count - 1, 0));
}

bool SliceViews::beginWindowDrag(float x, float y) {
  if (!grey) {
    return false;
  }
  for (int p = 0; p < 3; ++p) {
    if (panes[static_cast<std::size_t>(p)].contains(x, y)) {
      drag_ = {p, x, y, centre_, width_};
      return true;
    }
  }
  return false;
}

void SliceViews::dragWindowTo(float x, float y, double range, bool fine) {
  if (drag_.pane < 0) {
    return;
  }
  // As the window/level drag of Slicer and of PACS viewers: across the pane moves the width
  // (right: wider, less contrast) and the level (up: higher, darker).
  range = std::max(range, 1e-9);
  const ViewRect& r = panes[static_cast<std::size_t>(drag_.pane)];
  const double rate = windowDragRate(drag_.width, range, std::max(r.w, r.h), fine);
  width_ = std::max(drag_.width + (x - drag_.x) * rate, range * 1e-6);
  centre_ = drag_.centre - (y - drag_.y) * rate;
}

std::string SliceViews::paneKey(const Document& doc, int p, int index,
                                std::uint64_t labelsVersion) const {
  const bool labels = doc.labels && doc.labelMode == LabelMode::Mask;
  char key[256];
  std::snprintf(key, sizeof key, "%p %d %d %llu %d %.17g %.17g %p %.9g %.9g %.9g",
                static_cast<const void*>(doc.volume.get()), p, index,
                static_cast<unsigned long long>(doc.tf.version()), grey ? 1 : 0, centre_, width_,
                labels ? static_cast<const void*>(doc.labels.get()) : nullptr,
                doc.settings.background.r, doc.settings.background.g, doc.settings.background.b);
  // The labels by their version: no copy of the table a frame.
  if (!labels) {
    return key;
  }
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, " labels %llu %.9g %d",
                static_cast<unsigned long long>(labelsVersion), labelFill, labelOutline ? 1 : 0);
  return std::string(key) + overlay;
}

}  // namespace tfs::app
