// Volume formats beyond raw/NRRD: NIfTI-1/2 (nifticlib), MetaImage (.mha/.mhd), NumPy .npy/.npz
// (libzip), InVesalius projects (main.plist via pugixml), DICOM series and multi-frame files
// (GDCM). Each checks sizes before allocating and names the file and field in its errors.
#include "tfs/volume_formats.h"

#include <gdcmImageReader.h>
#include <gdcmTrace.h>
#include <nifti/nifti2_io.h>
#include <zip.h>
#include <zlib.h>
#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "text_util.h"
#include "tfs/error.h"

namespace tfs {
namespace fs = std::filesystem;
using detail::lower;
using detail::splitWords;

namespace {

void progress(LoadControl* control, double f) {
  if (control != nullptr) {
    control->progress = static_cast<float>(f);
    if (control->cancel) {
      throw LoadCancelled();
    }
  }
}

template <typename T>
void put(std::uint8_t* dst, std::size_t i, T v) {
  std::memcpy(dst + i * sizeof(T), &v, sizeof(T));
}

/// Converts `count` voxels of a type the GPU path does not keep (int8, int32, uint32, float64,
/// int64) into float32 (or int16 for int8, which is exact).
template <typename Src>
void convertTo(const std::uint8_t* src, std::size_t count, Volume& v) {
  v.data.resize(count * voxelSize(v.type));
  for (std::size_t i = 0; i < count; ++i) {
    Src s;
    std::memcpy(&s, src + i * sizeof(Src), sizeof(Src));
    if (v.type == VoxelType::Int16) {
      put<std::int16_t>(v.data.data(), i, static_cast<std::int16_t>(s));
    } else {
      put<float>(v.data.data(), i, static_cast<float>(s));
    }
  }
}

double number(const std::string& path, const std::string& field, const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(v)) {
      throw std::invalid_argument(text);
    }
    return v;
  } catch (const std::exception&) {
    throw InputError(path + ": " + field + ": '" + text + "' is not a number");
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// NIfTI
// ---------------------------------------------------------------------------------------------
Volume loadNifti(const std::string& path, LoadControl* control) {
  progress(control, 0.0);
  // Header first: sizes are checked before nifticlib allocates the data.
  std::unique_ptr<nifti_image, void (*)(nifti_image*)> header(nifti_image_read(path.c_str(), 0),
                                                              nifti_image_free);
  if (!header) {
    throw InputError(path + ": not a readable NIfTI-1/2 file (bad header, or not NIfTI)");
  }
  const nifti_image& h = *header;
  if (h.ndim < 3 && h.ndim != 2) {
    throw InputError(path + ": dim[0]: " + std::to_string(h.ndim) +
                     " dimensions; expected a 3D volume");
  }
  for (int d = 4; d <= std::min<int64_t>(h.ndim, 7); ++d) {
    if (h.dim[d] > 1) {
      throw InputError(path + ": dim[" + std::to_string(d) + "] = " + std::to_string(h.dim[d]) +
                       ": 4D series are not supported (expected one 3D volume)");
    }
  }
  const std::array<long long, 3> dims{h.nx, h.ny, std::max<long long>(h.nz, 1)};
  VoxelType type{};
  bool convert = false;
  switch (h.datatype) {
    case DT_UINT8:
      type = VoxelType::UInt8;
      break;
    case DT_INT16:
      type = VoxelType::Int16;
      break;
    case DT_UINT16:
      type = VoxelType::UInt16;
      break;
    case DT_FLOAT32:
      type = VoxelType::Float32;
      break;
    case DT_INT8:
      type = VoxelType::Int16;
      convert = true;
      break;
    case DT_INT32:
    case DT_UINT32:
    case DT_FLOAT64:
      type = VoxelType::Float32;
      convert = true;
      break;
    default:
      throw InputError(path + ": datatype: " + std::string(nifti_datatype_string(h.datatype)) +
                       " is not supported (scalar integer or float volumes only)");
  }
  const std::size_t srcBytes = checkedVolumeBytes(dims, static_cast<std::size_t>(h.nbyper), path);
  if (!fs::path(path).string().ends_with(".gz")) {
    std::error_code ec;
    const auto size = fs::file_size(h.iname ? h.iname : path, ec);
    if (!ec && size < static_cast<std::uintmax_t>(h.iname_offset) + srcBytes) {
      throw InputError(path + ": truncated data: " + std::to_string(dims[0]) + "x" +
                       std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + " voxels need " +
                       std::to_string(srcBytes) + " bytes after offset " +
                       std::to_string(h.iname_offset) + ", the file has " + std::to_string(size));
    }
  }
  progress(control, 0.05);
  if (nifti_image_load(header.get()) != 0 || h.data == nullptr) {
    throw InputError(path + ": cannot read the voxel data (truncated or corrupt file)");
  }
  progress(control, 0.9);
  Volume v;
  v.source = path;
  v.dims = {static_cast<int>(dims[0]), static_cast<int>(dims[1]), static_cast<int>(dims[2])};
  v.type = type;
  v.spacing = {h.dx > 0 ? h.dx : 1.0, h.dy > 0 ? h.dy : 1.0, h.dz > 0 ? h.dz : 1.0};
  // scl_slope = 0 means "no scaling" in the NIfTI standard.
  if (std::isfinite(h.scl_slope) && h.scl_slope != 0.0) {
    v.slope = h.scl_slope;
    v.intercept = std::isfinite(h.scl_inter) ? h.scl_inter : 0.0;
  }
  const auto* src = static_cast<const std::uint8_t*>(h.data);
  const std::size_t count = v.voxelCount();
  if (!convert) {
    v.data.assign(src, src + count * voxelSize(type));
  } else if (h.datatype == DT_INT8) {
    convertTo<std::int8_t>(src, count, v);
  } else if (h.datatype == DT_INT32) {
    convertTo<std::int32_t>(src, count, v);
  } else if (h.datatype == DT_UINT32) {
    convertTo<std::uint32_t>(src, count, v);
  } else {
    convertTo<double>(src, count, v);
  }
  v.updateRange();
  progress(control, 1.0);
  return v;
}

// ---------------------------------------------------------------------------------------------
// NumPy .npy / .npz
// ---------------------------------------------------------------------------------------------
namespace {

/// Parses an .npy image in memory (`what` names it in errors).
Volume parseNpy(const std::uint8_t* data, std::size_t size, const std::string& what,
                LoadControl* control) {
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
  const std::string header(reinterpret_cast<const char*>(data + offset), headerLen);
  auto field = [&](const std::string& key) -> std::string {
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
  };
  std::string descr = field("descr");
  descr.erase(std::remove(descr.begin(), descr.end(), '\''), descr.end());
  const std::string fortran = field("fortran_order");
  const bool fortranOrder = fortran.find("True") != std::string::npos;
  std::string shapeText = field("shape");
  std::replace(shapeText.begin(), shapeText.end(), ',', ' ');
  shapeText.erase(std::remove(shapeText.begin(), shapeText.end(), '('), shapeText.end());
  shapeText.erase(std::remove(shapeText.begin(), shapeText.end(), ')'), shapeText.end());
  std::vector<long long> shape;
  for (const auto& w : splitWords(shapeText)) {
    try {
      shape.push_back(std::stoll(w));
    } catch (const std::exception&) {
      throw InputError(what + ": shape: '" + w + "' is not an integer");
    }
  }
  if (shape.size() != 3) {
    throw InputError(what + ": shape: " + std::to_string(shape.size()) +
                     " dimensions; expected a 3D array");
  }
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
  const std::size_t dataStart = offset + headerLen;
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
    convertTo<std::int8_t>(src, count, v);
  } else if (kind == "i4") {
    convertTo<std::int32_t>(src, count, v);
  } else if (kind == "u4") {
    convertTo<std::uint32_t>(src, count, v);
  } else {
    convertTo<double>(src, count, v);
  }
  progress(control, 1.0);
  v.updateRange();
  return v;
}

std::vector<std::uint8_t> readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open file");
  }
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(in.tellg());
  in.seekg(0);
  std::vector<std::uint8_t> data(size);
  in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(size));
  return data;
}

}  // namespace

