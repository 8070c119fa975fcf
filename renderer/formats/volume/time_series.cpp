// Series of volumes: which sources hold several steps, how each reads one, the checks that every
// step lies on step 0's grid, the series' range, and the volume at a time between steps.
#include "renderer/formats/volume/time_series.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <utility>

#include "renderer/core/error.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/volume/io_util.h"
#include "renderer/formats/volume/readers.h"
#include "renderer/formats/volume/zarr.h"
#include "renderer/volume/synthetic.h"

namespace tfs {
namespace fs = std::filesystem;

const char* timeInterpolationName(TimeInterpolation mode) {
  return mode == TimeInterpolation::Linear ? "linear" : "nearest";
}

std::optional<TimeInterpolation> parseTimeInterpolation(std::string_view text) {
  if (text == "nearest") {
    return TimeInterpolation::Nearest;
  }
  if (text == "linear") {
    return TimeInterpolation::Linear;
  }
  return std::nullopt;
}

TimeSeries::TimeSeries(std::string source, std::string kind, int steps)
    : source_(std::move(source)), kind_(std::move(kind)), steps_(steps) {}

std::string TimeSeries::stepName(int t) const {
  return steps_ == 1 ? source_ : source_ + " step " + std::to_string(t);
}

std::size_t TimeSeries::stepBytes() const {
  std::size_t bytes = 0;
  for (int c = 0; c < grid_.channelCount(); ++c) {
    bytes += grid_.channel(c).voxelCount() * voxelSize(grid_.channel(c).type);
  }
  return bytes;
}

std::array<double, 2> TimeSeries::range(int channel) const {
  const std::lock_guard lock(mutex_);
  return ranges_.at(static_cast<std::size_t>(channel));
}

namespace {

std::string dimsText(const Volume& v) {
  return std::to_string(v.dims[0]) + "x" + std::to_string(v.dims[1]) + "x" +
         std::to_string(v.dims[2]);
}

/// Widens `r` to hold `v`'s range (a range of NaN, from a volume without finite values, adds
/// nothing).
void widen(std::array<double, 2>& r, const std::array<double, 2>& v) {
  if (std::isfinite(v[0]) && std::isfinite(v[1])) {
    r[0] = std::min(r[0], v[0]);
    r[1] = std::max(r[1], v[1]);
  }
}

}  // namespace

void TimeSeries::checkStep(const Volume& v, int t) const {
  const std::string name = stepName(t);
  if (v.dims != grid_.dims) {
    throw InputError(name + ": " + dimsText(v) + " voxels; step 0 has " + dimsText(grid_) +
                     " (every step of a series lies on one grid)");
  }
  if (!sameGrid(v, grid_)) {
    throw InputError(name + ": its spacing, orientation or origin is not step 0's (every step of " +
                     "a series lies on one grid)");
  }
  if (v.channelCount() != grid_.channelCount()) {
    throw InputError(name + ": " + std::to_string(v.channelCount()) + " channels; step 0 has " +
                     std::to_string(grid_.channelCount()));
  }
  for (int c = 0; c < v.channelCount(); ++c) {
    if (v.channel(c).type != grid_.channel(c).type ||
        v.channel(c).slope != grid_.channel(c).slope ||
        v.channel(c).intercept != grid_.channel(c).intercept) {
      throw InputError(name + ": voxel type " + voxelTypeName(v.channel(c).type) +
                       " or value scaling differs from step 0's (" +
                       voxelTypeName(grid_.channel(c).type) + ")");
    }
  }
}

void TimeSeries::open(const std::vector<const Volume*>& known, LoadControl* control) {
  std::vector<Volume> read;  // the sampled steps that no caller had
  std::vector<const Volume*> sample = known;
  if (known.empty()) {
    read.push_back(this->read(0, control));
  }
  // Every step while they are small (the range is then exact), else 8 spread over the series.
  const Volume& first = known.empty() ? read.front() : *known.front();
  const double total =
      static_cast<double>(first.byteSize()) * static_cast<double>(first.channelCount()) * steps_;
  const int count = known.empty() && total > 256.0 * 1048576.0 ? std::min(steps_, 8) : steps_;
  // Sample k of count: evenly spaced from the first step to the last.
  auto stepOf = [&](int k) {
    return count == 1
               ? 0
               : static_cast<int>(std::lround(static_cast<double>(k) * (steps_ - 1) / (count - 1)));
  };
  if (sample.empty()) {
    for (int k = 1; k < count; ++k) {
      read.push_back(this->read(stepOf(k), control));
    }
    for (const Volume& v : read) {
      sample.push_back(&v);
    }
  }
  grid_ = sample.front()->withoutVoxels();
  ranges_.assign(
      static_cast<std::size_t>(grid_.channelCount()),
      {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()});
  for (std::size_t k = 0; k < sample.size(); ++k) {
    const Volume& v = *sample[k];
    if (k > 0) {
      checkStep(v, stepOf(static_cast<int>(k)));
    }
    for (int c = 0; c < v.channelCount(); ++c) {
      widen(ranges_[static_cast<std::size_t>(c)], v.channel(c).range);
    }
  }
  for (auto& r : ranges_) {
    if (!(r[0] <= r[1])) {
      r = {0.0, 0.0};  // no finite value in any step read
    }
  }
  grid_.range = ranges_[0];
  const bool all = static_cast<int>(sample.size()) == steps_;
  rangeNote_ =
      all ? "over all " + std::to_string(steps_) + " steps"
          : "from " + std::to_string(sample.size()) + " of " + std::to_string(steps_) + " steps";
}

Volume TimeSeries::step(int t, LoadControl* control) const {
  if (t < 0 || t >= steps_) {
    throw InputError(source_ + ": time step " + std::to_string(t) + " is outside 0 .. " +
                     std::to_string(steps_ - 1));
  }
  Volume v = read(t, control);
  checkStep(v, t);
  const std::lock_guard lock(mutex_);
  for (int c = 0; c < v.channelCount(); ++c) {
    auto& r = ranges_[static_cast<std::size_t>(c)];
    widen(r, v.channel(c).range);
    (c == 0 ? v : v.channels[static_cast<std::size_t>(c - 1)]).range = r;
  }
  return v;
}

namespace {

/// Steps held in memory: a file that reads only whole (a NIfTI, a gzip NRRD), or one volume.
class MemorySeries : public TimeSeries {
 public:
  MemorySeries(std::string source, std::string kind, std::vector<Volume> steps)
      : TimeSeries(std::move(source), std::move(kind), static_cast<int>(steps.size())),
        steps_(std::move(steps)) {
    std::vector<const Volume*> all;
    for (const Volume& v : steps_) {
      all.push_back(&v);
    }
    open(all, nullptr);
  }
  std::string stepName(int t) const override {
    return steps_.size() == 1 ? source_ : steps_[static_cast<std::size_t>(t)].source;
  }

