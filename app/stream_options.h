// The flags of a streamed OME-Zarr render (docs/contract.md §12) and the frames render and bench
// draw of it (cmd_stream.cpp).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>

#include "app/render_options.h"
#include "renderer/formats/volume/zarr.h"
#include "renderer/gpu/paged_volume.h"
#include "renderer/gpu/ray_caster.h"

namespace tfs::app {

struct StreamOptions {
  std::string stream = "auto";  ///< off: read the store whole (the finest level that fits)
  std::string lod = "auto";
  double lodPixels = 1.0;
  double gpuMiB = 0.0;   ///< 0: the default
  double hostMiB = 0.0;  ///< 0: a quarter of the RAM
  bool noWait = false;
  /// render: also write every frame until convergence, to this pattern with %d (frame number).
  std::string progressImages;
};

/// Adds --stream, --lod, --lod-pixels, --gpu-memory, --host-memory and --no-wait.
void addStreamOptions(CLI::App& cmd, StreamOptions& s);
/// Whether VOLUME is a store that is streamed (one channel, no labels, no scene, no --channel,
/// not --stream off); the rest read it whole (loadOmeZarr).
bool streams(const RenderOptions& o, const StreamOptions& s);
PagedOptions pagedOptions(const StreamOptions& s);

/// A store opened for frames on the current GL context: its paged volume and a caster on it.
class StreamedFrames {
 public:
  StreamedFrames(const RenderOptions& o, const StreamOptions& s);
  ~StreamedFrames();
  StreamedFrames(const StreamedFrames&) = delete;
  StreamedFrames& operator=(const StreamedFrames&) = delete;
  const Volume& header() const;
  /// One frame: the view's plan and uploads, then the render (never waits).
  PagedProgress frame(const TransferFunction& tf, const RenderSettings& settings,
                      const Camera& camera, const Viewport& viewport, RenderStats* stats);
  /// Frames until the view has converged (one with --no-wait); sets the times below. `onFrame`
  /// (may be empty) is called after each frame with its number from 0.
  PagedProgress converge(const TransferFunction& tf, const RenderSettings& settings,
                         const Camera& camera, const Viewport& viewport, RenderStats* stats,
                         const std::function<void(int)>& onFrame = {});
  /// The last converge's levels, bytes and times on stdout.
  void report(const PagedProgress& p) const;
  BrickStreamStats stats() const;
  RayCaster& caster() { return caster_; }

  double openMs = 0.0;
  double firstFrameMs = 0.0;
  double convergedMs = -1.0;  ///< -1: not converged
  int frames = 0;

 private:
  zarr::Store store_;
  std::unique_ptr<PagedVolume> paged_;
  RayCaster caster_;
  bool noWait_ = false;
};

int runStreamedRender(const RenderOptions& o, const StreamOptions& s, const std::string& out);

}  // namespace tfs::app
