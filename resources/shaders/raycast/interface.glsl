// raycast.frag, interface: The shader's inputs: textures, the counters and occupancy buffers, the uniforms.

layout(binding = 0) uniform sampler3D uVolume;
layout(binding = 1) uniform sampler1D uTable;
#if PREINTEGRATED
// Pre-integrated classification (renderer/tf/preintegration.h): (C, A) of a segment whose value
// runs linearly from x (front, toward the eye) to y (back), integrated through the TF on the CPU,
// with opacity correction and association applied. The segments are those of the post-classified
// march, [t0 + k dt, t0 + (k + 1) dt], the last one partial; the value at each segment boundary is
// fetched once and shared by the two segments that meet there (gBoundary). Jitter does not apply:
// the boundaries are where the segments end. Shading is evaluated at the segment's midpoint.
layout(binding = 11) uniform sampler2D uPreTable;
float gBoundary = 0.0;
bool gHaveBoundary = false;
#endif

#if GRADIENT_TF
// Classification by value and gradient magnitude (docs/contract.md §6): the table over (v, g) baked with
// opacity correction and association, v along x as uTable, g from 0 to the volume's largest
// gradient along y.
layout(binding = 12) uniform sampler2D uTable2D;
#endif

#if LABELS
// The label map (one id per voxel, 8 or 16 bits, normalized: id / uLabelIdScale) and the label
// table (repeat wrap along x): entry id at texel (id % 256, id / 256), RGB the label's colour (negative: none, the
// TF's shows), A its opacity factor m (0: hidden).
layout(binding = 14) uniform sampler3D uLabels;
layout(binding = 15) uniform sampler2D uLabelTable;
#endif

#if MIX_CHANNELS > 0
// The physical mix of channels (channels.glsl): channels 1 on, each its texture and its table baked
// as uTable is (channel 0 is uVolume and uTable).
layout(binding = 16) uniform sampler3D uChannel[MIX_CHANNELS];
layout(binding = 19) uniform sampler1D uChannelTable[MIX_CHANNELS];
#endif
#if MIX_PACKED
// Every channel of the volume in one texture, channel k in component k (volume_texture.h): one
// fetch gives each mixed channel its value (uPick says which component is whose).
layout(binding = 22) uniform sampler3D uPacked;
#endif

layout(std430, binding = 0) buffer Counters {
  uint samplesLo;
  uint samplesHi;
  uint rays;
  uint skippedLo;   // samples empty-space skipping leapt over
  uint skippedHi;
  uint terminated;  // rays early termination stopped
};

