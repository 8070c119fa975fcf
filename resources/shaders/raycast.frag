#version 450 core
// Emission-absorption ray caster (DESIGN.md §1). Each fragment marches the ray of its pixel through
// the box [-extent/2, extent/2]. Segment k covers [t0 + k dt, t0 + (k+1) dt]; its sample is taken at
// the midpoint (or a jittered offset); the last, partial segment of fraction f is composited with
// opacity 1 - (1 - A)^f, so a homogeneous box renders exactly at any step. The TF table holds
// (C, A) per entry, baked on the CPU with opacity correction and association already applied.
//
// The switches are compile-time defines (the RayCaster builds one program per combination it
// meets): software rasterisers such as llvmpipe execute both sides of a uniform branch under a
// mask, and even GPUs keep registers for code they never run. Defines, each 0 or 1:
// EXACT_FILTERING, SHADING, BACK_TO_FRONT, EARLY_TERMINATION, JITTER, MIP, ASSOCIATED, ORTHO,
// COUNT_SAMPLES, SKIPPING, LONG_RAYS, CEILING (tfstudio bench --ceiling: samples only),
// BRICKED (the volume lies in bricks across ATLASES textures: bricks.h), PREINTEGRATED (each
// segment classified by its front and back values through uPreTable; see below), FLOAT_VOLUME
// (float voxels: samples may be NaN or infinite, and finite() tests them).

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

// The leap of block b (within the grid).
uint leapAt(ivec3 b) {
  int i = b.x + uBlocks.x * (b.y + uBlocks.y * b.z);
  return (occupancyWords[i >> 2] >> uint((i & 3) * 8)) & 255u;
}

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

// Per-pixel hash in [0, 1) for jitter: deterministic, so renders are repeatable.
float hash(vec2 p) {
  uvec2 q = uvec2(p);
  uint h = q.x * 1664525u + q.y * 1013904223u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return float(h) * (1.0 / 4294967296.0);
}

// Trilinear interpolation with cell-centred texels and clamp-to-edge, as the texture unit does, but
// in full float: texture units filter with 8-bit weights (and llvmpipe returns R8 results rounded to
// 8 bits), an error of up to ~1/512 of the step between neighbours that steep TFs amplify.
float cellTrilinear(sampler3D volume, ivec3 origin, vec3 x, ivec3 size) {
  vec3 base = floor(x);
  vec3 f = x - base;
  ivec3 i0 = ivec3(base);
  ivec3 i1 = min(i0 + 1, size - 1) + origin;
  i0 += origin;
  float c000 = texelFetch(volume, i0, 0).r;
  float c100 = texelFetch(volume, ivec3(i1.x, i0.y, i0.z), 0).r;
  float c010 = texelFetch(volume, ivec3(i0.x, i1.y, i0.z), 0).r;
  float c110 = texelFetch(volume, ivec3(i1.x, i1.y, i0.z), 0).r;
  float c001 = texelFetch(volume, ivec3(i0.x, i0.y, i1.z), 0).r;
  float c101 = texelFetch(volume, ivec3(i1.x, i0.y, i1.z), 0).r;
  float c011 = texelFetch(volume, ivec3(i0.x, i1.y, i1.z), 0).r;
  float c111 = texelFetch(volume, i1, 0).r;
  float c00 = mix(c000, c100, f.x);
  float c10 = mix(c010, c110, f.x);
  float c01 = mix(c001, c101, f.x);
  float c11 = mix(c011, c111, f.x);
  return mix(mix(c00, c10, f.y), mix(c01, c11, f.y), f.z);
}

float exactTrilinear(vec3 tc) {
  ivec3 size = textureSize(uVolume, 0);
  vec3 x = clamp(tc * vec3(size) - 0.5, vec3(0.0), vec3(size - 1));
  return cellTrilinear(uVolume, ivec3(0), x, size);
}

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

float volumeAt(vec3 tc) {
#if BRICKED
  return brickedAt(tc);
#elif EXACT_FILTERING
  return exactTrilinear(tc);
#else
  return texture(uVolume, tc).r;
#endif
}

// NaN and infinite values (float volumes; any sample whose cell holds one) are transparent:
// they must not poison the ray. Integer voxels are always finite: the test is left out, which
// saves 7% of a frame on llvmpipe (Marschner-Lobb band TF, skipping off).
bool finite(float v) {
#if FLOAT_VOLUME
  return !isnan(v) && !isinf(v);
#else
  return true;
#endif
}

vec4 classify(vec3 tc) {
  float s = volumeAt(tc);
  // The texture unit's filtered 1D lookup: on llvmpipe faster than two texelFetch and a mix
  // (docs/performance.md).
  return finite(s) ? texture(uTable, s * uTableMap.z * uTableMap.x + uTableMap.y) : vec4(0.0);
}

