// NRRD: attached or detached header, raw or gzip encoding, 3D scalar (or 4D with a leading
// size-1 axis).
#include "renderer/formats/volume/readers.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "renderer/core/error.h"
#include "renderer/core/files.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/volume/io_util.h"

namespace tfs {
namespace fs = std::filesystem;
using namespace detail;  // NOLINT(google-build-using-namespace): the loaders' own helpers

namespace {

bool nrrdType(const std::string& raw, VoxelType& out) {
  const std::string t = lower(trim(raw));
  static const std::map<std::string, VoxelType> kTypes = {
      {"uchar", VoxelType::UInt8},
      {"unsigned char", VoxelType::UInt8},
      {"uint8", VoxelType::UInt8},
      {"uint8_t", VoxelType::UInt8},
      {"short", VoxelType::Int16},
      {"short int", VoxelType::Int16},
      {"signed short", VoxelType::Int16},
      {"signed short int", VoxelType::Int16},
      {"int16", VoxelType::Int16},
      {"int16_t", VoxelType::Int16},
      {"ushort", VoxelType::UInt16},
      {"unsigned short", VoxelType::UInt16},
      {"unsigned short int", VoxelType::UInt16},
      {"uint16", VoxelType::UInt16},
      {"uint16_t", VoxelType::UInt16},
      {"float", VoxelType::Float32},
  };
  auto it = kTypes.find(t);
  if (it == kTypes.end()) {
    return false;
  }
  out = it->second;
  return true;
}

/// The header's fields (keys in lower case) and where attached data starts.
struct NrrdHeader {
  std::string path;
  std::map<std::string, std::string> fields;
  std::size_t dataOffset = 0;
  bool sawBlank = false;  ///< a blank line ended the header: data may follow in this file

  bool has(const std::string& name) const { return fields.count(name) != 0; }
  const std::string& field(const std::string& name) const {
    auto it = fields.find(name);
    if (it == fields.end()) {
      throw InputError(path + ": missing required field '" + name + "'");
    }
    return it->second;
  }
};

NrrdHeader readNrrdHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open file");
  }
  std::string line;
  if (!readHeaderLine(in, line, path) || line.rfind("NRRD000", 0) != 0) {
    throw InputError(path + ": not a NRRD file (missing the NRRD000X magic line)");
  }
  NrrdHeader h;
  h.path = path;
  int lineNo = 1;
  while (readHeaderLine(in, line, path)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    if (line.empty()) {
      h.sawBlank = true;
      break;
    }
    if (line[0] == '#') {
      continue;
    }
    if (line.find(":=") != std::string::npos) {
      continue;  // key/value pairs carry no geometry we use
    }
    const auto colon = line.find(": ");
    if (colon == std::string::npos) {
      throw InputError(path + ": line " + std::to_string(lineNo) +
                       ": expected 'field: value', got '" + line + "'");
    }
    std::string key = lower(trim(line.substr(0, colon)));
    if (key == "datafile") {
      key = "data file";
    }
    h.fields[key] = trim(line.substr(colon + 2));
  }
  h.dataOffset = h.sawBlank ? static_cast<std::size_t>(in.tellg()) : 0;
  return h;
}

/// "(a,b,c) (d,e,f) (g,h,i)", possibly after "none" for the component axis.
std::vector<glm::dvec3> parseSpaceDirections(const std::string& path, const std::string& s) {
  std::vector<glm::dvec3> dirs;
  std::size_t pos = 0;
  while ((pos = s.find('(', pos)) != std::string::npos) {
    const auto end = s.find(')', pos);
    if (end == std::string::npos) {
      throw InputError(path + ": space directions: unbalanced parenthesis");
    }
    std::string inner = s.substr(pos + 1, end - pos - 1);
    std::replace(inner.begin(), inner.end(), ',', ' ');
    const auto w = splitWords(inner);
    glm::dvec3 d{0.0};
    if (w.size() != 3) {
      throw InputError(path + ": space directions: expected 3 components in '(" +
                       s.substr(pos + 1, end - pos - 1) + ")'");
    }
    for (int a = 0; a < 3; ++a) {
      if (!parseDouble(w[static_cast<std::size_t>(a)], d[a]) || !std::isfinite(d[a])) {
        throw InputError(path + ": space directions: '" + w[static_cast<std::size_t>(a)] +
                         "' is not a finite number");
      }
    }
    dirs.push_back(d);
    pos = end + 1;
  }
  if (dirs.size() != 3) {
    throw InputError(path + ": space directions: expected 3 vectors, got " +
                     std::to_string(dirs.size()));
  }
  return dirs;
}

