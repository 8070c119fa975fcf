// OME-NGFF images: the `multiscales` of `.zattrs` (axes, levels, their scale and translation, in
// millimetres), the omero channel names, the tfstudio key for what NGFF cannot say (orientation,
// value scaling), and a level read whole into a Volume on all cores.
#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <iterator>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/core/parallel.h"
#include "renderer/core/system_memory.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/volume/io_util.h"
#include "renderer/formats/volume/readers.h"
#include "renderer/formats/volume/zarr.h"

namespace tfs::zarr {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

[[noreturn]] void fail(const fs::path& file, const std::string& field, const std::string& what) {
  throw InputError(file.string() + ": " + field + ": " + what);
}

json readJson(const fs::path& file) {
  const auto bytes = detail::readWholeFile(file.string());
  if (bytes.size() > (std::size_t{16} << 20)) {
    throw InputError(file.string() + ": more than 16 MiB of metadata");
  }
  try {
    json j = json::parse(bytes.begin(), bytes.end());
    if (!j.is_object()) {
      throw InputError(file.string() + ": not a JSON object");
    }
    return j;
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

/// Millimetres per NGFF space unit (the units of the 0.4 specification, from UDUNITS-2).
double unitToMm(const std::string& unit, const fs::path& file, std::vector<std::string>& warn) {
  static const std::pair<const char*, double> kUnits[] = {
      {"angstrom", 1e-7},    {"attometer", 1e-15},  {"centimeter", 10.0},  {"decimeter", 100.0},
      {"exameter", 1e21},    {"femtometer", 1e-12}, {"foot", 304.8},       {"gigameter", 1e12},
      {"hectometer", 1e5},   {"inch", 25.4},        {"kilometer", 1e6},    {"megameter", 1e9},
      {"meter", 1e3},        {"micrometer", 1e-3},  {"mile", 1609344.0},   {"millimeter", 1.0},
      {"nanometer", 1e-6},   {"parsec", 3.0857e19}, {"petameter", 1e18},   {"picometer", 1e-9},
      {"terameter", 1e15},   {"yard", 914.4},       {"yoctometer", 1e-21}, {"yottameter", 1e27},
      {"zeptometer", 1e-18}, {"zettameter", 1e24}};
  for (const auto& [name, mm] : kUnits) {
    if (unit == name) {
      return mm;
    }
  }
  warn.push_back(file.string() + ": axes: unit '" + unit +
                 "' is not a space unit of NGFF; taken as millimetres");
  return 1.0;
}

struct Axis {
  std::string name;
  std::string type;  ///< "space", "channel", "time" or other
  double mm = 1.0;   ///< millimetres per unit (space axes)
};

std::vector<Axis> readAxes(const json& ms, std::size_t rank, const fs::path& file,
                           std::vector<std::string>& warn) {
  std::vector<Axis> axes;
  if (ms.contains("axes")) {
    const json& a = ms["axes"];
    if (!a.is_array()) {
      fail(file, "multiscales.axes", "must be a list");
    }
    for (const json& e : a) {
      Axis ax;
      if (e.is_string()) {  // NGFF 0.3: names only
        ax.name = e.get<std::string>();
      } else if (e.is_object() && e.contains("name") && e["name"].is_string()) {
        ax.name = e["name"].get<std::string>();
        ax.type = e.value("type", json("")).is_string() ? e.value("type", std::string()) : "";
        if (e.contains("unit") && e["unit"].is_string() && ax.type == "space") {
          ax.mm = unitToMm(e["unit"].get<std::string>(), file, warn);
        }
      } else {
        fail(file, "multiscales.axes", "'" + e.dump() + "' is neither a name nor an axis object");
      }
      if (ax.type.empty()) {
        ax.type = ax.name == "t" ? "time" : ax.name == "c" ? "channel" : "space";
      }
      axes.push_back(ax);
    }
  } else {
    // NGFF 0.1/0.2: always t, c, z, y, x; fewer axes are the last ones.
    static const char* kNames[] = {"t", "c", "z", "y", "x"};
    for (std::size_t i = 5 - std::min<std::size_t>(rank, 5); i < 5; ++i) {
      axes.push_back({kNames[i], i == 0 ? "time" : i == 1 ? "channel" : "space", 1.0});
    }
  }
  if (axes.size() != rank) {
    fail(file, "multiscales.axes",
         std::to_string(axes.size()) + " axes, but the arrays have " + std::to_string(rank));
  }
  int space = 0;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    space += axes[i].type == "space" ? 1 : 0;
    if (i + 3 >= axes.size() && axes[i].type != "space") {
      fail(file, "multiscales.axes",
           "the last three axes must be space (z, y, x), not '" + axes[i].name + "' of type '" +
               axes[i].type + "'");
    }
  }
  if (space != 3) {
    fail(file, "multiscales.axes", std::to_string(space) + " space axes; a volume has 3 (z, y, x)");
  }
  return axes;
}

/// The scale and translation of a dataset (or of the multiscale as a whole), per axis.
void readTransforms(const json& t, std::vector<double>& scale, std::vector<double>& shift,
                    const fs::path& file, const std::string& field) {
  if (t.is_null()) {
    return;
  }
  if (!t.is_array()) {
    fail(file, field, "must be a list");
  }
  for (const json& e : t) {
    const std::string type = e.is_object() ? e.value("type", std::string()) : std::string();
    if (type != "scale" && type != "translation" && type != "identity") {
      fail(file, field, "'" + e.dump() + "' is not a scale, translation or identity");
    }
    if (type == "identity") {
      continue;
    }
    const json& v = e.value(type, json());
    if (!v.is_array() || v.size() != scale.size()) {
      fail(file, field + "." + type,
           "must list " + std::to_string(scale.size()) + " numbers, one per axis");
    }
    for (std::size_t i = 0; i < scale.size(); ++i) {
      const double x = v[i].is_number() ? v[i].get<double>() : std::nan("");
      if (!std::isfinite(x) || (type == "scale" && !(x > 0.0))) {
        fail(file, field + "." + type,
             "'" + v[i].dump() + "' is not a " + (type == "scale" ? "positive " : "") +
                 "finite number");
      }
      if (type == "scale") {
        scale[i] *= x;
      } else {
        shift[i] = shift[i] * 1.0 + x;
      }
    }
  }
}

/// The tfstudio key that `tfstudio convert` writes: orientation and value scaling.
void readOwnKey(const json& z, const fs::path& file, Store& s) {
  if (!z.contains("tfstudio") || !z["tfstudio"].is_object()) {
    return;
  }
  const json& t = z["tfstudio"];
  auto number = [&](const json& v, const std::string& field) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      fail(file, "tfstudio." + field, "'" + v.dump() + "' is not a finite number");
    }
    return v.get<double>();
  };
  if (t.contains("slope")) {
    s.slope = number(t["slope"], "slope");
    if (s.slope == 0.0) {
      fail(file, "tfstudio.slope", "must not be 0");
    }
  }
  if (t.contains("intercept")) {
    s.intercept = number(t["intercept"], "intercept");
  }
  if (t.contains("modality") && t["modality"].is_string()) {
    s.modality = t["modality"].get<std::string>();
  }
  s.labels = s.labels || (t.contains("labels") && t["labels"] == true);
  // Level 0's chunk ranges, channel 0's first: its value range without reading a chunk.
  const json& ranges = t.value("chunkRanges", json());
  if (ranges.is_object() && ranges.contains("0") && ranges["0"].is_array() && !s.levels.empty()) {
    const zarr::Array& a = s.levels[0].array;
    const std::vector<long long> grid = a.chunkGrid();
    std::size_t perChannel = 1;
    for (std::size_t ax = grid.size() - 3; ax < grid.size(); ++ax) {
      perChannel *= static_cast<std::size_t>(grid[ax]);
    }
    const json& r = ranges["0"];
    bool ok = r.size() >= perChannel;
    double lo = INFINITY;
    double hi = -INFINITY;
    for (std::size_t i = 0; ok && i < perChannel; ++i) {
      ok = r[i].is_array() && r[i].size() == 2 && r[i][0].is_number() && r[i][1].is_number();
      if (ok) {
        lo = std::min(lo, r[i][0].get<double>());
        hi = std::max(hi, r[i][1].get<double>());
      }
    }
    if (ok && std::isfinite(lo) && std::isfinite(hi) && lo <= hi) {
      s.hasRange = true;
      s.rangeLo = lo;
      s.rangeHi = hi;
    }
  }
  if (t.contains("directions") || t.contains("origin")) {
    const json& d = t.value("directions", json());
    const json& o = t.value("origin", json());
    if (!d.is_array() || d.size() != 3 || !o.is_array() || o.size() != 3) {
      fail(file, "tfstudio.directions", "needs three columns of three numbers and an origin");
    }
    for (int c = 0; c < 3; ++c) {
      if (!d[c].is_array() || d[c].size() != 3) {
        fail(file, "tfstudio.directions", "column " + std::to_string(c) + " is not 3 numbers");
      }
      for (int r = 0; r < 3; ++r) {
        s.directions[c][r] = number(d[c][r], "directions");
      }
      s.origin[c] = number(o[c], "origin");
    }
    s.oriented = true;
  }
}

