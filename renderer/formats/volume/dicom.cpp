// DICOM through GDCM: a folder of slices sorted by position, or one (multi-frame) file.
#include "renderer/formats/volume/readers.h"

#include <gdcmImageReader.h>
#include <gdcmTrace.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "renderer/core/error.h"
#include "renderer/core/files.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/volume/io_util.h"
#include "renderer/formats/volume/isolated.h"

namespace tfs {
namespace fs = std::filesystem;
using namespace detail;  // NOLINT(google-build-using-namespace): the loaders' own helpers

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
  double cosines[6] = {1, 0, 0, 0, 1, 0};  ///< Image Orientation (Patient): row, then column
  std::string modality;                    ///< (0008,0060)
  std::string series;                      ///< Series Instance UID (0020,000E)
  /// Its time point in a series over time: Temporal Position Identifier (0020,0100), else
  /// "t" and the Trigger Time (0018,1060); empty when it has neither.
  std::string temporal;
  double slope = 1.0;
  double intercept = 0.0;
  VoxelType type = VoxelType::UInt8;
  std::vector<char> pixels;  ///< decoded pixel data
};

std::string elementText(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
  if (!ds.FindDataElement(tag)) {
    return {};
  }
  const gdcm::ByteValue* bv = ds.GetDataElement(tag).GetByteValue();
  return bv == nullptr ? std::string() : trim(std::string(bv->GetPointer(), bv->GetLength()));
}

VoxelType dicomType(const gdcm::PixelFormat& f, const std::string& path) {
  // GDCM asserts (aborts) on bit depths it cannot represent; refuse them before asking it.
  const unsigned short bits = f.GetBitsAllocated();
  if (bits != 8 && bits != 16 && bits != 32) {
    throw InputError(path + ": BitsAllocated " + std::to_string(bits) +
                     " is not supported (expected 8, 16 or 32)");
  }
  if (f.GetBitsStored() > bits || f.GetBitsStored() == 0 || f.GetHighBit() >= bits) {
    throw InputError(path + ": BitsStored " + std::to_string(f.GetBitsStored()) + " / HighBit " +
                     std::to_string(f.GetHighBit()) + " do not fit BitsAllocated " +
                     std::to_string(bits));
  }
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

/// Whether the file holds all `length` bytes of its (uncompressed) Pixel Data element. GDCM reads
/// a file cut short in its pixel data without a word, the missing bytes left zero; so the element's
/// header (tag, then the length as four bytes) is looked for where it must be when the value ends
/// the file, and anywhere else (a trailing element) when it is not there.
bool pixelDataFits(const std::string& path, std::uint32_t length) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  const std::uint32_t swapped = ((length & 0xffu) << 24) | ((length & 0xff00u) << 8) |
                                ((length >> 8) & 0xff00u) | (length >> 24);
  auto lengthAt = [&](const std::string& bytes, std::size_t at) {
    std::uint32_t l = 0;
    std::memcpy(&l, bytes.data() + at, 4);
    return l == length || l == swapped;
  };
  auto tagAt = [&](const std::string& bytes, std::size_t at) {
    return bytes.compare(at, 4, std::string("\xe0\x7f\x10\x00", 4)) == 0 ||
           bytes.compare(at, 4, std::string("\x7f\xe0\x00\x10", 4)) == 0;
  };
  // The element ends the file: implicit VR (tag, length) or explicit (tag, VR, 0, length).
  if (size >= std::uint64_t{length} + 12) {
    std::string tail(12, '\0');
    in.seekg(static_cast<std::streamoff>(size - length - 12));
    in.read(tail.data(), 12);
    if (in && lengthAt(tail, 8) && (tagAt(tail, 4) || tagAt(tail, 0))) {
      return true;
    }
  }
  // Elsewhere: the last complete header whose value fits.
  in.clear();
  in.seekg(0);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t at = bytes.find(std::string("\xe0\x7f\x10\x00", 4)); at != std::string::npos;
       at = bytes.find(std::string("\xe0\x7f\x10\x00", 4), at + 1)) {
    for (const std::size_t header : {std::size_t{8}, std::size_t{12}}) {
      if (at + header <= bytes.size() && lengthAt(bytes, at + header - 4) &&
          at + header + length <= bytes.size()) {
        return true;
      }
    }
  }
  return false;
}

