// raycast.frag, classification: Post-classification: the sample looked up in the baked TF table.

// The differences of the volume over two voxels along each axis at tc (central differences, in
// texture values): the gradient that shading and the 2D classification share.
vec3 differencesAt(vec3 tc) {
  return vec3(volumeAt(tc + vec3(uVoxel.x, 0, 0)) - volumeAt(tc - vec3(uVoxel.x, 0, 0)),
              volumeAt(tc + vec3(0, uVoxel.y, 0)) - volumeAt(tc - vec3(0, uVoxel.y, 0)),
              volumeAt(tc + vec3(0, 0, uVoxel.z)) - volumeAt(tc - vec3(0, 0, uVoxel.z)));
}

#if GRADIENT_TF
// The differences at the sample classify() looked at last, kept for shade() at the same place.
vec3 gDifferences = vec3(0.0);

// The 2D table's entry for value s and differences d (texture values): g = |d · uGradScale| / 2
// in data units per mm. A sample whose value or gradient is not a number is transparent.
vec4 classify2D(float s, vec3 d) {
  float g = length(d * uGradScale) * uGradMap.z;
  return finite(s) && !isnan(g) && !isinf(g)
             ? texture(uTable2D, vec2(s * uTableMap.z * uTableMap.x + uTableMap.y,
                                      g * uGradMap.x + uGradMap.y))
             : vec4(0.0);
}
#endif

#if LABELS
// The label table's entry for the voxel nearest tc: voxel i's centre lies at (i + 0.5) / n, so
// the nearest is floor(tc · n) and the boundary lies halfway between centres (ids are never
// interpolated). Both fetches use the sampler's nearest filter, which takes that same floor and
// clamps at the edges: on llvmpipe it costs less than texelFetch after a floor and clamp of ours
// (docs/performance.md). The entry's texel needs no floor either: at u = (id + 0.5) / 256 the
// table's repeat wrap finds column id % 256, and at u / rows its nearest filter row id / 256
// (the id read back lies within 0.01 of the integer).
vec4 labelEntry(vec3 tc) {
  float u = (texture(uLabels, tc).r * uLabelIdScale + 0.5) * (1.0 / 256.0);
  return texture(uLabelTable, vec2(u, u * uLabelRowScale));
}

// The corrected opacity a of one step under label entry l: α = α_TF · m at the reference step,
// then corrected again, so that opacity correction stays invariant (renderer/volume/labels.h).
// Without LABEL_FACTORS every m is 0 or 1 and α needs no re-correction: llvmpipe runs both sides
// of an if for all lanes, so the two pow() would cost every sample (docs/performance.md).
float labelledAlpha(float a, vec4 l) {
  if (!(l.a > 0.0)) {
    return 0.0;
  }
#if LABEL_FACTORS
  if (l.a < 1.0) {
    float alphaRef = 1.0 - pow(1.0 - a, 1.0 / uLabelRatio);
    return 1.0 - pow(1.0 - l.a * alphaRef, uLabelRatio);
  }
#endif
  return a;
}

// Classification e (RGB Ĉ·Ã when `assoc`, else Ĉ) under label entry l: the mask of docs/contract.md §9,
// the label's colour where it has one.
vec4 labelled(vec4 e, vec4 l, bool assoc) {
#if !LABEL_FACTORS
  // Every m is 0 or 1: the TF's opacity or none, the label's colour in place of the TF's.
  vec3 c = l.r >= 0.0 ? (assoc ? l.rgb * e.a : l.rgb) : e.rgb;
  return l.a > 0.0 ? vec4(c, e.a) : vec4(0.0);
#else
  if (!(l.a > 0.0)) {
    return vec4(0.0);
  }
  if (l.a >= 1.0 && l.r < 0.0) {
    return e;
  }
  float a = labelledAlpha(e.a, l);
  vec3 c = l.r >= 0.0 ? l.rgb : (assoc ? (e.a > 0.0 ? e.rgb / e.a : vec3(0.0)) : e.rgb);
  return vec4(assoc ? c * a : c, a);
#endif
}
#endif

vec4 classify(vec3 tc) {
#if MIX_PACKED
  gPacked = packedAt(tc);
  float s = gPacked[uPick.x];
#else
  float s = volumeAt(tc);
#endif
  vec4 e;
#if GRADIENT_TF
  gDifferences = differencesAt(tc);
  e = classify2D(s, gDifferences);
#else
  // The texture unit's filtered 1D lookup: on llvmpipe faster than two texelFetch and a mix
  // (docs/performance.md).
  e = finite(s) ? texture(uTable, s * uTableMap.z * uTableMap.x + uTableMap.y) : vec4(0.0);
#endif
#if MIX_CHANNELS > 0
  e = mixChannels(e, tc);
#endif
#if LABELS && ASSOCIATED
  // A sample the TF leaves transparent stays so under any label (C = Ĉ·0): no label fetched.
  if (e.a > 0.0) {
    e = labelled(e, labelEntry(tc), true);
  }
#elif LABELS
  e = labelled(e, labelEntry(tc), false);
#endif
  return e;
}
