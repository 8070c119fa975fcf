// zarr v2 arrays: `.zarray` read and checked, chunks found, decoded (blosc, zlib, gzip, zstd or
// none) through the compressors' own libraries, and converted to the voxel types the renderer
// keeps.
#include "renderer/formats/volume/zarr.h"

#include <blosc.h>
#include <zstd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/core/files.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/volume/io_util.h"

namespace tfs::zarr {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// The largest chunk we decode (a `.zarray` may claim any shape): 1 GiB raw.
constexpr std::size_t kMaxChunkBytes = std::size_t{1} << 30;

[[noreturn]] void fail(const fs::path& file, const std::string& field, const std::string& what) {
  throw InputError(file.string() + ": " + field + ": " + what);
}

std::vector<long long> positiveList(const json& j, const fs::path& file, const char* field) {
  if (!j.is_array() || j.empty() || j.size() > 8) {
    fail(file, field, "must be a list of 1 to 8 positive integers");
  }
  std::vector<long long> out;
  for (const json& e : j) {
    if (!e.is_number_integer() || e.get<long long>() <= 0 || e.get<long long>() > (1LL << 40)) {
      fail(file, field, "'" + e.dump() + "' is not a positive integer (at most 2^40)");
    }
    out.push_back(e.get<long long>());
  }
  return out;
}

void readDtype(const json& j, const fs::path& file, Array& a) {
  const std::string d = j.is_string() ? j.get<std::string>() : j.dump();
  const bool known = d.size() == 3 && (d[0] == '<' || d[0] == '>' || d[0] == '|') &&
                     (d[1] == 'u' || d[1] == 'i' || d[1] == 'f') && d[2] >= '1' && d[2] <= '8';
  if (known) {
    a.kind = d[1];
    a.itemBytes = d[2] - '0';
    a.bigEndian = d[0] == '>';
  }
  const bool supported =
      known && (a.kind == 'f' ? (a.itemBytes == 4 || a.itemBytes == 8)
                              : (a.itemBytes == 1 || a.itemBytes == 2 || a.itemBytes == 4));
  if (!supported) {
    fail(file, "dtype",
         "'" + d +
             "' is not one TF Studio reads (u1, i1, u2, i2, u4, i4, f4, f8, either byte order)");
  }
}

void readCodec(const json& j, const fs::path& file, Array& a) {
  if (j.is_null()) {
    a.codec = Codec::None;
    return;
  }
  const std::string id = j.is_object() && j.contains("id") && j["id"].is_string()
                             ? j["id"].get<std::string>()
                             : std::string();
  if (id == "blosc") {
    a.codec = Codec::Blosc;
  } else if (id == "zlib") {
    a.codec = Codec::Zlib;
  } else if (id == "gzip") {
    a.codec = Codec::Gzip;
  } else if (id == "zstd") {
    a.codec = Codec::Zstd;
  } else {
    fail(file, "compressor",
         "'" + (id.empty() ? j.dump() : id) +
             "' is not one TF Studio decodes (blosc, zlib, gzip, zstd or null)");
  }
}

double readFill(const json& j, const fs::path& file) {
  if (j.is_null()) {
    return 0.0;
  }
  if (j.is_number()) {
    return j.get<double>();
  }
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "NaN") {
      return std::numeric_limits<double>::quiet_NaN();
    }
    if (s == "Infinity" || s == "-Infinity") {
      return s[0] == '-' ? -std::numeric_limits<double>::infinity()
                         : std::numeric_limits<double>::infinity();
    }
  }
  fail(file, "fill_value", "'" + j.dump() + "' is not a number, \"NaN\", \"Infinity\" or null");
}

