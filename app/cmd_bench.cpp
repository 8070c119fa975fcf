// tfstudio bench: frame times (wall and GPU clock), memory, and the efficiency against the
// ceiling (the same samples with nothing else).
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <numeric>

#include "app/channel_options.h"
#include "app/commands.h"
#include "app/play_options.h"
#include "app/stream_options.h"
#include "renderer/core/error.h"
#include "renderer/core/output_file.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/gpu/channel_renderer.h"
#include "renderer/gpu/headless_context.h"
#include "renderer/gpu/ray_caster.h"
#include "renderer/render/classification.h"

namespace tfs::app {

double median(std::vector<double> v) {
  if (v.empty()) {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

namespace {

struct BenchOptions {
  int warmup = 3;
  int frames = 20;
  double azimuthStep = 1.0;
  std::string json;      ///< also write the figures and every setting to this file
  bool ceiling = false;  ///< also time the ceiling: the same samples, no classification/compositing
};

/// What `tfstudio bench` measured, and under which settings, as JSON.
nlohmann::json benchJson(const ResolvedRender& r, const BenchOptions& b, const GlInfo& info,
                         const std::vector<double>& wall, const std::vector<double>& gpu,
                         const RenderStats& last) {
  nlohmann::json j;
  j["median_ms"] = median(wall);
  j["min_ms"] = wall.empty() ? 0.0 : *std::min_element(wall.begin(), wall.end());
  j["max_ms"] = wall.empty() ? 0.0 : *std::max_element(wall.begin(), wall.end());
  j["frame_ms"] = wall;
  j["gpu_median_ms"] = median(gpu);
  j["gpu_ms"] = gpu;
  j["frames"] = b.frames;
  j["warmup"] = b.warmup;
  j["azimuth_step"] = b.azimuthStep;
  j["rays"] = last.rays;
  j["samples"] = last.samples;
  j["samples_skipped"] = last.samplesSkipped;
  j["rays_terminated_early"] = last.raysTerminated;
  j["gl"] = {{"vendor", detail::jsonSafe(info.vendor)},
             {"renderer", detail::jsonSafe(info.renderer)},
             {"version", detail::jsonSafe(info.version)}};
  // File names are bytes: jsonSafe carries those that are not UTF-8 (text_util.h).
  j["volume"] = {{"source", detail::jsonSafe(r.volume.source)},
                 {"dims", r.volume.dims},
                 {"type", voxelTypeName(r.volume.type)}};
  j["image"] = {{"width", r.width}, {"height", r.height}};
  j["transferFunction"] = detail::jsonSafe(r.tf.name);
  j["render"] = renderSettingsToJson(r.settings);
  j["camera"] = cameraToJson(r.camera);
  return j;
}

// Memory and load figures of a bench run.
struct MemoryFigures {
  double loadMs = 0.0;
  double uploadMs = 0.0;
  std::uint64_t voxelBytes = 0;
  std::uint64_t gpuBytes = 0;
  int bricks = 0;
  int atlases = 1;
  std::uint64_t peakAfterLoadBytes = 0;
  std::uint64_t rssAfterUploadBytes = 0;
  std::uint64_t peakRssBytes = 0;
};

// This process's resident set now (/proc/self/statm) and at its peak (getrusage).
std::uint64_t residentBytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t size = 0;
  std::uint64_t resident = 0;
  statm >> size >> resident;
  return resident * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

std::uint64_t peakResidentBytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<std::uint64_t>(u.ru_maxrss) * 1024;  // KiB on Linux
}

void printMemory(const MemoryFigures& m) {
  const double mib = 1024.0 * 1024.0;
  std::printf(
      "memory: voxels %.1f MiB, on the GPU %.1f MiB (%.2fx; %d bricks in %d atlas(es)); load "
      "%.0f ms, upload %.0f ms; peak RSS after load %.1f MiB, RSS after upload %.1f MiB, peak RSS "
      "%.1f MiB (%.2fx the voxels)\n",
      static_cast<double>(m.voxelBytes) / mib, static_cast<double>(m.gpuBytes) / mib,
      static_cast<double>(m.gpuBytes) / std::max<double>(static_cast<double>(m.voxelBytes), 1.0),
      m.bricks, m.atlases, m.loadMs, m.uploadMs, static_cast<double>(m.peakAfterLoadBytes) / mib,
      static_cast<double>(m.rssAfterUploadBytes) / mib, static_cast<double>(m.peakRssBytes) / mib,
      static_cast<double>(m.peakRssBytes) /
          std::max<double>(static_cast<double>(m.voxelBytes), 1.0));
}

nlohmann::json memoryJson(const MemoryFigures& m) {
  return {{"load_ms", m.loadMs},
          {"upload_ms", m.uploadMs},
          {"voxel_bytes", m.voxelBytes},
          {"gpu_bytes", m.gpuBytes},
          {"bricks", m.bricks},
          {"atlases", m.atlases},
          {"peak_rss_after_load_bytes", m.peakAfterLoadBytes},
          {"rss_after_upload_bytes", m.rssAfterUploadBytes},
          {"peak_rss_bytes", m.peakRssBytes}};
}

/// The figures of a bench run as they are timed.
struct BenchTimes {
  const std::vector<double>& wall;
  const std::vector<double>& gpu;
  const std::vector<double>& ceiling;
  const RenderStats& last;
};

void printBench(const GlInfo& info, const ResolvedRender& r, const BenchOptions& b,
                const BenchTimes& t, const MemoryFigures& mem) {
  std::vector<double> sorted = t.wall;
  std::sort(sorted.begin(), sorted.end());
  const double mid = median(t.wall);
  const double mean =
      sorted.empty() ? 0.0 : std::accumulate(sorted.begin(), sorted.end(), 0.0) / sorted.size();
  std::printf("GL: %s | %s\n", info.renderer.c_str(), info.version.c_str());
  std::printf("volume: %s %dx%dx%d %s; image %dx%d; step %g voxels\n", r.volume.source.c_str(),
              r.volume.dims[0], r.volume.dims[1], r.volume.dims[2], voxelTypeName(r.volume.type),
              r.width, r.height, r.settings.step);
  std::printf("timed %d frames after %d warm-up: median %.1f ms  min %.1f  mean %.1f  max %.1f\n",
              b.frames, b.warmup, mid, sorted.empty() ? 0.0 : sorted.front(), mean,
              sorted.empty() ? 0.0 : sorted.back());
  std::printf("GPU time (GL_TIME_ELAPSED): median %.1f ms\n", median(t.gpu));
  printMemory(mem);
  if (b.ceiling) {
    std::printf(
        "ceiling (the same samples, no classification or compositing): median %.1f ms; "
        "efficiency %.2f%s\n",
        median(t.ceiling), median(t.ceiling) / std::max(mid, 1e-9),
        r.settings.emptySpaceSkipping || r.settings.earlyTermination
            ? " (skipping or termination on: compare with --skipping off "
              "--early-termination off)"
            : "");
  }
  std::printf(
      "samples per frame (last): %llu over %llu rays; %llu skipped; %llu rays terminated "
      "early\n",
      static_cast<unsigned long long>(t.last.samples), static_cast<unsigned long long>(t.last.rays),
      static_cast<unsigned long long>(t.last.samplesSkipped),
      static_cast<unsigned long long>(t.last.raysTerminated));
}

/// The light volume of volume shadows built alone, warm-up and timed as the frames are (a frame
/// rebuilds it only when the TF, the light in the box or the crop changed); none without it.
std::vector<double> timeLightBuilds(RayCaster& caster, const ResolvedRender& r,
                                    const BenchOptions& b, const Viewport& vp) {
  std::vector<double> lightTimes;
  const bool lightVolume = usesLightVolume(r.settings);
  for (int i = 0; lightVolume && i < b.warmup + b.frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    caster.buildLightVolume(r.tf, r.settings, r.camera, vp);
    glFinish();
    if (i >= b.warmup) {
      lightTimes.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  if (lightVolume) {
    const auto g = caster.lightVolume().grid();
    std::printf("light volume %dx%dx%d (%.1f MiB): built in median %.1f ms\n", g[0], g[1], g[2],
                static_cast<double>(caster.lightVolume().bytesOnGpu()) / 1048576.0,
                median(lightTimes));
  }
  return lightTimes;
}

/// The voxels' bytes, every channel's.
std::uint64_t voxelBytesOf(const Volume& v) {
  std::uint64_t bytes = v.byteSize();
  for (const Volume& c : v.channels) {
    bytes += c.byteSize();
  }
  return bytes;
}

/// The bench's casters: one, or one per channel of a multi-channel volume (whose counters,
/// ceiling and light volume are those of the first channel rendered).
class BenchCasters {
 public:
  BenchCasters(ResolvedRender& r, int maxBrick) {
    if (rendersChannels(r)) {
      describeChannels(r);
      channels_ = std::make_unique<ChannelRenderer>();
      channels_->consumeVolume(r.volume, maxBrick);
      applyLabels(r, *channels_);
      layers_ = channelLayers(r);
    } else {
      single_ = std::make_unique<RayCaster>();
      single_->consumeVolume(r.volume, maxBrick);
      applyLabels(r, *single_);
    }
    first_ = channels_ ? &channels_->caster(r.channels.front().channel) : single_.get();
  }
  RayCaster& first() { return *first_; }
  std::uint64_t gpuBytes() {
    std::uint64_t bytes = channels_ ? channels_->packedBytes() : 0;
    for (int k = 0; k < (channels_ ? channels_->channelCount() : 1); ++k) {
      bytes += channels_ ? channels_->caster(k).volumeBytesOnGpu() : first_->volumeBytesOnGpu();
    }
    return bytes;
  }
  RenderStats render(const ResolvedRender& r, const Camera& camera, const Viewport& vp,
                     bool count) {
    return channels_ ? channels_->render(layers_, r.settings, camera, vp, count)
                     : first_->render(r.tf, r.settings, camera, vp, count);
  }

 private:
  std::unique_ptr<ChannelRenderer> channels_;
  std::unique_ptr<RayCaster> single_;
  RayCaster* first_ = nullptr;
  std::vector<ChannelLayer> layers_;
};

/// bench of a streamed store: open, first frame and converged times at the first camera, then
/// frames that orbit while bricks stream (never waiting), and the bytes, hits and memory.
int runStreamedBench(const RenderOptions& o, const StreamOptions& s, const BenchOptions& b) {
  if (!b.json.empty()) {
    checkOutputFolder(b.json);
  }
  RenderSettings settings = resolveSettings(o);
  Camera camera = cameraFromOptions(o);
  int width = 512;
  int height = 512;
  parseSize(o.size, width, height);
  HeadlessContext context;
  gl::checkTargetSize(width, height);
  const GlInfo info = queryGlInfo();
  gl::OffscreenTarget target(width, height);
  const Viewport vp{target.framebuffer(), 0, 0, width, height};
  StreamedFrames frames(o, s);
  const TransferFunction tf = resolveTransferFunction(o, frames.header());
  const PagedProgress p = frames.converge(tf, settings, camera, vp, nullptr);
  frames.report(p);
  std::vector<double> times;
  std::vector<int> resident;
  for (int i = 0; i < b.warmup + b.frames; ++i) {
    camera.azimuth += b.azimuthStep;
    const auto t0 = std::chrono::steady_clock::now();
    const PagedProgress f = frames.frame(tf, settings, camera, vp, nullptr);
    glFinish();
    if (i >= b.warmup) {
      times.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      resident.push_back(static_cast<int>(f.needed == 0 ? 100 : 100 * f.resident / f.needed));
    }
  }
  gl::checkErrors("bench");
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  const double p95 = sorted.empty() ? 0.0 : sorted[(sorted.size() * 95 + 99) / 100 - 1];
  const BrickStreamStats st = frames.stats();
  const double mib = 1048576.0;
  std::printf(
      "orbiting while streaming: median %.2f ms, p95 %.2f ms per frame (%d frames, %.1f "
      "deg each); peak RSS %.1f MiB, host cache peak %.1f MiB, bricks on the GPU %.1f MiB\n",
      median(times), p95, b.frames, b.azimuthStep, static_cast<double>(peakResidentBytes()) / mib,
      static_cast<double>(st.hostPeak) / mib,
      static_cast<double>(frames.caster().volumeBytesOnGpu()) / mib);
  if (!b.json.empty()) {
    nlohmann::json j;
    j["open_ms"] = frames.openMs;
    j["first_frame_ms"] = frames.firstFrameMs;
    j["converged_ms"] = frames.convergedMs;
    j["converged"] = p.converged;
    j["frames_to_converge"] = frames.frames;
    j["bytes_read"] = st.bytesRead;
    j["chunks_decoded"] = st.chunksDecoded;
    j["cache_hits"] = st.chunkHits;
    j["levels"] = p.levels;
    j["coarsened"] = p.coarsened;
    j["median_ms"] = median(times);
    j["p95_ms"] = p95;
    j["frame_ms"] = times;
    j["resident_percent"] = resident;
    j["memory"] = {{"peak_rss_bytes", peakResidentBytes()},
                   {"host_cache_peak_bytes", st.hostPeak},
                   {"gpu_bytes", frames.caster().volumeBytesOnGpu()}};
    j["gl"] = {{"vendor", detail::jsonSafe(info.vendor)},
               {"renderer", detail::jsonSafe(info.renderer)}};
    j["volume"] = {{"source", detail::jsonSafe(frames.header().source)},
                   {"dims", frames.header().dims},
                   {"type", voxelTypeName(frames.header().type)}};
    j["image"] = {{"width", width}, {"height", height}};
    j["stream"] = {{"lod", s.lod}, {"lod_pixels", s.lodPixels}};
    j["render"] = renderSettingsToJson(settings);
    writeFileAtomically(b.json, j.dump(2) + "\n");
    std::printf("wrote %s\n", b.json.c_str());
  }
  return kExitOk;
}

int runBench(const RenderOptions& o, const BenchOptions& b) {
  if (!b.json.empty()) {
    checkOutputFolder(b.json);
  }
  const auto tLoad = std::chrono::steady_clock::now();
  ResolvedRender r = resolveRender(o);
  const auto tLoaded = std::chrono::steady_clock::now();
  HeadlessContext context;
  gl::checkTargetSize(r.width, r.height);
  const GlInfo info = queryGlInfo();
  const auto tUpload = std::chrono::steady_clock::now();
  MemoryFigures mem;
  mem.voxelBytes = voxelBytesOf(r.volume);
  mem.peakAfterLoadBytes = peakResidentBytes();
  BenchCasters casters(r, o.maxBrick);
  RayCaster& caster = casters.first();
  mem.loadMs = std::chrono::duration<double, std::milli>(tLoaded - tLoad).count();
  mem.uploadMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - tUpload).count();
  mem.gpuBytes = casters.gpuBytes();
  mem.bricks = caster.bricks().bricked ? caster.bricks().brickCount() : 0;
  mem.atlases = caster.bricks().atlases;
  mem.rssAfterUploadBytes = residentBytes();
  gl::OffscreenTarget target(r.width, r.height);
  const Viewport vp{target.framebuffer(), 0, 0, r.width, r.height};
  std::vector<double> times;
  std::vector<double> gpuTimes;
  RenderStats last;
  // GPU time of each frame from a GL_TIME_ELAPSED query, beside the wall time to glFinish.
  const Camera start = r.camera;
  const gl::Query timer = gl::createQuery(GL_TIME_ELAPSED);
  const GLuint query = timer.id();
  auto timeFrame = [&](const Camera& camera, std::vector<double>& wall, std::vector<double>& gpu,
                       bool keep) {
    const auto t0 = std::chrono::steady_clock::now();
    glBeginQuery(GL_TIME_ELAPSED, query);
    casters.render(r, camera, vp, false);
    glEndQuery(GL_TIME_ELAPSED);
    glFinish();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    GLuint64 ns = 0;
    glGetQueryObjectui64v(query, GL_QUERY_RESULT, &ns);
    if (keep) {
      wall.push_back(ms);
      gpu.push_back(static_cast<double>(ns) * 1e-6);
    }
  };
  for (int i = 0; i < b.warmup + b.frames; ++i) {
    r.camera.azimuth += b.azimuthStep;
    timeFrame(r.camera, times, gpuTimes, i >= b.warmup);
  }
  // The ceiling: the same rays and samples (skipping off, no termination), nothing else.
  std::vector<double> ceilingTimes;
  std::vector<double> ceilingGpuTimes;
  if (b.ceiling) {
    caster.setCeilingMode(true);
    Camera c = start;
    for (int i = 0; i < b.warmup + b.frames; ++i) {
      c.azimuth += b.azimuthStep;
      timeFrame(c, ceilingTimes, ceilingGpuTimes, i >= b.warmup);
    }
    caster.setCeilingMode(false);
  }
  const std::vector<double> lightTimes = timeLightBuilds(caster, r, b, vp);
  const bool lightVolume = !lightTimes.empty();
  // One more frame with the counters on (their atomics cost time, so not in the timed ones).
  last = casters.render(r, r.camera, vp, true);
  gl::checkErrors("bench");
  mem.peakRssBytes = peakResidentBytes();
  printBench(info, r, b, {times, gpuTimes, ceilingTimes, last}, mem);
  const double mid = median(times);
  if (!b.json.empty()) {
    ResolvedRender first = r;
    first.camera = start;  // the settings as given: the first frame's camera
    nlohmann::json j = benchJson(first, b, info, times, gpuTimes, last);
    j["memory"] = memoryJson(mem);
    if (b.ceiling) {
      j["ceiling_median_ms"] = median(ceilingTimes);
      j["ceiling_ms"] = ceilingTimes;
      j["efficiency"] = median(ceilingTimes) / std::max(mid, 1e-9);
      // By the GPU's own clock: on a GPU the figure to quote (wall time adds the round trip of
      // glFinish); on llvmpipe the query does not time the frame (at 512² ≈ 2% of it).
      j["ceiling_gpu_median_ms"] = median(ceilingGpuTimes);
      j["gpu_efficiency"] = median(ceilingGpuTimes) / std::max(median(gpuTimes), 1e-9);
    }
    if (lightVolume) {
      const auto g = caster.lightVolume().grid();
      j["light_volume"] = {{"grid", {g[0], g[1], g[2]}},
                           {"bytes", caster.lightVolume().bytesOnGpu()},
                           {"build_median_ms", median(lightTimes)},
                           {"build_ms", lightTimes}};
    }
    writeFileAtomically(b.json, j.dump(2) + "\n");
    std::printf("wrote %s\n", b.json.c_str());
  }
  return kExitOk;
}

}  // namespace

Command addBenchCommand(CLI::App& cli) {
  struct Args {
    RenderOptions render;
    StreamOptions stream;
    BenchOptions bench;
    PlayBenchOptions play;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = cli.add_subcommand("bench", "Time frames of the ray caster (median ms per frame)");
  addRenderOptions(*cmd, a->render);
  addInteger(*cmd, "--warmup", a->bench.warmup, 0, ranges::kMaxBenchWarmup, "Untimed frames first");
  addInteger(*cmd, "--frames", a->bench.frames, 1, ranges::kMaxBenchFrames, "Timed frames");
  addNumber(*cmd, "--azimuth-step", a->bench.azimuthStep, ranges::kAzimuthStep,
            "Degrees the camera turns per frame");
  cmd->add_option("--json", a->bench.json,
                  "Also write the figures (median/min/max ms, GPU ms, samples, skipped, "
                  "terminated) and every setting to this JSON file");
  cmd->add_flag("--ceiling", a->bench.ceiling,
                "Also time the ceiling: the same rays and samples with no classification or "
                "compositing; prints our efficiency (ceiling ms / our ms)");
  addStreamOptions(*cmd, a->stream);
  cmd->add_flag("--play", a->play.play,
                "Play a time series (docs/contract.md §13) and time its frames against a still "
                "step's: the ratio, steps shown per second, and what bounds them");
  addNumber(*cmd, "--rate", a->play.rate, ranges::kPlayRate,
            "With --play: steps a second (0: the next step as soon as it is ready)");
  addInteger(*cmd, "--play-frames", a->play.playFrames, 1, ranges::kMaxBenchFrames,
             "With --play: frames played (default twice the steps)");
  cmd->add_option("--upload", a->play.upload,
                  "With --play: where steps upload: shared (a second GL context's thread, while "
                  "the frame renders; default) or render (on the render thread, between frames)")
      ->check(CLI::IsMember({"shared", "render"}));
  cmd->add_flag("!--no-recycle", a->play.recycle,
                "With --play: make a new texture for every step instead of filling the one of "
                "the step last shown again");
  return {cmd, [a] {
            if (a->play.play) {
              a->play.hostMiB = a->stream.hostMiB;
              a->play.warmup = a->bench.warmup;
              a->play.frames = a->bench.frames;
              a->play.json = a->bench.json;
              return runPlaybackBench(a->render, a->play);
            }
            return streams(a->render, a->stream) ? runStreamedBench(a->render, a->stream, a->bench)
                                                 : runBench(a->render, a->bench);
          }};
}

}  // namespace tfs::app