/// Patient orientation from `space` and `space directions` (and `space origin`): the directions
/// converted to LPS. Spaces that are not patient spaces leave the volume unoriented.
void readNrrdOrientation(const NrrdHeader& h, const std::vector<glm::dvec3>& dirs, Volume& v) {
  if (!h.has("space")) {
    return;
  }
  const std::string space = lower(h.field("space"));
  glm::dvec3 toLps{1.0};
  if (space == "left-posterior-superior" || space == "lps") {
    toLps = {1.0, 1.0, 1.0};
  } else if (space == "right-anterior-superior" || space == "ras") {
    toLps = {-1.0, -1.0, 1.0};
  } else if (space == "left-anterior-superior" || space == "las") {
    toLps = {1.0, -1.0, 1.0};
  } else {
    v.orientation = "none: NRRD space '" + h.field("space") + "' is not a patient space";
    return;
  }
  for (int a = 0; a < 3; ++a) {
    v.directions[a] = glm::normalize(dirs[static_cast<std::size_t>(a)] * toLps);
  }
  if (h.has("space origin")) {
    std::string o = h.field("space origin");
    std::replace(o.begin(), o.end(), '(', ' ');
    std::replace(o.begin(), o.end(), ')', ' ');
    std::replace(o.begin(), o.end(), ',', ' ');
    const auto w = splitWords(o);
    for (std::size_t a = 0; a < 3 && a < w.size(); ++a) {
      double x = 0.0;
      if (!parseDouble(w[a], x) || !std::isfinite(x)) {
        throw InputError(h.path + ": space origin: '" + w[a] + "' is not a number");
      }
      v.origin[static_cast<int>(a)] = x * toLps[static_cast<int>(a)];
    }
  }
  v.oriented = true;
  v.orientation = space == "left-posterior-superior" || space == "lps"
                      ? "LPS from NRRD space directions"
                      : "RAS->LPS from NRRD space directions";
  if (space == "left-anterior-superior" || space == "las") {
    v.orientation = "LAS->LPS from NRRD space directions";
  }
}

/// Spacing from `spacings` or from the lengths of `space directions`.
void readNrrdSpacing(const NrrdHeader& h, long long dimension, std::size_t first, Volume& v) {
  const std::string& path = h.path;
  if (h.has("spacings")) {
    const std::string& text = h.field("spacings");
    const auto w = splitWords(text);
    if (w.size() != static_cast<std::size_t>(dimension)) {
      throw InputError(path + ": spacings: expected " + std::to_string(dimension) + " values");
    }
    for (int a = 0; a < 3; ++a) {
      double s = 0.0;
      if (!parseDouble(w[first + static_cast<std::size_t>(a)], s)) {
        throw InputError(path + ": spacings: '" + w[first + static_cast<std::size_t>(a)] +
                         "' is not a number");
      }
      if (!(s > 0.0) || !std::isfinite(s)) {
        throw InputError(path + ": spacings: expected positive values, got '" + text + "'");
      }
      v.spacing[a] = s;
    }
  } else if (h.has("space directions")) {
    const auto dirs = parseSpaceDirections(path, h.field("space directions"));
    for (int a = 0; a < 3; ++a) {
      const double len =
          std::sqrt(glm::dot(dirs[static_cast<std::size_t>(a)], dirs[static_cast<std::size_t>(a)]));
      if (!(len > 0.0) || !std::isfinite(len)) {
        throw InputError(path + ": space directions: axis " + std::to_string(a) +
                         " has zero length");
      }
      v.spacing[a] = len;
    }
    readNrrdOrientation(h, dirs, v);
  }
}