Volume loadNpy(const std::string& path, LoadControl* control) {
  const auto data = readWholeFile(path);
  progress(control, 0.5);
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
  std::vector<std::uint8_t> data(st.size);
  std::size_t done = 0;
  while (done < data.size()) {
    const zip_int64_t got = zip_fread(file.get(), data.data() + done,
                                      std::min<std::size_t>(data.size() - done, 8u << 20));
    if (got <= 0) {
      throw InputError(path + ": " + member + ": corrupt compressed data after " +
                       std::to_string(done) + " of " + std::to_string(data.size()) + " bytes");
    }
    done += static_cast<std::size_t>(got);
    progress(control, 0.9 * static_cast<double>(done) / static_cast<double>(data.size()));
  }
  Volume v = parseNpy(data.data(), data.size(), path + ": " + member, control);
  v.source = path;
  return v;
}

// ---------------------------------------------------------------------------------------------
// MetaImage (.mha attached / .mhd + raw)
// ---------------------------------------------------------------------------------------------
Volume loadMetaImage(const std::string& path, LoadControl* control) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open file");
  }
  std::map<std::string, std::string> fields;
  std::string line;
  std::size_t dataOffset = 0;
  int lineNo = 0;
  while (std::getline(in, line)) {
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
    auto trim = [](std::string s) {
      s.erase(0, s.find_first_not_of(" \t"));
      s.erase(s.find_last_not_of(" \t") + 1);
      return s;
    };
    const std::string key = trim(line.substr(0, eq));
    fields[key] = trim(line.substr(eq + 1));
    if (key == "ElementDataFile") {
      dataOffset = static_cast<std::size_t>(in.tellg());
      break;
    }
  }
  auto field = [&](const std::string& k) -> const std::string& {
    auto it = fields.find(k);
    if (it == fields.end()) {
      throw InputError(path + ": missing required field '" + k + "'");
    }
    return it->second;
  };
  const std::string& file = field("ElementDataFile");
  const auto dimWords = splitWords(field("DimSize"));
  const long long ndims =
      fields.count("NDims") ? static_cast<long long>(number(path, "NDims", fields["NDims"])) : 3;
  if (ndims != 3 || dimWords.size() != 3) {
    throw InputError(path + ": DimSize: expected 3 sizes (a 3D image), got '" + field("DimSize") +
                     "'");
  }
  std::array<long long, 3> dims{};
  for (int a = 0; a < 3; ++a) {
    const double d = number(path, "DimSize", dimWords[static_cast<std::size_t>(a)]);
    if (d != std::floor(d)) {
      throw InputError(path + ": DimSize: '" + dimWords[static_cast<std::size_t>(a)] +
                       "' is not an integer");
    }
    dims[static_cast<std::size_t>(a)] = static_cast<long long>(d);
  }
  static const std::map<std::string, VoxelType> kTypes = {{"MET_UCHAR", VoxelType::UInt8},
                                                          {"MET_SHORT", VoxelType::Int16},
                                                          {"MET_USHORT", VoxelType::UInt16},
                                                          {"MET_FLOAT", VoxelType::Float32}};
  auto t = kTypes.find(field("ElementType"));
  if (t == kTypes.end()) {
    throw InputError(path + ": ElementType: '" + field("ElementType") +
                     "' is not supported (MET_UCHAR, MET_SHORT, MET_USHORT, MET_FLOAT)");
  }
  if (fields.count("ElementNumberOfChannels") && fields["ElementNumberOfChannels"] != "1") {
    throw InputError(path +
                     ": ElementNumberOfChannels: only scalar (1-channel) images are supported");
  }
  const std::size_t bytes = checkedVolumeBytes(dims, voxelSize(t->second), path);
  Volume v;
  v.source = path;
  v.type = t->second;
  v.dims = {static_cast<int>(dims[0]), static_cast<int>(dims[1]), static_cast<int>(dims[2])};
  const std::string spacingKey = fields.count("ElementSpacing") ? "ElementSpacing" : "ElementSize";
  if (fields.count(spacingKey)) {
    const auto w = splitWords(fields[spacingKey]);
    if (w.size() != 3) {
      throw InputError(path + ": " + spacingKey + ": expected 3 values");
    }
    for (int a = 0; a < 3; ++a) {
      v.spacing[a] = number(path, spacingKey, w[static_cast<std::size_t>(a)]);
      if (!(v.spacing[a] > 0.0)) {
        throw InputError(path + ": " + spacingKey + ": expected positive values");
      }
    }
  }
  const bool bigEndian =
      lower(fields.count("BinaryDataByteOrderMSB")
                ? fields["BinaryDataByteOrderMSB"]
                : (fields.count("ElementByteOrderMSB") ? fields["ElementByteOrderMSB"]
                                                       : "False")) == "true";
  const bool compressed =
      lower(fields.count("CompressedData") ? fields["CompressedData"] : "False") == "true";
  std::string dataPath = path;
  std::size_t offset = dataOffset;
  if (file != "LOCAL") {
    if (file == "LIST" || splitWords(file).size() > 1) {
      throw InputError(path + ": ElementDataFile: file lists are not supported");
    }
    fs::path p(file);
    dataPath = (p.is_relative() ? fs::path(path).parent_path() / p : p).string();
    offset = 0;
  }
  std::error_code ec;
  const auto total = fs::file_size(dataPath, ec);
  if (ec) {
    throw InputError(path + ": ElementDataFile: '" + dataPath +
                     "' cannot be read: " + ec.message());
  }
  if (total < offset) {
    throw InputError(dataPath + ": truncated data: no bytes after the header");
  }
  std::ifstream data(dataPath, std::ios::binary);
  data.seekg(static_cast<std::streamoff>(offset));
  if (!compressed) {
    if (total - offset < bytes) {
      throw InputError(dataPath + ": truncated data: expected " + std::to_string(bytes) +
                       " bytes, the file has " + std::to_string(total - offset));
    }
    v.data.resize(bytes);
    data.read(reinterpret_cast<char*>(v.data.data()), static_cast<std::streamsize>(bytes));
  } else {
    std::vector<std::uint8_t> packed(static_cast<std::size_t>(total - offset));
    data.read(reinterpret_cast<char*>(packed.data()), static_cast<std::streamsize>(packed.size()));
    v.data.resize(bytes);
    uLongf outLen = static_cast<uLongf>(bytes);
    const int rc =
        uncompress(v.data.data(), &outLen, packed.data(), static_cast<uLong>(packed.size()));
    if (rc == Z_BUF_ERROR && outLen == bytes) {
      // more data than the image: fine
    } else if (rc != Z_OK) {
      throw InputError(dataPath + ": corrupt compressed data (zlib error " + std::to_string(rc) +
                       ")");
    }
    if (outLen != bytes) {
      throw InputError(dataPath + ": truncated compressed data: " + std::to_string(outLen) +
                       " of " + std::to_string(bytes) + " bytes");
    }
  }
  if (bigEndian && voxelSize(v.type) > 1) {
    const std::size_t w = voxelSize(v.type);
    for (std::size_t i = 0; i + w <= v.data.size(); i += w) {
      std::reverse(v.data.begin() + static_cast<std::ptrdiff_t>(i),
                   v.data.begin() + static_cast<std::ptrdiff_t>(i + w));
    }
  }
  progress(control, 1.0);
  v.updateRange();
  return v;
}

