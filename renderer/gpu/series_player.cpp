#include "renderer/gpu/series_player.h"

#include <chrono>
#include <utility>

#include "renderer/gpu/gl.h"

namespace tfs {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

SeriesPlayer::SeriesPlayer(std::shared_ptr<const TimeSeries> series, std::size_t hostBudget,
                           UploadContext context, int histogramBins)
    : cache_(std::move(series), hostBudget), context_(std::move(context)), bins_(histogramBins) {
  if (context_) {
    thread_ = std::thread([this] { work(); });
  }
}

SeriesPlayer::~SeriesPlayer() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) {
    thread_.join();
  }
  if (spareFence_ != nullptr) {
    glDeleteSync(spareFence_);  // on the poller's context, which made it
  }
  if (ready_ && ready_->uploaded != nullptr) {
    glDeleteSync(ready_->uploaded);  // sync objects are shared between the contexts
  }
}

SeriesPlayerStats SeriesPlayer::stats() const {
  const std::lock_guard lock(mutex_);
  return stats_;
}

PreparedStep SeriesPlayer::prepare(int t, std::shared_ptr<const Volume> volume) {
  PreparedStep p;
  p.step = t;
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<VolumeTexture> spare;
  GLsync fence = nullptr;
  {
    const std::lock_guard lock(mutex_);
    spare = std::exchange(spare_, std::nullopt);
    fence = std::exchange(spareFence_, nullptr);
  }
  bool refilled = false;
  const auto make = [&] {
    if (fence != nullptr) {
      // The poller's last frame with it is done before its voxels change.
      glClientWaitSync(fence, 0, GLuint64{2000000000});
      glDeleteSync(fence);
    }
    refilled = spare && refillVolumeTexture(*spare, *volume);
    if (refilled) {
      p.texture = std::move(*spare);
    } else {
      spare.reset();  // deleted here, where a context is current
      p.texture = makeVolumeTexture(*volume);
    }
    // The poller's context waits for this fence before it samples the texture (poll): no wait
    // here (a glFinish would wait for the other context's frame too, on llvmpipe).
    p.uploaded = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    glFlush();
  };
  if (context_) {
    context_(make);
  } else {
    make();
  }
  const double upload = secondsSince(t0);
  const auto t1 = std::chrono::steady_clock::now();
  p.blocks = gradients_ ? computeBlockRanges(*volume) : computeValueBlockRanges(*volume);
  if (bins_ > 0) {
    const auto r = cache_.series().range();
    p.histogram = computeHistogram(*volume, bins_, r[0], r[1]);
  }
  p.volume = std::move(volume);
  const std::lock_guard lock(mutex_);
  ++stats_.uploads;
  stats_.refills += refilled ? 1 : 0;
  stats_.uploadSeconds += upload;
  stats_.blockSeconds += secondsSince(t1);
  return p;
}

void SeriesPlayer::recycle(VolumeTexture texture, GLsync fence) {
  const std::lock_guard lock(mutex_);
  if (spareFence_ != nullptr) {
    glDeleteSync(spareFence_);
  }
  spare_ = std::move(texture);
  spareFence_ = fence;
}

std::optional<PreparedStep> SeriesPlayer::poll(int t, int direction, bool loop) {
  std::shared_ptr<const Volume> held = cache_.get(t, direction, loop);
  if (!context_) {
    if (!held || t == shown_) {
      return std::nullopt;
    }
    shown_ = t;
    PreparedStep p = prepare(t, std::move(held));
    glDeleteSync(p.uploaded);  // made on this context: its commands are in order
    p.uploaded = nullptr;
    return p;
  }
  const std::lock_guard lock(mutex_);
  if (target_ != t) {
    target_ = t;
    wake_.notify_all();
  }
  // A step prepared for an earlier target is shown too: while playing, the target moves on
  // before its step is ready, and the nearest ready one beats the last.
  if (ready_ && ready_->step != shown_) {
    std::optional<PreparedStep> out = std::move(ready_);
    ready_.reset();
    if (out->uploaded != nullptr) {
      glWaitSync(out->uploaded, 0, GL_TIMEOUT_IGNORED);  // on this context's queue, not the CPU
      glDeleteSync(out->uploaded);
      out->uploaded = nullptr;
    }
    shown_ = out->step;
    return out;
  }
  return std::nullopt;
}

void SeriesPlayer::work() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    const int t = target_;
    if (t < 0 || t == shown_ || (ready_ && ready_->step == t)) {
      wake_.wait(lock);
      continue;
    }
    lock.unlock();
    // The cache's thread reads it; wait a little for it, then look at the target again.
    std::shared_ptr<const Volume> volume = cache_.wait(t, 20);
    std::optional<PreparedStep> p;
    if (volume) {
      try {
        p = prepare(t, std::move(volume));
      } catch (const std::exception&) {
        p.reset();  // the GL refused it: the step shown stays; the poller sees no new step
      }
    }
    lock.lock();
    if (p) {
      ready_ = std::move(p);
    } else {
      wake_.wait_for(lock, std::chrono::milliseconds(20));  // not read yet, or unreadable
    }
  }
}

}  // namespace tfs