 protected:
  Volume read(int t, LoadControl* /*control*/) const override {
    return steps_[static_cast<std::size_t>(t)];
  }

 private:
  std::vector<Volume> steps_;
};

/// A raw 4D NRRD: each step read at its offset.
class NrrdSeries : public TimeSeries {
 public:
  NrrdSeries(const std::string& path, int steps, LoadOptions options, LoadControl* control)
      : TimeSeries(path, "4D NRRD", steps), options_(options) {
    open({}, control);
  }

 protected:
  Volume read(int t, LoadControl* control) const override {
    const detail::ScopedLoadOptions scoped(options_);  // a detached header's data file
    return checkedVolume(loadNrrdStep(source_, t, control), options_);
  }

 private:
  LoadOptions options_;
};

/// A folder or glob of volume files, one step each.
class FileSeries : public TimeSeries {
 public:
  FileSeries(const std::string& spec, std::vector<std::string> files, LoadOptions options,
             LoadControl* control)
      : TimeSeries(spec, "a series of volumes", static_cast<int>(files.size())),
        files_(std::move(files)),
        options_(options) {
    open({}, control);
  }
  std::string stepName(int t) const override { return files_[static_cast<std::size_t>(t)]; }

 protected:
  Volume read(int t, LoadControl* control) const override {
    return loadVolume(files_[static_cast<std::size_t>(t)], std::nullopt, control, options_);
  }