Level makeLevel(Array array, const std::vector<Axis>& axes, const std::vector<double>& scale,
                const std::vector<double>& shift) {
  Level l;
  const std::size_t r = axes.size();
  for (int k = 0; k < 3; ++k) {
    const std::size_t a = r - 1 - static_cast<std::size_t>(k);  // x is the last axis
    if (array.shape[a] > (1 << 30)) {
      throw InputError(array.folder.string() +
                       "/.zarray: shape: " + std::to_string(array.shape[a]) + " voxels along " +
                       axes[a].name + ", more than 2^30");
    }
    l.dims[static_cast<std::size_t>(k)] = static_cast<int>(array.shape[a]);
    l.spacing[k] = scale[a] * axes[a].mm;
    l.offset[k] = shift[a] * axes[a].mm;
  }
  l.array = std::move(array);
  return l;
}

void readMultiscales(const json& z, const fs::path& root, Store& s) {
  const fs::path file = root / ".zattrs";
  const json& list = z["multiscales"];
  if (!list.is_array() || list.empty() || !list[0].is_object()) {
    fail(file, "multiscales", "must be a list of at least one multiscale object");
  }
  const json& ms = list[0];
  const json& datasets = ms.value("datasets", json());
  if (!datasets.is_array() || datasets.empty() || datasets.size() > 32) {
    fail(file, "multiscales.datasets", "must list 1 to 32 levels");
  }
  std::vector<Axis> axes;
  for (std::size_t i = 0; i < datasets.size(); ++i) {
    const json& d = datasets[i];
    if (!d.is_object() || !d.contains("path") || !d["path"].is_string()) {
      fail(file, "multiscales.datasets[" + std::to_string(i) + "].path", "missing or not text");
    }
    const std::string path = d["path"].get<std::string>();
    if (path.empty() || path.find("..") != std::string::npos || path[0] == '/') {
      fail(file, "multiscales.datasets[" + std::to_string(i) + "].path",
           "'" + path + "' must be a folder inside the store");
    }
    Array array = readArray(root / path);
    if (i == 0) {
      axes = readAxes(ms, array.shape.size(), file, s.warnings);
    } else if (array.shape.size() != axes.size()) {
      fail(root / path / ".zarray", "shape", "a different number of axes than level 0");
    }
    std::vector<double> scale(axes.size(), 1.0);
    std::vector<double> shift(axes.size(), 0.0);
    readTransforms(d.value("coordinateTransformations", json()), scale, shift, file,
                   "multiscales.datasets[" + std::to_string(i) + "].coordinateTransformations");
    if (!d.contains("coordinateTransformations") && i > 0) {
      // NGFF before 0.4: no transforms; a level's voxel is as much larger as its shape is smaller.
      for (std::size_t a = 0; a < axes.size(); ++a) {
        scale[a] =
            static_cast<double>(s.levels[0].array.shape[a]) / static_cast<double>(array.shape[a]);
      }
    }
    readTransforms(ms.value("coordinateTransformations", json()), scale, shift, file,
                   "multiscales.coordinateTransformations");
    Level level = makeLevel(std::move(array), axes, scale, shift);
    // The spacings the renderer can march (as loadVolume's check of every format).
    const double lo = std::min({level.spacing.x, level.spacing.y, level.spacing.z});
    const double hi = std::max({level.spacing.x, level.spacing.y, level.spacing.z});
    if (!(lo >= 1e-9) || !(hi <= 1e9) || !(hi <= 1e5 * lo)) {
      fail(file, "multiscales.datasets[" + std::to_string(i) + "].coordinateTransformations",
           "a voxel of " + detail::numberText(level.spacing.x) + " x " +
               detail::numberText(level.spacing.y) + " x " + detail::numberText(level.spacing.z) +
               " mm: each side must lie in [1e-9, 1e9] mm and the largest be at most 1e5 times "
               "the smallest");
    }
    s.levels.push_back(std::move(level));
  }
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (axes[a].type == "time") {
      s.timeAxis = static_cast<int>(a);
      s.timeSteps = static_cast<int>(std::min<long long>(s.levels[0].array.shape[a], 1 << 30));
    } else if (axes[a].type == "channel") {
      s.channelAxis = static_cast<int>(a);
      s.channelCount = static_cast<int>(std::min<long long>(s.levels[0].array.shape[a], 1 << 30));
    } else if (axes[a].type != "space") {
      fail(file, "multiscales.axes",
           "axis '" + axes[a].name + "' of type '" + axes[a].type +
               "' is not read (space, channel and time are)");
    }
  }
  if (axes.size() - 3 > static_cast<std::size_t>((s.timeAxis >= 0) + (s.channelAxis >= 0))) {
    fail(file, "multiscales.axes", "at most one time and one channel axis");
  }
}

