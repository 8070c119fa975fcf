// raycast.frag, light: Shadows (SHADOWS, docs/contract.md §7): each sample's transmittance toward the light, marched by the rule of §1.

#if SHADOWS
#if SHADOW_VOLUME
// The interactive mode: T_L at the texel centres of a grid aligned with the light, built by the
// light pass (light_pass.glsl) and filtered trilinearly here; uLightU/V/W map the box frame to
// its texture coordinates.
layout(binding = 13) uniform sampler3D uLightVolume;
#endif

// The corrected opacity of one full segment at tc, classified as the camera ray's samples are;
// gDifferences (the camera sample's, which shade() takes) is left alone.
float shadowAlpha(vec3 tc) {
  float s = volumeAt(tc);
#if GRADIENT_TF
  float a = classify2D(s, differencesAt(tc)).a;
#else
  float a = finite(s) ? texture(uTable, s * uTableMap.z * uTableMap.x + uTableMap.y).a : 0.0;
#endif
#if LABELS
  a = a > 0.0 ? labelledAlpha(a, labelEntry(tc)) : 0.0;
#endif
  return a;
}

// Where the ray from p (inside lo..hi) along d leaves that box.
float exitAlong(vec3 lo, vec3 hi, vec3 p, vec3 d) {
  vec3 inv = 1.0 / d;
  vec3 t = max((lo - p) * inv, (hi - p) * inv);
  return min(min(t.x, t.y), t.z);
}

#define SHADOW_STEP(u)                                                            \
  if (k + u < n - 1) {                                                            \
    T *= 1.0 - shadowAlpha(tcP + tcL * (a + (float(k + u) + 0.5) * uDt));         \
  }
#define SHADOW_STEPS_8(o)                                                         \
  SHADOW_STEP(o + 0) SHADOW_STEP(o + 1) SHADOW_STEP(o + 2) SHADOW_STEP(o + 3)     \
  SHADOW_STEP(o + 4) SHADOW_STEP(o + 5) SHADOW_STEP(o + 6) SHADOW_STEP(o + 7)

// The transmittance of [a, b] along p + uLight u: segments of uDt from a, the last one cut to end
// at b, each sampled at its midpoint (the camera ray's rule). 16 samples per iteration: drivers
// that stop a shader after 65535 loop iterations in all (llvmpipe) then allow rays of ~1000 steps
// lit through ~1000 more (RayCaster refuses what exceeds that).
float shadowSpan(vec3 p, float a, float b) {
  float segments = (b - a) / uDt;
  if (!(segments > 0.0)) {
    return 1.0;
  }
  int n = max(int(ceil(segments - 1e-4)), 1);
  float lastFraction = clamp(segments - float(n - 1), 1e-6, 1.0);
  vec3 tcP = p / uExtent + 0.5;
  vec3 tcL = uLight / uExtent;
  float T = 1.0;
  for (int k = 0; k < n - 1; k += 16) {
    SHADOW_STEPS_8(0) SHADOW_STEPS_8(8)
    if (T < 1e-7) {
      return 0.0;  // what is left would change no pixel
    }
  }
  float last = shadowAlpha(tcP + tcL * (a + (float(n - 1) + 0.5 * lastFraction) * uDt));
  return T * pow(1.0 - last, lastFraction);
}

// T_L at p (box frame): from p to where the ray toward the light leaves the box or the crop
// planes; with the inverse crop, the part inside the crop box holds nothing.
float lightTransmittance(vec3 p) {
  float u1 = exitAlong(uClipLo, uClipHi, p, uLight);
#if CROP_INVERSE
  vec3 inv = 1.0 / uLight;
  vec3 ta = (uCutLo - p) * inv;
  vec3 tb = (uCutHi - p) * inv;
  vec3 tmin = min(ta, tb);
  vec3 tmax = max(ta, tb);
  float c0 = max(max(tmin.x, tmin.y), tmin.z);
  float c1 = min(min(tmax.x, tmax.y), tmax.z);
  if (c1 > c0 && c1 > 0.0 && c0 < u1) {
    return shadowSpan(p, 0.0, max(c0, 0.0)) * shadowSpan(p, min(c1, u1), u1);
  }
#endif
  return shadowSpan(p, 0.0, u1);
}

// T_L at tc (texture coordinates), from the light volume or marched (SHADOW_VOLUME off).
float lightAt(vec3 tc) {
#if SHADOW_VOLUME
  vec3 p = (tc - 0.5) * uExtent;
#if SHADOW_NEAR
  // The first texel of the way (uShadow.w) sampled twice, the rest looked up where it ends: a
  // sample on a lit face would otherwise read the darker texels behind the face (it halves the
  // error on the head CT; docs/performance.md). Previews skip it (SHADOW_NEAR 0).
  float u1 = exitAlong(uClipLo, uClipHi, p, uLight);
  float near = min(uShadow.w, u1);
  // Two samples, unrolled: a loop here (shadowSpan's) cost llvmpipe three times the frame.
  vec3 tcP = p / uExtent + 0.5;
  vec3 tcL = near * uLight / uExtent;
  float T = pow((1.0 - shadowAlpha(tcP + 0.25 * tcL)) * (1.0 - shadowAlpha(tcP + 0.75 * tcL)),
                near / (2.0 * uDt));
  if (near >= u1) {
    return T;
  }
  vec3 q = p + near * uLight;
#else
  float T = 1.0;
  vec3 q = p;
#endif
  return T * texture(uLightVolume, vec3(dot(uLightU.xyz, q), dot(uLightV.xyz, q),
                                        dot(uLightW.xyz, q)) +
                                       vec3(uLightU.w, uLightV.w, uLightW.w)).r;
#else
  return lightTransmittance((tc - 0.5) * uExtent);
#endif
}

// P = 4π p_HG(μ), μ between the light's direction of travel (-uLight) and the way to the eye (-rd).
// G is held inside float's (-1, 1) (a G of the open range may round to ±1 on upload), and the
// denominator is written as (1 - G)² + 2G(1 - μ), which stays above 0 (light.cpp says why).
float phaseFactor(vec3 rd) {
  float g = clamp(uShadow.z, -0.99999994, 0.99999994);
  float mu = clamp(dot(uLight, rd), -1.0, 1.0);
  float d = (1.0 - g) * (1.0 - g) + 2.0 * g * (1.0 - mu);
  return (1.0 - g) * (1.0 + g) / (d * sqrt(d));
}
#endif
