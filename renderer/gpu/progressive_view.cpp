// Progressive preview/refinement for the interactive view; see progressive_view.h.
#include "renderer/gpu/progressive_view.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

namespace tfs {

namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The step grows to 1.5 times at most: at 1/4 of the resolution, the shaded head CT's preview at
// step 3 left holes in the skull (3.1 % of its opaque pixels against 0.35 % at step 1.5, for 4 ms
// more on llvmpipe; docs/performance.md), and a coarser resolution costs less of the picture.
constexpr std::array<PreviewLevel, 11> kLadder{{{1, 1.0},
                                                {2, 1.0},
                                                {3, 1.0},
                                                {4, 1.0},
                                                {4, 1.5},
                                                {5, 1.5},
                                                {6, 1.5},
                                                {8, 1.5},
                                                {10, 1.5},
                                                {12, 1.5},
                                                {16, 1.5}}};

// The coarsest level at a quarter of the resolution.
constexpr int kQuarterLevel = 4;
// Passes over the whole budget in a row that take the preview coarser than a quarter.
constexpr int kSlowPassesPastQuarter = 2;

// Relative cost of a preview level: rays times samples per ray.
double levelCost(const PreviewLevel& l) { return 1.0 / (l.divisor * l.divisor * l.stepFactor); }

// The preview pass keeps within this share of the frame budget (the UI and the presentation need
// the rest); a finer level is taken when its predicted cost stays under the lower share.
constexpr double kPreviewShareUp = 0.6;
constexpr double kPreviewShareDown = 0.45;
// A full-quality row costs at most this many times the preview's average row (rows through the
// middle of the volume against the average; exact filtering against the preview's).
constexpr double kRowPessimism = 3.0;
// Each band is sized to this share of the budget, so that a band whose rows cost twice the
// prediction still fits.
constexpr double kBandShare = 0.5;
// Rows predicted from the last refinement's profile: this margin on top, and the ratio of the
// preview's cost now to the preview's cost then (only upward: the preview's cost is mostly fixed
// overhead, so a cheaper preview says little).
constexpr double kProfileMargin = 1.3;
constexpr double kMaxProfileScale = 4.0;
// The profile is dilated (each row takes the dearest row within height / this) so that what moves
// across rows as the camera turns is still covered.
constexpr int kProfileRadiusDivisor = 8;

std::vector<double> dilated(const std::vector<double>& v, int radius) {
  const int n = static_cast<int>(v.size());
  std::vector<double> out(v.size(), 0.0);
  for (int i = 0; i < n; ++i) {
    const int lo = std::max(0, i - radius);
    const int hi = std::min(n - 1, i + radius);
    out[static_cast<std::size_t>(i)] = *std::max_element(v.begin() + lo, v.begin() + hi + 1);
  }
  return out;
}
// Band edges lie on multiples of this many rows (a band is at least this tall, and the last band
// takes what is left). Software rasterisers shade pixels in blocks (llvmpipe: 4x4, 8 lanes at a
// time); a band edge through a block shades it twice, once for each band with the other's lanes
// masked. With unaligned bands the head CT's refinement took 30% more work than one pass.
constexpr int kBandAlign = 8;
}  // namespace

PreviewLevel previewLevel(int level, bool stepMayGrow) {
  PreviewLevel l = kLadder[static_cast<std::size_t>(std::clamp(level, 0, previewLevelCount() - 1))];
  if (!stepMayGrow) {
    l.stepFactor = 1.0;
  }
  return l;
}

int previewLevelCount() { return static_cast<int>(kLadder.size()); }

void ProgressiveView::ensureTargets(int width, int height, int divisor) {
  if (!full_ || full_->width() != width || full_->height() != height) {
    full_ = std::make_unique<gl::OffscreenTarget>(width, height);
  }
  const int pw = std::max(1, width / divisor);
  const int ph = std::max(1, height / divisor);
  if (!preview_ || preview_->width() != pw || preview_->height() != ph) {
    preview_ = std::make_unique<gl::OffscreenTarget>(pw, ph);
  }
}

void ProgressiveView::update(RayCaster& caster, const TransferFunction& tf,
                             const RenderSettings& settings, const Camera& camera, int width,
                             int height, bool interacting, double budgetMs, int fixedLevel) {
  if (width <= 0 || height <= 0) {
    return;
  }
  if (width != status_.width || height != status_.height) {
    stage_ = Stage::Preview;
  }
  status_.width = width;
  status_.height = height;
  if (interacting) {
    stage_ = Stage::Preview;
  }
  if (stage_ == Stage::Preview) {
    renderPreview(caster, tf, settings, camera, budgetMs, fixedLevel);
    if (!interacting) {
      stage_ = Stage::Refining;
    }
  } else if (stage_ == Stage::Refining) {
    refine(caster, tf, settings, camera, budgetMs);
  }
}

