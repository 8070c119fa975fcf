// raycast.frag, march: The ray: its set-up, the march in each mode, the counters, the pixel.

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
#if LABELS
// MIP with labels: the largest value among the samples whose label is shown, classified at the
// first place along the ray it is taken (with its label, and a 2D TF's gradient there).
float gBestT = 0.0;
#define MIP_TAKE(v, t)                                            \
  if (finite(v) && v > best && labelEntry(tcO + tcD * t).a > 0.0) { \
    best = v;                                                     \
    gBestT = t;                                                   \
  }
#elif GRADIENT_TF
// MIP with a 2D TF classifies the largest value at the first place along the ray it is taken,
// with the gradient there.
float gBestT = 0.0;
#define MIP_TAKE(v, t)         \
  if (finite(v) && v > best) { \
    best = v;                  \
    gBestT = t;                \
  }
#else
#define MIP_TAKE(v, t) best = finite(v) ? max(best, v) : best;
#endif
#define MIP_STEP(u)                                                   \
  if (k + u < n) {                                                    \
    float len = (k + u == n - 1) ? lastFraction : 1.0;                \
    float tm = t0 + (float(k + u) + offset * len) * uDt;              \
    float v = volumeAt(tcO + tcD * tm);                               \
    MIP_TAKE(v, tm)                                                   \
    ++taken;                                                          \
  }
#define BTF_STEP(u)                                          \
  if (k - u >= 0) {                                          \
    composite(k - u, 1.0, t0, offset, tcO, tcD, rd, C, A);   \
    ++taken;                                                 \
  }

// One span [t0, t1] of the ray marched in this variant's mode: n segments of uDt from t0, the
// last one cut to end at t1 (the exact last segment), composited into (C, A); MIP keeps the
// largest value in `best`. A ray is one span, or two where the inverse crop cuts the box out.
void marchSpan(float t0, float t1, float offset, vec3 tcO, vec3 tcD, vec3 rd, inout vec3 C,
               inout float A, inout float best, inout int taken, inout int skipped,
               inout bool done) {
  if (!(t1 > t0) || done) {
    return;
  }
  float segments = (t1 - t0) / uDt;
  // Rounding must not turn an exact multiple into one more sliver of a segment.
  int n = max(int(ceil(segments - 1e-4)), 1);
  float lastFraction = clamp(segments - float(n - 1), 1e-6, 1.0);
#if PREINTEGRATED
  gHaveBoundary = false;  // the span's first segment fetches both its ends
#endif
  // Some drivers stop a shader's loops after 65535 iterations in all (llvmpipe keeps one counter
  // per invocation), which would cut long rays short. Each iteration of a sample loop therefore
  // takes kUnroll samples: an inner loop of constant trip count without break or continue, which
  // the compiler unrolls, so that 65535 x kUnroll samples fit (the minimum step is set from it).
#if MIP
  for (int k = 0; k < n; k += kUnroll) {
    // kUnroll samples written out: a loop here would count against the driver's limit.
    MIP_STEP(0) MIP_STEP(1) MIP_STEP(2) MIP_STEP(3) MIP_STEP(4) MIP_STEP(5) MIP_STEP(6) MIP_STEP(7)
  }
#elif BACK_TO_FRONT
  // i = 0 at the back: the partial segment first, then the full ones toward the eye.
  composite(n - 1, lastFraction, t0, offset, tcO, tcD, rd, C, A);
  ++taken;
#if SHADOWS && !SHADOW_VOLUME
  // Exact shadows: one segment an iteration. Each segment marches a shadow ray with its own
  // unrolled loop, so kUnroll segments written out would repeat that kUnroll times (with a 2D TF
  // and the inverse crop, llvmpipe took 50 s and 3.5 GB to compile it); and the rays are short
  // enough for one a step (RayCaster::checkShadowLoops counts these iterations).
  for (int k = n - 2; k >= 0; --k) {
    composite(k, 1.0, t0, offset, tcO, tcD, rd, C, A);
    ++taken;
  }
#else
  for (int k = n - 2; k >= 0; k -= kUnroll) {
    BTF_STEP(0) BTF_STEP(1) BTF_STEP(2) BTF_STEP(3) BTF_STEP(4) BTF_STEP(5) BTF_STEP(6) BTF_STEP(7)
  }
#endif
#else
  // The same step either way; with LONG_RAYS kUnroll of them an iteration, written out (a loop
  // here would count against the driver's limit).
  int k = 0;
  while (k < n - 1 && !done) {
#if LONG_RAYS
    FTB_STEP FTB_STEP FTB_STEP FTB_STEP FTB_STEP FTB_STEP FTB_STEP FTB_STEP
#else
    FTB_STEP
#endif
  }
  if (!done) {
    composite(n - 1, lastFraction, t0, offset, tcO, tcD, rd, C, A);
    ++taken;
  }
#endif
}

