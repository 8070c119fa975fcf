// raycast.frag, channels: The physical mix of a multi-channel volume (MIX_CHANNELS > 0).

#if MIX_CHANNELS > 0
// Channel i + 1's value at tc (channel 0 is uVolume), filtered as uVolume is.
float channelAt(int i, vec3 tc) {
#if EXACT_FILTERING
  ivec3 size = textureSize(uChannel[i], 0);
  vec3 x = clamp(tc * vec3(size) - 0.5, vec3(0.0), vec3(size - 1));
  return cellTrilinear(uChannel[i], ivec3(0), x, size);
#else
  return texture(uChannel[i], tc).r;
#endif
}

#if MIX_PACKED
// Every mixed channel at tc in one fetch, filtered as uVolume is (classify() keeps it for
// mixChannels()).
vec4 gPacked = vec4(0.0);
vec4 packedAt(vec3 tc) {
#if EXACT_FILTERING
  ivec3 size = textureSize(uPacked, 0);
  vec3 x = clamp(tc * vec3(size) - 0.5, vec3(0.0), vec3(size - 1));
  vec3 base = floor(x);
  vec3 f = x - base;
  ivec3 i0 = ivec3(base);
  ivec3 i1 = min(i0 + 1, size - 1);
  vec4 c00 = mix(texelFetch(uPacked, i0, 0), texelFetch(uPacked, ivec3(i1.x, i0.y, i0.z), 0), f.x);
  vec4 c10 = mix(texelFetch(uPacked, ivec3(i0.x, i1.y, i0.z), 0),
                 texelFetch(uPacked, ivec3(i1.x, i1.y, i0.z), 0), f.x);
  vec4 c01 = mix(texelFetch(uPacked, ivec3(i0.x, i0.y, i1.z), 0),
                 texelFetch(uPacked, ivec3(i1.x, i0.y, i1.z), 0), f.x);
  vec4 c11 = mix(texelFetch(uPacked, ivec3(i0.x, i1.y, i1.z), 0), texelFetch(uPacked, i1, 0), f.x);
  return mix(mix(c00, c10, f.y), mix(c01, c11, f.y), f.z);
#else
  return texture(uPacked, tc);
#endif
}
#endif

// −ln(1 − a) / a for a step of opacity a, the ratio of its optical depth κ·Δt̃ to its opacity:
// log(u)/(u − 1) with u = 1 − a rounded, which stays accurate to float rounding however small a
// is (Goldberg 1991: the error of rounding u cancels), and 1 at a = 0; an opaque step a depth
// of 69 (e^−69 ≈ 1e−30).
float depthPerOpacity(float a) {
  float u = 1.0 - a;
  return u == 1.0 ? 1.0 : log(max(u, 1e-30)) / (u - 1.0);
}

#if SHADING
// The channel whose κ was largest at the sample mixed last (0: uVolume's): shading takes its
// normal from that channel's gradient.
int gShadeChannel = 0;
#endif

// The channels at tc as media in one space (docs/model.md, Channels): their extinctions add, and
// the emitted colour is the κ-weighted mean of their colours. e0 is channel 0's classification.
// Each table is baked with opacity correction (and association) as uTable is, so the step's
// transmittance is the product of the channels' and the weights κ_k / κ are their optical depths'
// shares: the mixture's opacity at the reference step, corrected, without a second correction.
// With associated colours e.rgb = Ĉ·Ã, so Ĉ·τ = e.rgb·(τ/Ã): no division by Ã.
vec4 mixChannels(vec4 e0, vec3 tc) {
  float keep = 1.0 - e0.a;
  float r = depthPerOpacity(e0.a);
  float tau = e0.a * r;
  vec3 sum = ASSOCIATED != 0 ? e0.rgb * r : e0.rgb * tau;
#if SHADING
  float strongest = tau;
  gShadeChannel = 0;
#endif
  for (int i = 0; i < MIX_CHANNELS; ++i) {
#if MIX_PACKED
    float s = gPacked[uPick[i + 1]];
#elif MIX_FUSED
    // A volume joined from another file: sampled at this place in its own texture coordinates,
    // and nothing outside its own box.
    vec3 own = (uChannelMatrix[i] * vec4(tc, 1.0)).xyz;
    bool inside = all(greaterThanEqual(own, vec3(0.0))) && all(lessThanEqual(own, vec3(1.0)));
    float s = inside ? channelAt(i, own) : uintBitsToFloat(0x7fc00000u);
#else
    float s = channelAt(i, tc);
#endif
    vec4 m = uChannelMap[i];
    vec4 e = !isnan(s) && !isinf(s) ? texture(uChannelTable[i], s * m.z * m.x + m.y) : vec4(0.0);
    float ri = depthPerOpacity(e.a);
    float t = e.a * ri;
    keep *= 1.0 - e.a;
    sum += ASSOCIATED != 0 ? e.rgb * ri : e.rgb * t;
    tau += t;
#if SHADING
    if (t > strongest && uChannelGrad[i] != 0.0) {
      strongest = t;
      gShadeChannel = i + 1;
    }
#endif
  }
  float a = 1.0 - keep;
  vec3 c = tau > 0.0 ? sum * (1.0 / tau) : vec3(0.0);
  return vec4(ASSOCIATED != 0 ? c * a : c, a);
}
#endif