/// The channel axis of a 4D NRRD: its size (1 to kMaxChannels) after checking that its kind is one
/// that holds components, not a space or time axis.
int readNrrdChannels(const NrrdHeader& h, long long size) {
  const std::string& path = h.path;
  if (size == 1) {
    return 1;  // a scalar volume written with a component axis of one
  }
  if (h.has("kinds")) {
    const auto kinds = splitWords(h.field("kinds"));
    const std::string first = kinds.empty() ? "" : lower(kinds[0]);
    static const char* const kChannelKinds[] = {
        "vector",   "list",     "rgb-color", "rgba-color",       "3-color", "4-color", "2-vector",
        "3-vector", "4-vector", "point",     "covariant-vector", "normal",  "???",     "none"};
    bool ok = false;
    for (const char* k : kChannelKinds) {
      ok = ok || first == k;
    }
    if (!ok) {
      throw InputError(path + ": kinds: the first axis is of kind '" +
                       (kinds.empty() ? std::string() : kinds[0]) +
                       "'; a 4D NRRD is read as channels on its first axis (kind vector, list, "
                       "RGB-color, RGBA-color or 3-color)");
    }
  }
  if (size < 1 || size > kMaxChannels) {
    throw InputError(path + ": sizes: the channel axis holds " + std::to_string(size) +
                     " channels; at most " + std::to_string(kMaxChannels) + " are supported");
  }
  return static_cast<int>(size);
}

/// Whether a 4D NRRD's last axis is time (kind `time`, or `list` after three space axes):
/// a series of volumes (docs/contract.md §13) rather than channels first.
bool nrrdTimeLast(const NrrdHeader& h) {
  if (!h.has("kinds")) {
    return false;
  }
  const auto kinds = splitWords(h.field("kinds"));
  if (kinds.size() != 4) {
    return false;
  }
  const std::string first = lower(kinds[0]);
  const std::string last = lower(kinds[3]);
  const bool spaceFirst = first == "domain" || first == "space";
  return last == "time" || (last == "list" && spaceFirst);
}

/// Type, dims and spacing into `v`, the number of channels (the first axis of a 4D NRRD) and of
/// time steps (its last axis, when that is time); returns one step's size in bytes (checked).
std::size_t readNrrdGeometry(const NrrdHeader& h, Volume& v, int& channelCount, int& steps) {
  const std::string& path = h.path;
  VoxelType type{};
  if (!nrrdType(h.field("type"), type)) {
    throw InputError(path + ": type: '" + h.field("type") +
                     "' is not supported (supported: uchar, short, ushort, float)");
  }
  long long dimension = 0;
  if (!parseLongLong(h.field("dimension"), dimension)) {
    throw InputError(path + ": dimension: expected an integer, got '" + h.field("dimension") + "'");
  }
  const auto sizeWords = splitWords(h.field("sizes"));
  if (dimension != 3 && dimension != 4) {
    throw InputError(
        path + ": dimension: " + std::to_string(dimension) +
        " is not supported (expected a 3D volume, or 4D with channels first or time last)");
  }
  if (static_cast<long long>(sizeWords.size()) != dimension) {
    throw InputError(path + ": sizes: expected " + std::to_string(dimension) + " numbers, got '" +
                     h.field("sizes") + "'");
  }
  std::vector<long long> sizes;
  for (const auto& w : sizeWords) {
    long long s = 0;
    if (!parseLongLong(w, s)) {
      throw InputError(path + ": sizes: '" + w + "' is not an integer");
    }
    sizes.push_back(s);
  }
  const bool timeLast = dimension == 4 && nrrdTimeLast(h);
  const std::size_t first = dimension == 4 && !timeLast ? 1 : 0;
  channelCount = dimension == 4 && !timeLast ? readNrrdChannels(h, sizes[0]) : 1;
  steps = 1;
  if (timeLast) {
    if (sizes[3] < 1 || sizes[3] > kMaxTimeSteps) {
      throw InputError(path + ": sizes: the time axis holds " + std::to_string(sizes[3]) +
                       " steps; expected 1 to " + std::to_string(kMaxTimeSteps));
    }
    steps = static_cast<int>(sizes[3]);
  }
  const std::size_t bytes =
      checkedVolumeBytes({sizes[first], sizes[first + 1], sizes[first + 2]},
                         voxelSize(type) * static_cast<std::size_t>(channelCount), path);
  v.type = type;
  v.dims = {static_cast<int>(sizes[first]), static_cast<int>(sizes[first + 1]),
            static_cast<int>(sizes[first + 2])};
  readNrrdSpacing(h, dimension, first, v);
  return bytes;
}

