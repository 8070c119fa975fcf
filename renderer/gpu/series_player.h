// Playing a series on a caster (docs/contract.md §13): a StepCache reads steps ahead on its own
// thread; an uploader thread, with a GL context that shares the caster's, makes the next step's
// texture and empty-space ranges while the caster renders the current one (two textures: double
// buffered), and poll() hands the prepared step over once it is whole. A frame never waits for
// a read or an upload: until the step asked for is ready, the one shown stays.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "renderer/formats/volume/step_cache.h"
#include "renderer/gpu/gl.h"
#include "renderer/gpu/volume_texture.h"
#include "renderer/render/empty_space.h"
#include "renderer/volume/volume.h"

namespace tfs {

/// A step ready to show: its voxels (shared with the cache), texture, block ranges and, when
/// asked for, its histogram.
struct PreparedStep {
  int step = -1;
  std::shared_ptr<const Volume> volume;
  VolumeTexture texture;
  BlockRanges blocks;
  std::optional<Histogram> histogram;
  /// The upload's fence, which poll() has the caller's context wait for (null once it has).
  GLsync uploaded = nullptr;
};

struct SeriesPlayerStats {
  std::uint64_t uploads = 0;
  std::uint64_t refills = 0;   ///< uploads into a recycled texture (no allocation)
  double uploadSeconds = 0.0;  ///< textures made (on the uploader), summed
  double blockSeconds = 0.0;   ///< block ranges and histograms, summed
};

class SeriesPlayer {
 public:
  /// Runs `job` with the upload context current on the calling thread (and releases it after).
  using UploadContext = std::function<void(const std::function<void()>& job)>;
  /// Plays `series` with `hostBudget` bytes of host cache. `context` null: steps upload on the
  /// thread that polls (what a GL without shared contexts leaves). `histograms`: each step's
  /// histogram of `bins` bins over the series' range is made with it.
  SeriesPlayer(std::shared_ptr<const TimeSeries> series, std::size_t hostBudget,
               UploadContext context, int histogramBins = 0);
  ~SeriesPlayer();
  SeriesPlayer(const SeriesPlayer&) = delete;
  SeriesPlayer& operator=(const SeriesPlayer&) = delete;

  /// Asks for step t, playing in `direction` (+1 or -1) with `loop`; returns the step to show
  /// now when one other than the one shown is ready (the caller adopts it), else none. That is t
  /// or, while playing, a step asked for before t that became ready first.
  std::optional<PreparedStep> poll(int t, int direction = 1, bool loop = true);
  /// The texture of the step no longer shown (what RayCaster::adoptVolume hands back), to be filled
  /// with a later step instead of a new one made; `fence`, made on the poller's context after its
  /// last use there (and flushed), is waited for before it is written.
  void recycle(VolumeTexture texture, GLsync fence);
  /// The step on show (the last poll() handed over), -1 before the first.
  int shown() const { return shown_; }
  StepCache& cache() { return cache_; }
  /// Whether steps get their gradient ranges too (a 2D TF's empty-space skipping needs them; a
  /// 1D TF's only the value ranges, a fraction of the time). Off at first.
  void setGradientRanges(bool on) { gradients_ = on; }
  SeriesPlayerStats stats() const;

 private:
  PreparedStep prepare(int t, std::shared_ptr<const Volume> volume);
  void work();

  StepCache cache_;
  UploadContext context_;
  int bins_ = 0;
  std::atomic<bool> gradients_{false};
  int shown_ = -1;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  int target_ = -1;
  std::optional<PreparedStep> ready_;
  std::optional<VolumeTexture> spare_;  ///< a texture to fill again, and its fence
  GLsync spareFence_ = nullptr;
  bool stop_ = false;
  SeriesPlayerStats stats_;
  std::thread thread_;
};

}  // namespace tfs