vec3 shade(vec3 tc, vec3 c, float a, vec3 rd) {
#if ASSOCIATED
  // A transparent sample's associated colour is 0 and its highlight is weighted by 0: the shaded
  // colour is 0 without the six gradient fetches.
  if (a <= 0.0) {
    return vec3(0.0);
  }
#endif
  vec3 g = vec3(volumeAt(tc + vec3(uVoxel.x, 0, 0)) - volumeAt(tc - vec3(uVoxel.x, 0, 0)),
                volumeAt(tc + vec3(0, uVoxel.y, 0)) - volumeAt(tc - vec3(0, uVoxel.y, 0)),
                volumeAt(tc + vec3(0, 0, uVoxel.z)) - volumeAt(tc - vec3(0, 0, uVoxel.z)));
  g *= uGradScale;
  float len = length(g);
  if (!(len >= 1e-8) || isinf(len)) {  // also NaN: a neighbour that is not a number
    return c * uPhong.x;
  }
  // Headlight: the light comes from the eye. The normal points against the gradient (toward lower
  // values); two-sided, as for a boundary seen from either side.
  vec3 n = -g / len;
  vec3 l = -rd;
  float ndl = abs(dot(n, l));
  vec3 h = normalize(l - rd);
  float ndh = abs(dot(n, h));
  float spec = pow(ndh, uPhong.w) * uPhong.z;
  // With associated colours the highlight is weighted by the sample opacity like the colour.
  float w = ASSOCIATED != 0 ? a : 1.0;
  return c * (uPhong.x + uPhong.y * ndl) + vec3(spec * w);
}

// Composites segment k of fraction len (1 for all but the last) into (C, A) in the order the
// BACK_TO_FRONT define selects. Inlined with a literal len = 1.0, the partial-segment code folds away.
void composite(int k, float len, float t0, float offset, vec3 tcO, vec3 tcD, vec3 rd, inout vec3 C,
               inout float A) {
  float t = t0 + (float(k) + offset * len) * uDt;
  vec3 tc = tcO + tcD * t;
#if CEILING
  // The benchmark's ceiling: the same sample, no classification, no compositing.
  C.r += volumeAt(tc);
  return;
#endif
#if PREINTEGRATED
  // Front and back of the segment; the boundary it shares with the previous segment marched is
  // kept from that one (back-to-front marches toward the eye: the shared boundary is the back).
  // Written as t0 + m * dt for both ends, so that a boundary computed as one segment's back and as
  // the next one's front (after a skip) is the same float.
  // precise: the compiler may not rewrite (k + 1)·dt as k·dt + dt for one of them.
  precise float tFront = t0 + float(k) * uDt;
  precise float tBack = t0 + (len < 1.0 ? float(k) + len : float(k + 1)) * uDt;
#if BACK_TO_FRONT
  float sBack = gHaveBoundary ? gBoundary : volumeAt(tcO + tcD * tBack);
  float sFront = volumeAt(tcO + tcD * tFront);
  gBoundary = sFront;
#else
  float sFront = gHaveBoundary ? gBoundary : volumeAt(tcO + tcD * tFront);
  float sBack = volumeAt(tcO + tcD * tBack);
  gBoundary = sBack;
#endif
  gHaveBoundary = true;
  tc = tcO + tcD * (t0 + (float(k) + 0.5 * len) * uDt);
  vec4 e = finite(sFront) && finite(sBack)
               ? texture(uPreTable, vec2(sFront, sBack) * uTableMap.z * uTableMap.x + uTableMap.y)
               : vec4(0.0);
#else
  vec4 e = classify(tc);
#endif
  float a = e.a;
  vec3 c = e.rgb;
  if (len < 1.0) {
    float af = 1.0 - pow(1.0 - a, len);
#if ASSOCIATED
    // C = Ĉ·A is recomputed for the shorter segment; the ratio tends to len as a -> 0.
    c *= (a > 1e-6) ? af / a : len;
#endif
    a = af;
  }
#if SHADING
  c = shade(tc, c, a, rd);
#endif
#if BACK_TO_FRONT
  C = c + (1.0 - a) * C;
  A = a + (1.0 - a) * A;
#else
  C += (1.0 - A) * c;
  A += (1.0 - A) * a;
#endif
}

// Per ray, set by main: the direction's sign per axis, 1 / direction (texture coordinates per
// world unit; components of 0 made 1e-30, as 0 would make 0/0 at block faces), the size of a
// block in texture coordinates and 1 / step. Multiplications where there were divisions: a leap
// is a dozen divisions fewer, and rounding moves an exit by far less than the one voxel of apron
// by which every block's value range overlaps its neighbours'.
vec3 gDirSign = vec3(1.0);
vec3 gInvD = vec3(0.0);
vec3 gBlockSize = vec3(0.0);
float gInvDt = 0.0;