bool readNrrdBigEndian(const NrrdHeader& h, VoxelType type) {
  if (voxelSize(type) <= 1) {
    return false;
  }
  if (!h.has("endian")) {
    throw InputError(h.path + ": missing required field 'endian' for a " +
                     std::string(voxelTypeName(type)) + " volume");
  }
  const std::string e = lower(h.field("endian"));
  if (e != "little" && e != "big") {
    throw InputError(h.path + ": endian: expected 'little' or 'big', got '" + h.field("endian") +
                     "'");
  }
  return e == "big";
}

long long readSkip(const NrrdHeader& h, const std::string& name) {
  long long skip = 0;
  if (h.has(name) && !parseLongLong(h.field(name), skip)) {
    throw InputError(h.path + ": " + name + ": expected an integer, got '" + h.field(name) + "'");
  }
  return skip;
}

/// Reads the voxel data the header describes into v.data: `bytes` a step, of `steps` steps; a raw
/// file gives step `step` alone (read at its offset), a gzip one every step (inflated whole).
void readNrrdData(const NrrdHeader& h, std::size_t bytes, Volume& v, LoadControl* control,
                  int step = 0, int steps = 1) {
  const std::string& path = h.path;
  const std::string encoding = lower(h.field("encoding"));
  const bool gzip = encoding == "gzip" || encoding == "gz";
  if (!gzip && encoding != "raw") {
    throw InputError(path + ": encoding: '" + encoding +
                     "' is not supported (supported: raw, gzip)");
  }
  const bool bigEndian = readNrrdBigEndian(h, v.type);
  std::string dataPath = path;
  std::size_t offset = h.dataOffset;
  if (h.has("data file")) {
    const std::string& df = h.field("data file");
    if (df.rfind("LIST", 0) == 0 || splitWords(df).size() > 1) {
      throw InputError(path + ": data file: multi-file data ('" + df + "') is not supported");
    }
    dataPath = detachedDataPath(path, "data file", df);
    offset = 0;
  } else if (!h.sawBlank) {
    throw InputError(path +
                     ": no data: the header has no 'data file' field and no blank line "
                     "before attached data");
  }
  const long long byteSkip = readSkip(h, "byte skip");
  const long long lineSkip = readSkip(h, "line skip");
  if (byteSkip < -1 || lineSkip < 0) {
    throw InputError(path + ": byte skip / line skip: negative values other than byte skip -1");
  }
  if (byteSkip == -1 && gzip) {
    throw InputError(path + ": byte skip: -1 is only allowed with raw encoding");
  }

  requireRegularFile(dataPath, "detached data");
  std::ifstream data(dataPath, std::ios::binary);
  if (!data) {
    throw InputError(path + ": data file '" + dataPath + "' cannot be opened");
  }
  const auto total = fileSizeOrThrow(dataPath);
  data.seekg(static_cast<std::streamoff>(offset));
  for (long long i = 0; i < lineSkip; ++i) {
    std::string skipped;
    if (!std::getline(data, skipped)) {
      throw InputError(dataPath + ": line skip: file ends after " + std::to_string(i) + " lines");
    }
  }
  offset = static_cast<std::size_t>(data.tellg());

  v.data.resize(0);
  const std::size_t stepBytes = bytes;
  if (steps > 1 && bytes > kMaxVolumeBytes * 16 / static_cast<std::size_t>(steps)) {
    throw InputError(path + ": " + std::to_string(steps) + " steps of " + std::to_string(bytes) +
                     " bytes: more than TF Studio reads from one file");
  }
  bytes *= static_cast<std::size_t>(steps);
  if (!gzip) {
    std::size_t start = offset + static_cast<std::size_t>(std::max(0LL, byteSkip));
    if (byteSkip == -1) {
      if (total < bytes) {
        throw InputError(dataPath + ": truncated data: needs " + std::to_string(bytes) +
                         " bytes, file has " + std::to_string(total));
      }
      start = static_cast<std::size_t>(total) - bytes;
    }
    if (total < start + bytes) {
      throw InputError(dataPath + ": truncated data: expected " + std::to_string(bytes) +
                       " bytes from offset " + std::to_string(start) + ", file has " +
                       std::to_string(total > start ? total - start : 0));
    }
    v.data.resize(stepBytes);
    readExactly(data, v.data.data(), stepBytes, dataPath,
                start + static_cast<std::size_t>(step) * stepBytes, control);
  } else {
    if (bytes > kMaxVolumeBytes) {
      throw InputError(path + ": " + std::to_string(steps) + " gzip steps of " +
                       std::to_string(stepBytes) +
                       " bytes inflate whole, more than TF Studio holds; write the series with "
                       "raw encoding or as a folder of volumes");
    }
    const std::size_t start = offset;
    if (total <= start) {
      throw InputError(dataPath + ": truncated gzip data: no compressed bytes");
    }
    if (byteSkip > 0) {
      throw InputError(path + ": byte skip with gzip encoding is not supported");
    }
    inflateFileInto(dataPath, data, start, static_cast<std::size_t>(total) - start, bytes, v.data,
                    control, "gzip");
  }
  if (bigEndian) {
    swapBytes(v.data, voxelSize(v.type));
  }
}

