// The background brick readers and their host cache of decoded chunks.
#include "renderer/formats/volume/brick_stream.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <limits>

#include "renderer/core/error.h"

namespace tfs {

namespace {

template <typename T>
void rangeOf(const std::vector<std::uint8_t>& v, double& lo, double& hi) {
  const std::size_t n = v.size() / sizeof(T);
  T a = std::numeric_limits<T>::max();
  T b = std::numeric_limits<T>::lowest();
  for (std::size_t i = 0; i < n; ++i) {
    T x;
    std::memcpy(&x, v.data() + i * sizeof(T), sizeof(T));
    if constexpr (std::is_floating_point_v<T>) {
      if (!(x == x) || x - x != 0) {
        continue;  // NaN and infinities are transparent; they bound nothing
      }
    }
    a = std::min(a, x);
    b = std::max(b, x);
  }
  lo = a <= b ? static_cast<double>(a) : 0.0;
  hi = a <= b ? static_cast<double>(b) : 0.0;
}

void voxelRange(VoxelType t, const std::vector<std::uint8_t>& v, double& lo, double& hi) {
  switch (t) {
    case VoxelType::UInt8:
      rangeOf<std::uint8_t>(v, lo, hi);
      break;
    case VoxelType::Int16:
      rangeOf<std::int16_t>(v, lo, hi);
      break;
    case VoxelType::UInt16:
      rangeOf<std::uint16_t>(v, lo, hi);
      break;
    case VoxelType::Float32:
      rangeOf<float>(v, lo, hi);
      break;
  }
}

}  // namespace

BrickStream::BrickStream(zarr::Store store, PagedLayout layout, std::size_t hostBudget, int channel,
                         int threads)
    : store_(std::move(store)), layout_(std::move(layout)), cache_(hostBudget), channel_(channel) {
  for (int i = 0; i < std::max(threads, 2); ++i) {
    threads_.emplace_back([this] { work(); });
  }
}

BrickStream::~BrickStream() {
  {
    const std::scoped_lock lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : threads_) {
    t.join();
  }
}

void BrickStream::request(const std::vector<BrickKey>& keys) {
  {
    const std::scoped_lock lock(mutex_);
    queue_.clear();
    for (const BrickKey& k : keys) {
      if (flying_.count(k) == 0) {
        queue_.push_back(k);
      }
    }
  }
  wake_.notify_all();
}

std::vector<LoadedBrick> BrickStream::takeReady() {
  const std::scoped_lock lock(mutex_);
  std::vector<LoadedBrick> out;
  out.swap(ready_);
  return out;
}

bool BrickStream::waitForReady(int ms) {
  std::unique_lock lock(mutex_);
  if (!ready_.empty()) {
    return true;
  }
  if (queue_.empty() && inFlight_ == 0) {
    return false;
  }
  readyCv_.wait_for(lock, std::chrono::milliseconds(ms), [this] { return !ready_.empty(); });
  return !ready_.empty() || !queue_.empty() || inFlight_ > 0;
}

bool BrickStream::busy() const {
  const std::scoped_lock lock(mutex_);
  return !queue_.empty() || inFlight_ > 0;
}

BrickStreamStats BrickStream::stats() const {
  const std::scoped_lock lock(mutex_);
  return stats_;
}

std::vector<std::string> BrickStream::badChunks() const {
  const std::scoped_lock lock(mutex_);
  return bad_;
}

std::shared_ptr<const std::vector<std::uint8_t>> BrickStream::chunk(
    int level, const std::vector<long long>& index) {
  ChunkKey key{level, index};
  {
    const std::scoped_lock lock(mutex_);
    if (auto held = cache_.find(key)) {
      ++stats_.chunkHits;
      return held;
    }
  }
  // Decoded outside the lock: two threads may decode one chunk at once; the second's copy is
  // dropped below.
  const zarr::Array& a = store_.levels[static_cast<std::size_t>(level)].array;
  std::shared_ptr<const std::vector<std::uint8_t>> data;
  std::uint64_t bytes = 0;
  std::string bad;
  try {
    std::error_code ec;
    const auto size = std::filesystem::file_size(a.chunkPath(index), ec);
    bytes = ec ? 0 : size;
    data = std::make_shared<const std::vector<std::uint8_t>>(zarr::readChunk(a, index));
  } catch (const InputError& e) {
    bad = e.what();
    // The fill value in its place (a missing file reads as that), so the view still renders.
    data = std::make_shared<const std::vector<std::uint8_t>>(zarr::fillChunk(a));
  }
  const std::scoped_lock lock(mutex_);
  if (!bad.empty()) {
    bad_.push_back(bad + "; read as the fill value");
  }
  stats_.bytesRead += bytes;
  ++stats_.chunksDecoded;
  const std::size_t size = data->size();
  data = cache_.insert(key, std::move(data), size);
  stats_.hostBytes = cache_.bytes();
  stats_.hostPeak = cache_.peak();
  return data;
}

LoadedBrick BrickStream::load(const BrickKey& key) {
  const zarr::Level& level = store_.levels[static_cast<std::size_t>(key.level)];
  const zarr::Array& a = level.array;
  const std::size_t rank = a.shape.size();
  const VoxelType type = a.voxelType();
  const std::size_t item = voxelSize(type);
  LoadedBrick out;
  out.key = key;
  out.size = layout_.brickVoxels(key);
  const std::array<int, 3> origin = layout_.brickOrigin(key);
  out.voxels.resize(static_cast<std::size_t>(out.size[0]) * static_cast<std::size_t>(out.size[1]) *
                    static_cast<std::size_t>(out.size[2]) * item);
  // The chunk's strides (elements), C order over every axis.
  std::vector<std::size_t> stride(rank, 1);
  for (std::size_t ax = rank - 1; ax-- > 0;) {
    stride[ax] = stride[ax + 1] * static_cast<std::size_t>(a.chunks[ax + 1]);
  }
  std::vector<long long> index(rank, 0);
  std::size_t base = 0;  // the element offset of this channel (and step 0) within its chunk
  if (store_.channelAxis >= 0) {
    const auto c = static_cast<std::size_t>(store_.channelAxis);
    index[c] = channel_ / a.chunks[c];
    base += static_cast<std::size_t>(channel_ % a.chunks[c]) * stride[c];
  }
  std::array<long long, 3> c0{};
  std::array<long long, 3> c1{};
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t ax = rank - 1 - k;  // x, y, z are the last three axes
    c0[k] = origin[k] / a.chunks[ax];
    c1[k] = (origin[k] + out.size[k] - 1) / a.chunks[ax];
  }
  for (long long cz = c0[2]; cz <= c1[2]; ++cz) {
    for (long long cy = c0[1]; cy <= c1[1]; ++cy) {
      for (long long cx = c0[0]; cx <= c1[0]; ++cx) {
        index[rank - 3] = cz;
        index[rank - 2] = cy;
        index[rank - 1] = cx;
        const auto data = chunk(key.level, index);
        const long long chunkO[3] = {cx * a.chunks[rank - 1], cy * a.chunks[rank - 2],
                                     cz * a.chunks[rank - 3]};
        // The overlap of the chunk and the brick, in the level's voxels.
        long long lo[3];
        long long hi[3];
        for (int k = 0; k < 3; ++k) {
          const auto ax = rank - 1 - static_cast<std::size_t>(k);
          lo[k] = std::max<long long>(origin[static_cast<std::size_t>(k)], chunkO[k]);
          hi[k] = std::min<long long>(
              origin[static_cast<std::size_t>(k)] + out.size[static_cast<std::size_t>(k)],
              chunkO[k] + a.chunks[ax]);
        }
        for (long long z = lo[2]; z < hi[2]; ++z) {
          for (long long y = lo[1]; y < hi[1]; ++y) {
            const std::size_t src = base +
                                    static_cast<std::size_t>(z - chunkO[2]) * stride[rank - 3] +
                                    static_cast<std::size_t>(y - chunkO[1]) * stride[rank - 2] +
                                    static_cast<std::size_t>(lo[0] - chunkO[0]);
            const std::size_t dst =
                (static_cast<std::size_t>(z - origin[2]) * static_cast<std::size_t>(out.size[1]) +
                 static_cast<std::size_t>(y - origin[1])) *
                    static_cast<std::size_t>(out.size[0]) +
                static_cast<std::size_t>(lo[0] - origin[0]);
            std::memcpy(out.voxels.data() + dst * item, data->data() + src * item,
                        static_cast<std::size_t>(hi[0] - lo[0]) * item);
          }
        }
      }
    }
  }
  voxelRange(type, out.voxels, out.lo, out.hi);
  return out;
}