// The ray parameter at which the ray tc(t) = tcO + tcD·t leaves the cube of blocks
// b - (leap - 1) ... b + (leap - 1): per axis the face ahead, b + leap going up, b - (leap - 1)
// going down.
float emptyCubeExit(ivec3 b, uint leap, vec3 tcO) {
  vec3 face = vec3(b) + 0.5 + gDirSign * (float(leap) - 0.5);
  vec3 tx = (face * gBlockSize - tcO) * gInvD;
  return min(min(tx.x, tx.y), tx.z);
}

// Empty-space skipping tests the block at a segment's sample (post-classification) or at its front
// (pre-integrated), and leaps to the first sample at or past the ray's exit from the cube of empty
// blocks around it, or past the last segment that ends inside it (pre-integrated: a skipped
// segment must lie wholly in empty blocks; their value ranges overlap, one voxel of apron, so
// the values between its two ends all classify to 0). k itself when none may be skipped.
float skipOffset(float offset) {
#if PREINTEGRATED
  return 0.0;
#else
  return offset;
#endif
}

int skipTo(int k, float tExit, float t0, float offset, int n) {
#if PREINTEGRATED
  int next = min(int(floor((tExit - t0) * gInvDt)), n - 1);
  if (next > k) {
    gHaveBoundary = false;  // the next segment's front is fetched again
  }
  return max(next, k);
#else
  return min(max(k + 1, int(ceil((tExit - t0) * gInvDt - offset))), n - 1);
#endif
}

#if SKIPPING
// The segment to go on from at k: past the cube of empty blocks around the block that holds the
// segment's skip test sample, the first sample at or past the ray's exit from it; k itself when
// that block is occupied or no sample may be skipped. Both front-to-back loops use it.
int skipFrom(int k, int n, float t0, float offset, vec3 tcO, vec3 tcD) {
  vec3 tc = tcO + tcD * (t0 + (float(k) + skipOffset(offset)) * uDt);
  ivec3 b = clamp(ivec3(floor(tc * uTexToBlock)), ivec3(0), uBlocks - 1);
  uint leap = leapAt(b);
  if (leap == 0u) {
    return k;
  }
  return skipTo(k, emptyCubeExit(b, leap, tcO), t0, offset, n);
}
#endif

// One front-to-back step at segment k (< n - 1): skip an empty block, or composite the segment
// and check early termination.
void ftbStep(inout int k, inout bool done, inout int taken, inout int skipped, int n, float t0,
             float offset, vec3 tcO, vec3 tcD, vec3 rd, inout vec3 C, inout float A) {
  if (k >= n - 1 || done) {
    return;
  }
#if SKIPPING
  int next = skipFrom(k, n, t0, offset, tcO, tcD);
  if (next > k) {
    skipped += next - k;
    k = next;
    return;
  }
#endif
  composite(k, 1.0, t0, offset, tcO, tcD, rd, C, A);
  ++taken;
  ++k;
#if EARLY_TERMINATION
  done = A >= uErtThreshold;
#endif
}
#define FTB_STEP ftbStep(k, done, taken, skipped, n, t0, offset, tcO, tcD, rd, C, A);
// Sample k + u of a maximum intensity projection, and segment k - u of a back-to-front ray.
#define MIP_STEP(u)                                                   \
  if (k + u < n) {                                                    \
    float len = (k + u == n - 1) ? lastFraction : 1.0;                \
    float v = volumeAt(tcO + tcD * (t0 + (float(k + u) + offset * len) * uDt)); \
    best = finite(v) ? max(best, v) : best;                           \
    ++taken;                                                          \
  }
#define BTF_STEP(u)                                          \
  if (k - u >= 0) {                                          \
    composite(k - u, 1.0, t0, offset, tcO, tcD, rd, C, A);   \
    ++taken;                                                 \
  }