void ProgressiveView::renderPreview(RayCaster& caster, const TransferFunction& tf,
                                    const RenderSettings& settings, const Camera& camera,
                                    double budgetMs, int fixedLevel) {
  // With opacity correction a larger step leaves the image the same up to sampling; without it,
  // the step is part of the look and stays. Texture-unit filtering is 2x faster on llvmpipe.
  const bool stepMayGrow = settings.opacityCorrection;
  if (fixedLevel >= 0) {
    status_.previewLevel = std::min(fixedLevel, previewLevelCount() - 1);
  }
  const PreviewLevel level = previewLevel(status_.previewLevel, stepMayGrow);
  status_.previewDivisor = level.divisor;
  ensureTargets(status_.width, status_.height, level.divisor);
  RenderSettings preview = settings;
  if (stepMayGrow) {
    preview.step = std::max(settings.step, 1.0) * level.stepFactor;
  }
  preview.exactFiltering = false;
  status_.previewStep = preview.step;
  const auto t0 = std::chrono::steady_clock::now();
  // A coarser light volume, read more simply (volume shadows): orbiting with a camera light
  // rebuilds it each frame.
  struct FullLightAfter {
    RayCaster& caster;
    ~FullLightAfter() { caster.setPreviewLight(false); }
  } fullAfter{caster};
  caster.setPreviewLight(true);
  caster.render(tf, preview, camera,
                {preview_->framebuffer(), 0, 0, preview_->width(), preview_->height()});
  glFinish();
  status_.lastPassMs = msSince(t0);
  status_.bands = 0;
  status_.worstBandMs = 0.0;
  // What a full-quality row may cost: the preview's rays scaled to the full image's rays and
  // samples, spread over its rows, times the pessimism for rows denser than the average.
  const double scale = static_cast<double>(status_.width) * status_.height /
                       (static_cast<double>(preview_->width()) * preview_->height()) *
                       (preview.step / settings.step);
  estimateRowMs_ = status_.lastPassMs * scale / status_.height * kRowPessimism;
  previewMs_ = status_.lastPassMs;
  previewRenderedLevel_ = status_.previewLevel;
  profileNext_.assign(static_cast<std::size_t>(status_.height), 0.0);
  status_.rowsDone = 0;
  status_.fullMs = 0.0;
  status_.complete = false;
  if (fixedLevel >= 0) {
    return;  // set by the caller
  }
  // Adapt the level to the budget: one rung coarser when over, finer when the finer rung's
  // predicted cost fits (skipping rungs that are the same without step growth).
  int next = status_.previewLevel;
  const double target = previewBudgetMs_ > 0.0 ? previewBudgetMs_ : kPreviewShareUp * budgetMs;
  // Coarser than a quarter of the resolution only when passes take more than the whole budget,
  // twice running: one slow pass is more often the machine than the view (another process, a
  // shader built).
  overWholeBudget_ = status_.lastPassMs > budgetMs ? overWholeBudget_ + 1 : 0;
  const bool over = next < kQuarterLevel ? status_.lastPassMs > target
                                         : overWholeBudget_ >= kSlowPassesPastQuarter;
  if (over) {
    while (next + 1 < previewLevelCount()) {
      ++next;
      if (levelCost(previewLevel(next, stepMayGrow)) < levelCost(level)) {
        break;
      }
    }
  } else {
    for (int finer = next - 1; finer >= 0; --finer) {
      const double ratio = levelCost(previewLevel(finer, stepMayGrow)) / levelCost(level);
      if (ratio <= 1.0) {
        next = finer;  // the same cost (a step rung without step growth): go through it
        continue;
      }
      // Finer when its predicted cost stays under three quarters of the target (a quarter of the
      // resolution again as soon as it fits the whole budget).
      const double fits =
          finer < kQuarterLevel ? kPreviewShareDown / kPreviewShareUp * target : 0.8 * budgetMs;
      if (status_.lastPassMs * ratio < fits) {
        next = finer;
      }
      break;
    }
  }
  status_.previewLevel = next;
}