// ---------------------------------------------------------------------------------------------
// InVesalius project (main.plist + matrix.dat)
// ---------------------------------------------------------------------------------------------
Volume loadInVesalius(const std::string& pathIn, LoadControl* control) {
  fs::path plist(pathIn);
  if (fs::is_directory(plist)) {
    plist /= "main.plist";
  }
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(plist.c_str());
  if (!parsed) {
    throw InputError(plist.string() + ": not a readable plist (" + parsed.description() +
                     " at byte " + std::to_string(parsed.offset) + ")");
  }
  const pugi::xml_node root = doc.child("plist").child("dict");
  auto valueOf = [](pugi::xml_node dict, const char* key) {
    for (pugi::xml_node k = dict.child("key"); k; k = k.next_sibling("key")) {
      if (std::string(k.text().get()) == key) {
        return k.next_sibling();
      }
    }
    return pugi::xml_node();
  };
  const pugi::xml_node matrix = valueOf(root, "matrix");
  if (!matrix) {
    throw InputError(plist.string() + ": missing key 'matrix' (is this an InVesalius main.plist?)");
  }
  const std::string dtype = valueOf(matrix, "dtype").text().get();
  const std::string file = valueOf(matrix, "filename").text().get();
  const pugi::xml_node shape = valueOf(matrix, "shape");
  std::vector<long long> s;
  for (pugi::xml_node i = shape.first_child(); i; i = i.next_sibling()) {
    s.push_back(i.text().as_llong(-1));
  }
  if (s.size() != 3) {
    throw InputError(plist.string() + ": matrix.shape: expected 3 integers");
  }
  std::vector<double> sp;
  for (pugi::xml_node i = valueOf(root, "spacing").first_child(); i; i = i.next_sibling()) {
    sp.push_back(i.text().as_double(0.0));
  }
  if (sp.size() != 3 || !(sp[0] > 0 && sp[1] > 0 && sp[2] > 0)) {
    throw InputError(plist.string() + ": spacing: expected 3 positive numbers");
  }
  VoxelType type{};
  if (!parseVoxelType(dtype == "float32" ? "float32" : dtype, type)) {
    throw InputError(plist.string() + ": matrix.dtype: '" + dtype + "' is not supported");
  }
  if (file.empty()) {
    throw InputError(plist.string() + ": matrix.filename: missing");
  }
  RawSpec raw;
  // numpy memmap of shape (z, y, x), x fastest, little-endian.
  if (s[0] <= 0 || s[1] <= 0 || s[2] <= 0 || s[0] > INT32_MAX || s[1] > INT32_MAX ||
      s[2] > INT32_MAX) {
    throw InputError(plist.string() + ": matrix.shape: expected positive sizes");
  }
  raw.dims = {static_cast<int>(s[2]), static_cast<int>(s[1]), static_cast<int>(s[0])};
  raw.type = type;
  raw.spacing = {sp[0], sp[1], sp[2]};
  Volume v = loadRaw((plist.parent_path() / file).string(), raw, control);
  v.source = pathIn;
  return v;
}

