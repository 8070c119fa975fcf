// Shader variant keys: one bit per compile-time switch of raycast.frag.
#include "renderer/render/shader_variant.h"

#include <algorithm>
#include <initializer_list>
#include <set>

#include "renderer/render/classification.h"

namespace tfs {

namespace {
enum Bit : std::uint32_t {
  kExact = 1u << 0,
  kShading = 1u << 1,
  kBackToFront = 1u << 2,
  kEarlyTermination = 1u << 3,
  kJitter = 1u << 4,
  kMip = 1u << 5,
  kAssociated = 1u << 6,
  kOrtho = 1u << 7,
  kCount = 1u << 8,
  kSkipping = 1u << 9,
  kLongRays = 1u << 10,
  kCeiling = 1u << 11,
  kBricked = 1u << 12,
  kPreIntegrated = 1u << 16,
  kFloatVolume = 1u << 17,
  kCropInverse = 1u << 18,
  kGradientTf = 1u << 19,
  kShadows = 1u << 20,
  kShadowVolume = 1u << 21,
  kLightPass = 1u << 22,
  kShadowNear = 1u << 23,
  kLabels = 1u << 24,
  kLabelFactors = 1u << 25,
  kMixFused = 1u << 28,
  kMixPacked = 1u << 29,
  kPaged = 1u << 30,
};
// Bits 13..15 of a key: the number of atlases of a bricked volume, less one.
constexpr int kAtlasShift = 13;
// Bits 26..27: the channels mixed with the volume's own in the physical mix (0..3).
constexpr int kMixShift = 26;

struct ShaderSwitch {
  const char* define;
  Bit bit;
};
constexpr ShaderSwitch kSwitches[] = {{"EXACT_FILTERING", kExact},
                                      {"SHADING", kShading},
                                      {"BACK_TO_FRONT", kBackToFront},
                                      {"EARLY_TERMINATION", kEarlyTermination},
                                      {"JITTER", kJitter},
                                      {"MIP", kMip},
                                      {"ASSOCIATED", kAssociated},
                                      {"ORTHO", kOrtho},
                                      {"COUNT_SAMPLES", kCount},
                                      {"SKIPPING", kSkipping},
                                      {"LONG_RAYS", kLongRays},
                                      {"CEILING", kCeiling},
                                      {"BRICKED", kBricked},
                                      {"PREINTEGRATED", kPreIntegrated},
                                      {"FLOAT_VOLUME", kFloatVolume},
                                      {"CROP_INVERSE", kCropInverse},
                                      {"GRADIENT_TF", kGradientTf},
                                      {"SHADOWS", kShadows},
                                      {"SHADOW_VOLUME", kShadowVolume},
                                      {"LIGHT_PASS", kLightPass},
                                      {"SHADOW_NEAR", kShadowNear},
                                      {"LABELS", kLabels},
                                      {"LABEL_FACTORS", kLabelFactors},
                                      {"MIX_FUSED", kMixFused},
                                      {"MIX_PACKED", kMixPacked},
                                      {"PAGED", kPaged}};

int atlasesOf(std::uint32_t key) { return static_cast<int>((key >> kAtlasShift) & 7u) + 1; }
int mixChannelsOf(std::uint32_t key) { return static_cast<int>((key >> kMixShift) & 3u); }
}  // namespace

ShaderInputs shaderInputsFor(const RenderSettings& settings) {
  ShaderInputs in;
  in.exactFiltering = settings.exactFiltering;
  in.shading = settings.shading.enabled;
  in.mip = settings.mode == RenderMode::MaximumIntensity;
  in.backToFront = settings.compositing == Compositing::BackToFront;
  in.earlyTermination = settings.earlyTermination;
  in.ertBelowOne = settings.ertThreshold < 1.0;
  in.jitter = settings.jitter;
  in.associated = settings.associated;
  in.skipping = settings.emptySpaceSkipping;
  in.preIntegrated = preIntegrated(settings);
  in.cropInverse = settings.cropInverse && settings.crop.has_value();
  in.shadows = settings.shadows.enabled;
  in.shadowVolume = settings.shadows.mode == ShadowMode::Volume;
  return in;
}

std::uint32_t shaderKey(const ShaderInputs& in) {
  const bool mip = in.mip;
  const bool btf = in.backToFront;
  std::uint32_t key = 0;
  // Exact filtering: the shader's own trilinear, unless the texture unit is exact here (then the
  // 16-bit texture it filters gives the same values, twice as fast) and the volume is one texture.
  // Bricks are filtered in the shader: the texture unit's coordinate arithmetic at atlas scale
  // would differ from the unbricked image in the 5th digit.
  key |= in.exactFiltering && (!in.unitExact || in.bricked || in.paged) ? kExact : 0u;
  key |= in.shading && !mip ? kShading : 0u;
  key |= btf && !mip ? kBackToFront : 0u;
  // The ceiling's opacity stays 0: its termination test could never stop a ray, only cost time.
  key |=
      in.earlyTermination && !btf && !mip && in.ertBelowOne && !in.ceiling ? kEarlyTermination : 0u;
  // Pre-integrated segments run from end to end: no sample offset to jitter.
  key |= in.jitter && !(in.preIntegrated && !mip && !in.ceiling) ? kJitter : 0u;
  key |= mip ? kMip : 0u;
  key |= in.associated && !mip ? kAssociated : 0u;
  key |= in.orthographic ? kOrtho : 0u;
  key |= in.countSamples ? kCount : 0u;
  key |= in.longRays ? kLongRays : 0u;
  key |= in.skipping && in.associated && !btf && !mip && !in.paged ? kSkipping : 0u;
  key |= in.ceiling && !mip ? kCeiling : 0u;
  key |= in.preIntegrated && !mip && !in.ceiling ? kPreIntegrated : 0u;
  key |= in.floatVolume ? kFloatVolume : 0u;
  key |= in.cropInverse ? kCropInverse : 0u;
  // Pre-integration has no 2D table (the caster refuses the pair before it gets here); the
  // ceiling classifies nothing.
  key |= in.gradientTf && !(in.preIntegrated && !mip) && !(in.ceiling && !mip) ? kGradientTf : 0u;
  // MIP lights nothing; the ceiling classifies nothing (pre-integration with shadows is refused
  // before a key is asked for).
  key |= in.shadows && !mip && !in.ceiling ? kShadows : 0u;
  key |= (key & kShadows) != 0u && in.shadowVolume ? kShadowVolume : 0u;
  key |= (key & kShadowVolume) != 0u && in.shadowNear ? kShadowNear : 0u;
  // The ceiling classifies nothing.
  key |= in.labels && !(in.ceiling && !mip) ? kLabels : 0u;
  key |= (key & kLabels) != 0u && in.labelFactors ? kLabelFactors : 0u;
  // The physical mix composites (MIP and the ceiling classify no mixture).
  if (in.mixChannels > 0 && !mip && !in.ceiling) {
    key |= static_cast<std::uint32_t>(std::clamp(in.mixChannels, 0, 3)) << kMixShift;
    key |= in.mixFused ? kMixFused : 0u;
    key |= in.mixPacked && !in.mixFused ? kMixPacked : 0u;
  }
  if (in.paged) {
    key |= kPaged;
  } else if (in.bricked) {
    const auto atlases = static_cast<std::uint32_t>(std::clamp(in.atlases, 1, 8));
    key |= kBricked | ((atlases - 1) << kAtlasShift);
  }
  return key;
}

bool keyUsesPreIntegration(std::uint32_t key) { return (key & kPreIntegrated) != 0u; }
bool keyUsesLightVolume(std::uint32_t key) { return (key & kShadowVolume) != 0u; }
bool keyIsLightPass(std::uint32_t key) { return (key & kLightPass) != 0u; }

std::uint32_t lightPassKey(std::uint32_t renderKey) {
  // What the light pass's classification (shadowAlpha) and clipping read, and nothing else.
  constexpr std::uint32_t kAtlasBits = 7u << kAtlasShift;
  const std::uint32_t kept = kExact | kBricked | kAtlasBits | kFloatVolume | kCropInverse |
                             kGradientTf | kShadows | kLabels | kLabelFactors;
  return (renderKey & kept) | kLightPass;
}

std::string shaderDefines(std::uint32_t key) {
  std::string text;
  for (const ShaderSwitch& sw : kSwitches) {
    text += "#define " + std::string(sw.define) + ((key & sw.bit) != 0 ? " 1\n" : " 0\n");
  }
  text += "#define ATLASES " + std::to_string(atlasesOf(key)) + "\n";
  text += "#define MIX_CHANNELS " + std::to_string(mixChannelsOf(key)) + "\n";
  return text;
}

std::string describeShaderKey(std::uint32_t key) {
  std::string text;
  for (const ShaderSwitch& sw : kSwitches) {
    if ((key & sw.bit) != 0) {
      text += std::string(text.empty() ? "" : " ") + sw.define;
    }
  }
  if ((key & kBricked) != 0) {
    text += " ATLASES=" + std::to_string(atlasesOf(key));
  }
  if (mixChannelsOf(key) > 0) {
    text +=
        std::string(text.empty() ? "" : " ") + "MIX_CHANNELS=" + std::to_string(mixChannelsOf(key));
  }
  return text.empty() ? "(no switches)" : text;
}

std::vector<std::uint32_t> commonShaderKeys(const ShaderInputs& base) {
  std::vector<std::uint32_t> keys{shaderKey(base)};
  for (int i = 0; i < 7; ++i) {
    ShaderInputs in = base;
    in.shading = i == 0;
    in.backToFront = i == 1;
    in.mip = i == 2;
    in.preIntegrated = i == 3;
    in.jitter = i == 4;
    in.associated = i != 5;
    in.orthographic = i == 6;
    const std::uint32_t key = shaderKey(in);
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      keys.push_back(key);
    }
  }
  // Volume shadows, unshaded and shaded: the full image, the preview (texture-unit filtering, no
  // near samples) and their light passes, so that turning shadows on or orbiting with them
  // first does not wait on a compile.
  for (const bool shaded : {false, true}) {
    for (const bool preview : {false, true}) {
      ShaderInputs in = base;
      in.shadows = true;
      in.shadowVolume = true;
      in.shading = shaded;
      in.shadowNear = !preview;
      in.exactFiltering = !preview;
      for (const std::uint32_t key : {shaderKey(in), lightPassKey(shaderKey(in))}) {
        if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
          keys.push_back(key);
        }
      }
    }
  }
  return keys;
}

