#include "renderer/gpu/movie.h"

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "renderer/core/error.h"
#include "renderer/core/output_file.h"
#include "renderer/formats/labels/label_io.h"
#include "renderer/gpu/gl.h"
#include "renderer/image/image_io.h"
#include "renderer/image/movie_file.h"

namespace tfs {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Every file of a movie job is written to a temporary name beside its target and moved into
/// place only when the whole job has succeeded, so that a failure or a cancel removes exactly
/// the temporaries this run made: never a file an earlier run left, never a device. A target
/// that is a device or FIFO is written through (it cannot be renamed over) and never removed.
class Staging {
 public:
  /// Where `path` is to be written now: a temporary beside it, or `path` itself for a device.
  std::string stage(const std::string& path) {
    const OutputTarget target = outputTargetForWriting(path);
    if (target.stream) {
      return path;
    }
    const fs::path t(target.path);
    std::string temporary =
        (fs::path(target.tempDir) / ("." + t.filename().string() + ".partial-" +
                                     std::to_string(getpid()) + t.extension().string()))
            .string();
    std::lock_guard lock(mutex_);
    files_.push_back({temporary, target});
    return temporary;
  }

  /// Moves every temporary over its target, in the order staged.
  void placeAll() {
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < files_.size(); ++i) {
      try {
        placeOutput(files_[i].temporary, files_[i].target);
      } catch (...) {
        files_.erase(files_.begin(), files_.begin() + static_cast<std::ptrdiff_t>(i) + 1);
        throw;  // the rest stay temporaries, and discard() removes them
      }
    }
    files_.clear();
  }

  /// Removes the temporaries (the files this run made), nothing else.
  void discard() {
    std::lock_guard lock(mutex_);
    for (const File& f : files_) {
      std::error_code ec;
      fs::remove(f.temporary, ec);
    }
    files_.clear();
  }

 private:
  struct File {
    std::string temporary;
    OutputTarget target;
  };
  std::mutex mutex_;
  std::vector<File> files_;
};

/// The second thread: encodes (MP4) or writes (sequence) the frames the render loop hands over,
/// one waiting at most, so that a frame renders while the one before it is written.
class FrameWriter {
 public:
  FrameWriter(const MovieJob& job, const std::string& temporaryMp4, Staging& staging)
      : job_(job), staging_(staging) {
    if (!temporaryMp4.empty()) {
      mp4_ = std::make_unique<Mp4Writer>(temporaryMp4, job.width, job.height, job.animation.fps);
    }
    thread_ = std::thread([this] { loop(); });
  }
  ~FrameWriter() { stop(); }
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  /// Hands frame k over; returns the seconds spent waiting for room. Rethrows a writer's error.
  double push(int k, std::vector<float> pixels) {
    const auto t0 = Clock::now();
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return queue_.empty() || error_; });
    rethrowLocked();
    queue_.push_back({k, std::move(pixels)});
    changed_.notify_all();
    return secondsSince(t0);
  }

  /// Waits for every frame, then finishes the movie. Rethrows a writer's error.
  void finish() {
    stop();
    {
      std::lock_guard lock(mutex_);
      rethrowLocked();
    }
    if (mp4_) {
      const auto t0 = Clock::now();
      mp4_->finish();
      encodeSeconds_ += secondsSince(t0);
    }
  }

  void stop() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
      changed_.notify_all();
    }
    if (thread_.joinable()) {
      thread_.join();
    }
  }

  double encodeSeconds() const { return encodeSeconds_; }
  std::string encoder() const { return mp4_ ? mp4_->encoderName() : std::string(); }

 private:
  struct Item {
    int k = 0;
    std::vector<float> pixels;
  };

  void rethrowLocked() {
    if (error_) {
      std::rethrow_exception(error_);
    }
  }

  void loop() {
    for (;;) {
      Item item;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return !queue_.empty() || done_; });
        if (queue_.empty() || error_) {
          return;
        }
        item = std::move(queue_.front());
      }
      const auto t0 = Clock::now();
      try {
        write(item);
      } catch (...) {
        std::lock_guard lock(mutex_);
        error_ = std::current_exception();
      }
      std::lock_guard lock(mutex_);
      encodeSeconds_ += secondsSince(t0);
      queue_.pop_front();  // only now is there room: one frame is written at a time
      changed_.notify_all();
    }
  }

  void write(const Item& item) {
    if (mp4_) {
      mp4_->write(item.pixels);
      return;
    }
    writeImage(staging_.stage(framePath(job_.output, item.k)), job_.width, job_.height,
               item.pixels);
  }

  const MovieJob& job_;
  Staging& staging_;
  std::unique_ptr<Mp4Writer> mp4_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Item> queue_;
  bool done_ = false;
  std::exception_ptr error_;
  double encodeSeconds_ = 0.0;
  std::thread thread_;
};

