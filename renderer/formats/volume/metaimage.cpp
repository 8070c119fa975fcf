// MetaImage: .mha (attached) or .mhd + data file, raw or zlib-compressed.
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

/// The header's `Key = Value` fields, up to and including ElementDataFile, and where the data
/// starts when it is attached (LOCAL).
struct MetaHeader {
  std::string path;
  std::map<std::string, std::string> fields;
  std::size_t dataOffset = 0;

  bool has(const std::string& k) const { return fields.count(k) != 0; }
  const std::string& field(const std::string& k) const {
    auto it = fields.find(k);
    if (it == fields.end()) {
      throw InputError(path + ": missing required field '" + k + "'");
    }
    return it->second;
  }
  /// `k` is "True" (any case); `fallback` when absent.
  bool flag(const std::string& k, bool fallback = false) const {
    return has(k) ? lower(field(k)) == "true" : fallback;
  }
};

MetaHeader readMetaHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open file");
  }
  MetaHeader h;
  h.path = path;
  std::string line;
  int lineNo = 0;
  while (readHeaderLine(in, line, path)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      if (line.find_first_not_of(" \t") == std::string::npos) {
        continue;
      }
      throw InputError(path + ": line " + std::to_string(lineNo) +
                       ": expected 'Key = Value', got '" + line + "'");
    }
    const std::string key = trim(line.substr(0, eq));
    h.fields[key] = trim(line.substr(eq + 1));
    if (key == "ElementDataFile") {
      h.dataOffset = static_cast<std::size_t>(in.tellg());
      break;
    }
  }
  return h;
}

/// Type, dims and spacing into `v`; returns the data's size in bytes (checked).
std::size_t readMetaGeometry(const MetaHeader& h, Volume& v) {
  const std::string& path = h.path;
  const auto dimWords = splitWords(h.field("DimSize"));
  const double ndims = h.has("NDims") ? parseNumber(path, "NDims", h.field("NDims")) : 3.0;
  if (ndims != 3.0) {
    throw InputError(path + ": NDims: '" + h.field("NDims") +
                     "': only 3D images are supported (NDims = 3)");
  }
  if (dimWords.size() != 3) {
    throw InputError(path + ": DimSize: expected 3 sizes (a 3D image), got '" + h.field("DimSize") +
                     "'");
  }
  std::array<long long, 3> dims{};
  for (int a = 0; a < 3; ++a) {
    const double d = parseNumber(path, "DimSize", dimWords[static_cast<std::size_t>(a)]);
    if (d != std::floor(d) || d < 1.0 || d > 2147483647.0) {
      throw InputError(path + ": DimSize: '" + dimWords[static_cast<std::size_t>(a)] +
                       "' is not a whole number from 1 to 2147483647");
    }
    dims[static_cast<std::size_t>(a)] = static_cast<long long>(d);
  }
  static const std::map<std::string, VoxelType> kTypes = {{"MET_UCHAR", VoxelType::UInt8},
                                                          {"MET_SHORT", VoxelType::Int16},
                                                          {"MET_USHORT", VoxelType::UInt16},
                                                          {"MET_FLOAT", VoxelType::Float32}};
  auto t = kTypes.find(h.field("ElementType"));
  if (t == kTypes.end()) {
    throw InputError(path + ": ElementType: '" + h.field("ElementType") +
                     "' is not supported (MET_UCHAR, MET_SHORT, MET_USHORT, MET_FLOAT)");
  }
  if (h.has("ElementNumberOfChannels") && h.field("ElementNumberOfChannels") != "1") {
    throw InputError(path +
                     ": ElementNumberOfChannels: only scalar (1-channel) images are supported");
  }
  const std::size_t bytes = checkedVolumeBytes(dims, voxelSize(t->second), path);
  v.type = t->second;
  v.dims = {static_cast<int>(dims[0]), static_cast<int>(dims[1]), static_cast<int>(dims[2])};
  const std::string spacingKey = h.has("ElementSpacing") ? "ElementSpacing" : "ElementSize";
  if (h.has(spacingKey)) {
    const auto w = splitWords(h.field(spacingKey));
    if (w.size() != 3) {
      throw InputError(path + ": " + spacingKey + ": expected 3 values");
    }
    for (int a = 0; a < 3; ++a) {
      v.spacing[a] = parseNumber(path, spacingKey, w[static_cast<std::size_t>(a)]);
      if (!(v.spacing[a] > 0.0)) {
        throw InputError(path + ": " + spacingKey + ": expected positive values");
      }
    }
  }
  return bytes;
}

