// Volume loaders: raw, NRRD and synthetic volumes. Sizes are checked before anything is allocated.
#include "tfs/volume_io.h"

#include <zlib.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "text_util.h"
#include "tfs/error.h"
#include "tfs/volume_formats.h"

namespace tfs {
namespace fs = std::filesystem;
using detail::lower;
using detail::splitWords;

namespace {

std::string trim(std::string_view s) {
  std::size_t a = 0;
  std::size_t b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) {
    ++a;
  }
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) {
    --b;
  }
  return std::string(s.substr(a, b - a));
}

bool parseLongLong(const std::string& s, long long& out) {
  const char* b = s.data();
  const char* e = b + s.size();
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e;
}

bool parseDouble(const std::string& s, double& out) {
  const char* b = s.data();
  const char* e = b + s.size();
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e;
}

std::uintmax_t fileSizeOrThrow(const std::string& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) {
    throw InputError(path + ": cannot read file: " + ec.message());
  }
  return size;
}

void swapBytes(std::vector<std::uint8_t>& data, std::size_t width) {
  if (width <= 1) {
    return;
  }
  for (std::size_t i = 0; i + width <= data.size(); i += width) {
    std::reverse(data.begin() + static_cast<std::ptrdiff_t>(i),
                 data.begin() + static_cast<std::ptrdiff_t>(i + width));
  }
}

void report(LoadControl* control, double fraction) {
  if (control != nullptr) {
    control->progress = static_cast<float>(fraction);
    if (control->cancel) {
      throw LoadCancelled();
    }
  }
}

/// Reads `bytes` at `offset` in chunks, so progress is reported and a cancel is seen promptly.
void readExactly(std::ifstream& in, std::uint8_t* dst, std::size_t bytes, const std::string& path,
                 std::size_t offset, LoadControl* control = nullptr) {
  constexpr std::size_t kChunk = std::size_t{8} << 20;
  in.seekg(static_cast<std::streamoff>(offset));
  std::size_t done = 0;
  while (done < bytes) {
    const std::size_t n = std::min(kChunk, bytes - done);
    in.read(reinterpret_cast<char*>(dst + done), static_cast<std::streamsize>(n));
    const auto got = static_cast<std::size_t>(in.gcount());
    done += got;
    if (got != n) {
      throw InputError(path + ": truncated data: expected " + std::to_string(bytes) +
                       " bytes at offset " + std::to_string(offset) + ", file has " +
                       std::to_string(done));
    }
    report(control, static_cast<double>(done) / static_cast<double>(bytes));
  }
}

}  // namespace

std::size_t checkedVolumeBytes(const std::array<long long, 3>& dims, std::size_t voxelBytes,
                               const std::string& what) {
  std::size_t total = voxelBytes;
  for (int a = 0; a < 3; ++a) {
    if (dims[a] <= 0) {
      throw InputError(what + ": dimension " + std::to_string(a) + " is " +
                       std::to_string(dims[a]) + "; expected a positive size");
    }
    if (dims[a] > (1LL << 31) - 1) {
      throw InputError(what + ": dimension " + std::to_string(a) + " = " + std::to_string(dims[a]) +
                       " is too large");
    }
    const auto d = static_cast<std::size_t>(dims[a]);
    if (total > kMaxVolumeBytes / d) {
      throw InputError(what + ": sizes " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) +
                       "x" + std::to_string(dims[2]) + " overflow or exceed the " +
                       std::to_string(kMaxVolumeBytes >> 30) + " GiB volume limit");
    }
    total *= d;
  }
  return total;
}

Volume loadRaw(const std::string& path, const RawSpec& spec, LoadControl* control) {
  const std::size_t bytes =
      checkedVolumeBytes({spec.dims[0], spec.dims[1], spec.dims[2]}, voxelSize(spec.type), path);
  for (int a = 0; a < 3; ++a) {
    if (!(spec.spacing[a] > 0.0) || !std::isfinite(spec.spacing[a])) {
      throw InputError(path + ": spacing must be positive and finite");
    }
  }
  const auto size = fileSizeOrThrow(path);
  if (size < spec.headerBytes + bytes) {
    throw InputError(path + ": truncated data: " + std::to_string(spec.dims[0]) + "x" +
                     std::to_string(spec.dims[1]) + "x" + std::to_string(spec.dims[2]) + " " +
                     voxelTypeName(spec.type) + " needs " + std::to_string(bytes) +
                     " bytes after a " + std::to_string(spec.headerBytes) +
                     "-byte header, the file has " + std::to_string(size));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open file");
  }
  Volume v;
  v.dims = spec.dims;
  v.spacing = spec.spacing;
  v.type = spec.type;
  v.data.resize(bytes);
  readExactly(in, v.data.data(), bytes, path, spec.headerBytes, control);
  if (spec.bigEndian) {
    swapBytes(v.data, voxelSize(spec.type));
  }
  v.source = path;
  v.updateRange();
  return v;
}

