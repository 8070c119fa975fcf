// tfstudio: the command line (render, probe, info, bench). Exit codes follow DESIGN.md §4:
// 0 success, 2 bad input, 3 no usable OpenGL 4.5, 1 anything else.
#include <sys/resource.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>

#ifdef TFS_HAVE_GUI
#include "app/gui.h"
#endif
#include "app/render_options.h"
#include "renderer/core/checked_number.h"
#include "renderer/core/error.h"
#include "renderer/core/output_file.h"
#include "renderer/core/setting_ranges.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/scene/paraview_export.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/gl/headless_context.h"
#include "renderer/image/image_io.h"
#include "renderer/render/compare_choice.h"
#include "renderer/render/ray_caster.h"
#include "renderer/render/ray_probe.h"

namespace {

using namespace tfs;

constexpr int kExitOk = 0;
constexpr int kExitOther = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitNoGl = 3;

void noteIneffectiveOptions(const app::RenderOptions& o, const RenderSettings& s) {
  if (s.compositing == Compositing::BackToFront &&
      ((o.earlyTerminationOpt->count() > 0 && s.earlyTermination) ||
       o.ertThresholdOpt->count() > 0)) {
    std::cerr << "note: early ray termination has no effect with back-to-front compositing "
                 "(the accumulated opacity in front of a sample is not known until the ray ends)\n";
  }
  if (preIntegrated(s) && s.jitter) {
    std::cerr << "note: --jitter has no effect with pre-integrated classification (its samples "
                 "sit at the segments' ends)\n";
  }
}

/// Every output is checked before the work (renderer/core/output_file.h has the rule).
void checkOutputFolder(const std::string& out) { checkOutput(out); }

/// The memory a WxH render needs in this process: the GL's float framebuffer (llvmpipe keeps it
/// in process memory), the pixels read back, and a row to convert. Refused up front when the
/// address-space limit (ulimit -v) leaves less than that, naming both.
void checkImageMemory(int width, int height) {
  rlimit lim{};
  if (getrlimit(RLIMIT_AS, &lim) != 0 || lim.rlim_cur == RLIM_INFINITY) {
    return;
  }
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  statm >> pages;
  const std::uint64_t used = pages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
  const std::uint64_t pixels =
      static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
  // Two float RGBA copies (framebuffer, read-back) and a margin of a quarter for the driver.
  const std::uint64_t need = pixels * 16 * 2 + pixels * 4;
  const std::uint64_t limit = lim.rlim_cur;
  if (used + need > limit) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "--size %dx%d: needs about %.0f MiB for the image, but the address-space limit "
                  "(ulimit -v) leaves %.0f MiB",
                  width, height, static_cast<double>(need) / 1048576.0,
                  static_cast<double>(limit > used ? limit - used : 0) / 1048576.0);
    throw InputError(text);
  }
}

int runRender(const app::RenderOptions& o, const std::string& out) {
  checkOutputFolder(out);
  checkImageWritable(out);
  {
    int w = 0;
    int h = 0;
    if (o.scenePath.empty()) {
      app::parseSize(o.size, w, h);
      checkImageMemory(w, h);
    }
  }
  const auto tLoad = std::chrono::steady_clock::now();
  app::ResolvedRender r = app::resolveRender(o);
  const double loadMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - tLoad).count();
  std::cout << "loaded " << r.volume.source << " (" << r.volume.dims[0] << "x" << r.volume.dims[1]
            << "x" << r.volume.dims[2] << " " << voxelTypeName(r.volume.type) << ", values "
            << r.volume.range[0] << " .. " << r.volume.range[1] << ", orientation "
            << r.volume.orientation << ") in " << loadMs << " ms\n";
  for (const std::string& w : r.volume.warnings) {
    std::cerr << "warning: " << w << "\n";
  }
  noteIneffectiveOptions(o, r.settings);
  checkImageMemory(r.width, r.height);
  HeadlessContext context;
  gl::checkTargetSize(r.width, r.height);
  RayCaster caster;
  caster.consumeVolume(r.volume, o.maxBrick);  // no CPU copy is needed after the upload
  gl::OffscreenTarget target(r.width, r.height);
  const auto t0 = std::chrono::steady_clock::now();
  const RenderStats stats = caster.render(r.tf, r.settings, r.camera,
                                          {target.framebuffer(), 0, 0, r.width, r.height}, true);
  auto pixels = target.readPixels();
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  gl::checkErrors("render");
  if (o.opaque) {
    for (std::size_t i = 3; i < pixels.size(); i += 4) {
      pixels[i] = 1.0f;
    }
  }
  writeImage(out, r.width, r.height, pixels);
  std::cout << "wrote " << out << " (" << r.width << "x" << r.height << ", " << stats.rays
            << " rays, " << stats.samples << " samples, " << ms << " ms)\n";
  return kExitOk;
}

