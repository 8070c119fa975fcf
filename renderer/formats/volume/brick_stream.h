// Bricks of an OME-Zarr store read in the background (docs/contract.md §12): background threads
// take the bricks a frame asks for, nearest first, assemble each from the chunks it overlaps
// (decoded once into a host cache of chunks with a byte budget, least recently used out), and
// hand them over finished, so that a frame never waits for a read. GL-free.
#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "renderer/core/byte_lru.h"
#include "renderer/formats/volume/zarr.h"
#include "renderer/render/paged_layout.h"

namespace tfs {

/// A brick's voxels (x fastest, the level's voxel type), as the atlas takes them.
struct LoadedBrick {
  BrickKey key;
  std::array<int, 3> size{0, 0, 0};
  std::vector<std::uint8_t> voxels;
  double lo = 0.0;  ///< its stored values' range
  double hi = 0.0;
};

struct BrickStreamStats {
  std::uint64_t bytesRead = 0;  ///< compressed bytes read from the store
  std::uint64_t chunksDecoded = 0;
  std::uint64_t chunkHits = 0;  ///< chunk reads the host cache answered
  std::uint64_t hostBytes = 0;  ///< decoded chunks held now
  std::uint64_t hostPeak = 0;
  std::uint64_t bricksBuilt = 0;
};

class BrickStream {
 public:
  /// Streams channel `channel` at time step 0 of `store`'s levels as `layout` cuts them, with a
  /// host cache of `hostBudget` bytes of decoded chunks, on `threads` (at least 2) threads.
  BrickStream(zarr::Store store, PagedLayout layout, std::size_t hostBudget, int channel = 0,
              int threads = 2);
  ~BrickStream();
  BrickStream(const BrickStream&) = delete;
  BrickStream& operator=(const BrickStream&) = delete;

  /// The bricks wanted now, most urgent first: they replace the ones still waiting (a brick
  /// being read finishes).
  void request(const std::vector<BrickKey>& keys);
  /// The bricks finished since the last call.
  std::vector<LoadedBrick> takeReady();
  /// Waits until a brick is ready or `ms` pass; false when nothing is waiting or being read.
  bool waitForReady(int ms);
  /// Reads one brick on this thread (the coarsest level, which every frame can fall back on).
  LoadedBrick load(const BrickKey& key);
  /// Whether bricks are waiting or being read.
  bool busy() const;
  BrickStreamStats stats() const;
  /// Chunks that did not decode (their voxels read as the fill value), one line each.
  std::vector<std::string> badChunks() const;

 private:
  using ChunkKey = std::pair<int, std::vector<long long>>;
  std::shared_ptr<const std::vector<std::uint8_t>> chunk(int level,
                                                         const std::vector<long long>& index);
  void work();

  zarr::Store store_;
  PagedLayout layout_;
  ByteLru<ChunkKey, std::vector<std::uint8_t>> cache_;  ///< the host cache of decoded chunks
  int channel_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable readyCv_;
  std::deque<BrickKey> queue_;
  std::set<BrickKey> flying_;  ///< being read now
  std::vector<LoadedBrick> ready_;
  int inFlight_ = 0;
  bool stop_ = false;
  BrickStreamStats stats_;
  std::vector<std::string> bad_;
  std::vector<std::thread> threads_;
};

}  // namespace tfs
