// tfstudio convert's writer: the pyramid's levels (2x2x2 means, or modes for label maps), each
// chunk compressed on all cores and written under OUT.partial, the NGFF metadata last, then one
// rename, so a store is either whole or absent.
#include "renderer/formats/volume/zarr_write.h"

#include <blosc.h>
#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>

#include "renderer/core/error.h"
#include "renderer/core/parallel.h"

namespace tfs::zarr {
namespace fs = std::filesystem;
using nlohmann::json;

bool parseWriteCodec(const std::string& name, WriteCodec& out) {
  for (int i = 0; i < 4; ++i) {
    if (name == kWriteCodecNames[i]) {
      out = static_cast<WriteCodec>(i);
      return true;
    }
  }
  return false;
}

namespace {

template <typename T>
T at(const Volume& v, std::size_t i) {
  T x;
  std::memcpy(&x, v.data.data() + i * sizeof(T), sizeof(T));
  return x;
}

/// The block's value: the mean (half up for integers) or, for labels, the most frequent id.
template <typename T>
T reduce(const T* vals, int n, bool labels) {
  if (labels) {
    T best = vals[0];
    int bestCount = 0;
    for (int i = 0; i < n; ++i) {
      int count = 0;
      for (int j = 0; j < n; ++j) {
        count += vals[j] == vals[i] ? 1 : 0;
      }
      if (count > bestCount || (count == bestCount && vals[i] < best)) {
        best = vals[i];
        bestCount = count;
      }
    }
    return best;
  }
  if constexpr (std::is_floating_point_v<T>) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      sum += static_cast<double>(vals[i]);
    }
    return static_cast<T>(sum / n);
  } else {
    long long sum = 0;
    for (int i = 0; i < n; ++i) {
      sum += static_cast<long long>(vals[i]);
    }
    // floor((2 sum + n) / 2n): the mean rounded half up, exactly, for negative sums too.
    const long long num = 2 * sum + n;
    const long long den = 2LL * n;
    long long q = num / den;
    if (num % den != 0 && num < 0) {
      --q;
    }
    return static_cast<T>(q);
  }
}

template <typename T>
void downsampleAs(const Volume& in, Volume& out, bool labels) {
  const auto [nx, ny, nz] = in.dims;
  const auto [ox, oy, oz] = out.dims;
  for (int z = 0; z < oz; ++z) {
    for (int y = 0; y < oy; ++y) {
      for (int x = 0; x < ox; ++x) {
        T vals[8] = {};
        int n = 0;
        for (int dz = 0; dz < 2 && 2 * z + dz < nz; ++dz) {
          for (int dy = 0; dy < 2 && 2 * y + dy < ny; ++dy) {
            for (int dx = 0; dx < 2 && 2 * x + dx < nx; ++dx) {
              const std::size_t i =
                  (static_cast<std::size_t>(2 * z + dz) * static_cast<std::size_t>(ny) +
                   static_cast<std::size_t>(2 * y + dy)) *
                      static_cast<std::size_t>(nx) +
                  static_cast<std::size_t>(2 * x + dx);
              vals[n++] = at<T>(in, i);
            }
          }
        }
        const T r = reduce(vals, n, labels);
        const std::size_t o = (static_cast<std::size_t>(z) * static_cast<std::size_t>(oy) +
                               static_cast<std::size_t>(y)) *
                                  static_cast<std::size_t>(ox) +
                              static_cast<std::size_t>(x);
        std::memcpy(out.data.data() + o * sizeof(T), &r, sizeof(T));
      }
    }
  }
}

const char* dtypeOf(VoxelType t) {
  switch (t) {
    case VoxelType::UInt8:
      return "|u1";
    case VoxelType::Int16:
      return "<i2";
    case VoxelType::UInt16:
      return "<u2";
    case VoxelType::Float32:
      return "<f4";
  }
  return "<f4";
}

json codecJson(WriteCodec c) {
  switch (c) {
    case WriteCodec::BloscZstd:
    case WriteCodec::BloscLz4:
      return {{"id", "blosc"},
              {"cname", c == WriteCodec::BloscZstd ? "zstd" : "lz4"},
              {"clevel", 5},
              {"shuffle", 1},
              {"blocksize", 0}};
    case WriteCodec::Zlib:
      return {{"id", "zlib"}, {"level", 6}};
    case WriteCodec::None:
      break;
  }
  return nullptr;
}

