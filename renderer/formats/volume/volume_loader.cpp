// loadVolume: picks the reader for a volume spec (synthetic, raw, folder, glob, or a file by its
// magic bytes, then its extension), and the table of formats that help texts and dialogs read.
#include "renderer/formats/volume/volume_loader.h"

#include <fnmatch.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <limits>
#include <string>
#include <string_view>

#include "renderer/core/error.h"
#include "renderer/core/files.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/volume/io_util.h"
#include "renderer/formats/volume/readers.h"
#include "renderer/formats/volume/zarr.h"
#include "renderer/volume/synthetic.h"

namespace tfs {
namespace fs = std::filesystem;
using detail::lower;
using detail::lowerExtension;

namespace {

using namespace std::string_view_literals;

Volume readVolume(const std::string& spec, const std::optional<RawSpec>& raw, LoadControl* control);

const std::array<VolumeFormat, 12> kFormats{{
    {"NRRD",
     {".nrrd", ".nhdr"},
     {{0, "NRRD000"sv}},
     false,
     loadNrrd,
     "attached or detached header; raw or gzip",
     nullptr},
    {"NIfTI-1/2",
     {".nii", ".nii.gz", ".hdr"},
     {{344, "n+1\0"sv}, {344, "ni1\0"sv}, {4, "n+2\0"sv}},
     false,
     loadNifti,
     ".hdr with its .img",
     nullptr},
    {"MetaImage",
     {".mha", ".mhd"},
     {{0, "ObjectType"sv}},
     false,
     loadMetaImage,
     "raw or compressed",
     nullptr},
    {"DICOM",
     {".dcm"},
     {{128, "DICM"sv}},
     false,
     loadDicom,
     "a file, or a folder of slices",
     nullptr},
    {"image stack",
     {".tif", ".tiff"},
     {},
     false,
     loadImageStack,
     "a folder of PNG/TIFF/... slices, a glob, or a multi-page TIFF",
     nullptr},
    {"OpenVDB", {".vdb"}, {}, false, loadOpenVdb, "the first grid", nullptr},
    {"OME-Zarr",
     {".zarr"},
     {},
     false,
     loadOmeZarr,
     "NGFF 0.4 folder, or a bare zarr array; blosc, zlib, gzip or zstd",
     nullptr},
    {"NumPy",
     {".npy"},
     {{0, "\x93NUMPY"sv}},
     false,
     loadNpy,
     "a 3D array, C or Fortran order",
     nullptr},
    {"NumPy archive", {".npz"}, {{0, "PK\x03\x04"sv}}, true, loadNpz, "its first array", nullptr},
    {"InVesalius",
     {".plist"},
     {},
     false,
     loadInVesalius,
     "main.plist or its folder (an extracted .inv3)",
     nullptr},
    {"InVesalius archive",
     {".inv3"},
     {},
     false,
     nullptr,
     "extract it first",
     "an InVesalius .inv3 is a tar.gz archive; extract it and open the folder (or its "
     "main.plist)"},
    {"raw",
     {".raw"},
     {},
     false,
     nullptr,
     "with --raw-dims X,Y,Z and --raw-type",
     "a raw file needs --raw-dims X,Y,Z and --raw-type"},
}};

/// Extensions of 2D images that make a folder an image stack.
bool isSliceImage(const std::string& ext) {
  return ext == ".png" || ext == ".tif" || ext == ".tiff" || ext == ".jpg" || ext == ".jpeg" ||
         ext == ".exr" || ext == ".bmp" || ext == ".pgm";
}

/// Files that hold a whole 3D volume each (not slices, not a header's data file).
bool isVolumeFile(const std::string& path) {
  static const char* const kExtensions[] = {".nrrd", ".nhdr", ".nii", ".hdr", ".mha",
                                            ".mhd",  ".npy",  ".npz", ".vdb"};
  const std::string name = lower(fs::path(path).filename().string());
  if (name.empty() || name[0] == '.') {
    return false;
  }
  if (name.ends_with(".nii.gz")) {
    return true;
  }
  const std::string ext = lowerExtension(path);
  return std::any_of(std::begin(kExtensions), std::end(kExtensions),
                     [&](const char* e) { return ext == e; });
}

/// The first step of a folder or glob of volumes, saying that it is one of a series.
Volume loadFirstStep(const std::string& spec, const std::vector<std::string>& files,
                     LoadControl* control) {
  Volume v = readVolume(files.front(), std::nullopt, control);
  detail::noteFirstStep(v, spec, files.size(), "volumes",
                        fs::path(files.front()).filename().string());
  return v;
}

Volume loadFolder(const std::string& spec, LoadControl* control) {
  std::error_code ec;
  if (zarr::isZarr(spec)) {
    return loadOmeZarr(spec, control);
  }
  if (const auto files = volumeSeriesFiles(spec); !files.empty()) {
    return loadFirstStep(spec, files, control);
  }
  if (fs::exists(fs::path(spec) / "main.plist", ec)) {
    return loadInVesalius(spec, control);
  }
  // A folder of slices: DICOM when its files say so, else 2D images (PNG, TIFF, ...).
  for (const auto& e : fs::directory_iterator(spec, ec)) {
    if (e.is_regular_file(ec) && isSliceImage(lower(e.path().extension().string()))) {
      return loadImageStack(spec, control);
    }
  }
  return loadDicom(spec, control);
}

/// The first bytes of the file, for magic numbers.
std::string fileHead(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(352, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

/// The format of a file: by its magic bytes first, then by its extension; null when unknown.
const VolumeFormat* formatOf(const std::string& head, const std::string& ext) {
  for (const auto& f : kFormats) {
    const bool extMatches =
        std::find(f.extensions.begin(), f.extensions.end(), ext) != f.extensions.end();
    for (const auto& m : f.magic) {
      const bool at = head.size() >= m.offset + m.bytes.size() &&
                      std::string_view(head).substr(m.offset, m.bytes.size()) == m.bytes;
      if (at && (!f.magicNeedsExtension || extMatches)) {
        return &f;
      }
    }
  }
  for (const auto& f : kFormats) {
    if (std::find(f.extensions.begin(), f.extensions.end(), ext) != f.extensions.end()) {
      return &f;
    }
  }
  return nullptr;
}

}  // namespace

std::span<const VolumeFormat> volumeFormats() { return kFormats; }

std::vector<std::string> volumeFileExtensions() {
  std::vector<std::string> out;
  for (const auto& f : kFormats) {
    out.insert(out.end(), f.extensions.begin(), f.extensions.end());
  }
  return out;
}

std::string volumeFormatSummary() {
  std::string out;
  for (const auto& f : kFormats) {
    if (!out.empty()) {
      out += "; ";
    }
    out += f.label;
    for (std::size_t i = 0; i < f.extensions.size(); ++i) {
      out += (i == 0 ? " " : ", ") + f.extensions[i];
    }
    out += std::string(" (") + f.note + ")";
  }
  return out +
         "; synthetic:marschner-lobb[:N], synthetic:sphere[:N], synthetic:constant:NX,NY,NZ:V";
}

std::string volumeFormatNames() {
  std::string out;
  for (const auto& f : kFormats) {
    out += (out.empty() ? "" : ", ") + std::string(f.label);
  }
  return out + ", or a synthetic: spec";
}

namespace {

/// Spacings the renderer can march: each in [1e-9, 1e9] and the largest at most 1e5 times the
/// smallest (a step is in units of the smallest, so 1e-40 next to 1 would mean 1e40 samples).
Volume checkedSpacing(Volume v) {
  const double lo = std::min({v.spacing.x, v.spacing.y, v.spacing.z});
  const double hi = std::max({v.spacing.x, v.spacing.y, v.spacing.z});
  if (!(lo >= 1e-9) || !(hi <= 1e9) || !(hi <= 1e5 * lo)) {
    throw InputError(v.source + ": spacing " + detail::numberText(v.spacing.x) + " x " +
                     detail::numberText(v.spacing.y) + " x " + detail::numberText(v.spacing.z) +
                     ": each must lie in [1e-9, 1e9] and the largest be at most 1e5 times the "
                     "smallest");
  }
  return v;
}

/// The file's field that gave the orientation, for messages ("NIfTI sform", "NRRD space
/// directions", ...), read from the loader's own description of where it came from.
std::string orientationField(const Volume& v) {
  const std::string& o = v.orientation;
  const auto from = o.find("from ");
  return from == std::string::npos ? o : o.substr(from + 5);
}

/// An orientation the display frame can be built from: finite directions whose three axes are
/// far from parallel (|det| of the unit columns >= 1e-6). A singular or non-finite matrix (two
/// parallel axes, a 1e308 entry) would give a NaN camera (a blank image, a crashing probe): the
/// voxel frame is used instead, with a warning that names the file and the field.
Volume checkedOrientation(Volume v) {
  if (!v.oriented) {
    return v;
  }
  bool finite = true;
  glm::dmat3 unit(1.0);
  for (int c = 0; c < 3; ++c) {
    const double len = glm::length(v.directions[c]);
    finite = finite && std::isfinite(len) && len > 0.0 && std::isfinite(v.origin[c]);
    if (finite) {
      unit[c] = v.directions[c] / len;
    }
  }
  const double det = finite ? glm::determinant(unit) : 0.0;
  if (finite && std::abs(det) >= 1e-6) {
    return v;
  }
  v.warnings.push_back(v.source + ": " + orientationField(v) + ": the orientation matrix is " +
                       (finite ? "singular (two axes are parallel)" : "not finite") +
                       "; the volume is shown in its voxel frame");
  v.oriented = false;
  v.directions = glm::dmat3(1.0);
  v.origin = glm::dvec3(0.0);
  v.orientation = "none: voxel axes (the file's orientation is unusable)";
  return v;
}

/// Float data whose span (max - min) a 32-bit float cannot hold would overflow on the GPU while
/// the CPU model, in double, shows it: refused with the numbers.
Volume checkedValueSpan(Volume v) {
  if (v.type == VoxelType::Float32 &&
      !(v.range[1] - v.range[0] <= static_cast<double>(std::numeric_limits<float>::max()))) {
    throw InputError(v.source + ": values " + detail::numberText(v.range[0]) + " .. " +
                     detail::numberText(v.range[1]) + " span " +
                     detail::numberText(v.range[1] - v.range[0]) +
                     ", more than a 32-bit float holds (3.40282e+38); rescale the data");
  }
  return v;
}

Volume readVolume(const std::string& spec, const std::optional<RawSpec>& raw,
                  LoadControl* control) {
  if (spec.rfind("synthetic:", 0) == 0) {
    return makeSynthetic(spec);
  }
  if (raw) {
    requireRegularFile(spec, "volume");
    return loadRaw(spec, *raw, control);
  }
  const bool glob = spec.find_first_of("*?[") != std::string::npos;
  std::error_code ec;
  if (!fs::exists(spec, ec)) {
    if (glob) {
      const auto files = volumeSeriesFiles(spec);
      return files.empty() ? loadImageStack(spec, control) : loadFirstStep(spec, files, control);
    }
    throw InputError(spec + ": no such file");
  }
  if (fs::is_directory(spec, ec)) {
    return loadFolder(spec, control);
  }
  const std::string name = fs::path(spec).filename().string();
  if (name == ".zattrs" || name == ".zarray" || name == ".zgroup") {
    return loadFolder(fs::path(spec).parent_path().string(), control);  // a store's own metadata
  }
  requireRegularFile(spec, "volume");  // a FIFO or /dev/zero would block or never end
  const VolumeFormat* format = formatOf(fileHead(spec), lowerExtension(spec));
  if (format == nullptr) {
    throw InputError(spec + ": not a volume format TF Studio reads (" + volumeFormatNames() +
                     "; tfstudio render --help has the details)");
  }
  if (format->reader == nullptr) {
    throw InputError(spec + ": " + format->refusal);
  }
  return format->reader(spec, control);
}

}  // namespace

bool isDicomFolder(const std::string& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec) || zarr::isZarr(path) ||
      fs::exists(fs::path(path) / "main.plist", ec) || !volumeSeriesFiles(path).empty()) {
    return false;
  }
  for (const auto& e : fs::directory_iterator(path, ec)) {
    if (e.is_regular_file(ec) && isSliceImage(lower(e.path().extension().string()))) {
      return false;
    }
  }
  return true;
}

std::vector<std::string> volumeSeriesFiles(const std::string& folderOrGlob) {
  std::vector<std::string> files;
  std::error_code ec;
  const bool folder = fs::is_directory(folderOrGlob, ec);
  const fs::path pattern(folderOrGlob);
  const fs::path dir =
      folder ? pattern : (pattern.has_parent_path() ? pattern.parent_path() : fs::path("."));
  bool other = false;  // a file that is not a volume: slices or DICOM, not a series
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file(ec) || name.empty() || name[0] == '.' ||
        (!folder && fnmatch(pattern.filename().c_str(), name.c_str(), 0) != 0)) {
      continue;
    }
    if (isVolumeFile(e.path().string())) {
      files.push_back(e.path().string());
    } else if (!folder || isSliceImage(lowerExtension(name)) || lowerExtension(name) == ".dcm") {
      other = true;
    }
  }
  if (other) {
    return {};
  }
  std::sort(files.begin(), files.end(), detail::naturalLess);
  return files;
}

Volume loadVolume(const std::string& spec, const std::optional<RawSpec>& raw, LoadControl* control,
                  const LoadOptions& options) {
  const detail::ScopedLoadOptions scoped(options);
  return checkedVolume(readVolume(spec, raw, control), options);
}

Volume checkedVolume(Volume v, const LoadOptions& options) {
  if (options.spacing) {
    const glm::dvec3& s = *options.spacing;
    if (s != v.spacing) {
      v.warnings.push_back(
          v.source + ": spacing " + detail::numberText(s.x) + " x " + detail::numberText(s.y) +
          " x " + detail::numberText(s.z) + " mm as given (--spacing), over the file's " +
          detail::numberText(v.spacing.x) + " x " + detail::numberText(v.spacing.y) + " x " +
          detail::numberText(v.spacing.z));
    }
    v.spacing = s;
  }
  return checkedValueSpan(checkedOrientation(checkedSpacing(std::move(v))));
}

}  // namespace tfs
