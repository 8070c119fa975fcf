// The channels of a volume rendered and mixed; see channel_renderer.h.
#include "renderer/gpu/channel_renderer.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <string>
#include <utility>

#include "renderer/core/error.h"

namespace tfs {

namespace {
/// The channels packed in one texture, unless TFS_CHANNEL_TEXTURES=separate asks for each
/// channel's own (for measuring the two against each other).
VolumeTexture packedFor(const Volume& volume) {
  const char* forced = std::getenv("TFS_CHANNEL_TEXTURES");
  if (forced != nullptr && std::string(forced) == "separate") {
    return {};
  }
  return makePackedTexture(volume);
}

void addStats(RenderStats& total, const RenderStats& s) {
  total.samples += s.samples;
  total.rays = std::max(total.rays, s.rays);
  total.samplesSkipped += s.samplesSkipped;
  total.raysTerminated += s.raysTerminated;
}
}  // namespace

ChannelRenderer::ChannelRenderer(std::shared_ptr<ProgramCache> programs)
    : programs_(programs ? std::move(programs) : std::make_shared<ProgramCache>()) {}

void ChannelRenderer::setVolume(const Volume& volume, int maxBrick) {
  std::vector<std::unique_ptr<RayCaster>> casters;
  std::vector<Volume> geometry;
  for (int k = 0; k < volume.channelCount(); ++k) {
    casters.push_back(std::make_unique<RayCaster>(programs_));
    casters.back()->setVolume(volume.channel(k), {}, maxBrick);
    geometry.push_back(volume.channel(k).withoutVoxels());
  }
  casters_ = std::move(casters);
  geometry_ = std::move(geometry);
  packed_ = packedFor(volume);
}

void ChannelRenderer::consumeVolume(Volume& volume, int maxBrick) {
  std::vector<std::unique_ptr<RayCaster>> casters;
  std::vector<Volume> geometry;
  packed_ = packedFor(volume);  // before the voxels go
  for (int k = 0; k < volume.channelCount(); ++k) {
    casters.push_back(std::make_unique<RayCaster>(programs_));
    Volume& c = k == 0 ? volume : volume.channels[static_cast<std::size_t>(k - 1)];
    geometry.push_back(c.withoutVoxels());
    casters.back()->consumeVolume(c, maxBrick);
  }
  casters_ = std::move(casters);
  geometry_ = std::move(geometry);
}

void ChannelRenderer::setLabels(const LabelMap& map) {
  for (auto& c : casters_) {
    c->setLabels(map);
  }
}

void ChannelRenderer::setLabelTable(const LabelTable& table, LabelMode mode) {
  for (auto& c : casters_) {
    c->setLabelTable(table, mode);
  }
}

RenderStats ChannelRenderer::render(const std::vector<ChannelLayer>& layers,
                                    const RenderSettings& settings, const Camera& camera,
                                    const Viewport& viewport, bool countSamples) {
  std::vector<const ChannelLayer*> visible;
  for (const ChannelLayer& l : layers) {
    if (l.channel < 0 || l.channel >= channelCount()) {
      throw InputError("channel " + std::to_string(l.channel) + ": the volume has " +
                       std::to_string(channelCount()) + " channels (0 to " +
                       std::to_string(channelCount() - 1) + ")");
    }
    if (l.tf == nullptr) {
      throw InputError("channel " + std::to_string(l.channel) + ": no transfer function");
    }
    if (l.visible) {
      visible.push_back(&l);
    }
  }
  if (visible.empty()) {
    // Nothing shows: the background, transparent.
    const float clear[4] = {static_cast<float>(settings.background.r),
                            static_cast<float>(settings.background.g),
                            static_cast<float>(settings.background.b), 0.0f};
    glBindFramebuffer(GL_FRAMEBUFFER, viewport.framebuffer);
    glEnable(GL_SCISSOR_TEST);
    glScissor(viewport.x, viewport.y, viewport.width, viewport.height);
    glClearBufferfv(GL_COLOR, 0, clear);
    glDisable(GL_SCISSOR_TEST);
    return {};
  }
  const bool maximum =
      settings.mix == ChannelMix::Max || settings.mode == RenderMode::MaximumIntensity;
  bool fused = false;
  for (const ChannelLayer* l : visible) {
    fused = fused || !sameGrid(geometry_[static_cast<std::size_t>(l->channel)], geometry_[0]);
  }
  if (fused) {
    // The rays cross the first channel's box, whatever shows in it (docs/contract.md §11).
    if (maximum || settings.mix == ChannelMix::Additive) {
      throw InputError(
          "channels: a volume joined from another file mixes physically only (--mix additive "
          "and max, and MIP, are not supported with it yet)");
    }
    const bool firstShows = visible.front()->channel == 0;
    std::vector<const ChannelLayer*> others(visible.begin() + (firstShows ? 1 : 0), visible.end());
    return renderMixed(0, firstShows ? *visible.front()->tf : TransferFunction::transparent(),
                       others, settings, camera, viewport, countSamples);
  }
  if (visible.size() == 1) {
    // One channel is §1 (or the MIP) bit for bit: its caster alone.
    RenderSettings one = settings;
    one.mode = maximum ? RenderMode::MaximumIntensity : settings.mode;
    return caster(visible[0]->channel).render(*visible[0]->tf, one, camera, viewport, countSamples);
  }
  if (maximum || settings.mix == ChannelMix::Additive) {
    return renderSummed(visible, settings, camera, viewport, countSamples, maximum);
  }
  const std::vector<const ChannelLayer*> others(visible.begin() + 1, visible.end());
  return renderMixed(visible[0]->channel, *visible[0]->tf, others, settings, camera, viewport,
                     countSamples);
}

RenderStats ChannelRenderer::renderMixed(int main, const TransferFunction& mainTf,
                                         const std::vector<const ChannelLayer*>& visible,
                                         const RenderSettings& settings, const Camera& camera,
                                         const Viewport& viewport, bool countSamples) {
  RayCaster& first = caster(main);
  const Volume& at = geometry_[static_cast<std::size_t>(main)];
  std::vector<RayCaster::MixInput> inputs;
  std::array<int, 3> components{0, 0, 0};
  bool fused = false;
  for (const ChannelLayer* l : visible) {
    RayCaster::MixInput in = caster(l->channel).mixInput(*l->tf, settings);
    const Volume& own = geometry_[static_cast<std::size_t>(l->channel)];
    if (!sameGrid(own, at)) {
      in.fused = true;
      in.toChannel = textureToTexture(at, own);
      fused = true;
    }
    components[std::min<std::size_t>(inputs.size(), 2)] = l->channel;
    inputs.push_back(in);
  }
  first.setMixChannels(std::move(inputs));
  // One fetch for every channel when they all lie in the packed texture.
  first.setMixPacked(packed_.texture && !fused ? packed_.texture.id() : 0, main, components);
  try {
    const RenderStats stats = first.render(mainTf, settings, camera, viewport, countSamples);
    first.setMixChannels({});
    return stats;
  } catch (...) {
    first.setMixChannels({});
    throw;
  }
}

RenderStats ChannelRenderer::renderSummed(const std::vector<const ChannelLayer*>& visible,
                                          const RenderSettings& settings, const Camera& camera,
                                          const Viewport& viewport, bool countSamples,
                                          bool maximum) {
  const int w = viewport.width;
  const int h = viewport.height;
  gl::OffscreenTarget scratch(w, h);
  RenderSettings pass = settings;
  pass.background = glm::dvec3(0.0);
  pass.mode = maximum ? RenderMode::MaximumIntensity : RenderMode::Composite;
  Viewport into{scratch.framebuffer(), 0, 0, w, h, viewport.tiled, viewport.tile};
  std::vector<float> sum(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0.0f);
  RenderStats total;
  for (const ChannelLayer* l : visible) {
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearNamedFramebufferfv(scratch.framebuffer(), GL_COLOR, 0, zero);
    addStats(total, caster(l->channel).render(*l->tf, pass, camera, into, countSamples));
    const std::vector<float> image = scratch.readPixels();
    for (std::size_t i = 0; i < sum.size(); ++i) {
      sum[i] += image[i];
    }
  }
  const glm::vec3 bg(settings.background);
  for (std::size_t i = 0; i < sum.size(); i += 4) {
    const float a = std::min(sum[i + 3], 1.0f);
    for (int c = 0; c < 3; ++c) {
      sum[i + static_cast<std::size_t>(c)] += (1.0f - a) * bg[c];
    }
    sum[i + 3] = a;
  }
  scratch.upload(sum);
  int x0 = 0;
  int y0 = 0;
  int x1 = w;
  int y1 = h;
  if (viewport.tiled) {
    x0 = viewport.tile[0];
    y0 = viewport.tile[1];
    x1 = x0 + viewport.tile[2];
    y1 = y0 + viewport.tile[3];
  }
  glBlitNamedFramebuffer(scratch.framebuffer(), viewport.framebuffer, x0, y0, x1, y1,
                         viewport.x + x0, viewport.y + y0, viewport.x + x1, viewport.y + y1,
                         GL_COLOR_BUFFER_BIT, GL_NEAREST);
  return total;
}

}  // namespace tfs