template <typename T>
T loadAs(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

/// The value of element `i` of raw (native-order) data of `a`'s dtype.
double rawValue(const Array& a, const std::uint8_t* raw, std::size_t i) {
  const std::uint8_t* p = raw + i * static_cast<std::size_t>(a.itemBytes);
  switch (a.kind) {
    case 'u':
      return a.itemBytes == 1   ? loadAs<std::uint8_t>(p)
             : a.itemBytes == 2 ? loadAs<std::uint16_t>(p)
                                : loadAs<std::uint32_t>(p);
    case 'i':
      return a.itemBytes == 1   ? loadAs<std::int8_t>(p)
             : a.itemBytes == 2 ? loadAs<std::int16_t>(p)
                                : loadAs<std::int32_t>(p);
    default:
      return a.itemBytes == 4 ? loadAs<float>(p) : loadAs<double>(p);
  }
}

/// One element as the kept voxel type.
void putKept(VoxelType t, std::uint8_t* dst, std::size_t i, double v) {
  switch (t) {
    case VoxelType::UInt8:
      detail::putValue<std::uint8_t>(dst, i, static_cast<std::uint8_t>(v));
      break;
    case VoxelType::Int16:
      detail::putValue<std::int16_t>(dst, i, static_cast<std::int16_t>(v));
      break;
    case VoxelType::UInt16:
      detail::putValue<std::uint16_t>(dst, i, static_cast<std::uint16_t>(v));
      break;
    case VoxelType::Float32:
      detail::putValue<float>(dst, i, static_cast<float>(v));
      break;
  }
}

/// A chunk of `count` elements filled with the array's fill value, as the kept type.
std::vector<std::uint8_t> filled(const Array& a, std::size_t count) {
  const VoxelType t = a.voxelType();
  std::vector<std::uint8_t> out(count * voxelSize(t));
  double f = a.fill;
  if (t != VoxelType::Float32 && !std::isfinite(f)) {
    f = 0.0;  // an integer array's NaN fill (numcodecs writes none, others might) reads as 0
  }
  for (std::size_t i = 0; i < count; ++i) {
    putKept(t, out.data(), i, f);
  }
  return out;
}

/// C order of the chunk's elements from F order (the first axis fastest).
std::vector<std::uint8_t> fromFortran(const std::vector<std::uint8_t>& raw,
                                      const std::vector<long long>& shape, std::size_t item) {
  std::vector<std::uint8_t> out(raw.size());
  const std::size_t n = raw.size() / item;
  const std::size_t rank = shape.size();
  std::vector<long long> idx(rank, 0);
  for (std::size_t f = 0; f < n; ++f) {
    // idx is the F-order index of element f: axis 0 fastest.
    std::size_t c = 0;
    for (std::size_t a = 0; a < rank; ++a) {
      c = c * static_cast<std::size_t>(shape[a]) + static_cast<std::size_t>(idx[a]);
    }
    std::memcpy(out.data() + c * item, raw.data() + f * item, item);
    for (std::size_t a = 0; a < rank; ++a) {
      if (++idx[a] < shape[a]) {
        break;
      }
      idx[a] = 0;
    }
  }
  return out;
}

}  // namespace

std::size_t Array::chunkVoxels() const {
  std::size_t n = 1;
  for (long long c : chunks) {
    n *= static_cast<std::size_t>(c);
  }
  return n;
}

std::vector<long long> Array::chunkGrid() const {
  std::vector<long long> g;
  for (std::size_t a = 0; a < shape.size(); ++a) {
    g.push_back((shape[a] + chunks[a] - 1) / chunks[a]);
  }
  return g;
}

fs::path Array::chunkPath(const std::vector<long long>& index) const {
  std::string key;
  for (std::size_t a = 0; a < index.size(); ++a) {
    key += (a == 0 ? "" : separator) + std::to_string(index[a]);
  }
  return folder / key;
}

VoxelType Array::voxelType() const {
  if (kind == 'u' && itemBytes == 1) {
    return VoxelType::UInt8;
  }
  if (kind == 'i' && itemBytes <= 2) {
    return VoxelType::Int16;
  }
  if (kind == 'u' && itemBytes == 2) {
    return VoxelType::UInt16;
  }
  return VoxelType::Float32;
}

Array readArray(const fs::path& folder) {
  const fs::path file = folder / ".zarray";
  json j;
  try {
    const auto bytes = detail::readWholeFile(file.string());
    if (bytes.size() > (std::size_t{1} << 20)) {
      fail(file, "size", "more than 1 MiB of metadata");
    }
    j = json::parse(bytes.begin(), bytes.end());
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) {
    fail(file, "zarr_format", "the file is not a JSON object");
  }
  if (!j.contains("zarr_format") || j["zarr_format"] != 2) {
    fail(file, "zarr_format",
         "'" + (j.contains("zarr_format") ? j["zarr_format"].dump() : std::string("missing")) +
             "': only zarr v2 is read");
  }
  Array a;
  a.folder = folder;
  a.shape = positiveList(j.value("shape", json()), file, "shape");
  a.chunks = positiveList(j.value("chunks", json()), file, "chunks");
  if (a.chunks.size() != a.shape.size()) {
    fail(
        file, "chunks",
        std::to_string(a.chunks.size()) + " axes, but shape has " + std::to_string(a.shape.size()));
  }
  readDtype(j.value("dtype", json()), file, a);
  std::size_t raw = static_cast<std::size_t>(a.itemBytes);
  for (long long c : a.chunks) {
    if (raw > kMaxChunkBytes / static_cast<std::size_t>(c)) {
      fail(file, "chunks", "a chunk of more than 1 GiB is not read");
    }
    raw *= static_cast<std::size_t>(c);
  }
  readCodec(j.value("compressor", json()), file, a);
  const json filters = j.value("filters", json());
  if (!filters.is_null() && !(filters.is_array() && filters.empty())) {
    fail(file, "filters", "'" + filters.dump() + "': filters are not read (write with none)");
  }
  const std::string order = j.value("order", json("C")).is_string()
                                ? j.value("order", json("C")).get<std::string>()
                                : std::string("?");
  if (order != "C" && order != "F") {
    fail(file, "order", "'" + order + "' is neither \"C\" nor \"F\"");
  }
  a.fortranOrder = order == "F";
  const json sep = j.value("dimension_separator", json("."));
  if (!sep.is_string() || (sep != "." && sep != "/")) {
    fail(file, "dimension_separator", "'" + sep.dump() + "' is neither \".\" nor \"/\"");
  }
  a.separator = sep.get<std::string>();
  a.fill = readFill(j.value("fill_value", json()), file);
  return a;
}