/// The channel names of the omero key, when it gives them.
void readOmero(const json& z, Store& s) {
  if (!z.contains("omero") || !z["omero"].is_object()) {
    return;
  }
  const json& ch = z["omero"].value("channels", json());
  if (!ch.is_array()) {
    return;
  }
  for (const json& c : ch) {
    s.channelNames.push_back(c.is_object() && c.contains("label") && c["label"].is_string()
                                 ? c["label"].get<std::string>()
                                 : std::string());
  }
}

}  // namespace

bool isZarr(const fs::path& folder) {
  std::error_code ec;
  return fs::is_regular_file(folder / ".zarray", ec) ||
         fs::is_regular_file(folder / ".zattrs", ec) || fs::is_regular_file(folder / ".zgroup", ec);
}

Store openStore(const fs::path& root) {
  Store s;
  s.root = root;
  std::error_code ec;
  if (fs::is_regular_file(root / ".zarray", ec)) {
    // A bare array: z, y, x, or c, z, y, x; spacing 1.
    Array a = readArray(root);
    const std::size_t r = a.shape.size();
    if (r != 3 && r != 4) {
      fail(root / ".zarray", "shape",
           std::to_string(r) + " axes; a bare zarr array is read as z, y, x or c, z, y, x");
    }
    std::vector<Axis> axes;
    if (r == 4) {
      axes.push_back({"c", "channel", 1.0});
      s.channelAxis = 0;
      s.channelCount = static_cast<int>(std::min<long long>(a.shape[0], 1 << 30));
    }
    for (const char* n : {"z", "y", "x"}) {
      axes.push_back({n, "space", 1.0});
    }
    s.levels.push_back(
        makeLevel(std::move(a), axes, std::vector<double>(r, 1.0), std::vector<double>(r, 0.0)));
    return s;
  }
  if (!fs::is_regular_file(root / ".zattrs", ec)) {
    throw InputError(root.string() + ": a zarr group without .zattrs: not an OME-Zarr image");
  }
  const json z = readJson(root / ".zattrs");
  if (!z.contains("multiscales")) {
    throw InputError((root / ".zattrs").string() +
                     ": multiscales: missing; an OME-Zarr image lists its levels there (a "
                     "plate, a well or a bioformats2raw container: open the image inside it)");
  }
  s.labels = z.contains("image-label");
  readMultiscales(z, root, s);
  readOmero(z, s);
  readOwnKey(z, root / ".zattrs", s);
  return s;
}

