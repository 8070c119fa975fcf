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

#if PAGED
// The sample at tc from the finest resident level at or above the one its level-0 brick wants:
// within a level, the same eight voxels and weights as that level alone in one texture (each
// brick holds the apron of the next). The coarsest level is always resident. The levels are
// tried unrolled: a loop would count against the driver's loop limit. Shifts and masks only
// (bricks are a power of two, slots are stored as coordinates): integer division costs a
// software renderer one scalar operation per lane.
float pagedAt(vec3 tc) {
  ivec3 g0 = uLevelGrid[0].xyz;
  vec3 x0 = clamp(tc * uLevelScale[0].xyz - 0.5, vec3(0.0), vec3(uLevelDims[0].xyz - 1));
  ivec3 b0 = min(ivec3(x0) >> uPaged.y, g0 - 1);
  int want = int(pageWords[b0.x + g0.x * (b0.y + g0.y * b0.z)]);
  // First the level (a page-table read per level tried), then one filtered sample: a software
  // renderer runs every branch some lane takes, so the sample stays out of the branches.
  uint e = 0u;
  vec3 x = vec3(0.0);
  ivec3 b = ivec3(0);
  ivec3 dims = ivec3(1);
#define PAGE_FIND(L)                                                                    \
  if (e == 0u && L >= want && L < uPaged.w) {                                           \
    ivec3 d = uLevelDims[L].xyz;                                                        \
    ivec3 grid = uLevelGrid[L].xyz;                                                     \
    vec3 xl = clamp(tc * uLevelScale[L].xyz - 0.5, vec3(0.0), vec3(d - 1));             \
    ivec3 bl = min(ivec3(xl) >> uPaged.y, grid - 1);                                    \
    e = pageWords[uLevelDims[L].w + bl.x + grid.x * (bl.y + grid.y * bl.z)];            \
    x = xl;                                                                             \
    b = bl;                                                                             \
    dims = d;                                                                           \
  }
  PAGE_FIND(0)
  PAGE_FIND(1)
  PAGE_FIND(2)
  PAGE_FIND(3)
  PAGE_FIND(4)
  PAGE_FIND(5)
  PAGE_FIND(6)
  PAGE_FIND(7)
  if (e == 0u) {
    return 0.0;  // unreachable: the coarsest level is always resident
  }
  e -= 1u;
  ivec3 slot = ivec3(e & 1023u, (e >> 10u) & 1023u, e >> 20u);
  return cellTrilinear(uVolume, slot * (uPaged.x + 1) - (b << uPaged.y), x, dims);
}
#endif
