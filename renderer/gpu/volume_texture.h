// A volume's GL texture (or its bricks' atlases): the texel format for each voxel type, and the
// upload, whole or in bricks, that can give the voxels' pages back as it goes.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "renderer/gpu/gl.h"
#include "renderer/render/bricks.h"
#include "renderer/volume/volume.h"

namespace tfs {

/// A volume's 3D texture at its native precision (R8, R16, R16_SNORM, R32F), and the factor from
/// texel value to stored value. A bricked volume (bricks.h) lies in `texture` (atlas 0) and
/// `atlases` (atlas 1 on).
struct VolumeTexture {
  gl::Texture texture;
  std::vector<gl::Texture> atlases;
  BrickLayout layout;
  double scale = 1.0;
  std::uint64_t bytes = 0;  ///< texel bytes allocated on the GPU (aprons and atlas slack included)
  std::array<int, 3> dims{0, 0, 0};  ///< the volume's it was made for
  VoxelType type = VoxelType::UInt8;
};

/// Whether this GL's texture unit filters a 16-bit or float texture as exactly as the shader's own
/// trilinear (llvmpipe does: it filters in float); then "exact filtering" uses the texture unit on
/// a 16-bit copy of 8-bit volumes (twice the memory of R8, half the frame time). Elsewhere (GPUs
/// filter with 8-bit weights) the shader interpolates. TFS_TEXTURE_FILTERING=unit|shader forces
/// either. Needs a current context.
bool textureUnitFiltersExactly();

/// Creates and fills `volume`'s texture on the calling thread's current GL context, and finishes
/// before returning, so that a context sharing objects with it (the caster's) can use the texture
/// at once. An app calls it on its loading thread with a shared context: llvmpipe takes ~0.5 s
/// just to allocate 512^3 voxels. A volume that one texture cannot hold (a dimension over the GL's
/// 3D texture size, or more than it can allocate at once), or any volume when maxBrick > 0, is
/// uploaded in bricks of at most maxBrick cells per edge (planBricks). Throws InputError if the GL
/// refuses the allocation or the bricks need more atlases than the shader samples.
VolumeTexture makeVolumeTexture(const Volume& volume, int maxBrick = 0);
/// Every channel of `volume` (2 to 4, one type, one grid) interleaved in one RGBA texture at the
/// precision makeVolumeTexture gives each alone (the same texel values, the same `scale`), the
/// unused components 0: one fetch samples them all. Empty (no texture) when the channels differ
/// in type or grid, or the GL cannot hold it as one texture.
VolumeTexture makePackedTexture(const Volume& volume);
/// makeVolumeTexture, and with `releaseUploaded` the voxels' memory pages are given back to the
/// system as they are uploaded (they read as zeros after): for a caller that drops its CPU copy.
VolumeTexture uploadVolume(const Volume& volume, int maxBrick, bool releaseUploaded);
/// Writes `volume`'s voxels into `texture`, made by makeVolumeTexture for a volume of the same
/// dims and type and held in one texture, without allocating (on llvmpipe the allocation is most
/// of an upload): what playing a series does with the texture of a step no longer shown. False,
/// and nothing written, when it cannot.
bool refillVolumeTexture(VolumeTexture& texture, const Volume& volume);
/// An empty texture of `size` voxels in the format bricks of `type` are kept in (filtered in the
/// shader, as bricks are), for a brick atlas that is filled piece by piece.
VolumeTexture makeAtlasTexture(VoxelType type, const std::array<int, 3>& size);
/// Writes `size` voxels of `type` (x fastest) into `texture` at voxel `at`.
void uploadVoxels(GLuint texture, VoxelType type, const std::array<int, 3>& at,
                  const std::array<int, 3>& size, const void* voxels);

}  // namespace tfs