// ---------------------------------------------------------------------------------------------
// NRRD
// ---------------------------------------------------------------------------------------------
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

void inflateInto(const std::string& path, const std::vector<std::uint8_t>& compressed,
                 std::vector<std::uint8_t>& out, LoadControl* control) {
  z_stream zs{};
  if (inflateInit2(&zs, 15 + 32) != Z_OK) {  // 15 + 32: accept gzip and zlib headers
    throw InputError(path + ": cannot initialise zlib");
  }
  zs.next_in = const_cast<Bytef*>(compressed.data());
  zs.avail_in = static_cast<uInt>(compressed.size());
  // Inflate in chunks of output (zlib counts in 32 bits; volumes can be larger) so progress is
  // reported and a cancel is seen.
  constexpr std::size_t kChunk = std::size_t{16} << 20;
  std::size_t produced = 0;
  int rc = Z_OK;
  // A gzip file may hold several members; keep inflating until the output is full.
  while (produced < out.size()) {
    const std::size_t n = std::min(kChunk, out.size() - produced);
    zs.next_out = out.data() + produced;
    zs.avail_out = static_cast<uInt>(n);
    rc = inflate(&zs, Z_NO_FLUSH);
    produced += n - zs.avail_out;
    if (control != nullptr) {
      control->progress =
          static_cast<float>(static_cast<double>(produced) / static_cast<double>(out.size()));
      if (control->cancel) {
        inflateEnd(&zs);
        throw LoadCancelled();
      }
    }
    if (rc == Z_STREAM_END) {
      if (zs.avail_in == 0 || produced == out.size()) {
        break;
      }
      inflateReset(&zs);
      continue;
    }
    if (rc != Z_OK) {
      break;
    }
  }
  const char* msg = zs.msg;
  inflateEnd(&zs);
  // Z_BUF_ERROR here means the input ran out before the output was full: a truncated stream.
  if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR) {
    throw InputError(path + ": corrupt gzip data (" +
                     (msg ? msg : "zlib error " + std::to_string(rc)) + ") after " +
                     std::to_string(produced) + " of " + std::to_string(out.size()) + " bytes");
  }
  if (produced != out.size()) {
    throw InputError(path + ": truncated gzip data: " + std::to_string(produced) + " of " +
                     std::to_string(out.size()) + " bytes");
  }
}

}  // namespace

