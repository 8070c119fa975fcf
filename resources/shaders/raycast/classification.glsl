// raycast.frag, classification: Post-classification: the sample looked up in the baked TF table.

vec4 classify(vec3 tc) {
  float s = volumeAt(tc);
  // The texture unit's filtered 1D lookup: on llvmpipe faster than two texelFetch and a mix
  // (docs/performance.md).
  return finite(s) ? texture(uTable, s * uTableMap.z * uTableMap.x + uTableMap.y) : vec4(0.0);
}
