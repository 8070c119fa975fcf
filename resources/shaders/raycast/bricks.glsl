// raycast.frag, bricks: Sampling a volume that lies in bricks across several atlas textures (BRICKED).

#if BRICKED
// The sample at voxel coordinate x (cell i0) from the brick holding that cell: the same eight
// voxels and weights as from one texture, so the same value. origin + voxel index = atlas voxel.
float brickSample(sampler3D atlas, ivec3 origin, vec3 x) {
#if EXACT_FILTERING
  return cellTrilinear(atlas, origin, x, uDims);
#else
  return textureLod(atlas, (vec3(origin) + x + 0.5) / vec3(textureSize(atlas, 0)), 0.0).r;
#endif
}

float brickedAt(vec3 tc) {
  vec3 x = clamp(tc * vec3(uDims) - 0.5, vec3(0.0), vec3(uDims - 1));
  ivec3 b = min(ivec3(floor(x)) / uBrick, uGrid - 1);
  int i = b.x + uGrid.x * (b.y + uGrid.y * b.z);
  int perAtlas = uSlots.x * uSlots.y * uSlots.z;
  int atlas = i / perAtlas;
  int j = i - atlas * perAtlas;
  ivec3 slot = ivec3(j % uSlots.x, (j / uSlots.x) % uSlots.y, j / (uSlots.x * uSlots.y));
  ivec3 origin = slot * uSlotSize - b * uBrick;
  // One branch per atlas, written out: sampler arrays take only uniform indices, and a loop
  // would count against the driver's loop limit.
#define ATLAS_BRANCH(a)                            \
  if (atlas == a) {                                \
    return brickSample(uAtlas[a - 1], origin, x);  \
  }
#if ATLASES > 1
  ATLAS_BRANCH(1)
#endif
#if ATLASES > 2
  ATLAS_BRANCH(2)
#endif
#if ATLASES > 3
  ATLAS_BRANCH(3)
#endif
#if ATLASES > 4
  ATLAS_BRANCH(4)
#endif
#if ATLASES > 5
  ATLAS_BRANCH(5)
#endif
#if ATLASES > 6
  ATLAS_BRANCH(6)
#endif
#if ATLASES > 7
  ATLAS_BRANCH(7)
#endif
  return brickSample(uVolume, origin, x);
}
#endif
