// Progressive rendering for interactive use on slow GL (llvmpipe): while inputs change, a preview
// at reduced resolution (and a larger step when opacity correction keeps the image the same); when
// they stop, the full-quality image in bands of rows, a time budget per frame, so the UI never
// waits for a whole frame.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "renderer/gpu/gl.h"
#include "renderer/gpu/ray_caster.h"

namespace tfs {

struct ProgressiveStatus {
  int width = 0;  ///< full-quality image size
  int height = 0;
  int previewLevel = 3;      ///< index into the preview's (divisor, step) ladder, 0 the finest
  int previewDivisor = 1;    ///< the preview is width/divisor x height/divisor
  double previewStep = 0.0;  ///< step of the preview
  int rowsDone = 0;          ///< rows of the full image finished
  bool complete = false;     ///< the full-quality image is finished
  double lastPassMs = 0.0;   ///< this frame's work (the preview, or its bands), glFinish included
  int bands = 0;             ///< bands of the full image rendered this frame
  double worstBandMs = 0.0;  ///< the longest of those bands
  double fullMs = 0.0;       ///< render time of the full image so far: the sum of its bands
};

/// One rung of the preview's ladder: its resolution divisor, and the factor on its step (applied
/// only with opacity correction, which keeps the image the same up to sampling as the step grows).
struct PreviewLevel {
  int divisor = 1;
  double stepFactor = 1.0;
};

/// The ladder, finest first: the resolution falls to 1/4 first, then the step grows (to 3 voxels),
/// and only then the resolution falls further, and only when a preview pass takes longer than the
/// whole frame budget. Without opacity correction the step rungs are skipped (the step is part of
/// the look).
PreviewLevel previewLevel(int level, bool stepMayGrow);
/// The coarsest level.
int previewLevelCount();

class ProgressiveView {
 public:
  /// Starts again from a preview: call when the TF, settings, camera or size changed.
  void invalidate() { stage_ = Stage::Preview; }

  /// Does this frame's share of work: the preview after invalidate(), else bands of the full
  /// image within `budgetMs` together. `interacting` keeps it at the preview (input still
  /// changing). The preview's level adapts to the budget, unless `fixedLevel` >= 0 sets it (a
  /// compare view's right half follows its left half). Each band is sized to half the budget from
  /// the row profile of the last finished refinement (capped by a pessimistic estimate from the
  /// preview), and further bands follow while the next one's predicted cost fits; at least one
  /// band of two rows is done per frame.
  void update(RayCaster& caster, const TransferFunction& tf, const RenderSettings& settings,
              const Camera& camera, int width, int height, bool interacting, double budgetMs,
              int fixedLevel = -1);

  /// The time the preview pass may take; 0 (the default) means 60% of the frame budget. An app
  /// that knows what the rest of its frame costs sets what is left of its frame-time target.
  void setPreviewBudget(double ms) { previewBudgetMs_ = ms; }

  /// Draws what there is into the rectangle (x, y, w, h) of framebuffer `dst`: the preview scaled
  /// up, the finished rows of the full image over it. `srcX0/srcX1` in [0, 1] pick a horizontal
  /// part of the image (for split views); the destination rectangle gets only that part.
  void present(GLuint dst, int x, int y, int w, int h, double srcX0 = 0.0,
               double srcX1 = 1.0) const;

  const ProgressiveStatus& status() const { return status_; }
  /// The finished full image (RGBA float, bottom row first); empty until complete.
  std::vector<float> readFull() const;
  /// Pixel (i, j) of the finished full image (j upward); none until complete or outside it.
  std::optional<std::array<float, 4>> readFullPixel(int i, int j) const;
  /// The preview image, its size in `w`, `h`.
  std::vector<float> readPreview(int& w, int& h) const;

 private:
  enum class Stage { Preview, Refining, Done };
  void ensureTargets(int width, int height, int divisor);
  void renderPreview(RayCaster& caster, const TransferFunction& tf, const RenderSettings& settings,
                     const Camera& camera, double budgetMs, int fixedLevel);
  void refine(RayCaster& caster, const TransferFunction& tf, const RenderSettings& settings,
              const Camera& camera, double budgetMs);
  int bandRows(double budgetMs) const;
  double predictRowMs(int row) const;

  Stage stage_ = Stage::Preview;
  ProgressiveStatus status_;
  std::unique_ptr<gl::OffscreenTarget> full_;
  std::unique_ptr<gl::OffscreenTarget> preview_;
  double previewBudgetMs_ = 0.0;
  double estimateRowMs_ = 0.0;    ///< pessimistic cost per full-quality row, from the preview
  double previewMs_ = 0.0;        ///< the last preview pass
  int previewRenderedLevel_ = 3;  ///< the level it was rendered at
  int overWholeBudget_ = 0;       ///< preview passes in a row over the whole budget
  // Cost of each row in the last finished refinement (band time spread over its rows), and the
  // preview time and level it followed: the next refinement of the same size predicts from it.
  std::vector<double> profile_;
  double profilePreviewMs_ = 0.0;
  int profileLevel_ = -1;
  std::vector<double> profileNext_;  ///< being measured
};

}  // namespace tfs
