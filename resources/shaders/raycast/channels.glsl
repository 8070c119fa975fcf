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

// The optical depth κ·Δt̃ = −ln(1 − a) of a step of opacity a: its series where 1 − a would round
// the digits away, and a finite depth for an opaque step.
float opticalDepth(float a) {
  return a < 1e-3 ? a * (1.0 + a * (0.5 + a * (1.0 / 3.0))) : -log(max(1.0 - a, 1e-30));
}

// The channel whose κ was largest at the sample mixed last (0: uVolume's): shading takes its
// normal from that channel's gradient.
int gShadeChannel = 0;

// The channels at tc as media in one space (docs/model.md, Channels): their extinctions add, and
// the emitted colour is the κ-weighted mean of their colours. e0 is channel 0's classification.
// Each table is baked with opacity correction (and association) as uTable is, so the step's
// transmittance is the product of the channels' and the weights κ_k / κ are their optical depths'
// shares: the mixture's opacity at the reference step, corrected, without a second correction.
vec4 mixChannels(vec4 e0, vec3 tc) {
  float keep = 1.0 - e0.a;
  float tau = opticalDepth(e0.a);
  float strongest = tau;
  gShadeChannel = 0;
  vec3 sum = tau * (ASSOCIATED != 0 ? (e0.a > 0.0 ? e0.rgb / e0.a : vec3(0.0)) : e0.rgb);
  for (int i = 0; i < MIX_CHANNELS; ++i) {
    float s = channelAt(i, tc);
    vec4 m = uChannelMap[i];
    vec4 e = !isnan(s) && !isinf(s) ? texture(uChannelTable[i], s * m.z * m.x + m.y) : vec4(0.0);
    float t = opticalDepth(e.a);
    keep *= 1.0 - e.a;
    sum += t * (ASSOCIATED != 0 ? (e.a > 0.0 ? e.rgb / e.a : vec3(0.0)) : e.rgb);
    tau += t;
    if (t > strongest) {
      strongest = t;
      gShadeChannel = i + 1;
    }
  }
  float a = 1.0 - keep;
  vec3 c = tau > 0.0 ? sum / tau : vec3(0.0);
  return vec4(ASSOCIATED != 0 ? c * a : c, a);
}
#endif
