// tfstudio movie (docs/contract.md §4, §8): keyframes from scenes or an animation file,
// interpolated frame by frame and written as an H.264 MP4 or an image sequence.
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "renderer/core/checked_number.h"
#include "renderer/core/error.h"
#include "renderer/formats/labels/label_io.h"
#include "renderer/gpu/headless_context.h"
#include "renderer/gpu/movie.h"
#include "renderer/image/movie_file.h"

namespace tfs::app {

namespace {

namespace fs = std::filesystem;

struct MovieArgs {
  RenderOptions render;
  std::vector<std::string> scenes;
  std::string animation;
  std::string times;
  double duration = 0.0;
  double fps = 30.0;
  double orbit = 0.0;
  std::string scenesOut;
  std::string out;
  std::string play;  ///< --play T0,T1
};

std::atomic<bool> gInterrupted{false};

extern "C" void onInterrupt(int /*signal*/) { gInterrupted.store(true); }

/// Ctrl+C (and a polite kill) ask the loop to stop; restored when the movie is done.
class InterruptGuard {
 public:
  InterruptGuard() {
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &oldInt_);
    sigaction(SIGTERM, &action, &oldTerm_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &oldInt_, nullptr);
    sigaction(SIGTERM, &oldTerm_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction oldInt_ {};
  struct sigaction oldTerm_ {};
};

std::string clockText(double seconds) {
  const long s = std::lround(std::max(seconds, 0.0));
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

/// Frames done, rate and time left: a bar redrawn in place on a terminal, else a line a frame.
class ProgressPrinter {
 public:
  ProgressPrinter() : tty_(isatty(STDERR_FILENO) == 1) {}
  void operator()(const MovieProgress& p) {
    const double rate = p.elapsed > 0.0 ? p.done / p.elapsed : 0.0;
    const double left = rate > 0.0 ? (p.total - p.done) / rate : 0.0;
    char tail[96];
    std::snprintf(tail, sizeof tail, "%d/%d frames  %.2f frames/s  %s left", p.done, p.total, rate,
                  clockText(left).c_str());
    if (!tty_) {
      std::cerr << "frame " << tail << "\n";
      return;
    }
    constexpr int kWidth = 30;
    const int filled = p.total > 0 ? p.done * kWidth / p.total : kWidth;
    std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(kWidth - filled), '.') << "] " << tail
              << "\033[K" << (p.done == p.total ? "\n" : "") << std::flush;
  }

 private:
  bool tty_;
};

/// Keyframe times: --times, or evenly spaced over --duration (kSecondsPerSegment a segment).
std::vector<double> keyframeTimes(const MovieArgs& a, const CLI::App& cmd, std::size_t n) {
  std::vector<double> times;
  if (cmd.count("--times") > 0) {
    times = parseNumberList(a.times, "--times", n, {0.0, 1e6});
    return times;
  }
  const double duration =
      cmd.count("--duration") > 0
          ? a.duration
          : kSecondsPerSegment * static_cast<double>(std::max<std::size_t>(n - 1, 1));
  for (std::size_t i = 0; i < n; ++i) {
    times.push_back(n == 1 ? 0.0 : duration * static_cast<double>(i) / static_cast<double>(n - 1));
  }
  return times;
}

/// --labels, --label-table and --label-mode over every keyframe's volume.labels, as render
/// --scene takes them over a scene's.
void applyLabelFlags(const RenderOptions& o, Animation& anim) {
  for (Keyframe& k : anim.keyframes) {
    k.scene.volume.labels = labelsWithFlags(o, k.scene.volume.labels);
  }
  if ((!o.labelTablePath.empty() || !o.labelMode.empty()) && animationLabelMap(anim) == nullptr) {
    throw InputError(std::string(o.labelTablePath.empty() ? "--label-mode" : "--label-table") +
                     ": needs a label map (--labels FILE, or volume.labels in a keyframe)");
  }
}

Animation buildAnimation(const MovieArgs& a, const CLI::App& cmd, std::string& where) {
  Animation anim;
  if (!a.animation.empty()) {
    if (!a.scenes.empty()) {
      throw InputError("--animation " + a.animation +
                       " holds the keyframes: give it or --scene, not both");
    }
    where = a.animation;
    anim = loadAnimation(a.animation);
  } else {
    if (a.scenes.empty()) {
      throw InputError(
          "movie: no keyframes: give --scene FILE (once per keyframe) or "
          "--animation FILE");
    }
    where = "--scene";
    const std::vector<double> times = keyframeTimes(a, cmd, a.scenes.size());
    for (std::size_t i = 0; i < a.scenes.size(); ++i) {
      Keyframe k;
      k.time = times[i];
      k.source = a.scenes[i];
      k.scene = loadScene(a.scenes[i]);
      if (!k.scene.volume.path.empty()) {
        k.scene.volume.path = resolveSceneVolume(k.scene.volume.path, a.scenes[i]);
      }
      resolveSceneLabels(k.scene.volume.labels, a.scenes[i]);
      anim.keyframes.push_back(std::move(k));
    }
  }
  if (cmd.count("--fps") > 0) {
    anim.fps = a.fps;
  }
  if (cmd.count("--orbit") > 0) {
    anim.orbit = a.orbit;
  }
  if (cmd.count("--duration") > 0) {
    anim.duration = a.duration;
  }
  if (!a.render.volume.empty()) {
    for (Keyframe& k : anim.keyframes) {
      k.scene.volume.path = a.render.volume;
      k.scene.volume.raw = resolveRaw(a.render);
    }
  }
  for (std::size_t i = 0; i < anim.keyframes.size(); ++i) {
    if (anim.keyframes[i].scene.volume.path.empty()) {
      throw InputError(where + ": keyframe " + std::to_string(i) +
                       " names no volume, and no VOLUME on the command line");
    }
  }
  applyLabelFlags(a.render, anim);
  checkAnimation(anim, where);
  return anim;
}

/// VOLUME as a series (docs/contract.md §13): --time and --time-interpolation over every
/// keyframe's, --play checked, every keyframe's time checked against the steps before any frame.
/// Returns step 0 (for the range, the crop check and the labels' grid); the job's series is set
/// when there are several steps.
Volume openMovieSeries(const MovieArgs& a, const CLI::App& cmd, const std::string& where,
                       const std::optional<RawSpec>& raw, MovieJob& job) {
  Animation& anim = job.animation;
  OpenedVolume opened =
      openVolume(job.volumePath, raw, nullptr,
                 resolveLoadOptions(a.render, anim.keyframes[0].scene.volume.spacing));
  const int steps = opened.series ? opened.series->steps() : 1;
  for (std::size_t i = 0; i < anim.keyframes.size(); ++i) {
    SceneVolume& v = anim.keyframes[i].scene.volume;
    if (a.render.given("--time")) {
      v.time = a.render.time;
    }
    if (!a.render.timeInterpolation.empty()) {
      v.timeInterpolation = parseTimeInterpolation(a.render.timeInterpolation);
    }
    checkTime(v.time.value_or(0.0), steps,
              a.render.given("--time")
                  ? "--time"
                  : where + ": keyframe " + std::to_string(i) + ": volume.time");
  }
  if (cmd.count("--play") > 0) {
    const std::vector<double> play = parseNumberList(a.play, "--play", 2, ranges::kTime.range);
    checkTime(play[0], steps, "--play");
    checkTime(play[1], steps, "--play");
    job.play = std::array<double, 2>{play[0], play[1]};
  }
  if (opened.series) {
    const TimeSeries& series = *opened.series;
    std::cout << job.volumePath << ": " << series.kind() << ", " << series.steps()
              << " steps; value range " << series.range()[0] << " .. " << series.range()[1] << " "
              << series.rangeNote() << "\n";
    job.series = std::move(opened.series);
  }
  return std::move(opened.first);
}

int runMovie(const MovieArgs& a, const CLI::App& cmd) {
  std::string where;
  MovieJob job;
  job.animation = buildAnimation(a, cmd, where);
  Animation& anim = job.animation;
  const Scene& first = anim.keyframes.front().scene;
  job.width = anim.size ? (*anim.size)[0] : first.width;
  job.height = anim.size ? (*anim.size)[1] : first.height;
  if (a.render.given("--size")) {
    parseSize(a.render.size, job.width, job.height);
  }
  job.output = a.out;
  job.scenesPattern = a.scenesOut;
  job.opaque = a.render.opaque;
  job.volumePath = first.volume.path;
  job.inputs = {a.animation, a.render.tfPath, a.render.labelTablePath};
  checkMovieOutput(job);
  checkImageMemory(job.width, job.height);

  const std::optional<RawSpec> raw = first.volume.raw;
  Volume volume = openMovieSeries(a, cmd, where, raw, job);
  for (const std::string& w : volume.warnings) {
    std::cerr << "warning: " << w << "\n";
  }
  if (!a.render.channelSpecs.empty() || !a.render.channelVisible.empty()) {
    throw InputError(
        "--channel, --channel-visible: tfstudio movie renders one channel for now, the first");
  }
  if (volume.channelCount() > 1) {
    std::cerr << "note: " << volume.source << " has " << volume.channelCount()
              << " channels: the movie renders the first (a movie of the mix is not built yet)\n";
    volume.channels.clear();
  }
  job.range = job.series ? job.series->range() : volume.range;
  if (const std::string* map = animationLabelMap(anim)) {
    auto labels = std::make_shared<LabelMap>(loadLabelMap(*map, volume));
    for (const std::string& w : labels->warnings) {
      std::cerr << "warning: " << w << "\n";
    }
    job.labels = std::move(labels);
  }
  std::optional<TransferFunction> flagTf;
  if (!a.render.tfPath.empty() || a.render.given("--tf")) {
    flagTf = resolveTransferFunction(a.render, volume);
  }
  const RenderOptions& flags = a.render;
  for (std::size_t i = 0; i < anim.keyframes.size(); ++i) {
    Scene& s = anim.keyframes[i].scene;
    if (flagTf) {
      s.tf = *flagTf;
    } else if (!s.tf) {
      s.tf = TransferFunction::defaultRamp(volume.range[0], volume.range[1]);
    }
    // The flags hold in every frame: applied to the keyframes, so that blends of equal values
    // keep them exactly.
    int w = s.width;
    int h = s.height;
    applyGivenFlags(flags, s.settings, s.camera, w, h);
    checkCrop(s.settings, volume, where + ": keyframe " + std::to_string(i) + ": render.crop");
  }
  const int total = frameCount(anim);
  std::cout << "loaded " << volume.source << " (" << volume.dims[0] << "x" << volume.dims[1] << "x"
            << volume.dims[2] << "); " << anim.keyframes.size() << " keyframe"
            << (anim.keyframes.size() == 1 ? "" : "s") << ", " << total << " frames of "
            << job.width << "x" << job.height << " at " << anim.fps << " fps ("
            << animationDuration(anim) << " s)\n";
  if (job.labels) {
    std::cout << "labels " << *animationLabelMap(anim) << " (" << job.labels->present.size()
              << " ids)\n";
  }

  HeadlessContext context;
  RayCaster caster;
  caster.consumeVolume(volume, a.render.maxBrick);
  InterruptGuard guard;
  gInterrupted.store(false);
  ProgressPrinter printer;
  const MovieStats stats = renderMovie(
      job, caster, [&](const MovieProgress& p) { printer(p); }, gInterrupted);
  if (stats.cancelled) {
    std::cerr << "\ncancelled after " << stats.frames << " of " << total
              << " frames: nothing was written\n";
    return 130;
  }
  const double perFrame = stats.frames > 0 ? 1000.0 / stats.frames : 0.0;
  const std::string what =
      stats.encoder.empty() ? framePath(a.out, 0) + " .. " + framePath(a.out, total - 1) : a.out;
  std::cout << "wrote " << what << " (" << stats.frames << " frames"
            << (stats.encoder.empty() ? "" : ", " + stats.encoder) << ")\n"
            << "rendering " << stats.renderSeconds << " s (" << stats.renderSeconds * perFrame
            << " ms a frame); " << (stats.encoder.empty() ? "writing " : "encoding ")
            << stats.encodeSeconds << " s (" << stats.encodeSeconds * perFrame
            << " ms a frame, on a second thread); waiting for it " << stats.waitSeconds
            << " s; total " << stats.totalSeconds << " s = "
            << (stats.renderSeconds > 0.0 ? stats.totalSeconds / stats.renderSeconds : 0.0)
            << " x the renders\n";
  return kExitOk;
}

}  // namespace

Command addMovieCommand(CLI::App& cli) {
  auto a = std::make_shared<MovieArgs>();
  auto* cmd = cli.add_subcommand(
      "movie",
      "Render a movie: keyframes (scenes) interpolated frame by frame (docs/contract.md §8), to an "
      "H.264 .mp4 or an image sequence (a %04d pattern)");
  addRenderOptions(*cmd, a->render);
  cmd->remove_option(cmd->get_option("--scene"));
  cmd->add_option("--scene", a->scenes,
                  "A keyframe's scene file; give one per keyframe, in order (one scene and "
                  "--orbit 360 make a turntable)");
  cmd->add_option("--animation", a->animation,
                  "An animation file (tfstudio.animation): keyframes with times, fps, orbit, size");
  cmd->add_option("--times", a->times,
                  "The keyframes' times in seconds T0,T1,... (default: evenly over --duration)");
  addNumber(*cmd, "--duration", a->duration, ranges::kMovieDuration,
            "The movie's length in seconds (default 2 per segment, and 2 for one keyframe)");
  addNumber(*cmd, "--fps", a->fps, ranges::kMovieFps, "Frames per second");
  addNumber(*cmd, "--orbit", a->orbit, ranges::kMovieOrbit,
            "Degrees of azimuth added over the movie, on top of the keyframes");
  cmd->add_option("--play", a->play,
                  "Play a time series: volume.time swept from T0 at the first frame to T1 at the "
                  "last (T0,T1, steps from 0; over the keyframes' own time)");
  cmd->add_option(
      "--write-scenes", a->scenesOut,
      "Also save each frame's scene (a pattern with %04d, e.g. scenes/f%04d.scene.json): "
      "tfstudio render --scene remakes the frame exactly");
  cmd->add_option("-o,--output", a->out,
                  "movie.mp4 (H.264, yuv420p, even sizes) or frames/f%04d.png (any image format "
                  "render writes)")
      ->required();
  return {cmd, [a, cmd] { return runMovie(*a, *cmd); }};
}

}  // namespace tfs::app
