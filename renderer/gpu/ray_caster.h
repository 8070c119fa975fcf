// The GPU ray caster: one full-screen pass that marches every pixel's ray through the volume with
// the discrete emission-absorption model of docs/contract.md §1. It draws into a framebuffer it is
// handed.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "renderer/gpu/gl.h"
#include "renderer/gpu/light_volume.h"
#include "renderer/gpu/program_cache.h"
#include "renderer/gpu/volume_texture.h"
#include "renderer/render/bricks.h"
#include "renderer/render/camera.h"
#include "renderer/render/classification.h"
#include "renderer/render/empty_space.h"
#include "renderer/render/frame_uniforms.h"
#include "renderer/render/render_settings.h"
#include "renderer/render/shader_variant.h"
#include "renderer/tf/transfer_function.h"
#include "renderer/volume/labels.h"
#include "renderer/volume/volume.h"

namespace tfs {

/// Where to draw: a framebuffer and the pixel rectangle in it that is the image.
/// With `tile` set, only the pixels of the image inside tile (x, y, w, h; image pixels) are drawn,
/// for progressive refinement; the camera is still that of the whole image.
struct Viewport {
  GLuint framebuffer = 0;
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
  bool tiled = false;
  std::array<int, 4> tile{0, 0, 0, 0};
};

struct RenderStats {
  std::uint64_t samples = 0;  ///< volume samples taken, all rays together (when counting is on)
  std::uint64_t rays = 0;     ///< rays that hit the box
  std::uint64_t samplesSkipped = 0;  ///< samples empty-space skipping leapt over
  std::uint64_t raysTerminated = 0;  ///< rays early termination stopped
};

class RayCaster {
 public:
  /// Rays of up to this many samples march in the plain loops; longer ones (a tiny step through a
  /// big box) in loops unrolled kUnroll = 8 times, since llvmpipe stops a shader's loops after
  /// 65535 iterations in all.
  static constexpr double kPlainLoopSamples = 60000.0;
  /// The most samples a ray can take at all (65535 iterations of 8): smaller steps are refused.
  static constexpr double kMaxSamplesPerRay = 65000.0 * 8.0;
  /// The shader loop iterations exact shadows may take per pixel (light.glsl).
  static constexpr double kMaxShadowIterations = 65000.0;
  /// Refuses exact shadows at a step whose shadow rays would exceed kMaxShadowIterations.
  void checkShadowLoops(const RenderSettings& settings) const;
  /// The samples the longest ray through the current volume takes at `step` (voxels).
  double maxSamplesPerRay(double step) const;
  /// The smallest step (voxels) at which no ray through the current volume is cut short.
  double minimumStep() const;

  /// Builds the shaders; needs a current GL 4.5 core context. Throws GlError.
  /// `programs`: the shader variants to share (with a loading thread that prepares them); null:
  /// a cache of its own.
  explicit RayCaster(std::shared_ptr<ProgramCache> programs = nullptr);

  /// Uploads the volume at its native precision (R8, R16, R16_SNORM, R32F), bricked where needed
  /// or asked (makeVolumeTexture). `blocks`: the volume's empty-space block ranges when the
  /// caller computed them already (on a loading thread); computed here when empty. On an error
  /// the caster keeps the volume it had.
  void setVolume(const Volume& volume, BlockRanges blocks = {}, int maxBrick = 0);
  /// setVolume for a caller that needs no CPU copy afterwards (the CLI's render and bench): the
  /// voxels are released as they are uploaded, so the process never holds them twice (on llvmpipe
  /// the texture lives in process memory); `volume.data` is empty afterwards, even on an error.
  void consumeVolume(Volume& volume, int maxBrick = 0);
  /// Takes in a texture made by makeVolumeTexture(volume) (on any context sharing with this one),
  /// and hands back the one it held (empty when none) for a caller to fill again
  /// (refillVolumeTexture): a series played back cycles two textures this way.
  VolumeTexture adoptVolume(const Volume& volume, VolumeTexture texture, BlockRanges blocks = {});
  bool hasVolume() const { return static_cast<bool>(volumeTex_); }

