// Renders a multi-channel volume (docs/model.md, Channels): one ray caster per channel, and the
// visible channels mixed as RenderSettings::mix says. One visible channel is its caster's render,
// bit for bit; the physical mix is one pass that samples every visible channel; additive and max
// render each channel alone and sum the images.
#pragma once

#include <memory>
#include <vector>

#include "renderer/gpu/program_cache.h"
#include "renderer/gpu/ray_caster.h"
#include "renderer/render/channel_layer.h"

namespace tfs {

class ChannelRenderer {
 public:
  /// Needs a current GL 4.5 core context (as RayCaster). `programs` is shared by the casters.
  explicit ChannelRenderer(std::shared_ptr<ProgramCache> programs = nullptr);
  /// Uploads every channel of `volume` (channel 0 and volume.channels), each to its own caster. A
  /// channel on a grid of its own (a fused volume) is mixed through its own texture coordinates,
  /// in the first channel's box.
  void setVolume(const Volume& volume, int maxBrick = 0);
  /// setVolume, releasing each channel's voxels as they are uploaded (RayCaster::consumeVolume).
  void consumeVolume(Volume& volume, int maxBrick = 0);
  int channelCount() const { return static_cast<int>(casters_.size()); }
  /// Channel k's caster (labels, counters, the ceiling mode go to it).
  RayCaster& caster(int k) { return *casters_.at(static_cast<std::size_t>(k)); }
  /// Renders `layers` (each a channel of the volume, in order) into `viewport`. Throws
  /// InputError on a channel out of range, a layer without a TF, or what the physical mix cannot
  /// carry (RayCaster::mixInput). With `countSamples`, the stats are the passes' together.
  RenderStats render(const std::vector<ChannelLayer>& layers, const RenderSettings& settings,
                     const Camera& camera, const Viewport& viewport, bool countSamples = false);
  /// Bytes the packed texture of every channel holds on the GPU (0: none), beside the casters'.
  std::uint64_t packedBytes() const { return packed_.bytes; }
  /// Sets the same label map and table on every channel's caster.
  void setLabels(const LabelMap& map);
  void setLabelTable(const LabelTable& table, LabelMode mode);

 private:
  /// Each visible layer rendered alone (MIP for `max`) with no background, the images summed, and
  /// the background behind the sum: RGB = ΣC + (1 − min(1, ΣA))·background, A = min(1, ΣA).
  RenderStats renderSummed(const std::vector<const ChannelLayer*>& visible,
                           const RenderSettings& settings, const Camera& camera,
                           const Viewport& viewport, bool countSamples, bool maximum);
  /// The physical mix of `visible` through channel `main`'s caster (rendered with `mainTf`).
  RenderStats renderMixed(int main, const TransferFunction& mainTf,
                          const std::vector<const ChannelLayer*>& visible,
                          const RenderSettings& settings, const Camera& camera,
                          const Viewport& viewport, bool countSamples);
  std::shared_ptr<ProgramCache> programs_;
  std::vector<std::unique_ptr<RayCaster>> casters_;
  /// Each channel's grid and placement (its voxels dropped): which are fused, and their maps.
  std::vector<Volume> geometry_;
  /// Every channel in one texture (makePackedTexture), which the physical mix samples once a
  /// step; none when the channels differ in type or grid, or TFS_CHANNEL_TEXTURES=separate.
  VolumeTexture packed_;
};

}  // namespace tfs
