// The compare view: two progressive views of the same volume and camera, the right one with one
// switch of the optical model flipped, and their difference (statistics and a heat map). It owns
// both views so that their previews always have the same size and the difference is taken over
// matched pixels.
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "renderer/gpu/gl.h"
#include "renderer/gpu/progressive_view.h"
#include "renderer/gpu/ray_caster.h"
#include "renderer/image/image_diff.h"
#include "renderer/render/compare_choice.h"

namespace tfs {

class CompareView {
 public:
  /// Starts both views again from a preview (the TF, settings, camera or size changed).
  void invalidate();

  /// Does this frame's share of work on the left view and, when enabled, the right one (each gets
  /// half the budget); the right view's preview follows the left's resolution. Recomputes the
  /// difference when an image changed, and the heat map when only its scale did.
  void update(RayCaster& caster, const TransferFunction& tf, const RenderSettings& settings,
              const Camera& camera, const CompareChoice& choice, int width, int height,
              bool interacting, double budgetMs);

  /// The time the preview pass may take (both halves together when comparing); see
  /// ProgressiveView::setPreviewBudget.
  void setPreviewBudget(double ms) { previewBudgetMs_ = ms; }

  /// Draws into (x, y, w, h) of framebuffer `dst`: the left view alone, the two halves split at
  /// `split` (fraction of the width), or the heat map.
  void present(GLuint dst, int x, int y, int w, int h, double split) const;

  const ProgressiveView& left() const { return left_; }
  const ProgressiveView& right() const { return right_; }
  /// Both views that are on have finished their full-quality images.
  bool complete() const;

  /// The difference of the two images shown (max over RGB per pixel); valid once computed.
  const DiffStats& stats() const { return stats_; }
  bool statsValid() const { return statsValid_; }
  /// The stats are of the previews (the full images are not finished yet).
  bool statsFromPreview() const { return statsFromPreview_; }
  /// Size of the images the stats and the heat map were computed from.
  int diffWidth() const { return diffW_; }
  int diffHeight() const { return diffH_; }
  /// The heat map as last uploaded (RGBA float, bottom row first); empty when off.
  const std::vector<float>& heat() const { return heat_; }

 private:
  void updateDifference(const CompareChoice& choice);

  ProgressiveView left_;
  ProgressiveView right_;
  std::optional<gl::OffscreenTarget> heatTarget_;
  std::vector<float> heat_;
  DiffStats stats_;
  bool statsValid_ = false;
  bool statsFromPreview_ = false;
  int diffW_ = 0;
  int diffH_ = 0;
  CompareChoice last_;
  double previewBudgetMs_ = 0.0;  ///< 0: each view's default
};

}  // namespace tfs
