// NumPy .npy (own header parser) and .npz (libzip).
#include "renderer/formats/volume/readers.h"

#include <zip.h>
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

#include "renderer/core/error.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/volume/io_util.h"

namespace tfs {
namespace fs = std::filesystem;
using namespace detail;  // NOLINT(google-build-using-namespace): the loaders' own helpers

// ---------------------------------------------------------------------------------------------
// NumPy .npy / .npz
// ---------------------------------------------------------------------------------------------
namespace {

/// The header dictionary's text of an .npy image in memory; `dataStart` is where the array begins.
std::string npyHeaderText(const std::uint8_t* data, std::size_t size, const std::string& what,
                          std::size_t& dataStart) {
  if (size < 10 || std::memcmp(data, "\x93NUMPY", 6) != 0) {
    throw InputError(what + ": not a NumPy .npy file (missing the \\x93NUMPY magic)");
  }
  const int major = data[6];
  std::size_t headerLen = 0;
  std::size_t offset = 0;
  if (major == 1) {
    headerLen = data[8] | (static_cast<std::size_t>(data[9]) << 8);
    offset = 10;
  } else if (major == 2 || major == 3) {
    if (size < 12) {
      throw InputError(what + ": truncated .npy header");
    }
    headerLen = data[8] | (static_cast<std::size_t>(data[9]) << 8) |
                (static_cast<std::size_t>(data[10]) << 16) |
                (static_cast<std::size_t>(data[11]) << 24);
    offset = 12;
  } else {
    throw InputError(what + ": .npy format version " + std::to_string(major) + " is not supported");
  }
  if (offset + headerLen > size) {
    throw InputError(what + ": truncated .npy header");
  }
  dataStart = offset + headerLen;
  return {reinterpret_cast<const char*>(data + offset), headerLen};
}

/// The value text of 'key' in the header dictionary (a tuple keeps its parentheses).
std::string npyField(const std::string& header, const std::string& key, const std::string& what) {
  const auto k = header.find("'" + key + "'");
  if (k == std::string::npos) {
    throw InputError(what + ": header: missing '" + key + "'");
  }
  auto colon = header.find(':', k);
  auto start = header.find_first_not_of(' ', colon + 1);
  if (colon == std::string::npos || start == std::string::npos) {
    throw InputError(what + ": header: malformed '" + key + "'");
  }
  if (header[start] == '(') {
    const auto end = header.find(')', start);
    if (end == std::string::npos) {
      throw InputError(what + ": header: malformed '" + key + "'");
    }
    return header.substr(start, end - start + 1);
  }
  const auto end = header.find_first_of(",}", start);
  return header.substr(start, end - start);
}

/// The 3 sizes of the 'shape' tuple, as written.
std::vector<long long> npyShape(const std::string& header, const std::string& what) {
  std::string shapeText = npyField(header, "shape", what);
  std::replace(shapeText.begin(), shapeText.end(), ',', ' ');
  shapeText.erase(std::remove(shapeText.begin(), shapeText.end(), '('), shapeText.end());
  shapeText.erase(std::remove(shapeText.begin(), shapeText.end(), ')'), shapeText.end());
  std::vector<long long> shape;
  for (const auto& w : splitWords(shapeText)) {
    long long n = 0;
    if (!parseLongLong(w, n) || n < 0) {  // the whole word: "8.5" is not 8
      throw InputError(what + ": shape: '" + w + "' is not a whole number");
    }
    shape.push_back(n);
  }
  if (shape.size() != 3) {
    throw InputError(what + ": shape: " + std::to_string(shape.size()) +
                     " dimensions; expected a 3D array");
  }
  return shape;
}

/// Parses an .npy image in memory (`what` names it in errors).
Volume parseNpy(const std::uint8_t* data, std::size_t size, const std::string& what,
                LoadControl* control) {
  std::size_t dataStart = 0;
  const std::string header = npyHeaderText(data, size, what, dataStart);
  std::string descr = npyField(header, "descr", what);
  descr.erase(std::remove(descr.begin(), descr.end(), '\''), descr.end());
  const bool fortranOrder =
      npyField(header, "fortran_order", what).find("True") != std::string::npos;
  const std::vector<long long> shape = npyShape(header, what);
  if (descr.size() < 3) {
    throw InputError(what + ": descr: '" + descr + "' is not a NumPy type");
  }
  const char order = descr[0];
  const std::string kind = descr.substr(1);
  if (order == '>' && kind != "u1" && kind != "i1") {
    throw InputError(what + ": descr: big-endian '" + descr + "' is not supported");
  }
  struct TypeInfo {
    VoxelType type;
    std::size_t bytes;
    bool convert;
  };
  static const std::map<std::string, TypeInfo> kTypes = {
      {"u1", {VoxelType::UInt8, 1, false}},  {"i2", {VoxelType::Int16, 2, false}},
      {"u2", {VoxelType::UInt16, 2, false}}, {"f4", {VoxelType::Float32, 4, false}},
      {"i1", {VoxelType::Int16, 1, true}},   {"i4", {VoxelType::Float32, 4, true}},
      {"u4", {VoxelType::Float32, 4, true}}, {"f8", {VoxelType::Float32, 8, true}},
      {"b1", {VoxelType::UInt8, 1, false}},
  };
  auto it = kTypes.find(kind);
  if (it == kTypes.end()) {
    throw InputError(what + ": descr: '" + descr +
                     "' is not supported (uint8, int16, uint16, float32; "
                     "int8, int32, uint32, float64 are converted)");
  }
  // C order: shape is (z, y, x), x fastest. Fortran order: shape is (x, y, z), x fastest.
  const std::array<long long, 3> dims =
      fortranOrder ? std::array<long long, 3>{shape[0], shape[1], shape[2]}
                   : std::array<long long, 3>{shape[2], shape[1], shape[0]};
  const std::size_t bytes = checkedVolumeBytes(dims, it->second.bytes, what);
  if (size - dataStart < bytes) {
    throw InputError(what + ": truncated data: shape (" + std::to_string(shape[0]) + ", " +
                     std::to_string(shape[1]) + ", " + std::to_string(shape[2]) + ") " + descr +
                     " needs " + std::to_string(bytes) + " bytes, the file has " +
                     std::to_string(size - dataStart));
  }
  Volume v;
  v.source = what;
  v.dims = {static_cast<int>(dims[0]), static_cast<int>(dims[1]), static_cast<int>(dims[2])};
  v.type = it->second.type;
  const std::uint8_t* src = data + dataStart;
  const std::size_t count = v.voxelCount();
  if (!it->second.convert) {
    v.data.assign(src, src + bytes);
  } else if (kind == "i1") {
    convertVoxels<std::int8_t>(src, count, v);
  } else if (kind == "i4") {
    convertVoxels<std::int32_t>(src, count, v);
  } else if (kind == "u4") {
    convertVoxels<std::uint32_t>(src, count, v);
  } else {
    convertVoxels<double>(src, count, v);
  }
  reportProgress(control, 1.0);
  v.updateRange();
  return v;
}

}  // namespace

Volume loadNpy(const std::string& path, LoadControl* control) {
  const auto data = readWholeFile(path);
  reportProgress(control, 0.5);
  Volume v = parseNpy(data.data(), data.size(), path, control);
  v.source = path;
  return v;
}

Volume loadNpz(const std::string& path, LoadControl* control) {
  int err = 0;
  std::unique_ptr<zip_t, int (*)(zip_t*)> archive(zip_open(path.c_str(), ZIP_RDONLY, &err),
                                                  zip_close);
  if (!archive) {
    zip_error_t ze;
    zip_error_init_with_code(&ze, err);
    const std::string why = zip_error_strerror(&ze);
    zip_error_fini(&ze);
    throw InputError(path + ": not a readable .npz (zip) archive: " + why);
  }
  const zip_int64_t n = zip_get_num_entries(archive.get(), 0);
  zip_int64_t pick = -1;
  for (zip_int64_t i = 0; i < n; ++i) {
    const char* name = zip_get_name(archive.get(), static_cast<zip_uint64_t>(i), 0);
    if (name != nullptr && std::string(name).ends_with(".npy")) {
      pick = i;  // the first array
      break;
    }
  }
  if (pick < 0) {
    throw InputError(path + ": the .npz archive holds no .npy array");
  }
  const std::string member = zip_get_name(archive.get(), static_cast<zip_uint64_t>(pick), 0);
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat_index(archive.get(), static_cast<zip_uint64_t>(pick), 0, &st) != 0 ||
      !(st.valid & ZIP_STAT_SIZE)) {
    throw InputError(path + ": " + member + ": cannot read its size");
  }
  if (st.size > kMaxVolumeBytes + 4096) {
    throw InputError(path + ": " + member + ": " + std::to_string(st.size) +
                     " bytes exceed the volume limit");
  }
  std::unique_ptr<zip_file_t, int (*)(zip_file_t*)> file(
      zip_fopen_index(archive.get(), static_cast<zip_uint64_t>(pick), 0), zip_fclose);
  if (!file) {
    throw InputError(path + ": " + member + ": cannot open (" + zip_strerror(archive.get()) + ")");
  }
  // The buffer grows with the data read, never to the directory's claim before the member has
  // shown it holds that much (a 300-byte archive may claim 4 GiB).
  const std::size_t size = st.size;
  std::vector<std::uint8_t> data;
  std::size_t done = 0;
  while (done < size) {
    if (done == data.size()) {
      data.resize(std::min(size, done + std::max<std::size_t>(8u << 20, done)));
    }
    const zip_int64_t got = zip_fread(file.get(), data.data() + done,
                                      std::min<std::size_t>(data.size() - done, 8u << 20));
    if (got <= 0) {
      throw InputError(path + ": " + member + ": truncated or corrupt data after " +
                       std::to_string(done) + " of " + std::to_string(size) + " bytes");
    }
    done += static_cast<std::size_t>(got);
    reportProgress(control, 0.9 * static_cast<double>(done) / static_cast<double>(size));
  }
  Volume v = parseNpy(data.data(), data.size(), path + ": " + member, control);
  v.source = path;
  return v;
}

}  // namespace tfs
