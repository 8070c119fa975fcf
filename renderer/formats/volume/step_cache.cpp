#include "renderer/formats/volume/step_cache.h"

#include <algorithm>
#include <chrono>
#include <exception>

namespace tfs {

StepCache::StepCache(std::shared_ptr<const TimeSeries> series, std::size_t hostBudget)
    : series_(std::move(series)), cache_(std::max(hostBudget, series_->stepBytes())) {
  const std::size_t step = std::max<std::size_t>(series_->stepBytes(), 1);
  capacity_ = static_cast<int>(
      std::clamp<std::size_t>(hostBudget / step, 1, static_cast<std::size_t>(series_->steps())));
  thread_ = std::thread([this] { work(); });
}

StepCache::~StepCache() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::vector<int> StepCache::window() const {
  std::vector<int> w;
  const int n = series_->steps();
  for (int k = 0; k < capacity_; ++k) {
    int t = wanted_ + k * direction_;
    if (loop_) {
      t = ((t % n) + n) % n;
    } else if (t < 0 || t >= n) {
      break;
    }
    if (std::find(w.begin(), w.end(), t) == w.end()) {
      w.push_back(t);
    }
  }
  return w;
}

std::shared_ptr<const Volume> StepCache::get(int t, int direction, bool loop) {
  const std::lock_guard lock(mutex_);
  t = std::clamp(t, 0, series_->steps() - 1);
  const bool moved = t != wanted_ || direction != direction_ || loop != loop_;
  wanted_ = t;
  direction_ = direction < 0 ? -1 : 1;
  loop_ = loop;
  auto held = cache_.find(t);
  ++(held ? stats_.hits : stats_.misses);
  if (moved || !held) {
    wake_.notify_all();
  }
  return held;
}

std::shared_ptr<const Volume> StepCache::wait(int t, int ms, int direction, bool loop) {
  if (auto held = get(t, direction, loop)) {
    return held;
  }
  std::unique_lock lock(mutex_);
  ready_.wait_for(lock, std::chrono::milliseconds(ms),
                  [&] { return cache_.contains(t) || failed_.count(t) != 0 || stop_; });
  return cache_.find(t);
}

StepCacheStats StepCache::stats() const {
  const std::lock_guard lock(mutex_);
  StepCacheStats s = stats_;
  s.hostBytes = cache_.bytes();
  s.hostPeak = cache_.peak();
  s.resident = static_cast<int>(cache_.size());
  return s;
}

std::vector<std::string> StepCache::takeErrors() {
  const std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  out.swap(newErrors_);
  return out;
}

void StepCache::work() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    int next = -1;
    for (int t : window()) {
      if (!cache_.contains(t) && failed_.count(t) == 0) {
        next = t;
        break;
      }
    }
    if (next < 0) {
      wake_.wait(lock);
      continue;
    }
    lock.unlock();
    std::shared_ptr<const Volume> step;
    std::string error;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      step = std::make_shared<const Volume>(series_->step(next));
    } catch (const std::exception& e) {
      error = e.what();
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    lock.lock();
    stats_.decodeSeconds += seconds;
    if (step) {
      ++stats_.decoded;
      const std::vector<int> keep = window();
      std::size_t bytes = 0;
      for (int c = 0; c < step->channelCount(); ++c) {
        bytes += step->channel(c).data.size();
      }
      cache_.insert(next, std::move(step), bytes, [&](const int& t) {
        return std::find(keep.begin(), keep.end(), t) != keep.end();
      });
    } else {
      failed_[next] = error;
      newErrors_.push_back(error);
    }
    ready_.notify_all();
  }
}

}  // namespace tfs