namespace {

/// The chunks of time step `time` that hold one of the first `channels` channels, in C order of
/// the chunk grid.
std::vector<std::vector<long long>> chunksOfStep(const Store& s, const Array& a, int time,
                                                 int channels) {
  const std::vector<long long> grid = a.chunkGrid();
  const std::size_t rank = grid.size();
  std::vector<std::vector<long long>> todo;
  std::vector<long long> idx(rank, 0);
  for (;;) {
    const bool keep =
        (s.timeAxis < 0 || idx[s.timeAxis] == time / a.chunks[s.timeAxis]) &&
        (s.channelAxis < 0 || idx[s.channelAxis] * a.chunks[s.channelAxis] < channels);
    if (keep) {
      todo.push_back(idx);
    }
    std::size_t ax = rank;
    while (ax > 0 && ++idx[ax - 1] == grid[ax - 1]) {
      idx[--ax] = 0;
    }
    if (ax == 0) {
      return todo;
    }
  }
}

/// Copies the rows of chunk `c` that lie inside the array, at step `time`, into the channels'
/// voxels (x fastest).
void copyChunk(const Store& s, const Level& l, const std::vector<long long>& c,
               const std::vector<std::uint8_t>& chunk, int time,
               std::vector<std::vector<std::uint8_t>>& data) {
  const Array& a = l.array;
  const std::size_t rank = a.shape.size();
  const std::size_t item = voxelSize(a.voxelType());
  const long long cx = a.chunks[rank - 1];
  const long long x0 = c[rank - 1] * cx;
  const long long nx = std::min(cx, a.shape[rank - 1] - x0);
  const std::size_t rows = a.chunkVoxels() / static_cast<std::size_t>(cx);
  for (std::size_t row = 0; row < rows; ++row) {
    std::size_t rem = row;
    bool inside = true;
    long long g[8] = {};  // the row's index in the array, x left out
    for (std::size_t ax = rank - 1; ax-- > 0;) {
      const auto in = static_cast<long long>(rem % static_cast<std::size_t>(a.chunks[ax]));
      rem /= static_cast<std::size_t>(a.chunks[ax]);
      g[ax] = c[ax] * a.chunks[ax] + in;
      inside = inside && g[ax] < a.shape[ax];
    }
    const long long ch = s.channelAxis < 0 ? 0 : g[s.channelAxis];
    if (!inside || (s.timeAxis >= 0 && g[s.timeAxis] != time) ||
        ch >= static_cast<long long>(data.size())) {
      continue;
    }
    const auto z = static_cast<std::size_t>(g[rank - 3]);
    const auto y = static_cast<std::size_t>(g[rank - 2]);
    const std::size_t dst =
        (z * static_cast<std::size_t>(l.dims[1]) + y) * static_cast<std::size_t>(l.dims[0]) +
        static_cast<std::size_t>(x0);
    std::memcpy(data[static_cast<std::size_t>(ch)].data() + dst * item,
                chunk.data() + row * static_cast<std::size_t>(cx) * item,
                static_cast<std::size_t>(nx) * item);
  }
}

/// The channels' voxels as a Volume: channel 0, the others in its `channels`.
Volume assemble(const Store& s, const Level& l, std::vector<std::vector<std::uint8_t>> data) {
  std::vector<Volume> chans(data.size());
  for (std::size_t c = 0; c < data.size(); ++c) {
    Volume& ch = chans[c];
    ch.dims = l.dims;
    ch.spacing = l.spacing;
    ch.type = l.array.voxelType();
    ch.slope = s.slope;
    ch.intercept = s.intercept;
    ch.source = s.root.string();
    ch.modality = s.modality;
    ch.data = std::move(data[c]);
    ch.channelName = c < s.channelNames.size() && !s.channelNames[c].empty()
                         ? s.channelNames[c]
                         : "channel " + std::to_string(c);
    if (s.oriented) {
      ch.oriented = true;
      ch.directions = s.directions;
      ch.origin = s.origin + s.directions * (l.offset - s.levels[0].offset);
      ch.orientation = "LPS from the OME-Zarr tfstudio key";
    }
    ch.updateRange();
  }
  Volume v = std::move(chans[0]);
  v.channels.assign(std::make_move_iterator(chans.begin() + 1),
                    std::make_move_iterator(chans.end()));
  return v;
}

}  // namespace