  /// A further channel of a physical mix (docs/model.md, Channels), as another caster holds it:
  /// its volume texture, its table baked for the mix's settings, and their maps.
  struct MixInput {
    GLuint volume = 0;
    GLuint table = 0;
    glm::dvec3 tableMap{1.0, 0.0, 1.0};
    double texToData = 1.0;  ///< texture value to data value, the slope
    std::array<int, 3> dims{0, 0, 0};
    LeapCache::Leaps leaps;  ///< its blocks' leaps for this table (null: none)
    /// A volume joined from another file (its own grid): this caster's texture coordinates to
    /// its own (textureToTexture); it adds nothing outside its box. False: this volume's grid.
    bool fused = false;
    glm::dmat4 toChannel{1.0};
  };
  /// This caster's channel as a further channel of another caster's mix: its table baked for
  /// `tf` and `settings` as render() would bake it, its texture and their maps. Throws InputError
  /// for what the mix cannot carry (a bricked volume, a 2D TF, pre-integration). The handles stay
  /// valid until this caster's next volume or bake.
  MixInput mixInput(const TransferFunction& tf, const RenderSettings& settings);
  /// The further channels (at most 3) that the renders which follow mix with this caster's own:
  /// extinctions and emissions add. Empty: the volume alone. Throws InputError when one that is
  /// not fused is not on this volume's grid, or there are more than 3.
  void setMixChannels(std::vector<MixInput> channels);
  /// For the mix that follows: every channel in one texture (makePackedTexture), this caster's
  /// channel in component `own` and each mixed channel's in `components` (in setMixChannels'
  /// order); the mix then samples that texture once a step. 0: each channel's own texture.
  void setMixPacked(GLuint texture, int own, std::array<int, 3> components);
  /// The volume just adopted is a multiresolution volume streamed in bricks (paged_volume.h):
  /// its atlas is the adopted texture, and samples find their brick through `pages` (the page
  /// table, SSBO) and `levels` (the levels' block, UBO), both the PagedVolume's. Shadows, labels,
  /// channels and 2D TFs are refused with it; blocks are not skipped. A new volume ends it.
  void setPaged(GLuint pages, GLuint levels);
  bool paged() const { return pagedPages_ != 0; }
  /// Takes in a label map on the current volume's grid (labelMapFromVolume checked it against
  /// the volume): ids as 8-bit integers where they fit, else 16-bit. A new volume drops it.
  /// Throws InputError when the grid is not the current volume's or exceeds the GL's 3D limit.
  void setLabels(const LabelMap& map);
  void clearLabels();
  bool hasLabels() const { return static_cast<bool>(labelsTex_); }
  /// The label table and mode of the renders that follow (docs/contract.md §9): in mode mask, with
  /// a label map, each sample's opacity is scaled by its label's m and takes its colour.
  void setLabelTable(const LabelTable& table, LabelMode mode);
  /// Whether renders now classify by label (a map, and mode mask).
  bool labelsActive() const { return labelsTex_ && labelMode_ == LabelMode::Mask; }

  /// Renders into `viewport`. Re-bakes and re-uploads the TF table only when the TF version or the
  /// bake inputs changed. With `countSamples`, fills RenderStats (costs one atomic add per ray).
  RenderStats render(const TransferFunction& tf, const RenderSettings& settings,
                     const Camera& camera, const Viewport& viewport, bool countSamples = false);

  /// Builds the light volume that render() with these arguments reads (volume shadows), even
  /// when it is up to date: for timing a build. Does nothing when the render needs none.
  void buildLightVolume(const TransferFunction& tf, const RenderSettings& settings,
                        const Camera& camera, const Viewport& viewport);

  /// Data-value domain of the baked table: the volume's value range (widened when it is empty).
  std::array<double, 2> tableDomain() const;

  /// The empty-space block ranges of the current volume (for the ray probe's leap markers).
  const BlockRanges& blocks() const { return blocks_; }
  /// How the current volume is stored on the GPU (bricked or as one texture).
  const BrickLayout& bricks() const { return layout_; }
  /// Bytes the current volume's textures hold on the GPU.
  std::uint64_t volumeBytesOnGpu() const { return volumeBytes_; }
  /// The interactive shadow mode's light volume: built by the render that needs it.
  const LightVolume& lightVolume() const { return light_; }
  /// Makes the next render with volume shadows rebuild the light volume (for timing a build).
  void invalidateLightVolume() { light_.invalidate(); }
  /// For the renders that follow (the interactive view's previews): a light volume of
  /// kPreviewLightVolumeTexels, read without sampling its first texel toward the light.
  void setPreviewLight(bool on) {
    previewLight_ = on;
    lightTexels_ = on ? kPreviewLightVolumeTexels : kLightVolumeTexels;
  }

