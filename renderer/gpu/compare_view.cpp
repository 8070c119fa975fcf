// The compare view; see compare_view.h.
#include "renderer/gpu/compare_view.h"

#include <algorithm>
#include <cmath>

namespace tfs {

void CompareView::invalidate() {
  left_.invalidate();
  right_.invalidate();
  statsValid_ = false;
}

bool CompareView::complete() const {
  return left_.status().complete && (!last_.enabled || right_.status().complete);
}

void CompareView::update(RayCaster& caster, const TransferFunction& tf,
                         const RenderSettings& settings, const Camera& camera,
                         const CompareChoice& choice, int width, int height, bool interacting,
                         double budgetMs) {
  const bool choiceChanged = choice.enabled != last_.enabled || choice.what != last_.what ||
                             choice.heatmap != last_.heatmap;
  if (choiceChanged) {
    invalidate();
  }
  const bool wasComplete = complete();
  const bool leftWasPreview = !left_.status().complete && left_.status().rowsDone == 0;
  const double budget = choice.enabled ? budgetMs / 2.0 : budgetMs;
  // The level the left preview renders with this frame (it adapts only after its pass).
  const int level = left_.status().previewLevel;
  left_.setPreviewBudget(choice.enabled ? previewBudgetMs_ / 2.0 : previewBudgetMs_);
  right_.setPreviewBudget(previewBudgetMs_ / 2.0);
  left_.update(caster, tf, settings, camera, width, height, interacting, budget);
  if (choice.enabled) {
    // The right preview takes the left's resolution, so the halves (and their difference) match.
    right_.update(caster, tf, compareSettings(settings, choice.what), camera, width, height,
                  interacting, budget, level);
  }
  const bool nowComplete = choice.enabled && left_.status().complete && right_.status().complete;
  const bool previewing = !left_.status().complete && left_.status().rowsDone == 0;
  const bool imagesChanged =
      (nowComplete && !wasComplete) || (previewing && (leftWasPreview || !statsValid_));
  const bool scaleChanged = choice.heatScale != last_.heatScale;
  last_ = choice;
  if (choice.enabled && (imagesChanged || !statsValid_ || (scaleChanged && choice.heatmap))) {
    updateDifference(choice);
  }
}

void CompareView::updateDifference(const CompareChoice& choice) {
  std::vector<float> a;
  std::vector<float> b;
  int w = 0;
  int h = 0;
  const bool full = left_.status().complete && right_.status().complete;
  if (full) {
    a = left_.readFull();
    b = right_.readFull();
    w = left_.status().width;
    h = left_.status().height;
  } else {
    int bw = 0;
    int bh = 0;
    a = left_.readPreview(w, h);
    b = right_.readPreview(bw, bh);
    if (bw != w || bh != h) {
      return;  // the right view has no preview of this size yet: keep the old difference
    }
  }
  stats_ = diffImages(a, b, choice.heatScale, choice.heatmap ? &heat_ : nullptr);
  statsValid_ = true;
  statsFromPreview_ = !full;
  diffW_ = w;
  diffH_ = h;
  if (choice.heatmap) {
    if (!heatTarget_ || heatTarget_->width() != w || heatTarget_->height() != h) {
      heatTarget_.emplace(w, h);
    }
    heatTarget_->upload(heat_);
  } else {
    heat_.clear();
  }
}

void CompareView::present(GLuint dst, int x, int y, int w, int h, double split) const {
  if (!last_.enabled) {
    left_.present(dst, x, y, w, h);
    return;
  }
  if (last_.heatmap && heatTarget_ && statsValid_) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, heatTarget_->framebuffer());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, dst);
    glBlitFramebuffer(0, 0, heatTarget_->width(), heatTarget_->height(), x, y, x + w, y + h,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return;
  }
  split = std::clamp(split, 0.01, 0.99);
  const int sx = static_cast<int>(std::lround(split * w));
  left_.present(dst, x, y, sx, h, 0.0, split);
  right_.present(dst, x + sx, y, w - sx, h, split, 1.0);
}

}  // namespace tfs
