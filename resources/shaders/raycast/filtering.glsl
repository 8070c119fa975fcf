// raycast.frag, filtering: Jitter's per-pixel hash and the exact trilinear filter (cell-centred, in float).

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