double ProgressiveView::predictRowMs(int row) const {
  if (profile_.size() != static_cast<std::size_t>(status_.height)) {
    return estimateRowMs_;
  }
  // The previews' costs compare only at the same level.
  const double scale = profileLevel_ == previewRenderedLevel_ && profilePreviewMs_ > 0.0
                           ? std::clamp(previewMs_ / profilePreviewMs_, 1.0, kMaxProfileScale)
                           : 1.0;
  return std::min(estimateRowMs_, profile_[static_cast<std::size_t>(row)] * scale * kProfileMargin);
}

int ProgressiveView::bandRows(double budgetMs) const {
  const int left = status_.height - status_.rowsDone;
  double ms = 0.0;
  int rows = 0;
  while (rows < left) {
    const double next = predictRowMs(status_.rowsDone + rows);
    if (rows >= kBandAlign && ms + next > kBandShare * budgetMs) {
      break;
    }
    ms += next;
    ++rows;
  }
  if (rows >= left) {
    return left;
  }
  const int end = (status_.rowsDone + rows) / kBandAlign * kBandAlign;
  return std::max(end - status_.rowsDone, std::min(kBandAlign, left));
}

void ProgressiveView::refine(RayCaster& caster, const TransferFunction& tf,
                             const RenderSettings& settings, const Camera& camera,
                             double budgetMs) {
  ensureTargets(status_.width, status_.height, status_.previewDivisor);
  status_.lastPassMs = 0.0;
  status_.bands = 0;
  status_.worstBandMs = 0.0;
  const int height = status_.height;
  int rows = bandRows(budgetMs);
  while (true) {
    const int row0 = status_.rowsDone;
    Viewport vp{full_->framebuffer(),          0, 0, status_.width, height, true,
                {0, row0, status_.width, rows}};
    const auto t0 = std::chrono::steady_clock::now();
    caster.render(tf, settings, camera, vp);
    glFinish();
    const double ms = msSince(t0);
    status_.lastPassMs += ms;
    status_.worstBandMs = std::max(status_.worstBandMs, ms);
    ++status_.bands;
    status_.fullMs += ms;
    status_.rowsDone += rows;
    for (int r = row0; r < row0 + rows; ++r) {
      profileNext_[static_cast<std::size_t>(r)] = ms / rows;
    }
    if (status_.rowsDone >= height) {
      status_.complete = true;
      stage_ = Stage::Done;
      profile_ = dilated(profileNext_, std::max(1, height / kProfileRadiusDivisor));
      profilePreviewMs_ = previewMs_;
      profileLevel_ = previewRenderedLevel_;
      return;
    }
    // Another band only when its predicted cost still fits this frame's budget.
    rows = bandRows(budgetMs);
    double nextMs = 0.0;
    for (int r = status_.rowsDone; r < status_.rowsDone + rows; ++r) {
      nextMs += predictRowMs(r);
    }
    if (status_.lastPassMs + nextMs > budgetMs) {
      return;
    }
  }
}

void ProgressiveView::present(GLuint dst, int x, int y, int w, int h, double srcX0,
                              double srcX1) const {
  if (!preview_ || !full_) {
    return;
  }
  const int dx0 = x;
  const int dx1 = x + w;
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, dst);
  if (!status_.complete) {
    const int pw = preview_->width();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, preview_->framebuffer());
    glBlitFramebuffer(static_cast<int>(std::lround(srcX0 * pw)), 0,
                      static_cast<int>(std::lround(srcX1 * pw)), preview_->height(), dx0, y, dx1,
                      y + h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  }
  if (status_.rowsDone > 0) {
    const int fw = full_->width();
    const int fh = full_->height();
    const int rows = std::min(status_.rowsDone, fh);
    // Destination rows scale with h / fh (1:1 when the view is the full size).
    const int dyTop = y + static_cast<int>(std::lround(static_cast<double>(rows) * h / fh));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, full_->framebuffer());
    glBlitFramebuffer(static_cast<int>(std::lround(srcX0 * fw)), 0,
                      static_cast<int>(std::lround(srcX1 * fw)), rows, dx0, y, dx1, dyTop,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
}

std::vector<float> ProgressiveView::readFull() const {
  if (!full_ || !status_.complete) {
    return {};
  }
  return full_->readPixels();
}

std::optional<std::array<float, 4>> ProgressiveView::readFullPixel(int i, int j) const {
  if (!full_ || !status_.complete || i < 0 || j < 0 || i >= full_->width() ||
      j >= full_->height()) {
    return std::nullopt;
  }
  return full_->readPixel(i, j);
}

std::vector<float> ProgressiveView::readPreview(int& w, int& h) const {
  if (!preview_) {
    w = h = 0;
    return {};
  }
  w = preview_->width();
  h = preview_->height();
  return preview_->readPixels();
}

}  // namespace tfs
