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

vec4 classify(vec3 tc) {
  float s = volumeAt(tc);
#if GRADIENT_TF
  gDifferences = differencesAt(tc);
  return classify2D(s, gDifferences);
#else
  // The texture unit's filtered 1D lookup: on llvmpipe faster than two texelFetch and a mix
  // (docs/performance.md).
  return finite(s) ? texture(uTable, s * uTableMap.z * uTableMap.x + uTableMap.y) : vec4(0.0);
#endif
}
