// Export movie in the GUI: renderMovie (renderer/gpu/movie.h) on a thread of its own, with a
// headless GL context and a caster of its own, so that the window stays live while it runs.
// The UI polls it once per frame for the progress and the outcome.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "renderer/gpu/movie.h"
#include "renderer/volume/volume.h"
#include "ui/animation_panel.h"

namespace tfs::app {

class MovieExport {
 public:
  MovieExport() = default;
  ~MovieExport();
  MovieExport(const MovieExport&) = delete;
  MovieExport& operator=(const MovieExport&) = delete;

  /// Starts the export of `job` from `volume` (shared: the document may replace its volume
  /// meanwhile). The job was checked (checkMovieOutput) by the caller.
  void start(MovieJob job, std::shared_ptr<const Volume> volume);
  bool running() const { return running_.load(); }
  /// Asks the export to stop; it removes what it wrote.
  void cancel() { cancel_.store(true); }
  /// The progress and the last outcome, for the panel.
  ui::MovieExportView view() const;
  /// True once, on the first poll after an export ended.
  bool finished();

 private:
  void run(const MovieJob& job, const std::shared_ptr<const Volume>& volume);

  std::atomic<bool> running_{false};
  std::atomic<bool> cancel_{false};
  std::atomic<bool> ended_{false};
  std::atomic<int> done_{0};
  std::atomic<int> total_{0};
  std::atomic<double> elapsed_{0.0};
  mutable std::mutex mutex_;
  std::string last_;
  bool failed_ = false;
  std::thread thread_;
};

}  // namespace tfs::app