Volume loadNrrd(const std::string& path, LoadControl* control) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open file");
  }
  std::string line;
  if (!std::getline(in, line) || line.rfind("NRRD000", 0) != 0) {
    throw InputError(path + ": not a NRRD file (missing the NRRD000X magic line)");
  }
  std::map<std::string, std::string> fields;
  int lineNo = 1;
  bool sawBlank = false;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    if (line.empty()) {
      sawBlank = true;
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
    fields[key] = trim(line.substr(colon + 2));
  }
  const std::size_t dataOffset = sawBlank ? static_cast<std::size_t>(in.tellg()) : 0;

  auto field = [&](const std::string& name) -> const std::string& {
    auto it = fields.find(name);
    if (it == fields.end()) {
      throw InputError(path + ": missing required field '" + name + "'");
    }
    return it->second;
  };

  VoxelType type{};
  if (!nrrdType(field("type"), type)) {
    throw InputError(path + ": type: '" + field("type") +
                     "' is not supported (supported: uchar, short, ushort, float)");
  }
  long long dimension = 0;
  if (!parseLongLong(field("dimension"), dimension)) {
    throw InputError(path + ": dimension: expected an integer, got '" + field("dimension") + "'");
  }
  const auto sizeWords = splitWords(field("sizes"));
  if (dimension != 3 && dimension != 4) {
    throw InputError(path + ": dimension: " + std::to_string(dimension) +
                     " is not supported (expected a 3D scalar volume)");
  }
  if (static_cast<long long>(sizeWords.size()) != dimension) {
    throw InputError(path + ": sizes: expected " + std::to_string(dimension) + " numbers, got '" +
                     field("sizes") + "'");
  }
  std::vector<long long> sizes;
  for (const auto& w : sizeWords) {
    long long s = 0;
    if (!parseLongLong(w, s)) {
      throw InputError(path + ": sizes: '" + w + "' is not an integer");
    }
    sizes.push_back(s);
  }
  const std::size_t first = dimension == 4 ? 1 : 0;
  if (dimension == 4 && sizes[0] != 1) {
    throw InputError(path + ": sizes: a 4D NRRD needs a leading size of 1 (scalar), got " +
                     std::to_string(sizes[0]) + " components");
  }
  const std::size_t bytes =
      checkedVolumeBytes({sizes[first], sizes[first + 1], sizes[first + 2]}, voxelSize(type), path);

  Volume v;
  v.type = type;
  v.dims = {static_cast<int>(sizes[first]), static_cast<int>(sizes[first + 1]),
            static_cast<int>(sizes[first + 2])};
  v.source = path;

  if (fields.count("spacings")) {
    const auto w = splitWords(fields["spacings"]);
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
        throw InputError(path + ": spacings: expected positive values, got '" + fields["spacings"] +
                         "'");
      }
      v.spacing[a] = s;
    }
  } else if (fields.count("space directions")) {
    // "(a,b,c) (d,e,f) (g,h,i)", possibly after "none" for the component axis.
    std::string s = fields["space directions"];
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
        if (!parseDouble(w[static_cast<std::size_t>(a)], d[a])) {
          throw InputError(path + ": space directions: '" + w[static_cast<std::size_t>(a)] +
                           "' is not a number");
        }
      }
      dirs.push_back(d);
      pos = end + 1;
    }
    if (dirs.size() != 3) {
      throw InputError(path + ": space directions: expected 3 vectors, got " +
                       std::to_string(dirs.size()));
    }
    for (int a = 0; a < 3; ++a) {
      const double len =
          std::sqrt(glm::dot(dirs[static_cast<std::size_t>(a)], dirs[static_cast<std::size_t>(a)]));
      if (!(len > 0.0) || !std::isfinite(len)) {
        throw InputError(path + ": space directions: axis " + std::to_string(a) +
                         " has zero length");
      }
      v.spacing[a] = len;
    }
  }

  const std::string encoding = lower(field("encoding"));
  const bool gzip = encoding == "gzip" || encoding == "gz";
  if (!gzip && encoding != "raw") {
    throw InputError(path + ": encoding: '" + encoding +
                     "' is not supported (supported: raw, gzip)");
  }
  bool bigEndian = false;
  if (voxelSize(type) > 1) {
    auto it = fields.find("endian");
    if (it == fields.end()) {
      throw InputError(path + ": missing required field 'endian' for a " +
                       std::string(voxelTypeName(type)) + " volume");
    }
    const std::string e = lower(it->second);
    if (e != "little" && e != "big") {
      throw InputError(path + ": endian: expected 'little' or 'big', got '" + it->second + "'");
    }
    bigEndian = e == "big";
  }

  std::string dataPath = path;
  std::size_t offset = dataOffset;
  if (fields.count("data file")) {
    const std::string df = fields["data file"];
    if (df.rfind("LIST", 0) == 0 || splitWords(df).size() > 1) {
      throw InputError(path + ": data file: multi-file data ('" + df + "') is not supported");
    }
    fs::path p(df);
    if (p.is_relative()) {
      p = fs::path(path).parent_path() / p;
    }
    dataPath = p.string();
    offset = 0;
  } else if (!sawBlank) {
    throw InputError(path +
                     ": no data: the header has no 'data file' field and no blank line "
                     "before attached data");
  }
  long long byteSkip = 0;
  if (fields.count("byte skip") && !parseLongLong(fields["byte skip"], byteSkip)) {
    throw InputError(path + ": byte skip: expected an integer, got '" + fields["byte skip"] + "'");
  }
  long long lineSkip = 0;
  if (fields.count("line skip") && !parseLongLong(fields["line skip"], lineSkip)) {
    throw InputError(path + ": line skip: expected an integer, got '" + fields["line skip"] + "'");
  }
  if (byteSkip < -1 || lineSkip < 0) {
    throw InputError(path + ": byte skip / line skip: negative values other than byte skip -1");
  }
  if (byteSkip == -1 && gzip) {
    throw InputError(path + ": byte skip: -1 is only allowed with raw encoding");
  }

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
    v.data.resize(bytes);
    readExactly(data, v.data.data(), bytes, dataPath, start, control);
  } else {
    const std::size_t start = offset;
    if (total <= start) {
      throw InputError(dataPath + ": truncated gzip data: no compressed bytes");
    }
    std::vector<std::uint8_t> compressed(static_cast<std::size_t>(total) - start);
    readExactly(data, compressed.data(), compressed.size(), dataPath, start);
    if (byteSkip > 0) {
      throw InputError(path + ": byte skip with gzip encoding is not supported");
    }
    v.data.resize(bytes);
    inflateInto(dataPath, compressed, v.data, control);
  }
  if (bigEndian) {
    swapBytes(v.data, voxelSize(type));
  }
  v.updateRange();
  return v;
}

