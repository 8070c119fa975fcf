// A multiresolution volume on the GPU (docs/contract.md §12): a brick atlas within the GPU
// budget, a page table that says which brick of which level sits in which slot, and each frame's
// plan (paged_layout.h) turned into requests to the background readers (brick_stream.h) and
// uploads of what they finished. The coarsest level stays resident, so every sample has a
// brick to read and a frame never waits; the view refines as bricks arrive. The ray caster
// reads it through its PAGED variant (attach, RayCaster::setPaged).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "renderer/formats/volume/brick_stream.h"
#include "renderer/formats/volume/zarr.h"
#include "renderer/gpu/gl.h"
#include "renderer/gpu/volume_texture.h"
#include "renderer/render/camera.h"
#include "renderer/render/paged_layout.h"
#include "renderer/volume/volume.h"

namespace tfs {

class RayCaster;

struct PagedOptions {
  int brick = PagedLayout::kDefaultBrick;
  std::uint64_t gpuBudget = std::uint64_t{512} << 20;   ///< bytes of brick atlas
  std::uint64_t hostBudget = std::uint64_t{512} << 20;  ///< bytes of decoded chunks
  double lodPixels = 1.0;
  bool lodFull = false;  ///< level 0 everywhere
  int threads = 2;
  /// The most bricks uploaded by one update (a frame's share of the upload).
  int uploadsPerUpdate = 512;
};

/// Where a view stands.
struct PagedProgress {
  bool converged = false;  ///< every brick the view needs is resident
  std::size_t needed = 0;
  std::size_t resident = 0;  ///< of those needed
  std::vector<int> levels;   ///< bricks needed at each level
  bool coarsened = false;    ///< the GPU budget made the farthest bricks coarser
  std::size_t uploaded = 0;  ///< bricks this update uploaded
};

class PagedVolume {
 public:
  /// Opens the bricks of `store` (channel 0, time step 0) on the current GL context: allocates
  /// the atlas within the GPU budget and reads the coarsest level on this thread. Throws
  /// InputError when the coarsest level alone does not fit the budget.
  PagedVolume(const zarr::Store& store, const PagedOptions& options);
  ~PagedVolume();
  PagedVolume(const PagedVolume&) = delete;
  PagedVolume& operator=(const PagedVolume&) = delete;

  /// Level 0's grid, placement, type and value range, without voxels: what the caster takes.
  const Volume& header() const { return header_; }
  /// Hands `caster` this volume (once): the header, the atlas (this object keeps writing into
  /// it) and the page table; paged volumes are not skipped, so one block spans the range.
  void attach(RayCaster& caster);

  /// Plans the view of `camera` at width x height, asks for what it lacks, uploads what has
  /// arrived and writes the page table. Never waits.
  PagedProgress update(const Camera& camera, int width, int height);
  /// Waits until a brick arrives or `ms` pass; false when none is on its way.
  bool waitForBricks(int ms) { return stream_->waitForReady(ms); }
  BrickStreamStats stats() const { return stream_->stats(); }
  std::vector<std::string> badChunks() const { return stream_->badChunks(); }
  std::size_t slots() const { return slotCount_; }
  const PagedLayout& layout() const { return layout_; }

 private:
  struct Slot {
    BrickKey key;
    std::uint64_t lastUse = 0;
    bool used = false;
    bool pinned = false;
  };
  /// The atlas's slots: as many as the GPU budget holds (at most the store's bricks).
  void planAtlas();
  /// Reads the coarsest level on this thread into pinned slots; its stored value range.
  void pinCoarsest(double& lo, double& hi);
  void place(const LoadedBrick& b, int slot);
  int freeSlot(std::uint64_t frame);
  void writeLevels();

  PagedLayout layout_;
  PagedOptions options_;
  Volume header_;
  std::unique_ptr<BrickStream> stream_;
  VolumeTexture atlas_;
  GLuint atlasId_ = 0;
  std::array<int, 3> slotsPerAxis_{1, 1, 1};
  std::size_t slotCount_ = 0;
  bool holdsAll_ = false;  ///< the budget holds every brick of every level
  std::vector<Slot> slotInfo_;
  std::vector<std::uint32_t> table_;  ///< the page table as the GPU holds it
  std::vector<int> slotOf_;           ///< per page entry (bricks only): its slot, -1: none
  std::vector<LoadedBrick> held_;     ///< arrived, beyond an update's share of uploads
  gl::Buffer pages_;
  gl::Buffer levelsUbo_;
  std::uint64_t frame_ = 0;
  VoxelType type_ = VoxelType::UInt8;
};

}  // namespace tfs
