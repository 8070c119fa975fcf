// Bricked volumes: a volume larger than one 3D texture is cut into bricks of at most N
// cells per edge, each stored with a one-voxel apron on its high side (the voxels of the next
// brick's first layer), so that every trilinear cell lies whole inside one brick and the shader
// reconstructs across brick borders exactly. The bricks sit side by side in slots of one or more
// atlas textures; the shader finds a sample's brick, slot and atlas by arithmetic (raycast.frag,
// BRICKED), so rays march, skip, shade and terminate exactly as through one texture.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>

namespace tfs {

struct BrickLayout {
  /// The most atlas textures the shader samples (one branch each); beyond them the volume is
  /// refused.
  static constexpr int kMaxAtlases = 8;
  /// Cells per brick edge when bricking is needed and no --max-brick is given.
  static constexpr int kDefaultBrick = 256;

  bool bricked = false;               ///< false: one texture holds the volume as it is
  int brick = 0;                      ///< N: cells per brick edge
  std::array<int, 3> grid{1, 1, 1};   ///< bricks per axis
  std::array<int, 3> slot{0, 0, 0};   ///< voxels per slot edge: min(N, dims - 1) + 1
  std::array<int, 3> slots{1, 1, 1};  ///< slots per axis in a full atlas
  int atlases = 1;

  int brickCount() const { return grid[0] * grid[1] * grid[2]; }
  int slotsPerAtlas() const { return slots[0] * slots[1] * slots[2]; }
  /// Voxels of atlas `a` (the last may hold fewer layers of slots).
  std::array<int, 3> atlasSize(int a) const;
  /// Where brick `b` (per-axis index) lies: its atlas and the atlas voxel of its first voxel.
  void place(const std::array<int, 3>& b, int& atlas, std::array<int, 3>& origin) const;
  /// Voxels stored along each axis by brick `b` of a volume of `dims` (apron included).
  std::array<int, 3> brickVoxels(const std::array<int, 3>& b, const std::array<int, 3>& dims) const;
  /// Voxels stored in all atlases (what the GPU holds).
  std::uint64_t storedVoxels() const;
};

/// Whether the GL can hold a texture of these voxels (a proxy-texture test); atlases are shrunk
/// until it says yes.
using TextureFits = std::function<bool(const std::array<int, 3>& size)>;

/// Plans how a volume of `dims` is stored. Unbricked when maxBrick is 0 and the volume fits one
/// texture (no dimension over maxTexture and fits(dims)); else bricks of maxBrick cells per edge
/// (kDefaultBrick when 0, and never more than maxTexture - 1). Throws InputError naming `source`
/// when even kMaxAtlases atlases cannot hold it.
BrickLayout planBricks(const std::array<int, 3>& dims, int maxTexture, int maxBrick,
                       const TextureFits& fits, const std::string& source);

}  // namespace tfs