// Where the ray [ro + t rd] enters and leaves the box lo..hi (analytic slab clipping).
void slab(vec3 lo, vec3 hi, vec3 ro, vec3 inv, out float t0, out float t1) {
  vec3 ta = (lo - ro) * inv;
  vec3 tb = (hi - ro) * inv;
  vec3 tmin = min(ta, tb);
  vec3 tmax = max(ta, tb);
  t0 = max(max(tmin.x, tmin.y), tmin.z);
  t1 = min(min(tmax.x, tmax.y), tmax.z);
}

#if !LIGHT_PASS
// The ray of this fragment's pixel: through its centre, from the eye (perspective) or from the
// view plane (orthographic), in the box frame.
void cameraRay(out vec3 ro, out vec3 rd) {
  vec2 pixel = gl_FragCoord.xy - uViewport.xy;
  vec2 ndc = pixel / uViewport.zw * 2.0 - 1.0;
  vec2 s = vec2(ndc.x * uAspect, ndc.y) * uHalfHeight;
#if ORTHO
  ro = uEye + uRight * s.x + uUp * s.y;
  rd = uForward;
#else
  ro = uEye;
  rd = normalize(uForward + uRight * s.x + uUp * s.y);
#endif
}

#if COUNT_SAMPLES
// The counters of `tfstudio bench`: samples taken and skipped (64 bits each, carried by hand),
// rays, and rays stopped by early termination.
void countSamples(int taken, int skipped, bool stopped) {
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
}
#endif

void main() {
  vec3 ro;
  vec3 rd;
  cameraRay(ro, rd);

  // The box, or the part the crop planes keep.
  vec3 inv = 1.0 / rd;
  float t0;
  float t1;
  slab(uClipLo, uClipHi, ro, inv, t0, t1);
#if !ORTHO
  t0 = max(t0, 0.0);
#endif
  if (!(t1 > t0)) {
    fragColor = vec4(uBackground, 0.0);
    return;
  }
  // The inverse crop: the crop box cut out of the box. The ray's spans in front of it and behind
  // it each end exactly at its faces; a ray that misses it is one span.
  float frontEnd = t1;
  float backStart = t1;
#if CROP_INVERSE
  float c0;
  float c1;
  slab(uCutLo, uCutHi, ro, inv, c0, c1);
  if (c1 > c0 && c1 > t0 && c0 < t1) {
    frontEnd = max(c0, t0);
    backStart = min(c1, t1);
  }
#endif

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
  bool done = false;  // stopped by early termination
  // MIP: -infinity, so that any finite value, even -3e38, is larger (a sentinel of -1e30 hid such
  // volumes).
  float best = -uintBitsToFloat(0x7f800000u);
#if SKIPPING && !MIP && !BACK_TO_FRONT
  gDirSign = mix(vec3(-1.0), vec3(1.0), greaterThanEqual(tcD, vec3(0.0)));
  gInvD = 1.0 / mix(tcD, vec3(1e-30), equal(tcD, vec3(0.0)));
  gBlockSize = 1.0 / uTexToBlock;
  gInvDt = 1.0 / uDt;
#endif
#if BACK_TO_FRONT && !MIP
  // From the back: the span behind the cut first.
  marchSpan(backStart, t1, offset, tcO, tcD, rd, C, A, best, taken, skipped, done);
  marchSpan(t0, frontEnd, offset, tcO, tcD, rd, C, A, best, taken, skipped, done);
#else
  marchSpan(t0, frontEnd, offset, tcO, tcD, rd, C, A, best, taken, skipped, done);
  marchSpan(backStart, t1, offset, tcO, tcD, rd, C, A, best, taken, skipped, done);
#endif
#if MIP
  // Maximum intensity projection: the TF's colour and opacity at the largest value on the ray.
  // The table is baked associated for MIP (RayCaster::updateTable): its RGB is Ĉ·Ã already.
#if GRADIENT_TF
  vec4 e = !isinf(best) ? classify2D(best, differencesAt(tcO + tcD * gBestT)) : vec4(0.0);
#else
  vec4 e = !isinf(best) ? texture(uTable, best * uTableMap.z * uTableMap.x + uTableMap.y) : vec4(0.0);
#endif
#if LABELS
  e = !isinf(best) ? labelled(e, labelEntry(tcO + tcD * gBestT), true) : vec4(0.0);
#endif
  C = e.rgb;
  A = e.a;
#endif
  bool stopped = done;

#if COUNT_SAMPLES
  countSamples(taken, skipped, stopped);
#endif
  fragColor = vec4(C + (1.0 - A) * uBackground, A);
}
#endif
