// raycast.frag, compositing: One segment composited front-to-back or back-to-front, pre-integrated or not.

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
#if LABELS
  e = labelled(e, labelEntry(tc), ASSOCIATED != 0);
#endif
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
#if SHADOWS
  // The light that reaches the sample: T_L toward the light times the phase factor (a sample of
  // opacity 0 emits nothing, lit or not).
  float lit = a > 0.0 ? lightAt(tc) * phaseFactor(rd) : 0.0;
#else
  float lit = 1.0;
#endif
#if SHADING
  c = shade(tc, c, a, rd, lit);
#elif SHADOWS
  c *= uShadow.x + uShadow.y * lit;
#endif
#if BACK_TO_FRONT
  C = c + (1.0 - a) * C;
  A = a + (1.0 - a) * A;
#else
  C += (1.0 - A) * c;
  A += (1.0 - A) * a;
#endif
}