/// Reads one file with GDCM, in this process. Only the reader process calls it (GDCM aborts on
/// some corrupt files; see DicomReaderProcess).
DicomSlice readDicomSlice(const std::string& path) {
  requireRegularFile(path, "DICOM");
  gdcm::ImageReader reader;
  reader.SetFileName(path.c_str());
  if (!reader.Read()) {
    throw InputError(path + ": not a readable DICOM image");
  }
  const gdcm::Image& img = reader.GetImage();
  DicomSlice s;
  s.path = path;
  const unsigned int* d = img.GetDimensions();
  s.dims = {d[0], d[1], img.GetNumberOfDimensions() > 2 ? d[2] : 1u};
  if (s.dims[0] == 0 || s.dims[1] == 0 || s.dims[2] == 0) {
    throw InputError(path + ": Rows, Columns or NumberOfFrames is 0");
  }
  const double* sp = img.GetSpacing();
  const double* o = img.GetOrigin();
  const double* dc = img.GetDirectionCosines();
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(sp[a]) || sp[a] < 0 || sp[a] > 1e12) {
      throw InputError(path + ": pixel spacing " + numberText(sp[a]) +
                       " is not a positive finite number");
    }
    s.spacing[a] = sp[a] > 1e-12 ? sp[a] : 1.0;
    s.origin[a] = std::isfinite(o[a]) ? o[a] : 0.0;
  }
  std::copy(dc, dc + 6, s.cosines);
  const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  s.modality = elementText(ds, gdcm::Tag(0x0008, 0x0060));
  s.series = elementText(ds, gdcm::Tag(0x0020, 0x000e));
  s.temporal = elementText(ds, gdcm::Tag(0x0020, 0x0100));
  if (s.temporal.empty()) {
    const std::string trigger = elementText(ds, gdcm::Tag(0x0018, 0x1060));
    s.temporal = trigger.empty() ? "" : "t" + trigger;
  }
  s.normal[0] = dc[1] * dc[5] - dc[2] * dc[4];
  s.normal[1] = dc[2] * dc[3] - dc[0] * dc[5];
  s.normal[2] = dc[0] * dc[4] - dc[1] * dc[3];
  s.slope = img.GetSlope();
  s.intercept = img.GetIntercept();
  if (!std::isfinite(s.slope) || !std::isfinite(s.intercept) || s.slope == 0.0 ||
      std::abs(s.slope) > 1e30 || std::abs(s.intercept) > 1e30) {
    throw InputError(path + ": RescaleSlope " + numberText(s.slope) + " / RescaleIntercept " +
                     numberText(s.intercept) + " are out of range (|value| <= 1e30, slope != 0)");
  }
  const gdcm::PixelFormat& format = img.GetPixelFormat();
  if (format.GetSamplesPerPixel() != 1) {
    throw InputError(path + ": colour DICOM images are not supported (samples per pixel " +
                     std::to_string(format.GetSamplesPerPixel()) + ")");
  }
  s.type = dicomType(format, path);
  const std::size_t bytes =
      checkedVolumeBytes({s.dims[0], s.dims[1], s.dims[2]}, voxelSize(s.type), path);
  // Uncompressed pixel data must be in the file: a claim of more (65535 x 65535) or data cut
  // short is refused here, not zero-filled or allocated.
  if (!img.GetTransferSyntax().IsEncapsulated()) {
    const gdcm::Tag pixelData(0x7fe0, 0x0010);
    const gdcm::ByteValue* bv =
        ds.FindDataElement(pixelData) ? ds.GetDataElement(pixelData).GetByteValue() : nullptr;
    if (bv == nullptr) {
      throw InputError(path + ": no pixel data (7FE0,0010)");
    }
    if (bv->GetLength() < bytes || fileSizeOrThrow(path) < bytes ||
        !pixelDataFits(path, bv->GetLength())) {
      throw InputError(path + ": truncated pixel data: the file ends before the " +
                       std::to_string(bytes) + " bytes that " + std::to_string(s.dims[0]) + "x" +
                       std::to_string(s.dims[1]) + "x" + std::to_string(s.dims[2]) +
                       " voxels need");
    }
  }
  if (img.GetBufferLength() < bytes) {
    throw InputError(path + ": truncated pixel data");
  }
  checkPlausibleSize(path, img.GetBufferLength(),
                     std::to_string(s.dims[0]) + "x" + std::to_string(s.dims[1]) + "x" +
                         std::to_string(s.dims[2]) + " voxels");
  s.pixels.resize(img.GetBufferLength());
  if (!img.GetBuffer(s.pixels.data())) {
    throw InputError(path + ": cannot decode the pixel data (unsupported transfer syntax?)");
  }
  s.pixels.resize(bytes);
  return s;
}

