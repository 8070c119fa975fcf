// Progressive rendering for interactive use on slow GL (llvmpipe): while inputs change, a preview
// at reduced resolution (and a larger step when opacity correction keeps the image the same); when
// they stop, the full-quality image in bands of rows, a time budget per frame, so the UI never
// waits for a whole frame.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "renderer/gl/gl.h"
#include "renderer/render/ray_caster.h"

namespace tfs {

struct ProgressiveStatus {
  int width = 0;  ///< full-quality image size
  int height = 0;
  int previewDivisor = 1;    ///< the preview is width/divisor x height/divisor
  double previewStep = 0.0;  ///< step of the preview
  int rowsDone = 0;          ///< rows of the full image finished
  bool complete = false;     ///< the full-quality image is finished
  double lastPassMs = 0.0;   ///< wall time of the last pass (preview or band), glFinish included
  double fullMs = 0.0;       ///< render time of the full image so far: the sum of its bands
};

class ProgressiveView {
 public:
  /// Starts again from a preview: call when the TF, settings, camera or size changed.
  void invalidate() { stage_ = Stage::Preview; }

  /// Does this frame's share of work: the preview after invalidate(), else a band of the full
  /// image of about `budgetMs`. `interacting` keeps it at the preview (input still changing).
  /// The preview's divisor adapts to the budget, unless `fixedDivisor` > 0 sets it (a compare
  /// view's right half follows its left half).
  void update(RayCaster& caster, const TransferFunction& tf, const RenderSettings& settings,
              const Camera& camera, int width, int height, bool interacting, double budgetMs,
              int fixedDivisor = 0);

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

  Stage stage_ = Stage::Preview;
  ProgressiveStatus status_;
  std::unique_ptr<gl::OffscreenTarget> full_;
  std::unique_ptr<gl::OffscreenTarget> preview_;
  int bandRows_ = 16;
};

}  // namespace tfs
