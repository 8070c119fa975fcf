// Time series (docs/contract.md §13): a series of 3D volumes on one grid, read a step at a time
// (a 4D NRRD or NIfTI, a folder or glob of volumes, an OME-Zarr store's time axis, a DICOM
// series with temporal positions, synthetic:beating), and the volume at a time T between steps.
// GL-free; the step cache (step_cache.h) plays one back.
#pragma once

#include <array>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/formats/volume/volume_loader.h"
#include "renderer/volume/volume.h"

namespace tfs {

/// How a time between two steps is shown: the nearest step, or the two neighbours blended voxel by
/// voxel before classification.
enum class TimeInterpolation { Nearest, Linear };
const char* timeInterpolationName(TimeInterpolation mode);
/// "nearest" or "linear"; none for anything else.
std::optional<TimeInterpolation> parseTimeInterpolation(std::string_view text);

/// A series of volumes on one grid. Every step shares step 0's dims, spacing, orientation, voxel
/// type and channels; the series' value range is every step's `range`, so that one TF classifies
/// each step alike. Reading a step is thread-safe.
class TimeSeries {
 public:
  virtual ~TimeSeries() = default;
  TimeSeries(const TimeSeries&) = delete;
  TimeSeries& operator=(const TimeSeries&) = delete;

  int steps() const { return steps_; }
  /// Step 0 without its voxels (grid, type, value scaling, channels' names); `range` is the
  /// series' range as known when it opened.
  const Volume& grid() const { return grid_; }
  /// The value range over the series (per channel): exact when every step was read at the open,
  /// else from evenly spaced steps, widened by any step read since that goes beyond it.
  std::array<double, 2> range(int channel = 0) const;
  /// How the range was found: "over all 12 steps", "from 8 of 100 steps".
  const std::string& rangeNote() const { return rangeNote_; }
  /// What the series is, for info lines: "4D NRRD", "a folder of 12 volumes".
  const std::string& kind() const { return kind_; }
  /// Step t's name in messages: its file, or "FILE step T".
  virtual std::string stepName(int t) const;
  /// Step t, 0 <= t < steps(), with the series' range. Throws InputError naming the step when t
  /// is outside the series or the step's grid, type or channels are not step 0's.
  Volume step(int t, LoadControl* control = nullptr) const;
  /// The bytes one step holds in memory (every channel).
  std::size_t stepBytes() const;

 protected:
  TimeSeries(std::string source, std::string kind, int steps);
  /// Reads step t as its file gives it.
  virtual Volume read(int t, LoadControl* control) const = 0;
  /// Sets the grid from step 0 and the range from `known` steps already read (every step, when
  /// they are all of them) or from up to 8 evenly spaced steps read here.
  void open(const std::vector<const Volume*>& known, LoadControl* control);
  std::string source_;

 private:
  void checkStep(const Volume& v, int t) const;
  std::string kind_;
  int steps_ = 1;
  Volume grid_;
  std::string rangeNote_;
  mutable std::mutex mutex_;
  mutable std::vector<std::array<double, 2>> ranges_;  ///< per channel
};

/// Opens VOLUME as a series: its steps when it has several, else a series of one step (the volume
/// itself). Throws InputError as loadVolume does, and naming a step whose grid differs.
std::shared_ptr<const TimeSeries> openTimeSeries(const std::string& spec,
                                                 const std::optional<RawSpec>& raw = std::nullopt,
                                                 LoadControl* control = nullptr,
                                                 const LoadOptions& options = {});

/// The series VOLUME is when it has several steps (its open reads up to 8 of them for the
/// range, a DICOM folder whole); null for a single volume (nothing read but a DICOM folder).
std::shared_ptr<const TimeSeries> openTimeSeriesIfSeveral(
    const std::string& spec, const std::optional<RawSpec>& raw = std::nullopt,
    LoadControl* control = nullptr, const LoadOptions& options = {});

/// VOLUME read once: its series and step 0 of it when it has several steps, else the volume
/// itself (`series` null). What callers that may get either use (a DICOM folder is read whole to
/// find its temporal positions).
struct OpenedVolume {
  std::shared_ptr<const TimeSeries> series;
  Volume first;
};
OpenedVolume openVolume(const std::string& spec, const std::optional<RawSpec>& raw = std::nullopt,
                        LoadControl* control = nullptr, const LoadOptions& options = {});

/// Throws InputError "WHERE: ..." unless `time` is finite and in [0, steps - 1].
void checkTime(double time, int steps, const std::string& where);
/// The volume at `time` (docs/contract.md §13): the nearest step (halves round up), or with
/// Linear the blend (1 - f)·v_floor + f·v_ceil of data values (a step itself when f = 0).
/// `where` names the flag or field in an error.
Volume volumeAtTime(const TimeSeries& series, double time, TimeInterpolation mode,
                    const std::string& where, LoadControl* control = nullptr);
/// Voxel by voxel (1 - f)·a + f·b of the data values, every channel, as float32 on a's grid with
/// slope 1 and intercept 0; a's range. a and b lie on one grid.
Volume blendVolumes(const Volume& a, const Volume& b, double f);

/// loadVolume at a time: the volume itself when `time` is 0 and VOLUME is not a series, else
/// volumeAtTime of its series. Its warnings say which step (or blend) it is.
Volume loadVolumeAt(const std::string& spec, const std::optional<RawSpec>& raw,
                    const LoadOptions& options, double time, TimeInterpolation mode,
                    const std::string& where, LoadControl* control = nullptr);

}  // namespace tfs