/// The scene file of frame k: its volume named relative to where it goes (`path`), written to
/// `writeTo`.
void saveFrameScene(const MovieJob& job, Scene scene, const std::string& path,
                    const std::string& writeTo) {
  scene.volume.path = sceneRelativeVolume(job.volumePath, path);
  relativeSceneLabels(scene.volume.labels, path);
  saveScene(scene, writeTo);
}

/// Gives the caster frame `scene`'s label table and mode: mode off where the scene has none.
void applyFrameLabels(const MovieJob& job, const Scene& scene,
                      const std::map<std::string, LabelTable>& tables, RayCaster& caster) {
  if (!job.labels) {
    return;
  }
  const std::optional<SceneLabels>& l = scene.volume.labels;
  if (!l) {
    caster.setLabelTable(completeLabelTable({}, *job.labels), LabelMode::Off);
  } else if (l->table) {
    caster.setLabelTable(completeLabelTable(*l->table, *job.labels), l->mode);
  } else if (!l->tablePath.empty()) {
    caster.setLabelTable(tables.at(l->tablePath), l->mode);
  } else {
    caster.setLabelTable(completeLabelTable({}, *job.labels), l->mode);
  }
}

}  // namespace

namespace {

/// What two paths that name one file share: the device and inode of a file that exists (so that
/// hard links and symlinks meet), else the path made absolute with its existing folders'
/// symlinks resolved.
std::string fileIdentity(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    return "inode:" + std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino);
  }
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return "path:" + (ec ? path : canonical.lexically_normal().string());
}

/// Every file the job reads: the volume, the label map and tables, the keyframes' own files, and
/// the caller's (an animation file, a TF file).
std::map<std::string, std::string> jobInputs(const MovieJob& job) {
  std::vector<std::pair<std::string, std::string>> named;
  const auto add = [&](const std::string& path, const std::string& what) {
    if (!path.empty() && path.rfind("synthetic:", 0) != 0) {
      named.emplace_back(path, what);
    }
  };
  add(job.volumePath, "the volume");
  for (const Keyframe& k : job.animation.keyframes) {
    add(k.source, "a keyframe's scene");
    if (const std::optional<SceneLabels>& l = k.scene.volume.labels) {
      add(l->path, "the label map");
      add(l->tablePath, "a label table");
    }
  }
  for (const std::string& in : job.inputs) {
    add(in, "an input");
  }
  std::map<std::string, std::string> byIdentity;
  for (const auto& [path, what] : named) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) {
      byIdentity.emplace(fileIdentity(path), what + " " + path);
    }
  }
  return byIdentity;
}

/// `what` with the temporary file's name replaced by the movie's: the encoder's errors name the
/// file it writes, and the user knows the movie by its own name.
std::string namingTheMovie(std::string what, const std::string& partial, const std::string& movie) {
  for (std::size_t at = partial.empty() ? std::string::npos : what.find(partial);
       at != std::string::npos; at = what.find(partial)) {
    what.replace(at, partial.size(), movie);
  }
  return what;
}