/// Patient orientation from TransformMatrix (ITK writes each axis's direction as a consecutive
/// triple, in LPS) and Offset (or Position / Origin). Without TransformMatrix: none.
void readMetaOrientation(const MetaHeader& h, Volume& v) {
  const char* matrixKey = h.has("TransformMatrix") ? "TransformMatrix"
                          : h.has("Rotation")      ? "Rotation"
                          : h.has("Orientation")   ? "Orientation"
                                                   : nullptr;
  if (matrixKey == nullptr) {
    return;
  }
  const auto m = splitWords(h.field(matrixKey));
  if (m.size() != 9) {
    throw InputError(h.path + ": " + matrixKey + ": expected 9 numbers, got " +
                     std::to_string(m.size()));
  }
  glm::dmat3 dirs{1.0};
  for (int a = 0; a < 3; ++a) {
    for (int c = 0; c < 3; ++c) {
      dirs[a][c] = parseNumber(h.path, matrixKey,
                               m[static_cast<std::size_t>(a) * 3 + static_cast<std::size_t>(c)]);
    }
    const double len = glm::length(dirs[a]);
    if (!(len > 0.0)) {
      throw InputError(h.path + ": " + matrixKey + ": axis " + std::to_string(a) +
                       " has zero length");
    }
    dirs[a] /= len;
  }
  for (const char* key : {"Offset", "Position", "Origin"}) {
    if (h.has(key)) {
      const auto o = splitWords(h.field(key));
      if (o.size() != 3) {
        throw InputError(h.path + ": " + key + ": expected 3 numbers");
      }
      for (int a = 0; a < 3; ++a) {
        v.origin[a] = parseNumber(h.path, key, o[static_cast<std::size_t>(a)]);
      }
      break;
    }
  }
  v.directions = dirs;
  v.oriented = true;
  v.orientation = std::string("LPS from MetaImage ") + matrixKey;
}

/// Reads the `bytes` of voxel data into v.data: attached (LOCAL) or from the data file, raw or
/// zlib-compressed, byte order as the header says.
void readMetaData(const MetaHeader& h, std::size_t bytes, Volume& v, LoadControl* control) {
  const std::string& path = h.path;
  const std::string& file = h.field("ElementDataFile");
  const bool bigEndian = h.has("BinaryDataByteOrderMSB") ? h.flag("BinaryDataByteOrderMSB")
                                                         : h.flag("ElementByteOrderMSB");
  const bool compressed = h.flag("CompressedData");
  std::string dataPath = path;
  std::size_t offset = h.dataOffset;
  if (file != "LOCAL") {
    if (file == "LIST" || splitWords(file).size() > 1) {
      throw InputError(path + ": ElementDataFile: file lists are not supported");
    }
    dataPath = detachedDataPath(path, "ElementDataFile", file);
    offset = 0;
  }
  std::error_code ec;
  const auto total = fs::file_size(dataPath, ec);
  if (ec) {
    throw InputError(path + ": ElementDataFile: '" + dataPath +
                     "' cannot be read: " + ec.message());
  }
  if (h.has("BinaryData") && !h.flag("BinaryData")) {
    throw InputError(path + ": BinaryData = False (voxels as text) is not supported");
  }
  // HeaderSize: bytes to skip before the voxels (-1: the voxels end the file).
  if (h.has("HeaderSize")) {
    const double skip = parseNumber(path, "HeaderSize", h.field("HeaderSize"));
    if (skip == -1.0 && !compressed && total >= bytes) {
      offset = static_cast<std::size_t>(total) - bytes;
    } else if (skip >= 0.0 && skip == std::floor(skip) && skip <= static_cast<double>(total)) {
      offset += static_cast<std::size_t>(skip);
    } else {
      throw InputError(path + ": HeaderSize: '" + h.field("HeaderSize") +
                       "' is not -1 or a byte count within " + dataPath);
    }
  }
  if (total < offset) {
    throw InputError(dataPath + ": truncated data: no bytes after the header");
  }
  requireRegularFile(dataPath, "detached data");
  std::ifstream data(dataPath, std::ios::binary);
  if (!compressed) {
    if (total - offset < bytes) {
      throw InputError(dataPath + ": truncated data: expected " + std::to_string(bytes) +
                       " bytes, the file has " + std::to_string(total - offset));
    }
    v.data.resize(bytes);
    readExactly(data, v.data.data(), bytes, dataPath, offset, control);
  } else {
    inflateFileInto(dataPath, data, static_cast<std::size_t>(offset),
                    static_cast<std::size_t>(total - offset), bytes, v.data, control, "compressed");
  }
  if (bigEndian) {
    swapBytes(v.data, voxelSize(v.type));
  }
}

}  // namespace

Volume loadMetaImage(const std::string& path, LoadControl* control) {
  const MetaHeader header = readMetaHeader(path);
  header.field("ElementDataFile");  // checked first: without it there is no data to speak of
  Volume v;
  v.source = path;
  const std::size_t bytes = readMetaGeometry(header, v);
  readMetaOrientation(header, v);
  readMetaData(header, bytes, v, control);
  reportProgress(control, 1.0);
  v.updateRange();
  return v;
}

}  // namespace tfs