// ---------------------------------------------------------------------------------------------
// DICOM (GDCM): a folder of slices sorted by position, or one (multi-frame) file
// ---------------------------------------------------------------------------------------------
namespace {

struct DicomSlice {
  std::string path;
  std::array<unsigned int, 3> dims{};
  double spacing[3] = {1, 1, 1};
  double origin[3] = {0, 0, 0};
  double normal[3] = {0, 0, 1};
  double slope = 1.0;
  double intercept = 0.0;
  gdcm::PixelFormat format;
  std::vector<char> pixels;  ///< decoded pixel data
};

DicomSlice readDicomHeader(const std::string& path, gdcm::ImageReader& reader) {
  reader.SetFileName(path.c_str());
  if (!reader.Read()) {
    throw InputError(path + ": not a readable DICOM image");
  }
  const gdcm::Image& img = reader.GetImage();
  DicomSlice s;
  s.path = path;
  const unsigned int* d = img.GetDimensions();
  s.dims = {d[0], d[1], img.GetNumberOfDimensions() > 2 ? d[2] : 1u};
  const double* sp = img.GetSpacing();
  const double* o = img.GetOrigin();
  const double* dc = img.GetDirectionCosines();
  for (int a = 0; a < 3; ++a) {
    s.spacing[a] = sp[a] > 0 ? sp[a] : 1.0;
    s.origin[a] = o[a];
  }
  s.normal[0] = dc[1] * dc[5] - dc[2] * dc[4];
  s.normal[1] = dc[2] * dc[3] - dc[0] * dc[5];
  s.normal[2] = dc[0] * dc[4] - dc[1] * dc[3];
  s.slope = img.GetSlope();
  s.intercept = img.GetIntercept();
  s.format = img.GetPixelFormat();
  if (s.format.GetSamplesPerPixel() != 1) {
    throw InputError(path + ": colour DICOM images are not supported (samples per pixel " +
                     std::to_string(s.format.GetSamplesPerPixel()) + ")");
  }
  s.pixels.resize(img.GetBufferLength());
  if (!img.GetBuffer(s.pixels.data())) {
    throw InputError(path + ": cannot decode the pixel data (unsupported transfer syntax?)");
  }
  return s;
}

VoxelType dicomType(const gdcm::PixelFormat& f, const std::string& path) {
  switch (f.GetScalarType()) {
    case gdcm::PixelFormat::UINT8:
      return VoxelType::UInt8;
    case gdcm::PixelFormat::INT16:
      return VoxelType::Int16;
    case gdcm::PixelFormat::UINT16:
      return VoxelType::UInt16;
    case gdcm::PixelFormat::FLOAT32:
      return VoxelType::Float32;
    default:
      throw InputError(path + ": pixel format " + std::string(f.GetScalarTypeAsString()) +
                       " is not supported");
  }
}

}  // namespace

