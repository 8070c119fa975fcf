// The ray caster's shader variants: which compile-time switches of raycast.frag a render needs
// (the key), the #define lines a key stands for, and the keys the variant test compiles. GL-free,
// so that the rule is one function that the caster and the tests share.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/render/render_settings.h"

namespace tfs {

/// What decides a render's variant: its settings, the volume's storage and the context.
struct ShaderInputs {
  bool exactFiltering = true;  ///< the setting
  bool unitExact = false;      ///< the texture unit filters exactly here (then it is used)
  bool bricked = false;
  int atlases = 1;  ///< bricked: 1..8 textures
  bool shading = false;
  bool mip = false;
  bool backToFront = false;
  bool earlyTermination = true;
  bool ertBelowOne = true;  ///< the threshold is below 1 (1 never terminates)
  bool ceiling = false;     ///< the benchmark ceiling mode
  bool jitter = false;
  bool associated = true;
  bool orthographic = false;
  bool countSamples = false;
  bool longRays = false;  ///< more samples per ray than the plain loop's counter holds
  bool skipping = true;
  bool preIntegrated = false;  ///< pre-integrated classification in composite mode
  bool floatVolume = false;
  bool cropInverse = false;   ///< the crop box is cut out (there is one and the setting is on)
  bool gradientTf = false;    ///< the TF classifies by value and gradient (docs/contract.md §6)
  bool shadows = false;       ///< shadows from one light (docs/contract.md §7)
  bool shadowVolume = false;  ///< with shadows: T_L from the light volume (the interactive mode)
  bool shadowNear = true;  ///< the light volume read past its first texel, sampled (not previews)
  bool labels = false;     ///< a label map classifies in mode mask (docs/contract.md §9)
  /// with labels: some label's opacity factor m lies strictly between 0 and 1 (the rest need
  /// no re-correction of α, two pow() a sample fewer)
  bool labelFactors = false;
  /// Channels mixed with the volume's own in the physical mix (docs/model.md, Channels): 0 to 3.
  int mixChannels = 0;
  bool mixFused = false;  ///< some mixed channel lies on its own grid (a volume joined from a file)
  bool mixPacked = false;  ///< the mixed channels come from one packed texture (volume_texture.h)
  /// A multiresolution volume streamed in bricks (paged_layout.h): samples find their brick
  /// through the page table. Not bricked, not skipped.
  bool paged = false;
};

/// The inputs that `settings` decide (the switches); the volume's storage, the context, the
/// projection and the counters keep their defaults, for the caller to fill in.
ShaderInputs shaderInputsFor(const RenderSettings& settings);

/// The variant `in` needs. Switches that cannot matter are off (MIP neither shades nor
/// composites), so that one image never needs two programs.
std::uint32_t shaderKey(const ShaderInputs& in);
/// Whether the variant `key` reads the pre-integration table (which must then be bound).
bool keyUsesPreIntegration(std::uint32_t key);
/// Whether the variant `key` reads the light volume (which must then be built and bound).
bool keyUsesLightVolume(std::uint32_t key);
/// Whether `key` is a light pass (a compute program: light_pass.glsl), not a render.
bool keyIsLightPass(std::uint32_t key);
/// The light pass that builds the light volume `renderKey` reads: the same volume storage,
/// filtering, classification and crop.
std::uint32_t lightPassKey(std::uint32_t renderKey);
/// The #define lines of `key`, one per switch of raycast.frag, and ATLASES.
std::string shaderDefines(std::uint32_t key);
/// The defines of `key` on one line ("SHADING BACK_TO_FRONT ATLASES=2"), for messages.
std::string describeShaderKey(std::uint32_t key);

/// The variants a session is likely to meet on a volume stored as `base` says (its storage and
/// the context): the default settings and each common switch flipped alone (shading,
/// back-to-front, MIP, pre-integration, jitter, non-associated colours, orthographic), and volume
/// shadows (shaded or not, full and preview, with their light passes).
std::vector<std::uint32_t> commonShaderKeys(const ShaderInputs& base);

/// The keys the variant test compiles: every reachable combination of the switches that shape
/// classification and compositing (shading, order, termination, MIP, association, skipping,
/// ceiling, pre-integration, bricks), each once with the independent switches (filtering,
/// jitter, projection, counters, long rays, float volumes, atlases, the inverse crop) all off and
/// once all on, and
/// each independent switch on alone over the default variant, the 2D classification with
/// each combination of shading, MIP, order, skipping, bricks and float volumes, and shadows with
/// each combination of shading, order, the 2D classification, bricks and the inverse crop; the
/// light volume read with each combination of shading, order, the 2D classification and the near
/// texel's samples, and its
/// light pass with each of the 2D classification, bricks, the inverse crop and float volumes;
/// labels with each of shading, MIP, order, skipping, association, pre-integration, the 2D
/// classification, bricks and shadows (and the light pass), and labels with opacity factors
/// with each classification, MIP and the light pass; the physical mix of channels with each
/// combination of shading, order, association and labels; and a streamed volume's page table
/// with each combination of shading, MIP, order, pre-integration, float voxels and filtering.
std::vector<std::uint32_t> shaderKeysToCheck();

}  // namespace tfs
