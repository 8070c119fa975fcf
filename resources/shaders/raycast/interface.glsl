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

layout(std430, binding = 0) buffer Counters {
  uint samplesLo;
  uint samplesHi;
  uint rays;
  uint skippedLo;   // samples empty-space skipping leapt over
  uint skippedHi;
  uint terminated;  // rays early termination stopped
};

uniform vec3 uExtent;
uniform vec3 uClipLo;        // the part of the box rays enter and leave (crop planes), box frame
uniform vec3 uClipHi;
uniform vec3 uEye;
uniform vec3 uRight;
uniform vec3 uUp;
uniform vec3 uForward;
uniform float uHalfHeight;
uniform float uAspect;
uniform vec4 uViewport;      // x, y, width, height in framebuffer pixels

uniform float uDt;           // step in world units
uniform vec3 uTableMap;      // table coordinate = (texture value * z) * x + y; z a power of two
uniform float uErtThreshold;
uniform vec3 uBackground;

uniform vec4 uPhong;         // ambient, diffuse, specular, shininess
uniform vec3 uVoxel;         // one texel in texture coordinates (for gradients)
uniform vec3 uGradScale;     // texture-value gradient to data units per world unit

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
uniform ivec3 uBlocks;       // blocks per axis
uniform vec3 uTexToBlock;    // texture coordinates to block coordinates: block = floor(tc * uTexToBlock)

#if BRICKED
// Bricks of uBrick cells per edge, brick b storing voxels b·N .. b·N + N (the last of them the
// apron shared with the next brick), in slots of uSlotSize voxels, uSlots per atlas axis, filled
// in the order of the bricks (x fastest). Atlas 0 is uVolume.
uniform ivec3 uDims;
uniform int uBrick;
uniform ivec3 uGrid;
uniform ivec3 uSlots;
uniform ivec3 uSlotSize;
#if ATLASES > 1
layout(binding = 3) uniform sampler3D uAtlas[ATLASES - 1];
#endif
#endif

out vec4 fragColor;

// LONG_RAYS: rays may take more samples than a driver lets a shader loop (65535 iterations in
// all on llvmpipe); the sample loops then take kUnroll samples per iteration.
const int kUnroll = 8;