/// Step `step` of a NRRD (every step when -1), each split into its channels and its range set.
std::vector<Volume> readNrrdSteps(const std::string& path, int step, LoadControl* control,
                                  int* steps = nullptr) {
  const NrrdHeader header = readNrrdHeader(path);
  Volume v;
  v.source = path;
  int channelCount = 1;
  int stepCount = 1;
  const std::size_t bytes = readNrrdGeometry(header, v, channelCount, stepCount);
  if (steps != nullptr) {
    *steps = stepCount;
  }
  if (step >= stepCount) {
    throw InputError(path + ": time step " + std::to_string(step) + " is outside 0 .. " +
                     std::to_string(stepCount - 1));
  }
  readNrrdData(header, bytes, v, control, std::max(step, 0), stepCount);
  std::vector<Volume> out;
  if (v.data.size() == bytes && channelCount == 1) {  // one step, read alone: no copy
    v.updateRange();
    if (stepCount > 1) {
      v.source = path + " step " + std::to_string(std::max(step, 0));
    }
    out.push_back(std::move(v));
    return out;
  }
  const std::vector<std::uint8_t> data = std::move(v.data);
  const int first = step < 0 || data.size() <= bytes ? 0 : step;
  const int count = static_cast<int>(data.size() / bytes);
  for (int t = step < 0 ? 0 : first; t < (step < 0 ? count : first + 1); ++t) {
    Volume s = v;
    const auto at = data.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(t) * bytes);
    std::vector<std::uint8_t> one(at, at + static_cast<std::ptrdiff_t>(bytes));
    if (channelCount > 1) {
      splitChannels(s, one, channelCount, ChannelLayout::Interleaved, path);
    } else {
      s.data = std::move(one);
      s.updateRange();
    }
    if (stepCount > 1) {
      s.source = path + " step " + std::to_string(step < 0 ? t : step);
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

NrrdSeriesInfo nrrdSeriesInfo(const std::string& path) {
  const NrrdHeader header = readNrrdHeader(path);
  Volume v;
  int channelCount = 1;
  NrrdSeriesInfo info;
  readNrrdGeometry(header, v, channelCount, info.steps);
  const std::string encoding = lower(header.field("encoding"));
  info.seekable = encoding == "raw";
  return info;
}

Volume loadNrrdStep(const std::string& path, int step, LoadControl* control) {
  return std::move(readNrrdSteps(path, step, control).front());
}

std::vector<Volume> loadNrrdSteps(const std::string& path, LoadControl* control) {
  const NrrdSeriesInfo info = nrrdSeriesInfo(path);
  if (!info.seekable) {
    return readNrrdSteps(path, -1, control);
  }
  std::vector<Volume> out;
  out.reserve(static_cast<std::size_t>(info.steps));
  for (int t = 0; t < info.steps; ++t) {
    out.push_back(loadNrrdStep(path, t, control));
  }
  return out;
}

Volume loadNrrd(const std::string& path, LoadControl* control) {
  int steps = 1;
  Volume v = std::move(readNrrdSteps(path, 0, control, &steps).front());
  if (steps > 1) {
    v.source = path;
  }
  detail::noteFirstStep(v, path, static_cast<std::size_t>(steps), "steps");
  return v;
}

}  // namespace tfs