namespace {
using Switch = bool ShaderInputs::*;

/// Every combination of `switches` on `base`, each handed to `add`.
template <typename F>
void eachCombination(const ShaderInputs& base, std::initializer_list<Switch> switches, F add) {
  for (std::uint32_t bits = 0; bits < (1u << switches.size()); ++bits) {
    ShaderInputs in = base;
    std::uint32_t i = 0;
    for (const Switch s : switches) {
      in.*s = (bits >> i++ & 1u) != 0;
    }
    add(in);
  }
}
/// The physical mix: three further channels with each switch its code meets (shading, the
/// strongest channel's normal; the order; association; labels), one and two over the default,
/// and three with the independent switches all on, shaded or not.
template <typename F>
void insertMixKeys(const ShaderInputs& plain, const ShaderInputs& allOn, F insert) {
  using S = ShaderInputs;
  ShaderInputs mixed = plain;
  mixed.mixChannels = 3;
  eachCombination(mixed, {&S::shading, &S::backToFront, &S::associated, &S::labels, &S::skipping},
                  insert);
  for (int channels = 1; channels <= 2; ++channels) {
    mixed.mixChannels = channels;
    insert(mixed);
  }
  ShaderInputs mixedAllOn = allOn;
  mixedAllOn.mixChannels = 3;
  eachCombination(mixedAllOn, {&S::shading}, insert);
  // The channels from one packed texture, with each switch its code meets.
  ShaderInputs packed = plain;
  packed.mixChannels = 3;
  packed.mixPacked = true;
  eachCombination(packed, {&S::shading, &S::backToFront, &S::exactFiltering}, insert);
  // A fused channel (its own grid), shaded or not, in both orders.
  ShaderInputs fused = plain;
  fused.mixChannels = 1;
  fused.mixFused = true;
  eachCombination(fused, {&S::shading, &S::backToFront}, insert);
}
/// A streamed volume's page-table sampling, with each switch that samples differently around it
/// (gradients, MIP, order, pre-integrated segments, float voxels, the texture unit), and with the
/// independent switches all on.
template <typename F>
void insertPagedKeys(const ShaderInputs& plain, const ShaderInputs& allOn, F insert) {
  using S = ShaderInputs;
  ShaderInputs paged = plain;
  paged.paged = true;
  eachCombination(paged,
                  {&S::shading, &S::mip, &S::backToFront, &S::preIntegrated, &S::floatVolume,
                   &S::exactFiltering},
                  insert);
  ShaderInputs pagedAllOn = allOn;
  pagedAllOn.paged = true;
  insert(pagedAllOn);
}
}  // namespace

