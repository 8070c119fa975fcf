#include "renderer/render/movie.h"

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "renderer/core/error.h"
#include "renderer/core/output_file.h"
#include "renderer/formats/labels/label_io.h"
#include "renderer/gl/gl.h"
#include "renderer/image/image_io.h"
#include "renderer/image/movie_file.h"

namespace tfs {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The second thread: encodes (MP4) or writes (sequence) the frames the render loop hands over,
/// one waiting at most, so that a frame renders while the one before it is written.
class FrameWriter {
 public:
  FrameWriter(const MovieJob& job, const std::string& temporaryMp4) : job_(job) {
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
  std::vector<std::string> written() {
    std::lock_guard lock(mutex_);
    return written_;
  }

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
    const std::string path = framePath(job_.output, item.k);
    writeImage(path, job_.width, job_.height, item.pixels);
    std::lock_guard lock(mutex_);
    written_.push_back(path);
  }

  const MovieJob& job_;
  std::unique_ptr<Mp4Writer> mp4_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Item> queue_;
  bool done_ = false;
  std::exception_ptr error_;
  double encodeSeconds_ = 0.0;
  std::vector<std::string> written_;
  std::thread thread_;
};

void removeAll(const std::vector<std::string>& files) {
  for (const std::string& f : files) {
    std::error_code ec;
    fs::remove(f, ec);
  }
}

/// The scene file of frame k: its volume named relative to it.
void saveFrameScene(const MovieJob& job, Scene scene, const std::string& path) {
  scene.volume.path = sceneRelativeVolume(job.volumePath, path);
  relativeSceneLabels(scene.volume.labels, path);
  saveScene(scene, path);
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
    const std::string first = framePath(job.output, 0);
    checkOutput(first);
    checkImageWritable(first);
  }
  if (!job.scenesPattern.empty()) {
    checkFramePattern(job.scenesPattern);
    checkOutput(framePath(job.scenesPattern, 0));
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
  std::string temporary;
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
      removeAll(writer->written());
    }
    removeAll(scenes);
    if (!temporary.empty()) {
      removeAll({temporary});
    }
  };
  gl::checkTargetSize(job.width, job.height);
  std::map<std::string, LabelTable> labelTables;
  if (job.labels) {
    labelTables = movieLabelTables(job.animation, *job.labels);
    caster.setLabels(*job.labels);
  }
  gl::OffscreenTarget image(job.width, job.height);
  const auto t0 = Clock::now();
  std::unique_ptr<FrameWriter> writer;
  try {
    writer = std::make_unique<FrameWriter>(job, temporary);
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
        saveFrameScene(job, scene, scenes.back());
      }
      const auto tRender = Clock::now();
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
  } catch (...) {
    discard(writer.get());
    throw;
  }
  stats.encodeSeconds = writer->encodeSeconds();
  stats.encoder = writer->encoder();
  if (target) {
    placeOutput(temporary, *target);
    stats.written.push_back(job.output);
  } else {
    stats.written = writer->written();
  }
  stats.written.insert(stats.written.end(), scenes.begin(), scenes.end());
  stats.totalSeconds = secondsSince(t0);
  return stats;
}

}  // namespace tfs