// --- The reader process (isolated.h): GDCM's assertions end the child, not the app -----------
// It reads the files in order and sends each slice (or the error); when it dies, the file it was
// reading is reported as one GDCM could not read, and a new child goes on with the next file.

/// The fixed-size part of a slice on the wire (both ends are this same binary).
struct WireSlice {
  std::array<unsigned int, 3> dims;
  double spacing[3];
  double origin[3];
  double normal[3];
  double cosines[6];
  double slope;
  double intercept;
  int type;
};

}  // namespace

void detail::sendDicomSlices(int fd, const std::vector<std::string>& files, std::size_t from) {
  // GDCM reports every oddity of a file it can still read on stderr (a million lines for some);
  // errors come back to us anyway.
  gdcm::Trace::WarningOff();
  gdcm::Trace::DebugOff();
  for (std::size_t i = from; i < files.size(); ++i) {
    DicomSlice s;
    if (sendFailure(
            fd, [&] { s = readDicomSlice(files[i]); },
            files[i] + ": out of memory decoding the pixel data")) {
      continue;
    }
    WireSlice w{};
    w.dims = s.dims;
    std::copy(std::begin(s.spacing), std::end(s.spacing), w.spacing);
    std::copy(std::begin(s.origin), std::end(s.origin), w.origin);
    std::copy(std::begin(s.normal), std::end(s.normal), w.normal);
    std::copy(std::begin(s.cosines), std::end(s.cosines), w.cosines);
    w.slope = s.slope;
    w.intercept = s.intercept;
    w.type = static_cast<int>(s.type);
    writeAll(fd, &w, sizeof w);
    writeString(fd, s.modality);
    writeString(fd, s.series);
    writeString(fd, s.temporal);
    const std::uint64_t n = s.pixels.size();
    writeAll(fd, &n, sizeof n);
    writeAll(fd, s.pixels.data(), s.pixels.size());
  }
}

