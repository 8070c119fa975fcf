// Loading a volume off the UI thread: the file is read, its histogram and empty-space block ranges
// computed, and (given a context that shares with the UI's) its texture made, on a worker; the UI
// thread polls once per frame and only takes the result in. Starting a
// new load or cancelling never waits for the old worker: a cancelled job is kept aside until it
// notices and ends, then dropped.
#pragma once

#include <chrono>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "renderer/formats/volume/time_series.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/gpu/ray_caster.h"
#include "renderer/render/empty_space.h"

namespace tfs::app {

struct LoadedVolume {
  Volume volume;
  Histogram histogram;
  JointHistogram joint;  ///< value × gradient magnitude, for the 2D editor
  BlockRanges blocks;
  std::optional<VolumeTexture> texture;  ///< made on the worker when the app can; else empty
  std::optional<RawSpec> raw;            ///< the raw layout it was read with, if any
  std::optional<glm::dvec3> spacing;     ///< the spacing given over the file's own, if any
  double seconds = 0.0;                  ///< time from start() to the result
  /// The series `volume` is step 0 of (docs/contract.md §13); null for a single volume.
  std::shared_ptr<const TimeSeries> series;
};

class BackgroundLoad {
 public:
  /// `prepare`, when given, runs on the worker after the volume is read (the app makes the
  /// texture there); what it throws ends the load with that error.
  explicit BackgroundLoad(std::function<void(LoadedVolume&)> prepare = {})
      : prepare_(std::move(prepare)) {}
  BackgroundLoad(const BackgroundLoad&) = delete;
  BackgroundLoad& operator=(const BackgroundLoad&) = delete;
  /// Cancels every job and waits for them (at exit only).
  ~BackgroundLoad();

  /// The loads started from now on may read data outside a header's folder (for the session,
  /// once the user said so).
  void allowDataOutsideHeaderFolder() { options_.allowDataOutsideHeaderFolder = true; }
  /// Starts loading `spec` (with `spacing` over the file's own, when given); a load in progress
  /// is cancelled (not waited for).
  void start(const std::string& spec, const std::optional<RawSpec>& raw = std::nullopt,
             const std::optional<glm::dvec3>& spacing = std::nullopt);
  /// Cancels the load in progress; poll() then throws LoadCancelled once.
  void cancel();
  bool active() const { return current_.has_value(); }
  const std::string& spec() const;
  /// The raw layout of the load in progress, if it has one.
  std::optional<RawSpec> raw() const { return current_ ? current_->raw : std::nullopt; }
  float progress() const;

  /// The finished volume, once; nullopt while the load runs or when there is none. Rethrows the
  /// load's error (InputError, LoadCancelled, ...) once it has ended with one. Never blocks.
  std::optional<LoadedVolume> poll();

 private:
  struct Job {
    std::string spec;
    std::optional<RawSpec> raw;
    std::shared_ptr<LoadControl> control;
    std::future<LoadedVolume> result;
    std::chrono::steady_clock::time_point started;
  };
  void reapAbandoned();

  std::function<void(LoadedVolume&)> prepare_;
  LoadOptions options_;
  std::optional<Job> current_;
  std::vector<Job> abandoned_;
};

}  // namespace tfs::app