struct ProbeOptions {
  std::string pixel;  ///< X,Y: X right, Y down from the image's top row (as in the PNG)
  std::string csv;
  bool table = true;
  bool gpu = true;
};

/// Prints the per-sample table of the pixel's ray, its pixel from the discrete model, the GPU's
/// pixel (one pixel rendered and read back) and the fine-step integral.
int runProbe(const app::RenderOptions& o, const ProbeOptions& p) {
  if (!p.csv.empty()) {
    checkOutputFolder(p.csv);
  }
  app::ResolvedRender r = app::resolveRender(o);
  const auto comma = p.pixel.find(',');
  const std::string expected = "--pixel " + p.pixel + ": expected X,Y inside the " +
                               std::to_string(r.width) + "x" + std::to_string(r.height) +
                               " image (X right, Y down from the top row)";
  if (comma == std::string::npos) {
    throw InputError(expected);
  }
  int x = 0;
  int y = 0;
  try {
    x = static_cast<int>(parseInteger(p.pixel.substr(0, comma), "--pixel", 0, r.width - 1));
    y = static_cast<int>(parseInteger(p.pixel.substr(comma + 1), "--pixel", 0, r.height - 1));
  } catch (const InputError&) {
    throw InputError(expected);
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
  const BlockRanges blocks =
      r.settings.emptySpaceSkipping ? computeBlockRanges(r.volume) : BlockRanges{};
  const ProbeResult probe = probeRay(r.volume, r.tf, r.settings, r.camera, request, blocks);
  if (!p.csv.empty()) {
    writeFileAtomically(p.csv, probeCsv(probe));
  }
  std::printf("volume: %s %dx%dx%d %s; image %dx%d; pixel %d,%d (from the top left)\n",
              r.volume.source.c_str(), r.volume.dims[0], r.volume.dims[1], r.volume.dims[2],
              voxelTypeName(r.volume.type), r.width, r.height, x, y);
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
    try {
      HeadlessContext context;
      RayCaster caster;
      caster.setVolume(r.volume, {}, o.maxBrick);
      gl::OffscreenTarget target(r.width, r.height);
      Viewport vp{target.framebuffer(), 0, 0, r.width, r.height};
      vp.tiled = true;
      vp.tile = {request.i, request.j, 1, 1};
      caster.render(r.tf, r.settings, r.camera, vp);
      float px[4] = {0, 0, 0, 0};
      glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer());
      glReadPixels(request.i, request.j, 1, 1, GL_RGBA, GL_FLOAT, px);
      gl::checkErrors("probe");
      double diff = 0.0;
      for (int k = 0; k < 4; ++k) {
        diff = std::max(diff, std::abs(px[k] - c[k]));
      }
      std::printf("pixel (GPU, read back):           %.7f %.7f %.7f %.7f  (max difference %.3g)\n",
                  px[0], px[1], px[2], px[3], diff);
    } catch (const GlUnavailableError& e) {
      std::printf("pixel (GPU): not rendered, %s\n", e.what());
    }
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

int runInfo() {
  HeadlessContext context;
  const GlInfo info = queryGlInfo();
  std::cout << "context:        " << context.description() << "\n"
            << "GL vendor:      " << info.vendor << "\n"
            << "GL renderer:    " << info.renderer << "\n"
            << "GL version:     " << info.version << "\n"
            << "GLSL version:   " << info.glslVersion << "\n"
            << "max 3D texture: " << info.max3DTextureSize << "\n"
            << "max 2D texture: " << info.maxTextureSize << "\n"
            << "max viewport:   " << info.maxViewportWidth << "x" << info.maxViewportHeight << "\n"
            << "max SSBO block: " << info.maxSsboSize << " bytes\n";
  return kExitOk;
}

struct BenchOptions {
  int warmup = 3;
  int frames = 20;
  double azimuthStep = 1.0;
  std::string json;      ///< also write the figures and every setting to this file
  bool ceiling = false;  ///< also time the ceiling: the same samples, no classification/compositing
};

double median(std::vector<double> v) {
  if (v.empty()) {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// What `tfstudio bench` measured, and under which settings, as JSON.
nlohmann::json benchJson(const app::ResolvedRender& r, const BenchOptions& b, const GlInfo& info,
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

CLI::App* addExportCommand(CLI::App& cli, app::RenderOptions& o, std::string& out) {
  auto* cmd = cli.add_subcommand(
      "export-paraview",
      "Write a pvpython script that renders this view with ParaView (pvbatch SCRIPT.py IMAGE.png, "
      "or mpiexec -n N pvbatch SCRIPT.py IMAGE.png across N ranks)");
  app::addRenderOptions(*cmd, o);
  cmd->add_option("-o,--output", out, "The script to write (.py)")->required();
  return cmd;
}

int runExportParaView(const app::RenderOptions& o, const std::string& out) {
  checkOutputFolder(out);
  app::ResolvedRender r = app::resolveRender(o);
  ParaViewView view;
  view.volume = &r.volume;
  view.raw = app::resolveRaw(o);
  view.tf = r.tf;
  view.settings = r.settings;
  view.camera = r.camera;
  view.width = r.width;
  view.height = r.height;
  for (const std::string& f : exportParaView(view, out)) {
    std::cout << "wrote " << f << "\n";
  }
  std::cout << "render it with: pvbatch " << out << " IMAGE.png   (or mpiexec -n N pvbatch ...)\n";
  return 0;
}

int runBench(const app::RenderOptions& o, const BenchOptions& b) {
  if (!b.json.empty()) {
    checkOutputFolder(b.json);
  }
  const auto tLoad = std::chrono::steady_clock::now();
  app::ResolvedRender r = app::resolveRender(o);
  const auto tLoaded = std::chrono::steady_clock::now();
  HeadlessContext context;
  gl::checkTargetSize(r.width, r.height);
  const GlInfo info = queryGlInfo();
  RayCaster caster;
  const auto tUpload = std::chrono::steady_clock::now();
  MemoryFigures mem;
  mem.voxelBytes = r.volume.byteSize();
  mem.peakAfterLoadBytes = peakResidentBytes();
  caster.consumeVolume(r.volume, o.maxBrick);
  mem.loadMs = std::chrono::duration<double, std::milli>(tLoaded - tLoad).count();
  mem.uploadMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - tUpload).count();
  mem.gpuBytes = caster.volumeBytesOnGpu();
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
    caster.render(r.tf, r.settings, camera, vp, false);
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
  // One more frame with the counters on (their atomics cost time, so not in the timed ones).
  last = caster.render(r.tf, r.settings, r.camera, vp, true);
  gl::checkErrors("bench");
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  const double mid = median(times);
  const double mean =
      sorted.empty() ? 0.0 : std::accumulate(sorted.begin(), sorted.end(), 0.0) / sorted.size();
  std::printf("GL: %s | %s\n", info.renderer.c_str(), info.version.c_str());
  std::printf("volume: %s %dx%dx%d %s; image %dx%d; step %g voxels\n", r.volume.source.c_str(),
              r.volume.dims[0], r.volume.dims[1], r.volume.dims[2], voxelTypeName(r.volume.type),
              r.width, r.height, r.settings.step);
  std::printf("timed %d frames after %d warm-up: median %.1f ms  min %.1f  mean %.1f  max %.1f\n",
              b.frames, b.warmup, mid, sorted.empty() ? 0.0 : sorted.front(), mean,
              sorted.empty() ? 0.0 : sorted.back());
  std::printf("GPU time (GL_TIME_ELAPSED): median %.1f ms\n", median(gpuTimes));
  mem.peakRssBytes = peakResidentBytes();
  printMemory(mem);
  if (b.ceiling) {
    std::printf(
        "ceiling (the same samples, no classification or compositing): median %.1f ms; "
        "efficiency %.2f%s\n",
        median(ceilingTimes), median(ceilingTimes) / std::max(mid, 1e-9),
        r.settings.emptySpaceSkipping || r.settings.earlyTermination
            ? " (skipping or termination on: compare with --skipping off "
              "--early-termination off)"
            : "");
  }
  std::printf(
      "samples per frame (last): %llu over %llu rays; %llu skipped; %llu rays terminated "
      "early\n",
      static_cast<unsigned long long>(last.samples), static_cast<unsigned long long>(last.rays),
      static_cast<unsigned long long>(last.samplesSkipped),
      static_cast<unsigned long long>(last.raysTerminated));
  if (!b.json.empty()) {
    app::ResolvedRender first = r;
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
    writeFileAtomically(b.json, j.dump(2) + "\n");
    std::printf("wrote %s\n", b.json.c_str());
  }
  return kExitOk;
}

#ifdef TFS_HAVE_GUI
constexpr SettingRange kSoakSeconds{"gui.soak", "--soak", {0.0, 86400.0}, 0.0};
#endif

#ifndef TFS_HAVE_GUI
int runGuiCommand(int /*argc*/, char** /*argv*/) {
  std::cerr << "error: this tfstudio was built without the GUI (TFS_BUILD_GUI=OFF); use "
               "`tfstudio render`, `bench` or `info`\n";
  return kExitNoGl;
}
#else
int runGuiCommand(int argc, char** argv) {
  CLI::App cli{
      "TF Studio: edit a transfer function and see the volume rendered live.\n"
      "Subcommands: render (headless image), bench (timing), probe (one pixel's ray), "
      "export-paraview (a pvpython script of the view), info (GL); see `tfstudio render "
      "--help`."};
  app::GuiOptions o;
  std::string size;
  cli.add_option("VOLUME", o.volume,
                 "Volume to open (default: the last one, else the Marschner-Lobb signal)");
  cli.add_option("--tf", o.tf, "Transfer-function preset to start with");
  cli.add_option(
      "--screenshot", o.screenshot,
      "Render --frames frames at full quality, save the window (UI included) to this PNG, exit");
  app::addInteger(cli, "--frames", o.frames, 1, 100000,
                  "Full-quality frames before the screenshot");
  cli.add_option("--size", size, "Window size WxH (default: remembered, else 1280x800)");
  // The compare view's own table: every choice the GUI offers, by the name settings files use.
  std::vector<std::string> compareNames;
  for (const auto& c : compareChoices()) {
    compareNames.emplace_back(compareName(c.what));
  }
  cli.add_option("--compare", o.compare, "Start with the compare view flipping this switch")
      ->check(CLI::IsMember(compareNames));
  cli.add_flag("--heatmap", o.heatmap, "With --compare: show the difference heat map");
  cli.add_option("--scene", o.scene,
                 "Open this scene file (its volume, TF, settings and camera; VOLUME, when given, "
                 "replaces its volume and --tf its TF)");
  cli.add_option("--save-scene", o.saveScene,
                 "With --screenshot: also save the view as a scene file (for `tfstudio render "
                 "--scene`)");
  cli.add_option("--panel", o.panel, "The left panel's tab to start on")
      ->check(CLI::IsMember({"presets", "render", "camera", "compare"}));
  cli.add_flag("--remember", o.remember,
               "With --screenshot: start from the remembered session (volume, TF, camera, "
               "settings) and remember it at exit, as a normal run does");
  cli.add_flag("--restore", o.restore,
               "Restore the autosave of a session that ended without closing (a crash), without "
               "asking");
  app::addNumber(cli, "--soak", o.soak, kSoakSeconds,
                 "Edit at random (TF, switches, camera, loads) for this many seconds, count GL "
                 "errors, exit (scripts/soak)");
  cli.add_option("--pin", o.pin,
                 "Pin this pixel of the view (X,Y from its top left, as Ctrl+click does) and open "
                 "the ray inspector");
  cli.add_option(
      "--probe-log", o.probeLog,
      "Append the ray inspector's numbers to this file whenever they change (for tests)");
  cli.add_option("--frame-log", o.frameLog,
                 "Write each frame's time and state to this file (for measurements)");
  try {
    cli.parse(argc, argv);
    if (!size.empty()) {
      app::parseSize(size, o.width, o.height);
    }
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    cli.exit(e);
    return kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  return app::runGui(o);
}
#endif

int run(int argc, char** argv) {
  if (argc < 2 || (std::string(argv[1]) != "render" && std::string(argv[1]) != "bench" &&
                   std::string(argv[1]) != "info" && std::string(argv[1]) != "probe" &&
                   std::string(argv[1]) != "export-paraview" && std::string(argv[1]) != "help")) {
    return runGuiCommand(argc, argv);
  }
  CLI::App cli{"TF Studio: direct volume rendering with an exact emission-absorption ray caster"};
  cli.require_subcommand(1);

  app::RenderOptions renderOpts;
  std::string out;
  auto* render = cli.add_subcommand("render", "Render a volume headless to an image file");
  app::addRenderOptions(*render, renderOpts);
  render->add_option("-o,--output", out, "Output image (.png 8-bit; .exr/.tif/.tiff float)")
      ->required();

  cli.add_subcommand("info", "Print the OpenGL vendor, renderer, version and limits");

  app::RenderOptions benchOpts;
  BenchOptions bench;
  auto* benchCmd =
      cli.add_subcommand("bench", "Time frames of the ray caster (median ms per frame)");
  app::addRenderOptions(*benchCmd, benchOpts);
  app::addInteger(*benchCmd, "--warmup", bench.warmup, 0, ranges::kMaxBenchWarmup,
                  "Untimed frames first");
  app::addInteger(*benchCmd, "--frames", bench.frames, 1, ranges::kMaxBenchFrames, "Timed frames");
  app::addNumber(*benchCmd, "--azimuth-step", bench.azimuthStep, ranges::kAzimuthStep,
                 "Degrees the camera turns per frame");
  benchCmd->add_option("--json", bench.json,
                       "Also write the figures (median/min/max ms, GPU ms, samples, skipped, "
                       "terminated) and every setting to this JSON file");
  benchCmd->add_flag("--ceiling", bench.ceiling,
                     "Also time the ceiling: the same rays and samples with no classification or "
                     "compositing; prints our efficiency (ceiling ms / our ms)");

  app::RenderOptions probeOpts;
  ProbeOptions probe;
  auto* probeCmd = cli.add_subcommand(
      "probe",
      "Print one pixel's ray sample by sample (value, opacity, colour, contribution, "
      "accumulation) and its pixel");
  app::addRenderOptions(*probeCmd, probeOpts);
  probeCmd->add_option("--pixel", probe.pixel, "X,Y: X right, Y down from the image's top row")
      ->required();
  probeCmd->add_option("--csv", probe.csv, "Also write the table to this CSV file");
  probeCmd->add_flag("!--no-table", probe.table, "Print only the summary lines");
  probeCmd->add_flag("!--no-gpu", probe.gpu, "Do not render the pixel on the GPU to compare");

  app::RenderOptions exportOpts;
  std::string exportOut;
  CLI::App* exportCmd = addExportCommand(cli, exportOpts, exportOut);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    cli.exit(e);
    return kExitBadInput;
  }

  try {
    if (render->parsed()) {
      return runRender(renderOpts, out);
    }
    if (benchCmd->parsed()) {
      return runBench(benchOpts, bench);
    }
    if (probeCmd->parsed()) {
      return runProbe(probeOpts, probe);
    }
    if (exportCmd->parsed()) {
      return runExportParaView(exportOpts, exportOut);
    }
    return runInfo();
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const GlUnavailableError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitNoGl;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory (a smaller --size, or a smaller volume, fits)\n";
    return kExitOther;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitOther;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (...) {
    std::fputs("error: unexpected failure\n", stderr);
    return kExitOther;
  }
}