  /// Benchmark ceiling: every ray takes the same trilinear samples as it would, with no
  /// classification and no compositing (the image is meaningless). Off by default.
  void setCeilingMode(bool on) { ceiling_ = on; }

  /// How many shader variants have been built (one per combination of switches in use).
  std::size_t variantCount() const { return programs_->size(); }
  /// The variants a GUI session is likely to meet on the current volume (the default settings and
  /// each common switch flipped), for ProgramCache::prepare on another thread.
  std::vector<std::uint32_t> commonVariants() const;
  /// Builds the variant `key` (shader_variant.h) now; throws GlError with the compiler's log and
  /// the variant's switches when it does not compile or link.
  GLuint buildVariant(std::uint32_t key) { return program(key); }

 private:
  void updateTable(const TransferFunction& tf, const RenderSettings& settings);
  /// Everything a render does before its draw: the checks, the table, the variant (left in use),
  /// its uniforms and textures, the light volume.
  void setUpFrame(const TransferFunction& tf, const RenderSettings& settings, const Camera& camera,
                  const Viewport& viewport, bool countSamples);
  /// The counters of the last render with countSamples (after a barrier).
  RenderStats readCounters() const;
  /// A bricked volume's atlases 1 on (units 3 on).
  void bindBricks() const;
  /// The leaps (SSBO binding 1).
  void bindOccupancy() const;
  /// The shader's Frame block for this render.
  FrameUniforms frameUniforms(const RenderSettings& settings, const CameraFrame& frame,
                              const Viewport& viewport, const glm::dvec3& tableMap) const;
  void createOccupancyBuffer();
  /// Rebuilds the light volume that the variant `key` reads when its inputs changed, and binds it.
  void updateLightVolume(std::uint32_t key, const FrameUniforms& u);
  /// The light volume's grid for the light and crop box of `u`.
  LightGrid lightGridOf(const FrameUniforms& u) const;
  void updateOccupancy(const BakedTable& table);
  void uploadPreIntegrated(const TransferFunction& tf, const BakeSettings& bake, int size);
  void upload2D(const TransferFunction& tf, const BakeSettings& bake);
  /// What decides the shader variant of a render with `settings` on the current volume.
  ShaderInputs shaderInputs(const RenderSettings& settings, bool orthographic,
                            bool countSamples) const;
  /// The program specialised for the switches in `key` (see raycast.frag), built on first use.
  GLuint program(std::uint32_t key);

  bool unitExact_ = false;    ///< textureUnitFiltersExactly() for this context
  bool floatVolume_ = false;  ///< float voxels, which may be NaN or infinite (FLOAT_VOLUME)
  bool ceiling_ = false;
  std::shared_ptr<ProgramCache> programs_;
  gl::VertexArray vao_;
  gl::Texture volumeTex_;
  std::vector<gl::Texture> atlases_;  ///< bricked: atlases 1 on (atlas 0 is volumeTex_)
  BrickLayout layout_;
  std::uint64_t volumeBytes_ = 0;
  double volumeScale_ = 1.0;  ///< the texture's texel-to-stored factor
  VoxelType volumeType_ = VoxelType::UInt8;
  gl::Texture tableTex_;
  gl::Texture table2DTex_;  ///< the table over (value, gradient) of a TF that needs it
  // Pre-integrated classification: the last two 2D tables (the progressive view alternates a
  // preview step and the full step; each table takes a visible part of a frame to build and
  // 16 MiB to upload).
  struct PreTable {
    gl::Texture texture;
    const TransferFunction* tf = nullptr;
    std::uint64_t tfVersion = 0;
    std::array<double, 2> range{0.0, 0.0};
    double length = 0.0;
    bool associated = false;
    int size = 0;
    std::uint64_t lastUse = 0;
  };
  std::array<PreTable, 2> preTables_;
  std::size_t preActive_ = 0;
  std::uint64_t preUses_ = 0;
  gl::Buffer counter_;
  gl::Buffer frameBuffer_;  ///< the Frame uniform block (binding 0)
  gl::Buffer occupancy_;    ///< the leaps, a byte per block (a buffer: 4% faster than a texture)
  LeapCache leapCache_;     ///< what occupancy_ holds