Volume readLevel(const Store& s, int level, int time, LoadControl* control) {
  const Level& l = s.levels.at(static_cast<std::size_t>(level));
  const Array& a = l.array;
  const std::size_t item = voxelSize(a.voxelType());
  const int channels = std::min(s.channelCount, kMaxChannels);
  const std::size_t bytes =
      checkedVolumeBytes({l.dims[0], l.dims[1], l.dims[2]},
                         item * static_cast<std::size_t>(channels),
                         s.root.string() + " level " + std::to_string(level)) /
      static_cast<std::size_t>(channels);
  std::vector<std::vector<std::uint8_t>> data(static_cast<std::size_t>(channels));
  for (auto& d : data) {
    d.resize(bytes);
  }
  const std::vector<std::vector<long long>> todo = chunksOfStep(s, a, time, channels);
  std::atomic<std::size_t> done{0};
  std::mutex mutex;
  std::vector<std::string> bad;
  parallelFor(todo.size(), [&](std::size_t n) {
    std::vector<std::uint8_t> chunk;
    try {
      chunk = readChunk(a, todo[n]);
    } catch (const InputError& e) {
      const std::scoped_lock lock(mutex);
      bad.emplace_back(e.what());
      return;
    }
    copyChunk(s, l, todo[n], chunk, time, data);  // chunks never overlap: no lock
    const std::size_t d = ++done;
    if ((d & 15) == 0) {
      const std::scoped_lock lock(mutex);
      detail::reportProgress(control, static_cast<double>(d) / static_cast<double>(todo.size()));
    }
  });
  Volume v = assemble(s, l, std::move(data));
  v.warnings = s.warnings;
  std::sort(bad.begin(), bad.end());
  for (std::size_t i = 0; i < bad.size() && i < 8; ++i) {
    v.warnings.push_back(bad[i] + "; read as the fill value");
  }
  if (bad.size() > 8) {
    v.warnings.push_back(std::to_string(bad.size() - 8) + " more chunks did not decode");
  }
  return v;
}

}  // namespace tfs::zarr

