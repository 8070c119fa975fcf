// Empty-space skipping's data, without GL: the value range of each 8^3-voxel block (with one
// voxel of apron, the trilinear support) and the range of the gradient magnitudes its samples can
// have, and, for a baked table, which blocks can hold a visible sample. The ranges are a pass over
// every voxel, so a GUI computes them on its loading thread.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "renderer/tf/transfer_function.h"
#include "renderer/volume/volume.h"

namespace tfs {

struct BlockRanges {
  static constexpr int kBlock = 8;  ///< voxels per block edge
  std::array<int, 3> blocks{0, 0, 0};
  std::vector<float> min;  ///< per block, x fastest: the smallest data value a sample can see
  std::vector<float> max;
  /// Per block, bounds on the gradient magnitude g (data units per mm, docs/contract.md §6) of
  /// every sample in it. A sample's gradient (central differences of the trilinear field) is the
  /// trilinear blend of the voxels' central differences D over its cell (with 0 for the part
  /// of a difference beyond the box), so per component it lies within the components' range
  /// over the block's voxels: gradMin is the distance from 0 to that box of vectors, gradMax the
  /// largest |D| (the norm is convex).
  std::vector<float> gradMin;
  std::vector<float> gradMax;
  /// The largest |D| over the volume: no sample's g exceeds it. The 2D table's gradient axis.
  double gradientMax = 0.0;
  /// Who these ranges are, for caches (LeapCache): computeBlockRanges gives each result an id of
  /// its own, copies keep it. 0 (ranges filled in by hand): never cached. Whoever changes the
  /// ranges after computing them sets it to 0.
  std::uint64_t id = 0;
  bool empty() const { return min.empty(); }
};

/// The ranges of `volume`'s blocks: a sample anywhere in block b interpolates voxels
/// 8b - 1 ... 8b + 8, so each range (of values and of gradients) covers those.
BlockRanges computeBlockRanges(const Volume& volume);

/// The value ranges of computeBlockRanges alone (no gradient ranges: gradMin and gradMax empty,
/// gradientMax 0), on all cores: a fraction of its time, for the steps of a series played back
/// under a 1D TF.
BlockRanges computeValueBlockRanges(const Volume& volume);

/// 1 for each block where some table entry its value range can interpolate between (widened by
/// one entry for float rounding) has opacity > 0, else 0: skipped blocks composite as the identity.
std::vector<std::uint8_t> blockOccupancy(const BlockRanges& ranges, const BakedTable& table);

/// blockOccupancy for a table over (value, gradient): 1 where some entry the block's value and
/// gradient ranges can interpolate between (widened by one entry each way) has opacity > 0.
std::vector<std::uint8_t> blockOccupancy(const BlockRanges& ranges, const BakedTable2D& table);

/// The most blocks a leap may cover from its block to each side, plus one.
constexpr int kMaxLeap = 8;

/// Per block, how far a ray may leap from it: 0 for an occupied block; for an empty one d >= 1,
/// the chessboard distance to the nearest occupied block capped at kMaxLeap, so that every block
/// of the cube b - (d - 1) ... b + (d - 1) is empty (outside the grid counts as empty). The
/// ray then leaves that cube at once instead of block by block.
std::vector<std::uint8_t> blockLeaps(const std::vector<std::uint8_t>& occupancy,
                                     const std::array<int, 3>& blocks);

/// blockLeaps(blockOccupancy(ranges, table), ranges.blocks), kept while what it depends on stays
/// the same: the ranges (BlockRanges::id), the table's size and domain, and which of its entries
/// have opacity > 0. A colour edit, or an opacity edit that leaves the same entries visible, then
/// costs a comparison of the table's entries instead of a pass over every block (bench
/// BM_LeapCacheColourEdit512 times it; docs/performance.md).
class LeapCache {
 public:
  /// Shared, never changed once made: a holder keeps its leaps when the cache makes new ones.
  using Leaps = std::shared_ptr<const std::vector<std::uint8_t>>;
  /// The leaps for `ranges` and `table`; `*rebuilt` (when given) says whether they were computed
  /// anew, so that a caller holding a copy (a GL buffer) knows to refresh it.
  Leaps leaps(const BlockRanges& ranges, const BakedTable& table, bool* rebuilt = nullptr);
  /// The same for a table over (value, gradient).
  Leaps leaps(const BlockRanges& ranges, const BakedTable2D& table, bool* rebuilt = nullptr);
  /// The leaps last made (null before any).
  Leaps current() const { return valid_ ? leaps_ : nullptr; }
  /// Forget the leaps: the next call computes them.
  void clear() { valid_ = false; }

 private:
  /// Whether the leaps for (ranges, the table's visible entries, `shape`) are the ones held;
  /// if not, `make` computes them. `rebuilt` as above.
  Leaps cached(const BlockRanges& ranges, std::vector<std::uint8_t> visible,
               const std::array<double, 5>& shape, bool* rebuilt,
               const std::function<std::vector<std::uint8_t>()>& make);

  bool valid_ = false;
  std::uint64_t rangesId_ = 0;
  std::array<double, 5> shape_{};      ///< the table's entries per axis and domains
  std::vector<std::uint8_t> visible_;  ///< per table entry: opacity > 0
  Leaps leaps_;
};

}  // namespace tfs