// ---------------------------------------------------------------------------------------------
// Synthetic volumes
// ---------------------------------------------------------------------------------------------
namespace {

std::vector<std::string> splitColon(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  out.push_back(cur);
  return out;
}

int parseSize(const std::string& spec, const std::string& s) {
  long long n = 0;
  if (!parseLongLong(s, n) || n < 2 || n > 2048) {
    throw InputError(spec + ": size '" + s + "': expected an integer in [2, 2048]");
  }
  return static_cast<int>(n);
}

template <typename T>
void put(Volume& v, std::size_t index, T value) {
  std::memcpy(v.data.data() + index * sizeof(T), &value, sizeof(T));
}

}  // namespace

Volume makeSynthetic(const std::string& spec) {
  const auto parts = splitColon(spec, ':');
  if (parts.size() < 2 || parts[0] != "synthetic") {
    throw InputError(spec +
                     ": expected synthetic:marschner-lobb[:N], synthetic:sphere[:N] or "
                     "synthetic:constant:NX,NY,NZ:V");
  }
  const std::string& kind = parts[1];
  Volume v;
  v.source = spec;
  if (kind == "marschner-lobb" || kind == "sphere") {
    if (parts.size() > 3) {
      throw InputError(spec + ": too many fields");
    }
    const int n = parts.size() == 3 ? parseSize(spec, parts[2]) : 64;
    v.dims = {n, n, n};
    const bool ml = kind == "marschner-lobb";
    v.type = ml ? VoxelType::UInt8 : VoxelType::Float32;
    v.data.resize(v.byteSize());
    constexpr double kFm = 6.0;
    constexpr double kAlpha = 0.25;
    constexpr double kPi = std::numbers::pi;
    for (int z = 0; z < n; ++z) {
      const double pz = -1.0 + 2.0 * z / (n - 1);
      for (int y = 0; y < n; ++y) {
        const double py = -1.0 + 2.0 * y / (n - 1);
        for (int x = 0; x < n; ++x) {
          const double px = -1.0 + 2.0 * x / (n - 1);
          const std::size_t index = (static_cast<std::size_t>(z) * n + y) * n + x;
          if (ml) {
            // Marschner & Lobb 1994: rho = (1 - sin(pi z / 2) + a (1 + rho_r(r))) / (2 (1 + a)).
            const double r = std::sqrt(px * px + py * py);
            const double rhoR = std::cos(2.0 * kPi * kFm * std::cos(kPi * r / 2.0));
            const double rho =
                (1.0 - std::sin(kPi * pz / 2.0) + kAlpha * (1.0 + rhoR)) / (2.0 * (1.0 + kAlpha));
            const double q = std::clamp(std::nearbyint(rho * 255.0), 0.0, 255.0);
            v.data[index] = static_cast<std::uint8_t>(q);
          } else {
            // Signed distance to the sphere of radius 0.5 (in the [-1,1]^3 box): negative inside.
            const double r = std::sqrt(px * px + py * py + pz * pz);
            put<float>(v, index, static_cast<float>(r - 0.5));
          }
        }
      }
    }
  } else if (kind == "constant") {
    if (parts.size() != 4) {
      throw InputError(spec + ": expected synthetic:constant:NX,NY,NZ:V");
    }
    const auto d = splitColon(parts[2], ',');
    if (d.size() != 3) {
      throw InputError(spec + ": dims '" + parts[2] + "': expected NX,NY,NZ");
    }
    for (int a = 0; a < 3; ++a) {
      long long n = 0;
      if (!parseLongLong(d[static_cast<std::size_t>(a)], n) || n < 1 || n > 2048) {
        throw InputError(spec + ": dims '" + parts[2] + "': expected integers in [1, 2048]");
      }
      v.dims[static_cast<std::size_t>(a)] = static_cast<int>(n);
    }
    double value = 0.0;
    if (!parseDouble(parts[3], value) || !std::isfinite(value)) {
      throw InputError(spec + ": value '" + parts[3] + "': expected a finite number");
    }
    v.type = VoxelType::Float32;
    v.data.resize(v.byteSize());
    for (std::size_t i = 0; i < v.voxelCount(); ++i) {
      put<float>(v, i, static_cast<float>(value));
    }
  } else {
    throw InputError(spec + ": unknown synthetic volume '" + kind +
                     "' (expected marschner-lobb, sphere or constant)");
  }
  v.updateRange();
  return v;
}