std::vector<std::uint8_t> encode(WriteCodec c, const std::vector<std::uint8_t>& raw,
                                 std::size_t item) {
  std::vector<std::uint8_t> out;
  switch (c) {
    case WriteCodec::BloscZstd:
    case WriteCodec::BloscLz4: {
      out.resize(raw.size() + BLOSC_MAX_OVERHEAD);
      const int n =
          blosc_compress_ctx(5, BLOSC_SHUFFLE, item, raw.size(), raw.data(), out.data(), out.size(),
                             c == WriteCodec::BloscZstd ? "zstd" : "lz4", 0, 1);
      if (n <= 0) {
        throw Error("blosc could not compress a chunk");
      }
      out.resize(static_cast<std::size_t>(n));
      return out;
    }
    case WriteCodec::Zlib: {
      uLongf len = compressBound(static_cast<uLong>(raw.size()));
      out.resize(len);
      if (compress2(out.data(), &len, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK) {
        throw Error("zlib could not compress a chunk");
      }
      out.resize(len);
      return out;
    }
    case WriteCodec::None:
      break;
  }
  return raw;
}

/// The channels as written: one voxel type and one value scaling for all, or, when they differ,
/// each channel's data values as float32.
/// Levels as their channels: the volume's own where they can be written as they are (never
/// copied), the rest in `owned`.
using Levels = std::vector<std::vector<const Volume*>>;

std::vector<const Volume*> commonChannels(const Volume& v, std::deque<Volume>& owned) {
  std::vector<const Volume*> out;
  bool same = true;
  for (int k = 1; k < v.channelCount(); ++k) {
    const Volume& c = v.channel(k);
    if (!sameGrid(v, c)) {
      throw InputError(v.source + ": channel " + std::to_string(k) + " (" + c.source +
                       ") lies on another grid; a store holds channels of one grid");
    }
    same = same && c.type == v.type && c.slope == v.slope && c.intercept == v.intercept;
  }
  for (int k = 0; k < v.channelCount(); ++k) {
    const Volume& src = v.channel(k);
    if (same) {
      out.push_back(&src);
      continue;
    }
    Volume c = src.withoutVoxels();
    c.type = VoxelType::Float32;
    c.slope = 1.0;
    c.intercept = 0.0;
    c.data.resize(src.voxelCount() * sizeof(float));
    std::size_t i = 0;
    for (int z = 0; z < src.dims[2]; ++z) {
      for (int y = 0; y < src.dims[1]; ++y) {
        for (int x = 0; x < src.dims[0]; ++x, ++i) {
          const auto f = static_cast<float>(src.value(x, y, z));
          std::memcpy(c.data.data() + i * sizeof(float), &f, sizeof f);
        }
      }
    }
    owned.push_back(std::move(c));
    out.push_back(&owned.back());
  }
  return out;
}

struct ChunkJob {
  int level;
  int channel;
  std::array<int, 3> index;  ///< x, y, z chunk index
};

/// Gathers chunk `j` (zero padded at the edges) and its range over the voxels that exist.
std::vector<std::uint8_t> gather(const Volume& v, const std::array<int, 3>& index, int b,
                                 std::array<double, 2>& range, bool& empty) {
  const std::size_t item = voxelSize(v.type);
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(b) * b * b * item, 0);
  const int x0 = index[0] * b;
  const int nx = std::min(b, v.dims[0] - x0);
  range = {INFINITY, -INFINITY};
  empty = true;
  for (int z = 0; z < b && index[2] * b + z < v.dims[2]; ++z) {
    for (int y = 0; y < b && index[1] * b + y < v.dims[1]; ++y) {
      const int gy = index[1] * b + y;
      const int gz = index[2] * b + z;
      const std::size_t src = (static_cast<std::size_t>(gz) * static_cast<std::size_t>(v.dims[1]) +
                               static_cast<std::size_t>(gy)) *
                                  static_cast<std::size_t>(v.dims[0]) +
                              static_cast<std::size_t>(x0);
      std::uint8_t* dst = buf.data() + ((static_cast<std::size_t>(z) * b + y) * b) * item;
      std::memcpy(dst, v.data.data() + src * item, static_cast<std::size_t>(nx) * item);
      for (int x = 0; x < nx; ++x) {
        const double s = v.stored(x0 + x, gy, gz);
        range[0] = std::min(range[0], s);
        range[1] = std::max(range[1], s);
      }
    }
  }
  empty = range[0] == 0.0 && range[1] == 0.0;  // every voxel is the fill value
  return buf;
}