/// The volume a frame shows: its scene's volume.time of job.series, uploaded when it is not what
/// the last frame showed (`shown`: the step, or the blend's time; NaN before the first).
void showFrameTime(const MovieJob& job, const Scene& scene, int k, double& shown,
                   RayCaster& caster) {
  if (!job.series) {
    return;
  }
  const double time = scene.volume.time.value_or(0.0);
  const TimeInterpolation mode =
      scene.volume.timeInterpolation.value_or(TimeInterpolation::Nearest);
  const bool blend = mode == TimeInterpolation::Linear && time != std::floor(time);
  const double key = blend ? time : std::floor(time + 0.5);
  if (key == shown) {
    return;
  }
  caster.setVolume(
      volumeAtTime(*job.series, time, mode, "frame " + std::to_string(k) + ": volume.time"));
  if (job.labels) {
    caster.setLabels(*job.labels);  // a new volume drops the last one's labels
  }
  shown = key;
}

}  // namespace

void checkMovieOutput(const MovieJob& job) {
  if (isMp4Path(job.output)) {
    if (checkOutput(job.output).stream) {
      throw InputError(
          job.output +
          ": an MP4 is written to a file (its index comes last), not a device or pipe");
    }
    checkMp4Size(job.output, job.width, job.height);
  } else {
    checkFramePattern(job.output);
    checkImageWritable(framePath(job.output, 0));
  }
  if (!job.scenesPattern.empty()) {
    checkFramePattern(job.scenesPattern);
  }
  // Every output of the whole job, before any frame: each writable, none an input, none twice
  // (a pattern whose folder differs per frame is checked frame by frame too).
  const std::map<std::string, std::string> inputs = jobInputs(job);
  std::map<std::string, std::string> outputs;
  const int total = frameCount(job.animation);
  const auto claim = [&](const std::string& path, const std::string& what) {
    const OutputTarget t = checkOutput(path);
    if (t.stream) {
      return;  // a device is written through, by any number of frames
    }
    const std::string id = fileIdentity(t.path);
    if (const auto in = inputs.find(id); in != inputs.end()) {
      throw InputError(path + ": " + what + " would overwrite " + in->second +
                       ", which this movie reads; choose another name");
    }
    if (const auto [at, fresh] = outputs.emplace(id, what + " " + path); !fresh) {
      throw InputError(path + ": " + what + " and " + at->second +
                       " are one file; give -o and --write-scenes different names");
    }
  };
  const bool mp4 = isMp4Path(job.output);
  if (mp4) {
    claim(job.output, "the movie");
  }
  for (int k = 0; k < total; ++k) {
    if (!mp4) {
      claim(framePath(job.output, k), "frame " + std::to_string(k));
    }
    if (!job.scenesPattern.empty()) {
      claim(framePath(job.scenesPattern, k), "frame " + std::to_string(k) + "'s scene");
    }
  }
}

std::map<std::string, LabelTable> movieLabelTables(const Animation& animation,
                                                   const LabelMap& map) {
  std::map<std::string, LabelTable> tables;
  for (const Keyframe& k : animation.keyframes) {
    const std::optional<SceneLabels>& l = k.scene.volume.labels;
    if (l && !l->table && !l->tablePath.empty() && tables.count(l->tablePath) == 0) {
      tables[l->tablePath] = completeLabelTable(loadLabelTable(l->tablePath), map);
    }
  }
  return tables;
}

Scene movieFrameScene(const MovieJob& job, int k) {
  Scene scene = frameScene(job.animation, k, job.range[0], job.range[1]);
  if (job.play) {
    const int total = frameCount(job.animation);
    const double u = total > 1 ? static_cast<double>(k) / (total - 1) : 0.0;
    scene.volume.time = (*job.play)[0] + ((*job.play)[1] - (*job.play)[0]) * u;
  }
  scene.width = job.width;
  scene.height = job.height;
  scene.volume.path = job.volumePath;
  if (job.adjust) {
    job.adjust(scene);
  }
  return sceneFromJson(sceneToJson(scene), "frame " + std::to_string(k));
}