Volume loadVolume(const std::string& spec, const std::optional<RawSpec>& raw,
                  LoadControl* control) {
  if (spec.rfind("synthetic:", 0) == 0) {
    return makeSynthetic(spec);
  }
  if (raw) {
    return loadRaw(spec, *raw, control);
  }
  std::error_code ec;
  if (!fs::exists(spec, ec) && spec.find_first_of("*?[") == std::string::npos) {
    throw InputError(spec + ": no such file");
  }
  if (fs::is_directory(spec, ec)) {
    if (fs::exists(fs::path(spec) / "main.plist", ec)) {
      return loadInVesalius(spec, control);
    }
    // A folder of slices: DICOM when its files say so, else 2D images (PNG, TIFF, ...).
    for (const auto& e : fs::directory_iterator(spec, ec)) {
      if (!e.is_regular_file(ec)) {
        continue;
      }
      const std::string x = lower(e.path().extension().string());
      if (x == ".png" || x == ".tif" || x == ".tiff" || x == ".jpg" || x == ".jpeg" ||
          x == ".exr" || x == ".bmp" || x == ".pgm") {
        return loadImageStack(spec, control);
      }
    }
    return loadDicom(spec, control);
  }
  if (spec.find_first_of("*?[") != std::string::npos && !fs::exists(spec, ec)) {
    return loadImageStack(spec, control);
  }
  // Content first (magic bytes), then the extension.
  std::ifstream in(spec, std::ios::binary);
  std::string head(352, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  auto at = [&](std::size_t offset, std::string_view magic) {
    return head.size() >= offset + magic.size() &&
           std::string_view(head).substr(offset, magic.size()) == magic;
  };
  const std::string name = lower(fs::path(spec).filename().string());
  const std::string ext = lower(fs::path(spec).extension().string());
  if (at(0, "NRRD000")) {
    return loadNrrd(spec, control);
  }
  if (at(0, "\x93NUMPY")) {
    return loadNpy(spec, control);
  }
  if (at(128, "DICM")) {
    return loadDicom(spec, control);
  }
  if (at(344, std::string_view("n+1\0", 4)) || at(344, std::string_view("ni1\0", 4)) ||
      at(4, std::string_view("n+2\0", 4)) || name.ends_with(".nii.gz") || ext == ".nii" ||
      ext == ".hdr") {
    return loadNifti(spec, control);
  }
  if (at(0, "PK\x03\x04") && ext == ".npz") {
    return loadNpz(spec, control);
  }
  if (ext == ".mha" || ext == ".mhd" || at(0, "ObjectType")) {
    return loadMetaImage(spec, control);
  }
  if (ext == ".nrrd" || ext == ".nhdr") {
    return loadNrrd(spec, control);
  }
  if (ext == ".tif" || ext == ".tiff") {
    return loadImageStack(spec, control);  // a multi-page TIFF
  }
  if (ext == ".vdb") {
    return loadOpenVdb(spec, control);
  }
  if (ext == ".plist") {
    return loadInVesalius(spec, control);
  }
  if (ext == ".dcm") {
    return loadDicom(spec, control);
  }
  if (ext == ".inv3") {
    throw InputError(spec +
                     ": an InVesalius .inv3 is a tar.gz archive; extract it and open the folder "
                     "(or its main.plist)");
  }
  if (ext == ".raw") {
    throw InputError(spec + ": a raw file needs --raw-dims X,Y,Z and --raw-type");
  }
  throw InputError(
      spec +
      ": unknown volume format (supported: .nrrd, .nhdr, .nii, .nii.gz, .mha, .mhd, "
      ".npy, .npz, DICOM files and folders, InVesalius main.plist, image stacks (folder, glob or "
      "multi-page TIFF), .vdb, raw with --raw-dims)");
}

}  // namespace tfs
