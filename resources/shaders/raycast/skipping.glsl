// raycast.frag, skipping: Empty-space skipping: the leaps over blocks whose samples are all transparent.

// The leap of block b (within the grid).
uint leapAt(ivec3 b) {
  int i = b.x + uBlocks.x * (b.y + uBlocks.y * b.z);
  return (occupancyWords[i >> 2] >> uint((i & 3) * 8)) & 255u;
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