json ngffAttributes(const Volume& v, const Levels& levels, const WriteOptions& o,
                    const json& ranges) {
  const bool multi = levels[0].size() > 1;
  json axes = json::array();
  if (multi) {
    axes.push_back({{"name", "c"}, {"type", "channel"}});
  }
  for (const char* n : {"z", "y", "x"}) {
    axes.push_back({{"name", n}, {"type", "space"}, {"unit", "millimeter"}});
  }
  json datasets = json::array();
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const Volume& l = *levels[k][0];
    const double f = std::ldexp(1.0, static_cast<int>(k));
    // A level-k voxel covers 2^k level-0 voxels: its centre lies (2^k - 1) / 2 of them in.
    json scale = json::array();
    json shift = json::array();
    if (multi) {
      scale.push_back(1.0);
      shift.push_back(0.0);
    }
    for (int a = 2; a >= 0; --a) {
      scale.push_back(l.spacing[a]);
      shift.push_back(v.spacing[a] * (f - 1.0) / 2.0);
    }
    datasets.push_back({{"path", std::to_string(k)},
                        {"coordinateTransformations",
                         {{{"type", "scale"}, {"scale", scale}},
                          {{"type", "translation"}, {"translation", shift}}}}});
  }
  const std::string name = fs::path(v.source).filename().string();
  json ms = {{"version", "0.4"},
             {"name", name},
             {"axes", axes},
             {"datasets", datasets},
             {"type", o.labels ? "mode" : "mean"}};
  json own = {{"version", 1},
              {"slope", levels[0][0]->slope},
              {"intercept", levels[0][0]->intercept},
              {"chunkRanges", ranges}};
  if (!v.modality.empty()) {
    own["modality"] = v.modality;
  }
  if (o.labels) {
    own["labels"] = true;
  }
  if (v.oriented) {
    own["directions"] = json::array();
    for (int c = 0; c < 3; ++c) {
      own["directions"].push_back({v.directions[c][0], v.directions[c][1], v.directions[c][2]});
    }
    own["origin"] = {v.origin[0], v.origin[1], v.origin[2]};
  }
  json z = {{"multiscales", {ms}}, {"tfstudio", own}};
  if (o.labels) {
    z["image-label"] = {{"version", "0.4"}};
  }
  if (multi || !v.channelName.empty()) {
    static const char* kColours[] = {"00FF00", "FF00FF", "00FFFF", "FFFF00"};
    json chans = json::array();
    for (std::size_t c = 0; c < levels[0].size(); ++c) {
      const Volume& ch = *levels[0][c];
      chans.push_back(
          {{"label", ch.channelName.empty() ? "channel " + std::to_string(c) : ch.channelName},
           {"color", kColours[c % 4]},
           {"active", true},
           {"window",
            {{"min", ch.range[0]},
             {"max", ch.range[1]},
             {"start", ch.range[0]},
             {"end", ch.range[1]}}}});
    }
    z["omero"] = {{"channels", chans}, {"rdefs", {{"model", "color"}}}};
  }
  return z;
}

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    throw Error(p.string() + ": cannot write");
  }
}

/// Compresses and writes every chunk of `jobs` on all cores; returns the ranges of each chunk.
void writeChunks(const Levels& levels, const std::vector<ChunkJob>& jobs, const fs::path& root,
                 const WriteOptions& o, WriteReport& report,
                 std::vector<std::array<double, 2>>& ranges) {
  ranges.assign(jobs.size(), {0.0, 0.0});
  std::atomic<std::size_t> written{0};
  std::atomic<std::size_t> empty{0};
  std::atomic<std::uintmax_t> bytes{0};
  std::mutex mutex;
  const bool multi = levels[0].size() > 1;
  parallelFor(jobs.size(), [&](std::size_t n) {
    const ChunkJob& j = jobs[n];
    const Volume& v =
        *levels[static_cast<std::size_t>(j.level)][static_cast<std::size_t>(j.channel)];
    bool isEmpty = false;
    const auto raw = gather(v, j.index, o.chunk, ranges[n], isEmpty);
    if (isEmpty) {
      ++empty;
    } else {
      const auto data = encode(o.codec, raw, voxelSize(v.type));
      fs::path p = root / std::to_string(j.level);
      if (multi) {
        p /= std::to_string(j.channel);
      }
      p = p / std::to_string(j.index[2]) / std::to_string(j.index[1]) / std::to_string(j.index[0]);
      std::ofstream out(p, std::ios::binary | std::ios::trunc);
      out.write(reinterpret_cast<const char*>(data.data()),
                static_cast<std::streamsize>(data.size()));
      out.close();
      if (!out) {
        throw Error(p.string() + ": cannot write (is the disk full?)");
      }
      ++written;
      bytes += data.size();
    }
    if (o.progress && (n & 31) == 0) {
      const std::scoped_lock lock(mutex);
      o.progress(static_cast<double>(n) / static_cast<double>(jobs.size()));
    }
  });
  report.chunksWritten = written;
  report.chunksEmpty = empty;
  report.bytes = bytes;
}

}  // namespace

