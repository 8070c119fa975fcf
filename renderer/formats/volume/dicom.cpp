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
#include "renderer/core/text_util.h"
#include "renderer/formats/volume/io_util.h"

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
  std::copy(dc, dc + 6, s.cosines);
  const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  const gdcm::Tag modality(0x0008, 0x0060);
  if (ds.FindDataElement(modality)) {
    if (const gdcm::ByteValue* bv = ds.GetDataElement(modality).GetByteValue(); bv != nullptr) {
      s.modality = trim(std::string(bv->GetPointer(), bv->GetLength()));
    }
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

/// The files to read: those of a folder (regular files), or the one file.
std::vector<std::string> dicomFiles(const std::string& path) {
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
  return files;
}

/// Stacks single-slice files into v, sorted by position along the first slice's normal.
void assembleDicomSeries(std::vector<DicomSlice>& slices, const std::string& path, Volume& v) {
  DicomSlice first = slices.front();
  first.pixels = {};  // only its header fields are used below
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
  // Sorted ascending along the normal: k runs along +normal (or against it when the positions
  // decrease, which a negative dz would say; the sort makes it ascending).
  setDicomOrientation(slices.front(), v);
}

}  // namespace

Volume loadDicom(const std::string& path, LoadControl* control) {
  // GDCM reports every oddity of a file it can still read on stderr; errors come back to us anyway.
  gdcm::Trace::WarningOff();
  gdcm::Trace::DebugOff();
  const std::vector<std::string> files = dicomFiles(path);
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
    reportProgress(control, 0.95 * static_cast<double>(i + 1) / static_cast<double>(files.size()));
  }
  if (slices.empty()) {
    throw InputError(path + ": no DICOM image in the folder (" + skipped.front() + ")");
  }
  Volume v;
  v.source = path;
  const DicomSlice& first = slices.front();
  v.type = dicomType(first.format, first.path);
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

}  // namespace tfs