void main() {
  vec2 pixel = gl_FragCoord.xy - uViewport.xy;
  vec2 ndc = pixel / uViewport.zw * 2.0 - 1.0;
  vec2 s = vec2(ndc.x * uAspect, ndc.y) * uHalfHeight;
  vec3 ro;
  vec3 rd;
#if ORTHO
  ro = uEye + uRight * s.x + uUp * s.y;
  rd = uForward;
#else
  ro = uEye;
  rd = normalize(uForward + uRight * s.x + uUp * s.y);
#endif

  // Analytic slab clipping against the box, or the part the crop planes keep.
  vec3 inv = 1.0 / rd;
  vec3 ta = (uClipLo - ro) * inv;
  vec3 tb = (uClipHi - ro) * inv;
  vec3 tmin = min(ta, tb);
  vec3 tmax = max(ta, tb);
  float t0 = max(max(tmin.x, tmin.y), tmin.z);
  float t1 = min(min(tmax.x, tmax.y), tmax.z);
#if !ORTHO
  t0 = max(t0, 0.0);
#endif
  if (!(t1 > t0)) {
    fragColor = vec4(uBackground, 0.0);
    return;
  }

  float segments = (t1 - t0) / uDt;
  // Rounding must not turn an exact multiple into one more sliver of a segment.
  int n = max(int(ceil(segments - 1e-4)), 1);
  float lastFraction = clamp(segments - float(n - 1), 1e-6, 1.0);
#if JITTER
  float offset = hash(gl_FragCoord.xy);
#else
  float offset = 0.5;
#endif
  // Texture coordinate along the ray: tc(t) = tcO + tcD * t.
  vec3 tcO = ro / uExtent + 0.5;
  vec3 tcD = rd / uExtent;
  vec3 C = vec3(0.0);
  float A = 0.0;
  int taken = 0;
  int skipped = 0;
  bool stopped = false;  // by early termination

  // Some drivers stop a shader's loops after 65535 iterations in all (llvmpipe keeps one counter
  // per invocation), which would cut long rays short. Each iteration of a sample loop therefore
  // takes kUnroll samples: an inner loop of constant trip count without break or continue, which
  // the compiler unrolls, so that 65535 x kUnroll samples fit (the minimum step is set from it).
#if MIP
  // Maximum intensity projection: the TF's colour and opacity at the largest value on the ray.
  // -infinity: any finite value, even -3e38, is larger (a sentinel of -1e30 hid such volumes).
  float best = -uintBitsToFloat(0x7f800000u);
  for (int k = 0; k < n; k += kUnroll) {
    // kUnroll samples written out: a loop here would count against the driver's limit.
    MIP_STEP(0) MIP_STEP(1) MIP_STEP(2) MIP_STEP(3) MIP_STEP(4) MIP_STEP(5) MIP_STEP(6) MIP_STEP(7)
  }
  // The table is baked associated for MIP (RayCaster::updateTable): its RGB is Ĉ·Ã already.
  vec4 e = !isinf(best) ? texture(uTable, best * uTableMap.z * uTableMap.x + uTableMap.y) : vec4(0.0);
  C = e.rgb;
  A = e.a;
#elif BACK_TO_FRONT
  // i = 0 at the back: the partial segment first, then the full ones toward the eye.
  composite(n - 1, lastFraction, t0, offset, tcO, tcD, rd, C, A);
  ++taken;
  for (int k = n - 2; k >= 0; k -= kUnroll) {
    BTF_STEP(0) BTF_STEP(1) BTF_STEP(2) BTF_STEP(3) BTF_STEP(4) BTF_STEP(5) BTF_STEP(6) BTF_STEP(7)
  }
#else
#if SKIPPING
  gDirSign = mix(vec3(-1.0), vec3(1.0), greaterThanEqual(tcD, vec3(0.0)));
  gInvD = 1.0 / mix(tcD, vec3(1e-30), equal(tcD, vec3(0.0)));
  gBlockSize = 1.0 / uTexToBlock;
  gInvDt = 1.0 / uDt;
#endif
#if LONG_RAYS
  bool done = false;
  int k = 0;
  while (k < n - 1 && !done) {
    // kUnroll steps written out: a loop here would count against the driver's limit.
    FTB_STEP FTB_STEP FTB_STEP FTB_STEP FTB_STEP FTB_STEP FTB_STEP FTB_STEP
  }
#else
  bool done = false;
  for (int k = 0; k < n - 1;) {
#if SKIPPING
    int next = skipFrom(k, n, t0, offset, tcO, tcD);
    if (next > k) {
      skipped += next - k;
      k = next;
      continue;
    }
#endif
    composite(k, 1.0, t0, offset, tcO, tcD, rd, C, A);
    ++taken;
    ++k;
#if EARLY_TERMINATION
    if (A >= uErtThreshold) {
      done = true;
      break;
    }
#endif
  }
#endif
  if (!done) {
    composite(n - 1, lastFraction, t0, offset, tcO, tcD, rd, C, A);
    ++taken;
  }
  stopped = done;
#endif

#if COUNT_SAMPLES
  uint old = atomicAdd(samplesLo, uint(taken));
  if (old + uint(taken) < old) {
    atomicAdd(samplesHi, 1u);
  }
  atomicAdd(rays, 1u);
  if (skipped > 0) {
    uint oldSkipped = atomicAdd(skippedLo, uint(skipped));
    if (oldSkipped + uint(skipped) < oldSkipped) {
      atomicAdd(skippedHi, 1u);
    }
  }
  if (stopped) {
    atomicAdd(terminated, 1u);
  }
#endif
  fragColor = vec4(C + (1.0 - A) * uBackground, A);
}
