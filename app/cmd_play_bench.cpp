// `tfstudio bench SERIES --play`: a series played back (docs/contract.md §13) against a still
// step, both at the same camera: the frame time while playing over the still frame time (the
// upload hidden when it is near 1), the steps shown per second, and what bounds them.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/play_options.h"
#include "renderer/core/output_file.h"
#include "renderer/core/system_memory.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/gpu/gl.h"
#include "renderer/gpu/headless_context.h"
#include "renderer/gpu/ray_caster.h"
#include "renderer/gpu/series_player.h"

namespace tfs::app {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct PlaybackFigures {
  double playSeconds = 0.0;
  std::vector<double> still;
  std::vector<double> playing;
  int shown = 0;
  int stale = 0;
  std::size_t budget = 0;
  bool shared = false;
};

/// Prints the figures, and writes them to --json.
void reportPlayback(const RenderOptions& o, const PlayBenchOptions& p, const ResolvedRender& r,
                    SeriesPlayer& player, const PlaybackFigures& f) {
  const TimeSeries& series = player.cache().series();
  const double playSeconds = f.playSeconds;
  const std::vector<double>& still = f.still;
  const std::vector<double>& playing = f.playing;
  const int shownCount = f.shown;
  const int stale = f.stale;
  const std::size_t budget = f.budget;
  const bool shared = f.shared;
  const int steps = series.steps();
  const int frames = static_cast<int>(playing.size());
  const StepCacheStats cs = player.cache().stats();
  const SeriesPlayerStats ps = player.stats();
  const double stillMs = median(still);
  const double playMs = median(playing);
  const double decodeMs = cs.decoded > 0 ? cs.decodeSeconds * 1e3 / cs.decoded : 0.0;
  const double uploadMs = ps.uploads > 0 ? ps.uploadSeconds * 1e3 / ps.uploads : 0.0;
  const double blockMs = ps.uploads > 0 ? ps.blockSeconds * 1e3 / ps.uploads : 0.0;
  const char* bound = decodeMs >= std::max(uploadMs + blockMs, stillMs)
                          ? "reading steps"
                          : (uploadMs + blockMs >= stillMs ? "uploading steps" : "rendering");
  std::printf(
      "series %s: %s, %d steps of %dx%dx%d (%.1f MiB a step); host budget %.0f MiB = %d steps\n",
      o.volume.c_str(), series.kind().c_str(), steps, r.volume.dims[0], r.volume.dims[1],
      r.volume.dims[2], static_cast<double>(series.stepBytes()) / 1048576.0,
      static_cast<double>(budget) / 1048576.0, player.cache().capacity());
  std::printf("still step: median %.2f ms a frame (%d frames, %dx%d)\n", stillMs, p.frames, r.width,
              r.height);
  std::printf(
      "playing (%s uploads): median %.2f ms a frame = %.3f x still; %d frames in %.2f s; %d steps "
      "shown = %.2f steps/s; %d frames kept the last step\n",
      shared ? "shared-context" : "render-thread", playMs, playMs / std::max(stillMs, 1e-9), frames,
      playSeconds, shownCount, shownCount / std::max(playSeconds, 1e-9), stale);
  std::printf(
      "per step: read %.2f ms, upload %.2f ms (%llu of %llu into a recycled texture), block "
      "ranges %.2f ms; bound by %s; host cache peak %.1f MiB of %.1f MiB (%llu steps read)\n",
      decodeMs, uploadMs, static_cast<unsigned long long>(ps.refills),
      static_cast<unsigned long long>(ps.uploads), blockMs, bound,
      static_cast<double>(cs.hostPeak) / 1048576.0, static_cast<double>(budget) / 1048576.0,
      static_cast<unsigned long long>(cs.decoded));
  if (!p.json.empty()) {
    nlohmann::json j = {{"volume", o.volume},
                        {"steps", steps},
                        {"step_bytes", series.stepBytes()},
                        {"width", r.width},
                        {"height", r.height},
                        {"upload", shared ? "shared" : "render-thread"},
                        {"still_median_ms", stillMs},
                        {"still_ms", still},
                        {"playing_median_ms", playMs},
                        {"playing_ms", playing},
                        {"ratio", playMs / std::max(stillMs, 1e-9)},
                        {"steps_shown", shownCount},
                        {"steps_per_second", shownCount / std::max(playSeconds, 1e-9)},
                        {"stale_frames", stale},
                        {"read_ms_per_step", decodeMs},
                        {"upload_ms_per_step", uploadMs},
                        {"uploads", ps.uploads},
                        {"refills", ps.refills},
                        {"blocks_ms_per_step", blockMs},
                        {"bound_by", bound},
                        {"host_budget_bytes", budget},
                        {"host_peak_bytes", cs.hostPeak},
                        {"steps_read", cs.decoded}};
    writeFileAtomically(p.json, j.dump(2) + "\n");
    std::printf("wrote %s\n", p.json.c_str());
  }
}

}  // namespace