namespace {

/// The next file's result from the child: true with `slice` or `error` set; false when it died.
bool receiveSlice(int fd, const std::string& path, DicomSlice& slice, std::string& error) {
  char status = 0;
  if (!readAll(fd, &status, 1)) {
    return false;
  }
  if (status != 0) {
    return readString(fd, error, 1u << 20);
  }
  WireSlice w{};
  std::uint64_t n = 0;
  if (!readAll(fd, &w, sizeof w) || !readString(fd, slice.modality, 1u << 20) ||
      !readString(fd, slice.series, 1u << 20) || !readString(fd, slice.temporal, 1u << 20) ||
      !readAll(fd, &n, sizeof n) || n > kMaxVolumeBytes) {
    return false;
  }
  slice.path = path;
  slice.dims = w.dims;
  std::copy(std::begin(w.spacing), std::end(w.spacing), slice.spacing);
  std::copy(std::begin(w.origin), std::end(w.origin), slice.origin);
  std::copy(std::begin(w.normal), std::end(w.normal), slice.normal);
  std::copy(std::begin(w.cosines), std::end(w.cosines), slice.cosines);
  slice.slope = w.slope;
  slice.intercept = w.intercept;
  slice.type = static_cast<VoxelType>(w.type);
  slice.pixels.resize(n);
  return readAll(fd, slice.pixels.data(), n);
}

/// Reads every file through reader processes. Each result goes to `onSlice` or `onError` (with
/// the message); a file the library died on is an error that says so.
template <typename OnSlice, typename OnError>
void readDicomFiles(const std::vector<std::string>& files, LoadControl* control, OnSlice&& onSlice,
                    OnError&& onError) {
  std::size_t i = 0;
  while (i < files.size()) {
    std::vector<std::string> args = {"dicom", std::to_string(i)};
    args.insert(args.end(), files.begin(), files.end());
    ChildProcess reader(args, [&files, i](int fd) { sendDicomSlices(fd, files, i); });
    for (; i < files.size(); ++i) {
      DicomSlice s;
      std::string error;
      if (!receiveSlice(reader.fd(), files[i], s, error)) {
        const std::string fate = reader.finish();
        onError(files[i] + ": the DICOM library (GDCM) failed reading it (" +
                (fate.empty() ? std::string("no result") : fate) +
                "); the file is corrupt or uses an encoding it cannot decode");
        ++i;
        break;
      }
      if (error.empty()) {
        onSlice(std::move(s));
      } else {
        onError(error);
      }
      reportProgress(control,
                     0.95 * static_cast<double>(i + 1) / static_cast<double>(files.size()));
    }
  }
}

/// Patient orientation from the first slice's Image Orientation and Position (Patient), both in
/// LPS: i along the row direction, j along the column direction, k along their cross product
/// (the slices are sorted along it). Degenerate cosines leave the volume unoriented.
void setDicomOrientation(const DicomSlice& first, Volume& v) {
  const glm::dvec3 row(first.cosines[0], first.cosines[1], first.cosines[2]);
  const glm::dvec3 col(first.cosines[3], first.cosines[4], first.cosines[5]);
  const glm::dvec3 normal = glm::cross(row, col);
  if (!(std::abs(glm::length(row) - 1.0) < 1e-3) || !(std::abs(glm::length(col) - 1.0) < 1e-3) ||
      !(glm::length(normal) > 0.5)) {
    v.orientation = "none: DICOM Image Orientation (Patient) is missing or degenerate";
    return;
  }
  v.directions = glm::dmat3(row, col, glm::normalize(normal));
  v.origin = glm::dvec3(first.origin[0], first.origin[1], first.origin[2]);
  v.oriented = true;
  v.orientation = "LPS from DICOM";
}

/// The files to read: those of a folder (regular files, after symlinks; a link that loops or
/// dangles is skipped with a warning), or the one file.
std::vector<std::string> dicomFiles(const std::string& path, std::vector<std::string>& warnings) {
  std::vector<std::string> files;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec)) {
      std::error_code fileEc;
      const bool regular = it->is_regular_file(fileEc);
      if (fileEc) {
        warnings.push_back(it->path().string() + ": skipped (" + fileEc.message() + ")");
      } else if (regular) {
        files.push_back(it->path().string());
      }
    }
    if (ec) {
      throw InputError(path + ": cannot list the folder (" + ec.message() + ")");
    }
    if (files.empty()) {
      throw InputError(path + ": the folder holds no files");
    }
    std::sort(files.begin(), files.end());
  } else {
    files.push_back(path);
  }
  return files;
}