  // Empty-space skipping: the value range per block, and the occupancy derived from them and the
  // current table.
  BlockRanges blocks_;

  glm::dvec3 extent_{1.0};
  glm::dmat3 boxToDisplay_{1.0};
  std::array<int, 3> dims_{0, 0, 0};
  double voxelLength_ = 1.0;
  std::array<double, 2> range_{0.0, 1.0};
  double texToData_[2] = {1.0, 0.0};  // data = tex * [0] + [1]

  // The inputs of the table now on the GPU.
  std::uint64_t tableTfVersion_ = 0;
  const TransferFunction* tableTf_ = nullptr;
  BakeSettings tableBake_{};
  int tableSize_ = 0;
  bool tablePreIntegrated_ = false;
  bool tableGradient_ = false;  ///< the table is table2DTex_ (GRADIENT_TF)
  double tableGHi_ = 1.0;       ///< its gradient axis's top
  std::array<double, 2> tableRange_{0.0, 0.0};
  bool tableValid_ = false;
  /// The table's classification as the light volume sees it (light_volume.h), and its count.
  struct ClassKey {
    const TransferFunction* tf = nullptr;
    std::uint64_t version = 0;
    bool gradient = false;
    bool preIntegrated = false;
    std::array<double, 2> range{0.0, 0.0};
    double referenceStep = 0.0;
    bool opacityCorrection = false;
    double step = 0.0;
    std::uint64_t labels = 0;  ///< labelStamp_ while labels classify, else 0
    bool operator==(const ClassKey&) const = default;
  };
  ClassKey classKey_;
  std::uint64_t classStamp_ = 0;
  std::int64_t lightTexels_ = kLightVolumeTexels;
  bool previewLight_ = false;
  // Labels: the map's ids, the table's entries (RGB colour, A = m), and what the light volume
  // depends on (labelStamp_ counts the maps, tables and modes taken in).
  gl::Texture labelsTex_;
  gl::Texture labelTableTex_;
  int labelMaxId_ = 0;
  int labelTableRows_ = 0;
  bool labelFactors_ = false;  ///< some label's m lies strictly between 0 and 1
  std::vector<MixInput> mix_;  ///< the physical mix's further channels (setMixChannels)
  /// The mix's leaps: a block is empty only where every channel's table leaves it empty.
  gl::Buffer mixOccupancy_;
  std::vector<const void*> mixLeapsKey_;  ///< the channels' leaps mixOccupancy_ was made from
  bool mixSkipping_ = false;              ///< mixOccupancy_ holds the current mix's leaps
  GLuint mixPacked_ = 0;                  ///< setMixPacked's texture (0: none)
  std::array<int, 4> mixPick_{0, 1, 2, 3};
  /// Rebuilds mixOccupancy_ when a channel's leaps changed.
  void updateMixOccupancy();
  /// The mix's maps, matrices and packed components in the frame's uniforms.
  void mixUniforms(FrameUniforms& u) const;
  /// The mix's textures and tables on their units.
  void bindMix() const;
  /// Refuses what the physical mix cannot carry, naming it.
  void checkMix(const RenderSettings& settings) const;
  GLuint pagedPages_ = 0;  ///< setPaged's page table (0: not paged)
  GLuint pagedLevels_ = 0;
  /// Refuses what a paged volume cannot carry yet, naming it.
  void checkPaged(const RenderSettings& settings) const;
  LabelMode labelMode_ = LabelMode::Mask;
  LabelTable labelTable_;
  std::uint64_t labelStamp_ = 0;
  void uploadLabelTable();
  std::uint64_t volumeStamp_ = 0;  ///< counts the volumes taken in
  LightVolume light_;
};

}  // namespace tfs
