// render and bench of an OME-Zarr store streamed in bricks (docs/contract.md §12): the store's
// metadata opened, its coarsest level read, then frames that never wait while the readers bring
// the bricks the view needs, until the view has converged (or at once with --no-wait).
#include "app/stream_options.h"
#include "renderer/core/system_memory.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "app/commands.h"
#include "renderer/core/error.h"
#include "renderer/formats/volume/zarr.h"
#include "renderer/gpu/headless_context.h"
#include "renderer/gpu/paged_volume.h"
#include "renderer/gpu/ray_caster.h"
#include "renderer/image/image_io.h"

namespace tfs::app {

namespace {

double msSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

void addStreamOptions(CLI::App& cmd, StreamOptions& s) {
  cmd.add_option("--stream", s.stream,
                 "OME-Zarr: auto (streamed in bricks, each at the level the view needs) or off "
                 "(read whole: the finest level that fits a quarter of the memory)")
      ->check(CLI::IsMember({"auto", "off"}))
      ->capture_default_str();
  cmd.add_option("--lod", s.lod,
                 "OME-Zarr: auto (each brick at the level its pixels need) or full (level 0 "
                 "everywhere: the exact image)")
      ->check(CLI::IsMember({"auto", "full"}))
      ->capture_default_str();
  cmd.add_option("--lod-pixels", s.lodPixels,
                 "OME-Zarr, --lod auto: a brick takes the coarsest level whose voxel covers at "
                 "most this many pixels")
      ->check(CLI::Range(0.01, 64.0))
      ->capture_default_str();
  cmd.add_option("--gpu-memory", s.gpuMiB, "OME-Zarr: MiB of bricks on the GPU (default 512)")
      ->check(CLI::Range(16.0, 1048576.0));
  cmd.add_option("--host-memory", s.hostMiB,
                 "OME-Zarr: MiB of decoded chunks in memory (default a quarter of the RAM)")
      ->check(CLI::Range(16.0, 1048576.0));
  cmd.add_flag("--no-wait", s.noWait,
               "OME-Zarr: render what is resident at once instead of waiting for the view to "
               "converge");
  cmd.add_option("--progress-images", s.progressImages,
                 "OME-Zarr, render: also write each frame until the view converges, to this "
                 "pattern (its %d becomes the frame number from 0)")
      ->check(checkedValidator(
          [](const std::string& p) {
            if (p.find("%d") == std::string::npos) {
              throw InputError("--progress-images: '" + p + "' needs a %d for the frame number");
            }
          },
          "PATTERN"));
}

bool streams(const RenderOptions& o, const StreamOptions& s) {
  if (s.stream == "off" || o.volume.empty() || !o.scenePath.empty() || !o.labelsPath.empty() ||
      !o.channelSpecs.empty() || !zarr::isZarr(o.volume)) {
    return false;
  }
  // A time axis reads a step at a time, whole (a series' steps are each one volume).
  const zarr::Store store = zarr::openStore(o.volume);
  return store.channelCount == 1 && !store.labels && store.timeSteps == 1;
}

PagedOptions pagedOptions(const StreamOptions& s) {
  PagedOptions p;
  p.lodFull = s.lod == "full";
  p.lodPixels = s.lodPixels;
  p.gpuBudget =
      s.gpuMiB > 0.0 ? static_cast<std::uint64_t>(s.gpuMiB * 1048576.0) : std::uint64_t{512} << 20;
  p.hostBudget = s.hostMiB > 0.0 ? static_cast<std::uint64_t>(s.hostMiB * 1048576.0)
                                 : physicalMemoryBytes() / 4;
  return p;
}

StreamedFrames::StreamedFrames(const RenderOptions& o, const StreamOptions& s) {
  const auto t0 = std::chrono::steady_clock::now();
  store_ = zarr::openStore(o.volume);
  openMs = msSince(t0);
  paged_ = std::make_unique<PagedVolume>(store_, pagedOptions(s));
  const Volume& h = paged_->header();
  for (const std::string& w : h.warnings) {
    std::cerr << "warning: " << w << "\n";
  }
  paged_->attach(caster_);
  noWait_ = s.noWait;
  std::cout << "opened " << h.source << " (OME-Zarr, " << store_.levels.size()
            << " levels, level 0 " << h.dims[0] << "x" << h.dims[1] << "x" << h.dims[2] << " "
            << voxelTypeName(h.type) << ", values " << h.range[0] << " .. " << h.range[1] << "; "
            << paged_->slots() << " brick slots) in " << openMs << " ms\n";
}

StreamedFrames::~StreamedFrames() = default;

const Volume& StreamedFrames::header() const { return paged_->header(); }

PagedProgress StreamedFrames::frame(const TransferFunction& tf, const RenderSettings& settings,
                                    const Camera& camera, const Viewport& viewport,
                                    RenderStats* stats) {
  PagedProgress p = paged_->update(camera, viewport.width, viewport.height);
  const RenderStats s = caster_.render(tf, settings, camera, viewport, stats != nullptr);
  if (stats != nullptr) {
    *stats = s;
  }
  return p;
}

PagedProgress StreamedFrames::converge(const TransferFunction& tf, const RenderSettings& settings,
                                       const Camera& camera, const Viewport& viewport,
                                       RenderStats* stats,
                                       const std::function<void(int)>& onFrame) {
  const auto t0 = std::chrono::steady_clock::now();
  PagedProgress p = frame(tf, settings, camera, viewport, stats);
  glFinish();
  firstFrameMs = msSince(t0);
  frames = 1;
  if (onFrame) {
    onFrame(0);
  }
  while (!p.converged && !noWait_) {
    paged_->waitForBricks(100);
    p = frame(tf, settings, camera, viewport, stats);
    if (onFrame) {
      onFrame(frames);
    }
    ++frames;
  }
  glFinish();
  convergedMs = p.converged ? msSince(t0) : -1.0;
  return p;
}

void StreamedFrames::report(const PagedProgress& p) const {
  const BrickStreamStats st = paged_->stats();
  std::cout << "streamed: " << p.resident << " of " << p.needed << " bricks resident (";
  for (std::size_t k = 0; k < p.levels.size(); ++k) {
    std::cout << (k == 0 ? "" : ", ") << "level " << k << ": " << p.levels[k];
  }
  std::cout << "); " << (p.converged ? "converged" : "not converged (--no-wait)") << " after "
            << frames << " frames, first frame " << firstFrameMs << " ms";
  if (p.converged) {
    std::cout << ", converged " << convergedMs << " ms";
  }
  std::cout << "; " << st.bytesRead << " bytes read, " << st.chunksDecoded << " chunks decoded, "
            << st.chunkHits << " cache hits\n";
  if (p.coarsened) {
    std::cerr << "note: the view needs more bricks than --gpu-memory holds at its levels: the "
                 "farthest are drawn a level coarser\n";
  }
  for (const std::string& b : paged_->badChunks()) {
    std::cerr << "warning: " << b << "\n";
  }
}

BrickStreamStats StreamedFrames::stats() const { return paged_->stats(); }

int runStreamedRender(const RenderOptions& o, const StreamOptions& s, const std::string& out) {
  RenderSettings settings = resolveSettings(o);
  Camera camera = cameraFromOptions(o);
  int width = 512;
  int height = 512;
  parseSize(o.size, width, height);
  checkImageMemory(width, height);
  noteIneffectiveOptions(o, settings);
  HeadlessContext context;
  gl::checkTargetSize(width, height);
  gl::OffscreenTarget target(width, height);
  const Viewport viewport{target.framebuffer(), 0, 0, width, height};
  StreamedFrames frames(o, s);
  const TransferFunction tf = resolveTransferFunction(o, frames.header());
  checkCrop(settings, frames.header(), "--crop");
  RenderStats stats;
  const auto pixelsOut = [&] {
    auto pixels = target.readPixels();
    if (o.opaque) {
      for (std::size_t i = 3; i < pixels.size(); i += 4) {
        pixels[i] = 1.0f;
      }
    }
    return pixels;
  };
  std::function<void(int)> onFrame;
  if (!s.progressImages.empty()) {
    std::string first = s.progressImages;
    checkOutputFolder(first.replace(first.find("%d"), 2, "0"));
    onFrame = [&](int k) {
      std::string name = s.progressImages;
      name.replace(name.find("%d"), 2, std::to_string(k));
      writeImage(name, width, height, pixelsOut());
    };
  }
  const PagedProgress p = frames.converge(tf, settings, camera, viewport, &stats, onFrame);
  writeImage(out, width, height, pixelsOut());
  gl::checkErrors("render");
  frames.report(p);
  std::cout << "wrote " << out << " (" << width << "x" << height << ", " << stats.rays << " rays, "
            << stats.samples << " samples)\n";
  return kExitOk;
}

}  // namespace tfs::app