/// The slices of the folder's largest series (by Series Instance UID); the others are named in
/// a warning.
void keepLargestSeries(std::vector<DicomSlice>& slices, const std::string& path,
                       std::vector<std::string>& warnings) {
  std::map<std::string, std::size_t> counts;
  for (const auto& s : slices) {
    ++counts[s.series];
  }
  if (counts.size() < 2) {
    return;
  }
  const auto largest =
      std::max_element(counts.begin(), counts.end(),
                       [](const auto& a, const auto& b) { return a.second < b.second; });
  const std::string keep = largest->first;
  warnings.push_back(path + ": holds " + std::to_string(counts.size()) +
                     " series; loaded the largest, " + (keep.empty() ? "(no UID)" : keep) + " (" +
                     std::to_string(largest->second) + " slices), skipped " +
                     std::to_string(slices.size() - largest->second) + " files of the others");
  slices.erase(std::remove_if(slices.begin(), slices.end(),
                              [&](const DicomSlice& s) { return s.series != keep; }),
               slices.end());
}

/// Refuses slices that do not belong to one regular grid: other size, type, orientation, pixel
/// spacing or rescale.
void checkSeriesConsistent(const std::vector<DicomSlice>& slices) {
  const DicomSlice& first = slices.front();
  for (const auto& s : slices) {
    if (s.dims[0] != first.dims[0] || s.dims[1] != first.dims[1] || s.dims[2] != 1) {
      throw InputError(s.path + ": slice size " + std::to_string(s.dims[0]) + "x" +
                       std::to_string(s.dims[1]) + " differs from " +
                       std::to_string(first.dims[0]) + "x" + std::to_string(first.dims[1]) +
                       " of " + first.path + " (mixed series?)");
    }
    if (s.type != first.type) {
      throw InputError(s.path + ": pixel format differs from " + first.path);
    }
    for (int c = 0; c < 6; ++c) {
      if (std::abs(s.cosines[c] - first.cosines[c]) > 1e-3) {
        throw InputError(s.path + ": Image Orientation (Patient) differs from " + first.path +
                         " (a tilted or mixed series is not supported)");
      }
    }
    for (int a = 0; a < 2; ++a) {
      if (std::abs(s.spacing[a] - first.spacing[a]) > 1e-4 * first.spacing[a]) {
        throw InputError(s.path + ": pixel spacing " + numberText(s.spacing[a]) + " differs from " +
                         numberText(first.spacing[a]) + " of " + first.path);
      }
    }
    if (s.slope != first.slope || s.intercept != first.intercept) {
      throw InputError(s.path + ": rescale slope/intercept differ from " + first.path +
                       "; not supported");
    }
  }
}

/// Stacks single-slice files into v, sorted by position along the first slice's normal. Slices
/// at the same position are kept once (warning); a gap (a missing slice) is refused.
void assembleDicomSeries(std::vector<DicomSlice>& slices, const std::string& path, Volume& v) {
  checkSeriesConsistent(slices);
  DicomSlice first = slices.front();
  first.pixels = {};  // only its header fields are used below
  // Sort by position along the slice normal, not by file name.
  auto along = [&](const DicomSlice& s) {
    return s.origin[0] * first.normal[0] + s.origin[1] * first.normal[1] +
           s.origin[2] * first.normal[2];
  };
  std::stable_sort(slices.begin(), slices.end(),
                   [&](const DicomSlice& a, const DicomSlice& b) { return along(a) < along(b); });
  const double tolerance = 1e-3 * std::max(first.spacing[0], first.spacing[1]);
  std::vector<DicomSlice> unique;
  for (auto& s : slices) {
    if (!unique.empty() && std::abs(along(s) - along(unique.back())) <= tolerance) {
      v.warnings.push_back(s.path + ": skipped, same position as " + unique.back().path +
                           " (duplicate slice)");
      continue;
    }
    unique.push_back(std::move(s));
  }
  slices = std::move(unique);
  double dz = 0.0;
  if (slices.size() > 1) {
    dz = (along(slices.back()) - along(slices.front())) / static_cast<double>(slices.size() - 1);
    for (std::size_t i = 1; i < slices.size(); ++i) {
      const double step = along(slices[i]) - along(slices[i - 1]);
      if (std::abs(step - dz) > 0.1 * dz) {
        throw InputError(path + ": slice positions are not evenly spaced: " + numberText(step) +
                         " mm between " + slices[i - 1].path + " and " + slices[i].path +
                         " where the series averages " + numberText(dz) + " mm (missing slices?)");
      }
    }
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
  }
  v.dims = {static_cast<int>(first.dims[0]), static_cast<int>(first.dims[1]),
            static_cast<int>(slices.size())};
  v.spacing = {first.spacing[0], first.spacing[1], std::abs(dz)};
  // Sorted ascending along the normal: k runs along +normal.
  setDicomOrientation(slices.front(), v);
}

}  // namespace