std::vector<std::uint32_t> shaderKeysToCheck() {
  using S = ShaderInputs;
  std::set<std::uint32_t> keys;
  const auto insert = [&keys](const ShaderInputs& in) { keys.insert(shaderKey(in)); };
  // The shaping switches: every combination of the inputs, reduced by shaderKey's own rules,
  // once with the independent switches all off and once all on.
  const std::initializer_list<Switch> shaping{
      &S::bricked,     &S::shading, &S::mip,        &S::backToFront, &S::earlyTermination,
      &S::ertBelowOne, &S::ceiling, &S::associated, &S::skipping,    &S::preIntegrated};
  ShaderInputs allOff;
  for (const Switch s : {&S::exactFiltering, &S::jitter, &S::orthographic, &S::countSamples,
                         &S::longRays, &S::floatVolume, &S::cropInverse}) {
    allOff.*s = false;
  }
  ShaderInputs allOn = allOff;
  for (const Switch s : {&S::exactFiltering, &S::jitter, &S::orthographic, &S::countSamples,
                         &S::longRays, &S::floatVolume, &S::cropInverse}) {
    allOn.*s = true;
  }
  allOn.atlases = 8;
  eachCombination(allOff, shaping, insert);
  eachCombination(allOn, shaping, insert);
  // Each independent switch alone over the default variant (and each atlas count).
  const ShaderInputs plain;
  for (const Switch s : {&S::exactFiltering, &S::jitter, &S::orthographic, &S::countSamples,
                         &S::longRays, &S::floatVolume, &S::cropInverse}) {
    ShaderInputs in = plain;
    in.*s = !(plain.*s);
    insert(in);
  }
  // The 2D classification with each switch it meets in its code: shading (which shares its
  // gradient), MIP (which classifies once), the order, skipping, bricks, floats.
  ShaderInputs gradient = plain;
  gradient.gradientTf = true;
  eachCombination(
      gradient, {&S::shading, &S::mip, &S::backToFront, &S::skipping, &S::bricked, &S::floatVolume},
      insert);
  // Shadows with each switch their code meets: shading (the lit terms), the order, the 2D
  // classification (its own differences per shadow sample), bricks, the inverse crop.
  ShaderInputs lit = plain;
  lit.shadows = true;
  eachCombination(lit, {&S::shading, &S::backToFront, &S::gradientTf, &S::bricked, &S::cropInverse},
                  insert);
  // The light volume read with shading, order, the 2D classification and (previews) without its
  // near texel's samples; its light pass (a compute program) over each storage, classification
  // and crop it samples.
  ShaderInputs volume = lit;
  volume.shadowVolume = true;
  eachCombination(volume, {&S::shading, &S::backToFront, &S::gradientTf, &S::shadowNear}, insert);
  eachCombination(volume, {&S::gradientTf, &S::bricked, &S::cropInverse, &S::floatVolume},
                  [&keys](const ShaderInputs& in) { keys.insert(lightPassKey(shaderKey(in))); });
  // Labels with each switch their code meets: classification (1D, 2D, pre-integrated), MIP,
  // shading, order, skipping, association, bricks, and shadows (exact, and the light volume with
  // its light pass).
  ShaderInputs labelled = plain;
  labelled.labels = true;
  eachCombination(labelled,
                  {&S::shading, &S::mip, &S::backToFront, &S::skipping, &S::associated,
                   &S::gradientTf, &S::bricked},
                  insert);
  labelled.preIntegrated = true;
  insert(labelled);
  labelled.preIntegrated = false;
  labelled.shadows = true;
  insert(labelled);
  labelled.shadowVolume = true;
  eachCombination(labelled, {&S::gradientTf, &S::bricked}, [&keys](const ShaderInputs& in) {
    keys.insert(shaderKey(in));
    keys.insert(lightPassKey(shaderKey(in)));
  });
  insertMixKeys(plain, allOn, insert);
  insertPagedKeys(plain, allOn, insert);
  // Opacity factors (the re-correction of α) where labelledAlpha is called: the 1D and 2D
  // classification, pre-integrated segments, MIP, and the light volume's pass.
  ShaderInputs factors = plain;
  factors.labels = true;
  factors.labelFactors = true;
  eachCombination(factors, {&S::gradientTf, &S::mip}, insert);
  factors.preIntegrated = true;
  insert(factors);
  factors.preIntegrated = false;
  factors.shadows = true;
  factors.shadowVolume = true;
  insert(factors);
  keys.insert(lightPassKey(shaderKey(factors)));
  for (int atlases = 1; atlases <= 8; ++atlases) {
    ShaderInputs in = plain;
    in.bricked = true;
    in.atlases = atlases;
    insert(in);
  }
  return {keys.begin(), keys.end()};
}

}  // namespace tfs