void BrickStream::work() {
  for (;;) {
    BrickKey key;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || !queue_.empty(); });
      if (stop_) {
        return;
      }
      key = queue_.front();
      queue_.pop_front();
      ++inFlight_;
      flying_.insert(key);
    }
    LoadedBrick b;
    try {
      b = load(key);
    } catch (const std::exception& e) {
      // Nothing the store holds should get here (a chunk that does not decode is its fill
      // value); a brick of zeros keeps the view converging, and the reason is kept.
      b.key = key;
      b.size = layout_.brickVoxels(key);
      b.voxels.assign(
          static_cast<std::size_t>(b.size[0]) * static_cast<std::size_t>(b.size[1]) *
              static_cast<std::size_t>(b.size[2]) *
              voxelSize(store_.levels[static_cast<std::size_t>(key.level)].array.voxelType()),
          0);
      const std::scoped_lock lock(mutex_);
      bad_.push_back(store_.root.string() + ": a brick of level " + std::to_string(key.level) +
                     " could not be read (" + e.what() + "); shown as zeros");
    }
    {
      const std::scoped_lock lock(mutex_);
      flying_.erase(key);
      ready_.push_back(std::move(b));
      --inFlight_;
      ++stats_.bricksBuilt;
    }
    readyCv_.notify_all();
  }
}

}  // namespace tfs