namespace tfs {

int zarr::wholeLevel(const Store& s) {
  // Whole in memory, at the finest level that fits a quarter of the RAM (the host budget's
  // default); the levels finer than that stream once the brick cache reads chunks on demand.
  const double budget = static_cast<double>(physicalMemoryBytes()) / 4.0;
  const int channels = std::min(s.channelCount, kMaxChannels);
  int level = 0;
  auto bytes = [&](int k) {
    const zarr::Level& l = s.levels[static_cast<std::size_t>(k)];
    return static_cast<double>(l.dims[0]) * l.dims[1] * l.dims[2] *
           static_cast<double>(voxelSize(l.array.voxelType())) * channels;
  };
  while (level + 1 < static_cast<int>(s.levels.size()) &&
         bytes(level) > std::min(budget, static_cast<double>(kMaxVolumeBytes))) {
    ++level;
  }
  return level;
}

Volume loadOmeZarr(const std::string& path, LoadControl* control) {
  const zarr::Store s = zarr::openStore(path);
  const int level = zarr::wholeLevel(s);
  Volume v = zarr::readLevel(s, level, 0, control);
  if (level > 0) {
    const zarr::Level& l0 = s.levels[0];
    v.warnings.push_back(path + ": level 0 (" + std::to_string(l0.dims[0]) + " x " +
                         std::to_string(l0.dims[1]) + " x " + std::to_string(l0.dims[2]) +
                         ") does not fit a quarter of the memory; level " + std::to_string(level) +
                         " of " + std::to_string(s.levels.size()) + " is shown");
  }
  detail::noteFirstStep(v, path, static_cast<std::size_t>(s.timeSteps), "steps");
  if (s.channelCount > kMaxChannels) {
    v.warnings.push_back(path + ": the first " + std::to_string(kMaxChannels) + " of " +
                         std::to_string(s.channelCount) + " channels are read");
  }
  return v;
}

}  // namespace tfs
