// Progressive preview/refinement for the interactive view; see progressive_view.h.
#include "renderer/render/progressive_view.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace tfs {

namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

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
                             int height, bool interacting, double budgetMs, int fixedDivisor) {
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
  if (fixedDivisor > 0) {
    status_.previewDivisor = fixedDivisor;
  }
  if (stage_ == Stage::Preview) {
    ensureTargets(width, height, status_.previewDivisor);
    RenderSettings preview = settings;
    // With opacity correction a larger step leaves the image the same up to sampling; without it,
    // the step is part of the look and stays. Texture-unit filtering is 2x faster on llvmpipe.
    if (settings.opacityCorrection) {
      preview.step = std::max(settings.step, 1.0);
    }
    preview.exactFiltering = false;
    status_.previewStep = preview.step;
    const auto t0 = std::chrono::steady_clock::now();
    caster.render(tf, preview, camera,
                  {preview_->framebuffer(), 0, 0, preview_->width(), preview_->height()});
    glFinish();
    status_.lastPassMs = msSince(t0);
    // Keep the preview pass within 60% of the frame budget: the UI and the presentation need the
    // rest. Halving the divisor quadruples the cost, so step down only when far under.
    if (fixedDivisor > 0) {
      // set by the caller
    } else if (status_.lastPassMs > 0.6 * budgetMs && status_.previewDivisor < 16) {
      ++status_.previewDivisor;
    } else if (status_.lastPassMs < 0.12 * budgetMs && status_.previewDivisor > 1) {
      --status_.previewDivisor;
    }
    status_.rowsDone = 0;
    status_.fullMs = 0.0;
    status_.complete = false;
    if (!interacting) {
      stage_ = Stage::Refining;
    }
    return;
  }
  if (stage_ == Stage::Refining) {
    ensureTargets(width, height, status_.previewDivisor);
    const int rows = std::min(bandRows_, height - status_.rowsDone);
    Viewport vp{
        full_->framebuffer(), 0, 0, width, height, true, {0, status_.rowsDone, width, rows}};
    const auto t0 = std::chrono::steady_clock::now();
    caster.render(tf, settings, camera, vp);
    glFinish();
    status_.lastPassMs = msSince(t0);
    status_.fullMs += status_.lastPassMs;
    status_.rowsDone += rows;
    // Size the next band to the budget.
    const double perRow = status_.lastPassMs / std::max(rows, 1);
    bandRows_ = std::clamp(static_cast<int>(budgetMs / std::max(perRow, 1e-3)), 2, height);
    if (status_.rowsDone >= height) {
      status_.complete = true;
      stage_ = Stage::Done;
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