MovieStats renderMovie(const MovieJob& job, RayCaster& caster,
                       const std::function<void(const MovieProgress&)>& progress,
                       const std::atomic<bool>& cancel) {
  MovieStats stats;
  const int total = frameCount(job.animation);
  Staging staging;
  std::string temporary;  // the MP4 as it is encoded
  std::optional<OutputTarget> target;
  if (isMp4Path(job.output)) {
    target = outputTargetForWriting(job.output);
    temporary = (fs::path(target->tempDir) / ("." + fs::path(target->path).filename().string() +
                                              ".partial-" + std::to_string(getpid()) + ".mp4"))
                    .string();
  }
  std::vector<std::string> scenes;
  const auto discard = [&](FrameWriter* writer) {
    if (writer != nullptr) {
      writer->stop();
    }
    staging.discard();
    if (!temporary.empty()) {
      std::error_code ec;
      fs::remove(temporary, ec);
    }
  };
  gl::checkTargetSize(job.width, job.height);
  std::map<std::string, LabelTable> labelTables;
  if (job.labels) {
    labelTables = movieLabelTables(job.animation, *job.labels);
    caster.setLabels(*job.labels);
  }
  gl::OffscreenTarget image(job.width, job.height);
  double shownTime = std::numeric_limits<double>::quiet_NaN();
  const auto t0 = Clock::now();
  std::unique_ptr<FrameWriter> writer;
  try {
    writer = std::make_unique<FrameWriter>(job, temporary, staging);
    for (int k = 0; k < total; ++k) {
      if (cancel.load()) {
        stats.cancelled = true;
        discard(writer.get());
        stats.totalSeconds = secondsSince(t0);
        return stats;
      }
      const Scene scene = movieFrameScene(job, k);
      if (!job.scenesPattern.empty()) {
        scenes.push_back(framePath(job.scenesPattern, k));
        saveFrameScene(job, scene, scenes.back(), staging.stage(scenes.back()));
      }
      const auto tRender = Clock::now();
      showFrameTime(job, scene, k, shownTime, caster);
      applyFrameLabels(job, scene, labelTables, caster);
      caster.render(*scene.tf, scene.settings, scene.camera,
                    {image.framebuffer(), 0, 0, job.width, job.height}, true);
      std::vector<float> pixels = image.readPixels();
      gl::checkErrors("movie frame");
      if (job.opaque) {
        for (std::size_t i = 3; i < pixels.size(); i += 4) {
          pixels[i] = 1.0f;
        }
      }
      stats.renderSeconds += secondsSince(tRender);
      stats.waitSeconds += writer->push(k, std::move(pixels));
      stats.frames = k + 1;
      if (progress) {
        progress({k + 1, total, secondsSince(t0)});
      }
    }
    writer->finish();
    // Every frame and scene is written: only now do they replace what was there.
    staging.placeAll();
    if (target) {
      placeOutput(temporary, *target);
      temporary.clear();
    }
  } catch (const Error& e) {
    discard(writer.get());
    const std::string what = namingTheMovie(e.what(), target ? temporary : "", job.output);
    if (dynamic_cast<const InputError*>(&e) != nullptr) {
      throw InputError(what);
    }
    throw Error(what);
  } catch (...) {
    discard(writer.get());
    throw;
  }
  stats.encodeSeconds = writer->encodeSeconds();
  stats.encoder = writer->encoder();
  if (target) {
    stats.written.push_back(job.output);
  } else {
    for (int k = 0; k < total; ++k) {
      stats.written.push_back(framePath(job.output, k));
    }
  }
  stats.written.insert(stats.written.end(), scenes.begin(), scenes.end());
  stats.totalSeconds = secondsSince(t0);
  return stats;
}

}  // namespace tfs
