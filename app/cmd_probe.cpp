// tfstudio probe: one pixel's ray, sample by sample, beside the GPU's pixel and the integral.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <utility>

#include "app/channel_options.h"
#include "app/commands.h"
#include "renderer/core/checked_number.h"
#include "renderer/core/error.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/gpu/channel_renderer.h"
#include "renderer/gpu/headless_context.h"
#include "renderer/gpu/ray_caster.h"
#include "renderer/render/classification.h"
#include "renderer/render/empty_space.h"
#include "renderer/render/ray_probe.h"

namespace tfs::app {

namespace {

struct ProbeOptions {
  std::string pixel;  ///< X,Y: X right, Y down from the image's top row (as in the PNG)
  std::string csv;
  bool table = true;
  bool gpu = true;
};

/// The ray's entry, exit, length and how many samples were composited, skipped and cut off.
void printRaySummary(const ProbeResult& probe) {
  if (!probe.hit) {
    std::printf("ray: misses the box\n");
  } else {
    int composited = 0;
    int skipped = 0;
    int after = 0;
    for (const ProbeSample& s : probe.samples) {
      composited += s.fate == SampleFate::Composited ? 1 : 0;
      skipped += s.fate == SampleFate::Skipped ? 1 : 0;
      after += s.fate == SampleFate::AfterTermination ? 1 : 0;
    }
    std::printf(
        "ray: enters (%.4g, %.4g, %.4g), leaves (%.4g, %.4g, %.4g), %.6g voxels at step "
        "%g: %zu samples, %d composited, %d skipped, %d after early termination\n",
        probe.entry.x, probe.entry.y, probe.entry.z, probe.exit.x, probe.exit.y, probe.exit.z,
        probe.lengthVoxels, probe.stepVoxels, probe.samples.size(), composited, skipped, after);
  }
}

/// The same pixel rendered on the GPU (one tile of one pixel) and read back, beside the CPU's.
void printGpuPixel(const ResolvedRender& r, int maxBrick, const ProbeRequest& request,
                   const glm::dvec4& c) {
  try {
    HeadlessContext context;
    // A multi-channel render goes through the channels' casters, as `render` does.
    const bool channels = rendersChannels(r);
    ChannelRenderer mix;
    RayCaster caster;
    if (channels) {
      mix.setVolume(r.volume, maxBrick);
      applyLabels(r, mix);
    } else {
      caster.setVolume(r.volume, {}, maxBrick);
      applyLabels(r, caster);
    }
    const std::vector<ChannelLayer> layers = channelLayers(r);
    gl::OffscreenTarget target(r.width, r.height);
    Viewport vp{target.framebuffer(), 0, 0, r.width, r.height};
    vp.tiled = true;
    vp.tile = {request.i, request.j, 1, 1};
    auto pixel = [&](const RenderSettings& s) {
      if (channels) {
        mix.render(layers, s, r.camera, vp);
      } else {
        caster.render(r.tf, s, r.camera, vp);
      }
      std::array<float, 4> px{0, 0, 0, 0};
      glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer());
      glReadPixels(request.i, request.j, 1, 1, GL_RGBA, GL_FLOAT, px.data());
      gl::checkErrors("probe");
      double diff = 0.0;
      for (std::size_t k = 0; k < 4; ++k) {
        diff = std::max(diff, std::abs(px[k] - c[static_cast<int>(k)]));
      }
      return std::pair{px, diff};
    };
    // The probe marches each shadow ray: its pixel is the exact mode's, which the GPU renders
    // too; the light volume's pixel is shown beside it.
    RenderSettings exact = r.settings;
    const bool volume = usesLightVolume(exact);
    exact.shadows.mode = ShadowMode::Exact;
    const auto [px, diff] = pixel(exact);
    std::printf("pixel (GPU, read back):           %.7f %.7f %.7f %.7f  (max difference %.3g)\n",
                px[0], px[1], px[2], px[3], diff);
    if (volume) {
      const auto [pv, dv] = pixel(r.settings);
      std::printf(
          "pixel (GPU, light volume):        %.7f %.7f %.7f %.7f  (max difference %.3g: "
          "the interactive mode's error)\n",
          pv[0], pv[1], pv[2], pv[3], dv);
    }
  } catch (const GlUnavailableError& e) {
    std::printf("pixel (GPU): not rendered, %s\n", e.what());
  }
}

/// What the probe marches: the volume and TF of its ray, and the channels mixed with it.
struct ProbeSource {
  const Volume* volume = nullptr;
  const TransferFunction* tf = nullptr;
  std::vector<ProbeRequest::MixChannel> mix;
};

/// A physical mix of several visible channels is probed as one ray through them all, as the GPU
/// mixes them: through the first visible channel, or through channel 0 (transparent when hidden)
/// when a volume joined from another file shows, whose box the rays then cross. Any other
/// multi-channel render shows one channel (useSingleChannel).
ProbeSource probeSource(ResolvedRender& r) {
  std::vector<const ResolvedRender::Channel*> shown;
  for (const auto& c : r.channels) {
    if (c.visible) {
      shown.push_back(&c);
    }
  }
  const bool mixed = shown.size() > 1 && r.settings.mix == ChannelMix::Physical &&
                     r.settings.mode == RenderMode::Composite;
  if (rendersChannels(r) && !mixed) {
    useSingleChannel(r, "tfstudio probe");
    shown = {&r.channels.front()};
  }
  bool fused = false;
  for (const auto* c : shown) {
    fused = fused || !sameGrid(r.volume.channel(c->channel), r.volume);
  }
  const bool firstShows = !fused || shown.front()->channel == 0;
  ProbeSource s;
  s.volume = &r.volume.channel(fused ? 0 : shown.front()->channel);
  s.tf = firstShows ? &shown.front()->tf : &TransferFunction::transparent();
  for (std::size_t k = firstShows ? 1 : 0; k < shown.size(); ++k) {
    const Volume& own = r.volume.channel(shown[k]->channel);
    const bool apart = !sameGrid(own, *s.volume);
    s.mix.push_back(
        {&own, &shown[k]->tf, apart, apart ? textureToTexture(*s.volume, own) : glm::dmat4(1.0)});
  }
  return s;
}

/// Prints the per-sample table of the pixel's ray, its pixel from the discrete model, the GPU's
/// pixel (one pixel rendered and read back) and the fine-step integral.
int runProbe(const RenderOptions& o, const ProbeOptions& p) {
  if (!p.csv.empty()) {
    checkOutputFolder(p.csv);
  }
  ResolvedRender r = resolveRender(o);
  const ProbeSource source = probeSource(r);
  const Volume& probed = *source.volume;
  const TransferFunction& probedTf = *source.tf;
  const bool mixed = !source.mix.empty();
  int x = 0;
  int y = 0;
  if (!parsePixel(p.pixel, r.width, r.height, x, y)) {
    throw InputError("--pixel " + p.pixel + ": expected X,Y inside the " + std::to_string(r.width) +
                     "x" + std::to_string(r.height) + " image (X right, Y down from the top row)");
  }
  for (const std::string& w : r.volume.warnings) {
    std::cerr << "warning: " << w << "\n";
  }
  noteIneffectiveOptions(o, r.settings);
  ProbeRequest request;
  request.width = r.width;
  request.height = r.height;
  request.i = x;
  request.j = r.height - 1 - y;
  if (r.labels && r.labelMode == LabelMode::Mask) {
    request.labels = &*r.labels;
    request.labelTable = &r.labelTable;
  }
  request.mix = source.mix;
  const BlockRanges blocks =
      r.settings.emptySpaceSkipping ? computeBlockRanges(probed) : BlockRanges{};
  const ProbeResult probe = probeRay(probed, probedTf, r.settings, r.camera, request, blocks);
  if (!p.csv.empty()) {
    writeFileAtomically(p.csv, probeCsv(probe));
  }
  std::printf("volume: %s %dx%dx%d %s; image %dx%d; pixel %d,%d (from the top left)\n",
              r.volume.source.c_str(), r.volume.dims[0], r.volume.dims[1], r.volume.dims[2],
              voxelTypeName(r.volume.type), r.width, r.height, x, y);
  printRaySummary(probe);
  if (mixed) {
    std::printf(
        "physical mix of %zu channels (docs/contract.md §11): each channel's value, "
        "opacity and kappa per voxel are in --csv\n",
        source.mix.size() + 1);
  }
  if (p.table && probe.hit) {
    std::printf("%9s %12s %10s %10s %10s %10s %10s %10s %10s %10s %10s %10s %10s  %s\n", "t",
                "value", "alpha", "r", "g", "b", "contrib_r", "contrib_g", "contrib_b", "acc_r",
                "acc_g", "acc_b", "acc_a", "fate");
    for (const ProbeSample& s : probe.samples) {
      std::printf(
          "%9.4f %12.6g %10.6f %10.6f %10.6f %10.6f %10.6f %10.6f %10.6f %10.6f %10.6f %10.6f "
          "%10.6f  %s\n",
          s.t, s.value, s.alpha, s.color.r, s.color.g, s.color.b, s.contribution.r,
          s.contribution.g, s.contribution.b, s.accumulated.r, s.accumulated.g, s.accumulated.b,
          s.accumulated.a, sampleFateName(s.fate));
    }
  }
  if (probe.terminatedAt >= 0) {
    std::printf("early termination: A' reached %g at sample %d (t = %.4f voxels)\n",
                r.settings.ertThreshold, probe.terminatedAt,
                probe.samples[static_cast<std::size_t>(probe.terminatedAt)].t);
  }
  const glm::dvec4& c = probe.pixel;
  std::printf("pixel (CPU, this discrete model): %.7f %.7f %.7f %.7f\n", c.r, c.g, c.b, c.a);
  if (p.gpu) {
    printGpuPixel(r, o.maxBrick, request, c);
  }
  if (probe.integralStep > 0.0) {
    const glm::dvec4& g = probe.integral;
    double diff = 0.0;
    for (int k = 0; k < 4; ++k) {
      diff = std::max(diff, std::abs(g[k] - c[k]));
    }
    std::printf(
        "integral (step %g voxels, exact TF): %.7f %.7f %.7f %.7f  (max difference from "
        "the pixel %.3g)\n",
        probe.integralStep, g.r, g.g, g.b, g.a, diff);
  }
  if (!p.csv.empty()) {
    std::printf("wrote %s (%zu samples)\n", p.csv.c_str(), probe.samples.size());
  }
  return kExitOk;
}

}  // namespace

Command addProbeCommand(CLI::App& cli) {
  struct Args {
    RenderOptions render;
    ProbeOptions probe;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = cli.add_subcommand(
      "probe",
      "Print one pixel's ray sample by sample (value, opacity, colour, contribution, "
      "accumulation) and its pixel");
  addRenderOptions(*cmd, a->render);
  cmd->add_option("--pixel", a->probe.pixel, "X,Y: X right, Y down from the image's top row")
      ->required();
  cmd->add_option("--csv", a->probe.csv, "Also write the table to this CSV file");
  cmd->add_flag("!--no-table", a->probe.table, "Print only the summary lines");
  cmd->add_flag("!--no-gpu", a->probe.gpu, "Do not render the pixel on the GPU to compare");
  return {cmd, [a] { return runProbe(a->render, a->probe); }};
}

}  // namespace tfs::app