Volume downsample(const Volume& in, bool labels) {
  Volume out = in.withoutVoxels();
  for (int a = 0; a < 3; ++a) {
    out.dims[static_cast<std::size_t>(a)] = (in.dims[static_cast<std::size_t>(a)] + 1) / 2;
    out.spacing[a] = in.spacing[a] * 2.0;
  }
  out.data.resize(out.byteSize());
  switch (in.type) {
    case VoxelType::UInt8:
      downsampleAs<std::uint8_t>(in, out, labels);
      break;
    case VoxelType::Int16:
      downsampleAs<std::int16_t>(in, out, labels);
      break;
    case VoxelType::UInt16:
      downsampleAs<std::uint16_t>(in, out, labels);
      break;
    case VoxelType::Float32:
      downsampleAs<float>(in, out, labels);
      break;
  }
  out.updateRange();
  return out;
}

WriteReport writeOmeZarr(const Volume& volume, const std::string& outPath, const WriteOptions& o) {
  const fs::path out(outPath);
  std::error_code ec;
  if (fs::exists(fs::symlink_status(out, ec))) {
    throw InputError(outPath +
                     ": exists; remove it or give another name (a store is never "
                     "written over)");
  }
  if (o.labels && volume.type == VoxelType::Float32) {
    throw InputError(volume.source + ": --labels: a label map holds integer ids, not float32");
  }
  // The levels, each as its channels.
  std::deque<Volume> owned;
  Levels levels{commonChannels(volume, owned)};
  while (o.levels == 0 || static_cast<int>(levels.size()) < o.levels) {
    const std::array<int, 3>& d = levels.back()[0]->dims;
    if (std::max({d[0], d[1], d[2]}) <= o.chunk || (d[0] == 1 && d[1] == 1 && d[2] == 1)) {
      break;
    }
    std::vector<const Volume*> next;
    for (const Volume* c : levels.back()) {
      owned.push_back(downsample(*c, o.labels));
      next.push_back(&owned.back());
    }
    levels.push_back(std::move(next));
  }
  const fs::path partial = outPath + ".partial";
  fs::remove_all(partial, ec);  // an earlier run's, cut short
  WriteReport report;
  try {
    fs::create_directories(partial);
    writeText(partial / ".zgroup", json{{"zarr_format", 2}}.dump());
    std::vector<ChunkJob> jobs;
    const bool multi = volume.channelCount() > 1;
    for (std::size_t k = 0; k < levels.size(); ++k) {
      const Volume& l = *levels[k][0];
      report.levels.push_back(l.dims);
      std::array<int, 3> grid{};
      for (int a = 0; a < 3; ++a) {
        grid[static_cast<std::size_t>(a)] =
            (l.dims[static_cast<std::size_t>(a)] + o.chunk - 1) / o.chunk;
      }
      const fs::path level = partial / std::to_string(k);
      json shape = json::array();
      json chunks = json::array();
      if (multi) {
        shape.push_back(levels[k].size());
        chunks.push_back(1);
      }
      for (int a = 2; a >= 0; --a) {
        shape.push_back(l.dims[static_cast<std::size_t>(a)]);
        chunks.push_back(o.chunk);
      }
      fs::create_directories(level);
      writeText(level / ".zarray", json{{"zarr_format", 2},
                                        {"shape", shape},
                                        {"chunks", chunks},
                                        {"dtype", dtypeOf(l.type)},
                                        {"compressor", codecJson(o.codec)},
                                        {"fill_value", 0},
                                        {"order", "C"},
                                        {"filters", nullptr},
                                        {"dimension_separator", "/"}}
                                       .dump(1));
      for (int c = 0; c < static_cast<int>(levels[k].size()); ++c) {
        const fs::path base = multi ? level / std::to_string(c) : level;
        for (int z = 0; z < grid[2]; ++z) {
          for (int y = 0; y < grid[1]; ++y) {
            fs::create_directories(base / std::to_string(z) / std::to_string(y));
            for (int x = 0; x < grid[0]; ++x) {
              jobs.push_back({static_cast<int>(k), c, {x, y, z}});
            }
          }
        }
      }
    }
    std::vector<std::array<double, 2>> ranges;
    writeChunks(levels, jobs, partial, o, report, ranges);
    json perLevel = json::object();
    for (std::size_t n = 0; n < jobs.size(); ++n) {
      perLevel[std::to_string(jobs[n].level)].push_back(
          {ranges[n][0] <= ranges[n][1] ? ranges[n][0] : 0.0,
           ranges[n][0] <= ranges[n][1] ? ranges[n][1] : 0.0});
    }
    writeText(partial / ".zattrs", ngffAttributes(volume, levels, o, perLevel).dump());
    fs::rename(partial, out);
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(partial, ec);
    throw Error(outPath + ": cannot write (" + e.code().message() + ")");
  } catch (...) {
    fs::remove_all(partial, ec);
    throw;
  }
  if (o.progress) {
    o.progress(1.0);
  }
  return report;
}

}  // namespace tfs::zarr
