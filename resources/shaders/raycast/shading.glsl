// raycast.frag, shading: Blinn-Phong gradient shading (SHADING): a headlight, or the light of SHADOWS.

#if MIX_CHANNELS > 0 && SHADING
// The differences of the channel mixChannels found strongest at tc, in channel 0's texture
// values. Each channel is fetched under a constant index: a sampler array may only be indexed by
// a value that every pixel of a draw shares.
vec3 mixedDifferencesAt(vec3 tc) {
  vec3 d = gShadeChannel == 0 ? differencesAt(tc) : vec3(0.0);
  for (int i = 0; i < MIX_CHANNELS; ++i) {
    if (gShadeChannel == i + 1) {
      d = vec3(channelAt(i, tc + vec3(uVoxel.x, 0, 0)) - channelAt(i, tc - vec3(uVoxel.x, 0, 0)),
               channelAt(i, tc + vec3(0, uVoxel.y, 0)) - channelAt(i, tc - vec3(0, uVoxel.y, 0)),
               channelAt(i, tc + vec3(0, 0, uVoxel.z)) - channelAt(i, tc - vec3(0, 0, uVoxel.z))) *
          uChannelGrad[i];
    }
  }
  return d;
}
#endif

// `lit` scales the light's diffuse and specular terms (T_L·P with shadows, else 1); the ambient
// term is not shadowed.
vec3 shade(vec3 tc, vec3 c, float a, vec3 rd, float lit) {
#if ASSOCIATED
  // A transparent sample's associated colour is 0 and its highlight is weighted by 0: the shaded
  // colour is 0 without the six gradient fetches.
  if (a <= 0.0) {
    return vec3(0.0);
  }
#endif
#if GRADIENT_TF
  // classify() took these differences at this sample: no second six fetches.
  vec3 g = gDifferences * uGradScale;
#elif MIX_CHANNELS > 0 && SHADING
  vec3 g = mixedDifferencesAt(tc) * uGradScale;
#else
  vec3 g = differencesAt(tc) * uGradScale;
#endif
  float len = length(g);
  if (!(len >= 1e-8) || isinf(len)) {  // also NaN: a neighbour that is not a number
    return c * uPhong.x;
  }
  // The normal points against the gradient (toward lower values); two-sided, as for a boundary
  // seen from either side. Without shadows the light comes from the eye.
  vec3 n = -g / len;
#if SHADOWS
  vec3 l = uLight;
#else
  vec3 l = -rd;
#endif
  float ndl = abs(dot(n, l));
  vec3 h = normalize(l - rd);
  float ndh = abs(dot(n, h));
  float spec = pow(ndh, uPhong.w) * uPhong.z;
  // With associated colours the highlight is weighted by the sample opacity like the colour.
  float w = ASSOCIATED != 0 ? a : 1.0;
  return c * (uPhong.x + uPhong.y * ndl * lit) + vec3(spec * w * lit);
}