std::vector<std::uint8_t> decode(const Array& a, const std::vector<std::uint8_t>& bytes,
                                 std::size_t expected, const std::string& what) {
  std::vector<std::uint8_t> out;
  switch (a.codec) {
    case Codec::None:
      if (bytes.size() != expected) {
        throw InputError(what + ": " + std::to_string(bytes.size()) + " bytes, a chunk is " +
                         std::to_string(expected));
      }
      return bytes;
    case Codec::Zlib:
    case Codec::Gzip:
      detail::inflateInto(what, bytes, expected, out, nullptr,
                          a.codec == Codec::Zlib ? "zlib" : "gzip");
      return out;
    case Codec::Zstd: {
      out.resize(expected);
      ZSTD_DCtx* ctx = ZSTD_createDCtx();
      ZSTD_inBuffer in{bytes.data(), bytes.size(), 0};
      ZSTD_outBuffer o{out.data(), out.size(), 0};
      std::size_t rc = 1;
      while (rc != 0 && !ZSTD_isError(rc) && (in.pos < in.size || o.pos < o.size)) {
        const std::size_t before = in.pos + o.pos;
        rc = ZSTD_decompressStream(ctx, &o, &in);
        if (in.pos + o.pos == before) {
          break;  // no progress: truncated input or output full
        }
      }
      ZSTD_freeDCtx(ctx);
      if (ZSTD_isError(rc) || rc != 0 || o.pos != expected || in.pos != in.size) {
        throw InputError(
            what + ": corrupt zstd data" +
            (ZSTD_isError(rc) ? std::string(" (") + ZSTD_getErrorName(rc) + ")" : std::string()));
      }
      return out;
    }
    case Codec::Blosc: {
      std::size_t nbytes = 0;
      if (bytes.size() < BLOSC_MIN_HEADER_LENGTH ||
          blosc_cbuffer_validate(bytes.data(), bytes.size(), &nbytes) != 0 || nbytes != expected) {
        throw InputError(what + ": corrupt blosc data (the header claims " +
                         std::to_string(nbytes) + " bytes, a chunk is " + std::to_string(expected) +
                         ")");
      }
      out.resize(expected);
      const int got = blosc_decompress_ctx(bytes.data(), out.data(), out.size(), 1);
      if (got < 0 || static_cast<std::size_t>(got) != expected) {
        throw InputError(what + ": corrupt blosc data");
      }
      return out;
    }
  }
  return out;
}

std::vector<std::uint8_t> fillChunk(const Array& a) { return filled(a, a.chunkVoxels()); }

std::vector<std::uint8_t> readChunk(const Array& a, const std::vector<long long>& index,
                                    bool* missing) {
  const fs::path file = a.chunkPath(index);
  const std::size_t count = a.chunkVoxels();
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    if (missing != nullptr) {
      *missing = true;
    }
    return fillChunk(a);
  }
  if (missing != nullptr) {
    *missing = false;
  }
  const std::size_t raw = count * static_cast<std::size_t>(a.itemBytes);
  const std::vector<std::uint8_t> bytes = detail::readWholeFile(file.string());
  std::vector<std::uint8_t> data = decode(a, bytes, raw, file.string());
  if (a.bigEndian && a.itemBytes > 1) {
    detail::swapBytes(data, static_cast<std::size_t>(a.itemBytes));
  }
  if (a.fortranOrder) {
    data = fromFortran(data, a.chunks, static_cast<std::size_t>(a.itemBytes));
  }
  const VoxelType t = a.voxelType();
  const bool same = (t == VoxelType::UInt8 && a.kind == 'u' && a.itemBytes == 1) ||
                    (t == VoxelType::Int16 && a.kind == 'i' && a.itemBytes == 2) ||
                    (t == VoxelType::UInt16 && a.kind == 'u' && a.itemBytes == 2) ||
                    (t == VoxelType::Float32 && a.kind == 'f' && a.itemBytes == 4);
  if (same) {
    return data;
  }
  std::vector<std::uint8_t> out(count * voxelSize(t));
  for (std::size_t i = 0; i < count; ++i) {
    putKept(t, out.data(), i, rawValue(a, data.data(), i));
  }
  return out;
}

}  // namespace tfs::zarr