int runPlaybackBench(const RenderOptions& o, const PlayBenchOptions& p) {
  if (!p.json.empty()) {
    checkOutputFolder(p.json);
  }
  ResolvedRender r = resolveRender(o);  // step 0 (or --time): the TF over the series' range
  const auto series = openTimeSeries(o.volume, resolveRaw(o), nullptr, resolveLoadOptions(o));
  if (series->steps() < 2) {
    throw InputError(o.volume + ": --play needs a series of several steps; this is one volume");
  }
  const std::size_t budget = p.hostMiB > 0.0 ? static_cast<std::size_t>(p.hostMiB * 1048576.0)
                                             : static_cast<std::size_t>(physicalMemoryBytes() / 4);
  HeadlessContext context;
  gl::checkTargetSize(r.width, r.height);
  std::unique_ptr<SharedContext> shared;
  if (p.upload == "shared") {
    shared = std::make_unique<SharedContext>(context);
  }
  RayCaster caster;
  caster.setVolume(r.volume);
  gl::OffscreenTarget target(r.width, r.height);
  const Viewport vp{target.framebuffer(), 0, 0, r.width, r.height};
  auto frame = [&] {
    caster.render(r.tf, r.settings, r.camera, vp, false);
    glFinish();
  };
  // The still step: the same camera every frame, as playback keeps it.
  std::vector<double> still;
  for (int i = 0; i < p.warmup + p.frames; ++i) {
    const auto t0 = Clock::now();
    frame();
    if (i >= p.warmup) {
      still.push_back(msSince(t0));
    }
  }
  SeriesPlayer::UploadContext upload;
  if (shared) {
    upload = [&shared](const std::function<void()>& job) {
      shared->makeCurrent();
      job();
      shared->release();
    };
  }
  SeriesPlayer player(series, budget, upload);
  // Playing: each frame asks for the step the clock has reached (--rate steps a second; 0: the
  // step after the one shown, as fast as steps come) and shows it when it is ready.
  const int steps = series->steps();
  const int frames = p.playFrames > 0 ? p.playFrames : 2 * steps;
  std::vector<double> playing;
  int shownCount = 0;
  int stale = 0;
  const auto tPlay = Clock::now();
  int wanted = 0;
  for (int i = 0; i < frames; ++i) {
    const auto t0 = Clock::now();
    if (p.rate > 0.0) {
      wanted = static_cast<int>(msSince(tPlay) * 1e-3 * p.rate) % steps;
    } else if (player.shown() == wanted) {
      wanted = (wanted + 1) % steps;
    }
    if (auto step = player.poll(wanted, 1, true)) {
      VolumeTexture old =
          caster.adoptVolume(*step->volume, std::move(step->texture), std::move(step->blocks));
      if (p.recycle) {
        GLsync fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
        glFlush();
        player.recycle(std::move(old), fence);
      }
      ++shownCount;
    } else if (player.shown() != wanted) {
      ++stale;
    }
    frame();
    playing.push_back(msSince(t0));
  }
  reportPlayback(
      o, p, r, player,
      {msSince(tPlay) * 1e-3, still, playing, shownCount, stale, budget, shared != nullptr});
  return kExitOk;
}

}  // namespace tfs::app