namespace {

/// The slices by time point, in time order; one group unless every time point holds the same
/// number of slices, two or more (a trigger time on each slice alone makes one volume).
std::vector<std::vector<DicomSlice>> byTime(std::vector<DicomSlice> slices) {
  std::map<std::string, std::size_t> counts;
  for (const DicomSlice& s : slices) {
    ++counts[s.temporal];
  }
  const std::size_t each = counts.begin()->second;
  const bool series =
      counts.size() > 1 && each > 1 &&
      std::all_of(counts.begin(), counts.end(), [each](const auto& c) { return c.second == each; });
  if (!series) {
    return {std::move(slices)};
  }
  // Identifiers and trigger times compare as numbers where they are ("2" before "10").
  std::map<std::string, std::vector<DicomSlice>, decltype(&detail::naturalLess)> groups(
      &detail::naturalLess);
  for (DicomSlice& s : slices) {
    groups[s.temporal].push_back(std::move(s));
  }
  std::vector<std::vector<DicomSlice>> out;
  out.reserve(groups.size());
  for (auto& g : groups) {
    out.push_back(std::move(g.second));
  }
  return out;
}

/// One step (or the one volume) from its slices, with `header`'s warnings.
Volume assembleStep(std::vector<DicomSlice>& slices, const std::string& path,
                    const Volume& header) {
  Volume v = header;
  const DicomSlice& first = slices.front();
  v.type = first.type;
  v.slope = first.slope;
  v.modality = first.modality;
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
    setDicomOrientation(s, v);
  } else {
    assembleDicomSeries(slices, path, v);
  }
  v.updateRange();
  return v;
}

}  // namespace

std::vector<Volume> loadDicomSteps(const std::string& path, LoadControl* control) {
  // GDCM reports every oddity of a file it can still read on stderr; errors come back to us anyway.
  gdcm::Trace::WarningOff();
  gdcm::Trace::DebugOff();
  Volume v;
  v.source = path;
  const std::vector<std::string> files = dicomFiles(path, v.warnings);
  const bool folder = files.size() > 1 || files.front() != path;
  std::vector<DicomSlice> slices;
  std::vector<std::string> skipped;
  readDicomFiles(
      files, control, [&](DicomSlice&& s) { slices.push_back(std::move(s)); },
      [&](const std::string& error) {
        if (!folder) {
          throw InputError(error);
        }
        skipped.push_back(error);
      });
  if (slices.empty()) {
    throw InputError(path + ": no DICOM image in the folder (" + skipped.front() + ")");
  }
  for (const auto& s : skipped) {
    v.warnings.push_back("skipped " + s);
  }
  keepLargestSeries(slices, path, v.warnings);
  std::vector<std::vector<DicomSlice>> steps = byTime(std::move(slices));
  std::vector<Volume> out;
  out.reserve(steps.size());
  for (std::size_t t = 0; t < steps.size(); ++t) {
    out.push_back(assembleStep(steps[t], path, v));
    if (steps.size() > 1) {
      out.back().source = path + " step " + std::to_string(t);
    }
  }
  return out;
}

Volume loadDicom(const std::string& path, LoadControl* control) {
  std::vector<Volume> steps = loadDicomSteps(path, control);
  Volume v = std::move(steps.front());
  if (steps.size() > 1) {
    v.source = path;
  }
  detail::noteFirstStep(v, path, steps.size(), "temporal positions");
  return v;
}

}  // namespace tfs
