// raycast.frag, light pass: The light volume of the interactive shadow mode (LIGHT_PASS, a compute shader).
//
// T_L on a grid aligned with the light (light_volume.h): its w axis points toward the light, so
// each column of texels lies on one ray toward the light, and one invocation marches it from
// the light's side, carrying T down the column: T_L(x) = T_L(x + s_w ℓ) · Π (1 − α_i)^(s_w/(k Δt)),
// the k samples α_i classified as the camera's (shadowAlpha) at the midpoints of k equal parts
// of the texel's length s_w, nothing outside the crop. No value is interpolated on the way, so a
// shadow's edge is as sharp as the grid; the render filters the grid once (lightAt).

#if LIGHT_PASS
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(r16f, binding = 0) uniform writeonly image3D uLightOut;
layout(location = 0) uniform ivec4 uLightGrid;  // texels along u, v, w; samples k per texel
layout(location = 1) uniform vec3 uStepU;       // one texel along u, box frame
layout(location = 2) uniform vec3 uStepV;
layout(location = 3) uniform vec3 uStepW;       // one texel toward the light
layout(location = 4) uniform vec3 uCorner;      // the centre of texel (0, 0, 0)

// The opacity at p (box frame): 0 outside the crop box, and inside the box the inverse crop cuts.
float clippedAlpha(vec3 p) {
  bool inside = all(greaterThanEqual(p, uClipLo)) && all(lessThanEqual(p, uClipHi));
#if CROP_INVERSE
  inside = inside && !(all(greaterThan(p, uCutLo)) && all(lessThan(p, uCutHi)));
#endif
  return inside ? shadowAlpha(p / uExtent + 0.5) : 0.0;
}

// T over [p, p + f uStepW] (f = 0.5 for the top texel's half, else 1).
float segment(vec3 p, float f) {
  int k = uLightGrid.w;
  float e = f * length(uStepW) / (float(k) * uDt);
  float T = 1.0;
  for (int i = 0; i < k; ++i) {
    T *= pow(1.0 - clippedAlpha(p + uStepW * (f * (float(i) + 0.5) / float(k))), e);
  }
  return T;
}

void main() {
  ivec2 uv = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(uv, uLightGrid.xy))) {
    return;
  }
  vec3 base = uCorner + float(uv.x) * uStepU + float(uv.y) * uStepV;
  int top = uLightGrid.z - 1;
  // The top texel's centre lies half a texel inside the grid, whose face the box touches at most.
  float T = segment(base + float(top) * uStepW, 0.5);
  imageStore(uLightOut, ivec3(uv, top), vec4(T));
  for (int w = top - 1; w >= 0; --w) {
    T *= segment(base + float(w) * uStepW, 1.0);
    imageStore(uLightOut, ivec3(uv, w), vec4(T));
  }
}
#endif
