// The compare view; see compare_view.h.
#include "renderer/render/compare_view.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace tfs {

namespace {
constexpr std::array<CompareWhatInfo, 7> kChoices{{
    {CompareWhat::Compositing, "compositing", "front-to-back | back-to-front"},
    {CompareWhat::Association, "association", "associated | non-associated"},
    {CompareWhat::OpacityCorrection, "opacity-correction", "opacity correction on | off"},
    {CompareWhat::EarlyTermination, "early-termination", "early termination on | off"},
    {CompareWhat::Filtering, "filtering", "exact | texture-unit filtering"},
    {CompareWhat::Step, "step", "step | 4x step"},
    {CompareWhat::Classification, "classification", "post | pre-integrated classification"},
}};

const CompareWhatInfo& infoOf(CompareWhat what) {
  for (const auto& c : kChoices) {
    if (c.what == what) {
      return c;
    }
  }
  return kChoices[0];
}
}  // namespace

std::span<const CompareWhatInfo> compareChoices() { return kChoices; }
const char* compareName(CompareWhat what) { return infoOf(what).name; }
const char* compareLabel(CompareWhat what) { return infoOf(what).label; }

std::optional<CompareWhat> parseCompareName(std::string_view name) {
  for (const auto& c : kChoices) {
    if (name == c.name) {
      return c.what;
    }
  }
  return std::nullopt;
}

RenderSettings compareSettings(const RenderSettings& a, CompareWhat what) {
  RenderSettings b = a;
  switch (what) {
    case CompareWhat::Compositing:
      b.compositing = a.compositing == Compositing::FrontToBack ? Compositing::BackToFront
                                                                : Compositing::FrontToBack;
      break;
    case CompareWhat::Association:
      b.associated = !a.associated;
      break;
    case CompareWhat::OpacityCorrection:
      b.opacityCorrection = !a.opacityCorrection;
      break;
    case CompareWhat::EarlyTermination:
      b.earlyTermination = !a.earlyTermination;
      break;
    case CompareWhat::Filtering:
      b.exactFiltering = !a.exactFiltering;
      break;
    case CompareWhat::Step:
      b.step = a.step * 4.0;
      break;
    case CompareWhat::Classification:
      b.classification = a.classification == Classification::Post ? Classification::PreIntegrated
                                                                  : Classification::Post;
      break;
  }
  return b;
}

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
