#version 450 core
// Emission-absorption ray caster (DESIGN.md §1). Each fragment marches the ray of its pixel through
// the box [-extent/2, extent/2]. Segment k covers [t0 + k dt, t0 + (k+1) dt]; its sample is taken at
// the midpoint (or a jittered offset); the last, partial segment of fraction f is composited with
// opacity 1 - (1 - A)^f, so a homogeneous box renders exactly at any step. The TF table holds
// (C, A) per entry, baked on the CPU with opacity correction and association already applied.

layout(binding = 0) uniform sampler3D uVolume;
layout(binding = 1) uniform sampler1D uTable;

layout(std430, binding = 0) buffer Counters {
  uint samplesLo;
  uint samplesHi;
  uint rays;
};

uniform vec3 uExtent;
uniform vec3 uEye;
uniform vec3 uRight;
uniform vec3 uUp;
uniform vec3 uForward;
uniform float uHalfHeight;
uniform float uAspect;
uniform bool uOrtho;
uniform vec4 uViewport;      // x, y, width, height in framebuffer pixels

uniform float uDt;           // step in world units
uniform vec2 uTableMap;      // table coordinate = texture value * x + y
uniform int uMode;           // 0 composite, 1 maximum intensity
uniform bool uBackToFront;
uniform bool uEarlyTermination;
uniform float uErtThreshold;
uniform bool uAssociated;
uniform bool uJitter;
uniform bool uCount;
uniform vec3 uBackground;

uniform bool uShading;
uniform vec4 uPhong;         // ambient, diffuse, specular, shininess
uniform vec3 uVoxel;         // one texel in texture coordinates (for gradients)
uniform vec3 uGradScale;     // texture-value gradient to data units per world unit

out vec4 fragColor;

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

vec4 classify(vec3 tc) {
  float s = texture(uVolume, tc).r;
  return texture(uTable, s * uTableMap.x + uTableMap.y);
}

vec3 shade(vec3 tc, vec3 c, float a, vec3 rd) {
  vec3 g = vec3(texture(uVolume, tc + vec3(uVoxel.x, 0, 0)).r - texture(uVolume, tc - vec3(uVoxel.x, 0, 0)).r,
                texture(uVolume, tc + vec3(0, uVoxel.y, 0)).r - texture(uVolume, tc - vec3(0, uVoxel.y, 0)).r,
                texture(uVolume, tc + vec3(0, 0, uVoxel.z)).r - texture(uVolume, tc - vec3(0, 0, uVoxel.z)).r);
  g *= uGradScale;
  float len = length(g);
  if (len < 1e-8) {
    return c * uPhong.x;
  }
  // Headlight: the light comes from the eye. The normal points against the gradient (toward lower
  // values); two-sided, as for a boundary seen from either side.
  vec3 n = -g / len;
  vec3 l = -rd;
  float ndl = abs(dot(n, l));
  vec3 h = normalize(l - rd);
  float ndh = abs(dot(n, h));
  float spec = pow(ndh, uPhong.w) * uPhong.z;
  // With associated colours the highlight is weighted by the sample opacity like the colour.
  float w = uAssociated ? a : 1.0;
  return c * (uPhong.x + uPhong.y * ndl) + vec3(spec * w);
}

void main() {
  vec2 pixel = gl_FragCoord.xy - uViewport.xy;
  vec2 ndc = pixel / uViewport.zw * 2.0 - 1.0;
  vec2 s = vec2(ndc.x * uAspect, ndc.y) * uHalfHeight;
  vec3 ro;
  vec3 rd;
  if (uOrtho) {
    ro = uEye + uRight * s.x + uUp * s.y;
    rd = uForward;
  } else {
    ro = uEye;
    rd = normalize(uForward + uRight * s.x + uUp * s.y);
  }

  // Analytic slab clipping against the box.
  vec3 inv = 1.0 / rd;
  vec3 ta = (-0.5 * uExtent - ro) * inv;
  vec3 tb = (0.5 * uExtent - ro) * inv;
  vec3 tmin = min(ta, tb);
  vec3 tmax = max(ta, tb);
  float t0 = max(max(tmin.x, tmin.y), tmin.z);
  float t1 = min(min(tmax.x, tmax.y), tmax.z);
  if (!uOrtho) {
    t0 = max(t0, 0.0);
  }
  if (!(t1 > t0)) {
    fragColor = vec4(uBackground, 0.0);
    return;
  }

  float segments = (t1 - t0) / uDt;
  // Rounding must not turn an exact multiple into one more sliver of a segment.
  int n = max(int(ceil(segments - 1e-4)), 1);
  float lastFraction = clamp(segments - float(n - 1), 1e-6, 1.0);
  float offset = uJitter ? hash(gl_FragCoord.xy) : 0.5;
  vec3 invExtent = 1.0 / uExtent;

  vec3 C = vec3(0.0);
  float A = 0.0;
  int taken = 0;
  bool ert = uEarlyTermination && !uBackToFront && uErtThreshold < 1.0;

  if (uMode == 1) {
    // Maximum intensity projection: the largest classified sample along the ray, as an opaque-less
    // lookup (no compositing).
    float best = -1e30;
    for (int k = 0; k < n; ++k) {
      float len = (k == n - 1) ? lastFraction : 1.0;
      float t = t0 + (float(k) + offset * len) * uDt;
      vec3 tc = (ro + rd * t) * invExtent + 0.5;
      best = max(best, texture(uVolume, tc).r);
      ++taken;
    }
    vec4 e = texture(uTable, best * uTableMap.x + uTableMap.y);
    vec3 c = uAssociated ? e.rgb : e.rgb * e.a;
    C = c;
    A = e.a;
  } else {
    for (int i = 0; i < n; ++i) {
      int k = uBackToFront ? n - 1 - i : i;
      float len = (k == n - 1) ? lastFraction : 1.0;
      float t = t0 + (float(k) + offset * len) * uDt;
      vec3 tc = (ro + rd * t) * invExtent + 0.5;
      vec4 e = classify(tc);
      ++taken;
      float a = e.a;
      vec3 c = e.rgb;
      if (len < 1.0) {
        float af = 1.0 - pow(1.0 - a, len);
        // Associated: C = Ĉ·A is recomputed for the shorter segment; the ratio tends to len as a -> 0.
        if (uAssociated) {
          c *= (a > 1e-6) ? af / a : len;
        }
        a = af;
      }
      if (a <= 0.0 && uAssociated) {
        continue;
      }
      if (uShading) {
        c = shade(tc, c, a, rd);
      }
      if (uBackToFront) {
        C = c + (1.0 - a) * C;
        A = a + (1.0 - a) * A;
      } else {
        C += (1.0 - A) * c;
        A += (1.0 - A) * a;
        if (ert && A >= uErtThreshold) {
          break;
        }
      }
    }
  }

  if (uCount) {
    uint old = atomicAdd(samplesLo, uint(taken));
    if (old + uint(taken) < old) {
      atomicAdd(samplesHi, 1u);
    }
    atomicAdd(rays, 1u);
  }
  fragColor = vec4(C + (1.0 - A) * uBackground, A);
}
