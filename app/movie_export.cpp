#include "app/movie_export.h"

#include <cstdio>
#include <exception>

#include "renderer/gpu/headless_context.h"

namespace tfs::app {

MovieExport::~MovieExport() {
  cancel_.store(true);
  if (thread_.joinable()) {
    thread_.join();
  }
}

void MovieExport::start(MovieJob job, std::shared_ptr<const Volume> volume) {
  if (thread_.joinable()) {
    thread_.join();  // the last export has ended (running() is false)
  }
  cancel_.store(false);
  ended_.store(false);
  done_.store(0);
  total_.store(frameCount(job.animation));
  elapsed_.store(0.0);
  running_.store(true);
  thread_ =
      std::thread([this, job = std::move(job), volume = std::move(volume)] { run(job, volume); });
}

void MovieExport::run(const MovieJob& job, const std::shared_ptr<const Volume>& volume) {
  std::string outcome;
  bool failed = false;
  try {
    // A context of this thread's own: the UI's stays with the window.
    HeadlessContext context;
    RayCaster caster;
    caster.setVolume(*volume);
    const MovieStats stats = renderMovie(
        job, caster,
        [this](const MovieProgress& p) {
          done_.store(p.done);
          elapsed_.store(p.elapsed);
        },
        cancel_);
    if (stats.cancelled) {
      outcome = "export cancelled: nothing was written";
    } else {
      char text[160];
      std::snprintf(text, sizeof text, " (%d frames in %.1f s, %.2f s a frame)", stats.frames,
                    stats.totalSeconds, stats.frames > 0 ? stats.totalSeconds / stats.frames : 0.0);
      outcome = "wrote " + job.output + text;
    }
  } catch (const std::exception& e) {
    outcome = std::string("export failed: ") + e.what();
    failed = true;
  }
  {
    std::lock_guard lock(mutex_);
    last_ = outcome;
    failed_ = failed;
  }
  running_.store(false);
  ended_.store(true);
}

ui::MovieExportView MovieExport::view() const {
  ui::MovieExportView v;
  v.running = running_.load();
  v.done = done_.load();
  v.total = total_.load();
  v.elapsed = elapsed_.load();
  std::lock_guard lock(mutex_);
  v.last = last_;
  v.failed = failed_;
  return v;
}

bool MovieExport::finished() { return ended_.exchange(false); }

}  // namespace tfs::app