 private:
  std::vector<std::string> files_;
  LoadOptions options_;
};

/// An OME-Zarr store's time axis, at the level a whole read takes.
class ZarrSeries : public TimeSeries {
 public:
  ZarrSeries(const std::string& path, zarr::Store store, LoadOptions options, LoadControl* control)
      : TimeSeries(path, "OME-Zarr time axis", store.timeSteps),
        store_(std::move(store)),
        level_(zarr::wholeLevel(store_)),
        options_(options) {
    open({}, control);
  }

 protected:
  Volume read(int t, LoadControl* control) const override {
    return checkedVolume(zarr::readLevel(store_, level_, t, control), options_);
  }

 private:
  zarr::Store store_;
  int level_;
  LoadOptions options_;
};

class BeatingSeries : public TimeSeries {
 public:
  BeatingSeries(const std::string& spec, BeatingSpec b, LoadOptions options)
      : TimeSeries(spec, "synthetic series", b.steps), spec_(b), options_(options) {
    open({}, nullptr);
  }

 protected:
  Volume read(int t, LoadControl* /*control*/) const override {
    return checkedVolume(makeBeatingStep(spec_, t), options_);
  }

 private:
  BeatingSpec spec_;
  LoadOptions options_;
};

std::vector<Volume> checkedVolumes(std::vector<Volume> steps, const LoadOptions& options) {
  for (Volume& v : steps) {
    v = checkedVolume(std::move(v), options);
  }
  return steps;
}

}  // namespace

std::shared_ptr<const TimeSeries> openTimeSeriesIfSeveral(const std::string& spec,
                                                          const std::optional<RawSpec>& raw,
                                                          LoadControl* control,
                                                          const LoadOptions& options) {
  const detail::ScopedLoadOptions scoped(options);
  if (spec.rfind("synthetic:beating", 0) == 0) {
    return std::make_shared<BeatingSeries>(spec, parseBeating(spec), options);
  }
  if (raw || spec.rfind("synthetic:", 0) == 0) {
    return nullptr;
  }
  std::error_code ec;
  const bool glob = spec.find_first_of("*?[") != std::string::npos && !fs::exists(spec, ec);
  if (glob || fs::is_directory(spec, ec)) {
    if (!glob && zarr::isZarr(spec)) {
      zarr::Store store = zarr::openStore(spec);
      return store.timeSteps > 1
                 ? std::make_shared<ZarrSeries>(spec, std::move(store), options, control)
                 : nullptr;
    }
    if (!glob && isDicomFolder(spec)) {
      std::vector<Volume> steps = checkedVolumes(loadDicomSteps(spec, control), options);
      return steps.size() > 1 ? std::make_shared<MemorySeries>(spec, "DICOM temporal positions",
                                                               std::move(steps))
                              : nullptr;
    }
    std::vector<std::string> files = volumeSeriesFiles(spec);
    return files.size() > 1 ? std::make_shared<FileSeries>(spec, std::move(files), options, control)
                            : nullptr;
  }
  if (!fs::is_regular_file(spec, ec)) {
    return nullptr;  // loadVolume says what is wrong with it
  }
  const std::string ext = detail::lowerExtension(spec);
  const std::string name = detail::lower(fs::path(spec).filename().string());
  if (ext == ".nrrd" || ext == ".nhdr") {
    const NrrdSeriesInfo info = nrrdSeriesInfo(spec);
    if (info.steps <= 1) {
      return nullptr;
    }
    if (info.seekable) {
      return std::make_shared<NrrdSeries>(spec, info.steps, options, control);
    }
    return std::make_shared<MemorySeries>(spec, "4D NRRD (gzip, held whole)",
                                          checkedVolumes(loadNrrdSteps(spec, control), options));
  }
  if (ext == ".nii" || ext == ".hdr" || name.ends_with(".nii.gz")) {
    std::vector<Volume> steps = checkedVolumes(loadNiftiSteps(spec, control), options);
    return steps.size() > 1
               ? std::make_shared<MemorySeries>(spec, "4D NIfTI (held whole)", std::move(steps))
               : nullptr;
  }
  return nullptr;
}

OpenedVolume openVolume(const std::string& spec, const std::optional<RawSpec>& raw,
                        LoadControl* control, const LoadOptions& options) {
  OpenedVolume o;
  if (!raw && isDicomFolder(spec)) {  // read once, whether or not it is a series
    std::vector<Volume> steps = checkedVolumes(loadDicomSteps(spec, control), options);
    if (steps.size() == 1) {
      o.first = std::move(steps.front());
      return o;
    }
    o.series = std::make_shared<MemorySeries>(spec, "DICOM temporal positions", std::move(steps));
  } else {
    o.series = openTimeSeriesIfSeveral(spec, raw, control, options);
  }
  o.first = o.series ? o.series->step(0, control) : loadVolume(spec, raw, control, options);
  return o;
}

std::shared_ptr<const TimeSeries> openTimeSeries(const std::string& spec,
                                                 const std::optional<RawSpec>& raw,
                                                 LoadControl* control, const LoadOptions& options) {
  OpenedVolume o = openVolume(spec, raw, control, options);
  if (o.series) {
    return o.series;
  }
  std::vector<Volume> one;
  one.push_back(std::move(o.first));
  return std::make_shared<MemorySeries>(spec, "one volume", std::move(one));
}

void checkTime(double time, int steps, const std::string& where) {
  if (!std::isfinite(time) || time < 0.0 || time > steps - 1) {
    throw InputError(
        where + ": time " + detail::numberText(time) + " is outside the series' " +
        (steps == 1 ? std::string("one step, 0") : "steps 0 .. " + std::to_string(steps - 1)));
  }
}

Volume blendVolumes(const Volume& a, const Volume& b, double f) {
  Volume out = a.withoutVoxels();
  out.channels.clear();
  out.type = VoxelType::Float32;
  out.slope = 1.0;
  out.intercept = 0.0;
  out.data.resize(out.byteSize());
  auto* dst = reinterpret_cast<float*>(out.data.data());
  const int nx = a.dims[0];
  const int ny = a.dims[1];
  for (int z = 0; z < a.dims[2]; ++z) {
    for (int y = 0; y < ny; ++y) {
      for (int x = 0; x < nx; ++x) {
        const double v = (1.0 - f) * a.value(x, y, z) + f * b.value(x, y, z);
        dst[(static_cast<std::size_t>(z) * ny + y) * nx + x] = static_cast<float>(v);
      }
    }
  }
  out.range = a.range;
  for (std::size_t c = 0; c < a.channels.size(); ++c) {
    out.channels.push_back(blendVolumes(a.channels[c], b.channels[c], f));
  }
  return out;
}

Volume volumeAtTime(const TimeSeries& series, double time, TimeInterpolation mode,
                    const std::string& where, LoadControl* control) {
  checkTime(time, series.steps(), where);
  const int lo = static_cast<int>(std::floor(time));
  const double f = time - lo;
  if (mode == TimeInterpolation::Nearest || f == 0.0) {
    const int t = std::min(static_cast<int>(std::floor(time + 0.5)), series.steps() - 1);
    Volume v = series.step(t, control);
    if (series.steps() > 1) {
      v.source = series.stepName(t);
    }
    return v;
  }
  const Volume a = series.step(lo, control);
  const Volume b = series.step(lo + 1, control);
  Volume v = blendVolumes(a, b, f);
  v.source = series.stepName(lo) + " blended with step " + std::to_string(lo + 1) + " at " +
             detail::numberText(f);
  return v;
}

Volume loadVolumeAt(const std::string& spec, const std::optional<RawSpec>& raw,
                    const LoadOptions& options, double time, TimeInterpolation mode,
                    const std::string& where, LoadControl* control) {
  OpenedVolume o = openVolume(spec, raw, control, options);
  const auto& series = o.series;
  if (!series) {
    checkTime(time, 1, where);
    return std::move(o.first);
  }
  Volume v = time == 0.0 ? std::move(o.first) : volumeAtTime(*series, time, mode, where, control);
  if (time == 0.0) {
    v.source = series->stepName(0);
  }
  v.warnings.push_back(spec + ": " + series->kind() + ", " + std::to_string(series->steps()) +
                       " steps; showing " +
                       (mode == TimeInterpolation::Linear && time != std::floor(time)
                            ? "time " + detail::numberText(time) + " (linear)"
                            : "step " + std::to_string(static_cast<int>(std::floor(time + 0.5)))) +
                       "; value range " + series->rangeNote());
  return v;
}

}  // namespace tfs