// Every uniform of a frame in one std140 block, written by one buffer update per render; the C++
// mirror is FrameUniforms (renderer/render/frame_uniforms.h), whose offsets a test checks against
// the driver's. Each vec3 shares its 16 bytes with the scalar after it.
layout(std140, binding = 0) uniform Frame {
  vec3 uExtent;
  float uHalfHeight;
  vec3 uClipLo;        // the part of the box rays enter and leave (crop planes), box frame
  float uAspect;
  vec3 uClipHi;
  float uDt;           // step in world units
  vec3 uEye;
  float uErtThreshold;
  vec3 uRight;
  float uLabelRatio;   // LABELS: Δt̃ / Δt_ref with opacity correction, else 1
  vec3 uUp;
  float uLabelIdScale; // LABELS: the largest id of the map's texel format, 255 or 65535
  vec3 uForward;
  float uLabelRowScale; // LABELS: 1 / the label table's rows
  vec4 uViewport;      // x, y, width, height in framebuffer pixels
  vec3 uTableMap;      // table coordinate = (texture value * z) * x + y; z a power of two
  float uPad3;
  vec3 uBackground;
  float uPad4;
  vec4 uPhong;         // ambient, diffuse, specular, shininess
  vec3 uVoxel;         // one texel in texture coordinates (for gradients)
  float uPad5;
  vec3 uGradScale;     // texture-value gradient to data units per world unit
  float uPad6;
  ivec3 uBlocks;       // empty-space skipping: blocks per axis
  int uBrick;          // bricks (BRICKED): cells per brick edge
  vec3 uTexToBlock;    // texture coordinates to block coordinates: block = floor(tc * uTexToBlock)
  float uPad7;
  // Bricks of uBrick cells per edge, brick b storing voxels b·N .. b·N + N (the last of them the
  // apron shared with the next brick), in slots of uSlotSize voxels, uSlots per atlas axis,
  // filled in the order of the bricks (x fastest). Atlas 0 is uVolume.
  ivec3 uDims;
  int uPad8;
  ivec3 uGrid;
  int uPad9;
  ivec3 uSlots;
  int uPad10;
  ivec3 uSlotSize;
  int uPad11;
  vec3 uCutLo;         // CROP_INVERSE: the crop box, cut out of the box (box frame)
  float uPad12;
  vec3 uCutHi;
  float uPad13;
  vec4 uGradMap;       // GRADIENT_TF: 2D table row coordinate = g * x + y; g * z: the gradient
                       // magnitude (data units per mm) from a difference over two voxels
  vec3 uLight;         // SHADOWS: the unit vector toward the light (box frame)
  float uPad14;
  vec4 uShadow;        // SHADOWS: shadow ambient k_a, k_d = 1 - k_a, anisotropy G, and
                       // (SHADOW_VOLUME) the length marched before the light volume is read
  vec4 uLightU;        // SHADOW_VOLUME: light-volume texture coordinate u = dot(xyz, p) + w
  vec4 uLightV;
  vec4 uLightW;
  vec4 uChannelMap[3]; // MIX_CHANNELS: channel 1 + i's table coordinate map, as uTableMap
  vec4 uChannelGrad;   // MIX_CHANNELS: channel 1 + i's texture-value scale over channel 0's
                       // (0: a fused channel, whose gradient is not in this box's frame)
  mat4 uChannelMatrix[3]; // MIX_FUSED: this volume's texture coordinates to channel 1 + i's
  ivec4 uPick;         // MIX_PACKED: uPacked's component of this volume (x) and of channel
                       // 1 + i (y, z, w)
};

// Empty-space skipping (SKIPPING): one byte per block of voxels, 0 where some sample the block
// can produce has opacity > 0; else d >= 1, every block of the cube b - (d - 1) ... b + (d - 1)
// being empty (empty_space.h, blockLeaps): a ray there leaves that cube at once. Skipped samples
// would composite as the identity (C = Ĉ·0), so the image is the same bit for bit; only with
// associated colours (off, transparent samples still add colour) and in front-to-back
// compositing. The bytes lie in a storage buffer, x fastest: on llvmpipe a word load and a shift
// cost less than a texelFetch (Marschner-Lobb 256^3 at 512^2: 4% a frame).
layout(std430, binding = 1) readonly buffer Occupancy {
  uint occupancyWords[];
};

#if PAGED
// A multiresolution volume in bricks (renderer/gpu/paged_volume.h): uVolume is the brick atlas,
// slots of uPaged.x + 1 voxels a side (uPaged.x = 1 << uPaged.y). pageWords holds, per level-0
// brick, the level its samples want, then per brick of level L (from uLevelDims[L].w) 1 + its
// slot's coordinates (x | y << 10 | z << 20), 0 while it is not resident.
layout(std430, binding = 2) readonly buffer PageTable {
  uint pageWords[];
};
layout(std140, binding = 1) uniform Paged {
  ivec4 uLevelDims[8];   // xyz: the level's voxels; w: its first page-table entry
  ivec4 uLevelGrid[8];   // xyz: its bricks per axis
  vec4 uLevelScale[8];   // xyz: texture coordinate to the level's voxel coordinate + 0.5
  ivec4 uPaged;          // x: cells per brick edge; y: its log2; w: levels
};
#endif

#if BRICKED && ATLASES > 1
layout(binding = 3) uniform sampler3D uAtlas[ATLASES - 1];
#endif

#if !LIGHT_PASS
out vec4 fragColor;
#endif

// LONG_RAYS: rays may take more samples than a driver lets a shader loop (65535 iterations in
// all on llvmpipe); the sample loops then take kUnroll samples per iteration.
const int kUnroll = 8;
