// A multiresolution volume streamed in bricks (docs/contract.md §12): each level cut into bricks
// of B cells (B + 1 voxels with the apron of the next brick's first layer, as bricks.h stores
// them), one page-table entry per brick of every level, and the rule that picks, per brick of
// level 0, the level a view needs, and so the bricks a frame must have resident. GL-free: the
// GPU's page table and atlas (renderer/gpu/paged_volume.h) follow what this plans.
#pragma once

#include <array>
#include <cstdint>
#include <tuple>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/render/camera.h"

namespace tfs {

/// One brick of one level.
struct BrickKey {
  int level = 0;
  std::array<int, 3> brick{0, 0, 0};
  bool operator==(const BrickKey&) const = default;
  bool operator<(const BrickKey& o) const {
    return std::tie(level, brick) < std::tie(o.level, o.brick);
  }
};

struct PagedLevel {
  std::array<int, 3> dims{0, 0, 0};
  std::array<int, 3> grid{1, 1, 1};  ///< bricks per axis
  int offset = 0;                    ///< the level's first page-table entry
  /// Texture coordinate (of level 0's box) to this level's voxel coordinate + 0.5: level 0's dims
  /// over 2^level, since a level-k voxel averages 2^k level-0 voxels and its centre lies
  /// (2^k - 1) / 2 of them in.
  glm::dvec3 scale{1.0};
  int brickCount() const { return grid[0] * grid[1] * grid[2]; }
};

struct PagedLayout {
  /// The most levels a paged render reads (the shader tries each, unrolled).
  static constexpr int kMaxLevels = 8;
  static constexpr int kDefaultBrick = 32;
  int brick = kDefaultBrick;  ///< cells per brick edge
  std::vector<PagedLevel> levels;

  /// Plans the bricks of levels of these dims (finest first; at most kMaxLevels are used).
  static PagedLayout plan(const std::vector<std::array<int, 3>>& levelDims, int brick);
  /// The page table's entries: the level-0 bricks' wanted levels, then every level's bricks.
  int pageEntries() const;
  /// Page-table entry of a brick (after the wanted levels).
  int entry(const BrickKey& k) const;
  /// Voxels a brick stores along each axis (its apron included; fewer at the volume's far side).
  std::array<int, 3> brickVoxels(const BrickKey& k) const;
  /// Where brick k starts, in its level's voxels.
  std::array<int, 3> brickOrigin(const BrickKey& k) const;
  int coarsest() const { return static_cast<int>(levels.size()) - 1; }
};

/// What a view needs: per level-0 brick, the level its samples read, and the bricks that are
/// then read (every level-L brick a sample in that level-0 brick's region can reach).
struct ViewNeeds {
  std::vector<std::uint8_t> wanted;  ///< per level-0 brick, x fastest
  std::vector<BrickKey> bricks;      ///< nearest first, no repeats
  std::vector<int> bricksPerLevel;   ///< how many of `bricks` are at each level
  bool coarsened = false;            ///< the slots could not hold the view's levels
};

/// The needs of a view (`frame` in the box's frame, box [-extent/2, extent/2]): a level-0
/// brick outside the view is not needed; one in view wants the coarsest level whose voxel
/// projects to at most `lodPixels` pixels at the brick's nearest point (level 0 when even its
/// voxel is larger; everywhere with `full`). When more bricks are needed than `slots` hold, the
/// farthest bricks go one level coarser at a time until they fit (`coarsened`).
ViewNeeds viewNeeds(const PagedLayout& layout, const CameraFrame& frame, const glm::dvec3& extent,
                    double lodPixels, bool full, std::size_t slots);

}  // namespace tfs
