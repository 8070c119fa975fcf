// Playing a series back (docs/contract.md §13): its steps decoded ahead, on a thread of their own,
// into a host cache with a byte budget (byte_lru.h, the brick stream's cache), so that a frame
// asks for the step it shows and never waits for one. GL-free; the player uploads what it gets.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "renderer/core/byte_lru.h"
#include "renderer/formats/volume/time_series.h"

namespace tfs {

struct StepCacheStats {
  std::uint64_t decoded = 0;    ///< steps read
  std::uint64_t hits = 0;       ///< get() of a resident step
  std::uint64_t misses = 0;     ///< get() of a step not yet read
  std::uint64_t hostBytes = 0;  ///< steps held now
  std::uint64_t hostPeak = 0;   ///< the most held at once
  double decodeSeconds = 0.0;   ///< the reads, summed
  int resident = 0;             ///< steps held now
};

class StepCache {
 public:
  /// Holds steps of `series` within `hostBudget` bytes (at least one step, whatever the budget).
  StepCache(std::shared_ptr<const TimeSeries> series, std::size_t hostBudget);
  ~StepCache();
  StepCache(const StepCache&) = delete;
  StepCache& operator=(const StepCache&) = delete;

  /// Step t when it is held (null when not yet); either way the thread then reads t and the
  /// steps after it in `direction` (+1 or -1, wrapping around with `loop`), as many as the
  /// budget holds, nearest first, dropping steps behind.
  std::shared_ptr<const Volume> get(int t, int direction = 1, bool loop = true);
  /// get(t), waiting up to `ms` milliseconds for the step; null when it is still not held.
  std::shared_ptr<const Volume> wait(int t, int ms, int direction = 1, bool loop = true);
  /// Steps the budget holds at once (at least 1).
  int capacity() const { return capacity_; }
  const TimeSeries& series() const { return *series_; }
  StepCacheStats stats() const;
  /// The steps that could not be read since the last call, one message each (each is tried once).
  std::vector<std::string> takeErrors();

 private:
  /// The steps wanted now, nearest first (under the lock).
  std::vector<int> window() const;
  void work();

  std::shared_ptr<const TimeSeries> series_;
  int capacity_ = 1;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable ready_;
  ByteLru<int, Volume> cache_;
  int wanted_ = 0;
  int direction_ = 1;
  bool loop_ = true;
  std::map<int, std::string> failed_;
  std::vector<std::string> newErrors_;
  StepCacheStats stats_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace tfs