Volume loadDicom(const std::string& path, LoadControl* control) {
  // GDCM reports every oddity of a file it can still read on stderr; errors come back to us anyway.
  gdcm::Trace::WarningOff();
  gdcm::Trace::DebugOff();
  std::vector<std::string> files;
  if (fs::is_directory(path)) {
    for (const auto& e : fs::directory_iterator(path)) {
      if (e.is_regular_file()) {
        files.push_back(e.path().string());
      }
    }
    if (files.empty()) {
      throw InputError(path + ": the folder holds no files");
    }
  } else {
    files.push_back(path);
  }
  std::vector<DicomSlice> slices;
  std::vector<std::string> skipped;
  for (std::size_t i = 0; i < files.size(); ++i) {
    gdcm::ImageReader reader;
    try {
      slices.push_back(readDicomHeader(files[i], reader));
    } catch (const InputError& e) {
      if (!fs::is_directory(path)) {
        throw;
      }
      skipped.emplace_back(e.what());
    }
    progress(control, 0.95 * static_cast<double>(i + 1) / static_cast<double>(files.size()));
  }
  if (slices.empty()) {
    throw InputError(path + ": no DICOM image in the folder (" + skipped.front() + ")");
  }
  Volume v;
  v.source = path;
  const DicomSlice& first = slices.front();
  v.type = dicomType(first.format, first.path);
  v.slope = first.slope;
  v.intercept = first.intercept;
  if (slices.size() == 1) {
    // One file: a single slice or a multi-frame image.
    const DicomSlice& s = first;
    const std::size_t bytes =
        checkedVolumeBytes({s.dims[0], s.dims[1], s.dims[2]}, voxelSize(v.type), s.path);
    if (s.pixels.size() < bytes) {
      throw InputError(s.path + ": truncated pixel data");
    }
    v.data.assign(s.pixels.begin(), s.pixels.begin() + static_cast<std::ptrdiff_t>(bytes));
    v.dims = {static_cast<int>(s.dims[0]), static_cast<int>(s.dims[1]),
              static_cast<int>(s.dims[2])};
    v.spacing = {s.spacing[0], s.spacing[1], s.spacing[2]};
  } else {
    for (const auto& s : slices) {
      if (s.dims[0] != first.dims[0] || s.dims[1] != first.dims[1] || s.dims[2] != 1) {
        throw InputError(s.path + ": slice size " + std::to_string(s.dims[0]) + "x" +
                         std::to_string(s.dims[1]) + " differs from " +
                         std::to_string(first.dims[0]) + "x" + std::to_string(first.dims[1]) +
                         " of " + first.path + " (mixed series?)");
      }
      if (s.format != first.format) {
        throw InputError(s.path + ": pixel format differs from " + first.path);
      }
    }
    // Sort by position along the slice normal, not by file name.
    auto along = [&](const DicomSlice& s) {
      return s.origin[0] * first.normal[0] + s.origin[1] * first.normal[1] +
             s.origin[2] * first.normal[2];
    };
    std::stable_sort(slices.begin(), slices.end(),
                     [&](const DicomSlice& a, const DicomSlice& b) { return along(a) < along(b); });
    double dz = 0.0;
    if (slices.size() > 1) {
      dz = (along(slices.back()) - along(slices.front())) / static_cast<double>(slices.size() - 1);
    }
    if (!(std::abs(dz) > 1e-6)) {
      dz = first.spacing[2];  // positions missing: fall back to the slice spacing
    }
    const std::size_t sliceBytes =
        static_cast<std::size_t>(first.dims[0]) * first.dims[1] * voxelSize(v.type);
    const std::size_t bytes =
        checkedVolumeBytes({first.dims[0], first.dims[1], static_cast<long long>(slices.size())},
                           voxelSize(v.type), path);
    v.data.resize(bytes);
    for (std::size_t i = 0; i < slices.size(); ++i) {
      if (slices[i].pixels.size() < sliceBytes) {
        throw InputError(slices[i].path + ": truncated pixel data");
      }
      std::memcpy(v.data.data() + i * sliceBytes, slices[i].pixels.data(), sliceBytes);
      if (slices[i].slope != v.slope || slices[i].intercept != v.intercept) {
        throw InputError(slices[i].path +
                         ": rescale slope/intercept differ between slices; not supported");
      }
    }
    v.dims = {static_cast<int>(first.dims[0]), static_cast<int>(first.dims[1]),
              static_cast<int>(slices.size())};
    v.spacing = {first.spacing[0], first.spacing[1], std::abs(dz)};
  }
  v.updateRange();
  return v;
}

}  // namespace tfs
