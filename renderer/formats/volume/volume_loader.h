// Loading a volume: the one entry point (loadVolume), the table of formats it knows, and the
// progress/cancel channel a background load reports through. The readers themselves are in
// readers.h, one source file per format beside this header.
#pragma once

#include <atomic>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/core/error.h"
#include "renderer/volume/volume.h"

namespace tfs {

/// How to read a headerless raw file.
struct RawSpec {
  std::array<int, 3> dims{0, 0, 0};
  VoxelType type = VoxelType::UInt8;
  glm::dvec3 spacing{1.0, 1.0, 1.0};
  bool bigEndian = false;
  std::size_t headerBytes = 0;
};

/// Progress and cancellation of a load running on another thread. The loader stores its progress
/// in [0, 1] and throws LoadCancelled soon after `cancel` becomes true.
struct LoadControl {
  std::atomic<float> progress{0.0f};
  std::atomic<bool> cancel{false};
};

/// Thrown by a loader whose LoadControl was cancelled.
class LoadCancelled : public std::exception {
 public:
  const char* what() const noexcept override { return "load cancelled"; }
};

/// A header (detached NRRD, MetaImage ElementDataFile, InVesalius matrix) names a data file
/// outside its own folder (`../../x`, an absolute path elsewhere, a symlink out): refused unless
/// allowed, since a file from elsewhere could make TF Studio read any file of the user's.
class DataOutsideFolder : public InputError {
 public:
  DataOutsideFolder(const std::string& message, std::string resolvedPath)
      : InputError(message), resolved(std::move(resolvedPath)) {}
  std::string resolved;  ///< the data file it would read
};
/// How a load may read: passed to loadVolume, never kept in the process.
struct LoadOptions {
  /// Headers may name data files outside their folder (the CLI's --allow-outside-data; the GUI
  /// after the user confirms).
  bool allowDataOutsideHeaderFolder = false;
  /// Voxel spacing in mm that replaces the file's own (--spacing; a stack of images, a NumPy
  /// array or a raw file says none, and opens as 1 x 1 x 1). The volume then says so in its
  /// warnings. The orientation's directions and origin stay the file's.
  std::optional<glm::dvec3> spacing;
};

/// Largest volume we agree to allocate (bytes); larger headers are refused before allocating.
inline constexpr std::size_t kMaxVolumeBytes = std::size_t{16} << 30;

/// Most time steps one series may hold (docs/contract.md §13).
inline constexpr int kMaxTimeSteps = 100000;

/// Reads a volume file (the readers of readers.h).
using VolumeReader = Volume (*)(const std::string& path, LoadControl* control);

/// Bytes at an offset that identify a format whatever the file is called.
struct VolumeMagic {
  std::size_t offset;
  std::string_view bytes;
};

/// One volume format: how it is recognised (magic bytes, then extensions), which reader reads it,
/// and what a user is told of it. This one table drives detection in loadVolume, the Open
/// dialog's filter, the unknown-format error and the CLI help: a new format is a row (and a
/// reader).
struct VolumeFormat {
  const char* label;                    ///< e.g. "NRRD"
  std::vector<std::string> extensions;  ///< lower case, with the dot
  std::vector<VolumeMagic> magic;       ///< any one identifies the format
  bool magicNeedsExtension;             ///< the magic is too common alone (zip): the extension too
  VolumeReader reader;                  ///< null: recognised but not read (see `refusal`)
  const char* note;                     ///< how it is opened, for help texts
  const char* refusal;                  ///< with no reader: what to do instead
};
/// Every format loadVolume reads, in the order the help lists them.
std::span<const VolumeFormat> volumeFormats();
/// All file extensions of volumeFormats() (for file dialogs).
std::vector<std::string> volumeFileExtensions();
/// One line naming the formats and their extensions, for help and error texts.
std::string volumeFormatSummary();
/// The formats by name on one line, for an error message ("NRRD, NIfTI-1/2, ..."; the details are
/// in --help).
std::string volumeFormatNames();

/// Loads VOLUME as the CLI names it: a synthetic spec, a raw file when `raw` is given, or a file
/// whose format comes from its magic bytes, then its extension. Throws InputError.
Volume loadVolume(const std::string& spec, const std::optional<RawSpec>& raw = std::nullopt,
                  LoadControl* control = nullptr, const LoadOptions& options = {});

/// What loadVolume does to what a reader gives: --spacing over the file's, then the checks of
/// spacing, orientation and value span. For the steps of a series read outside loadVolume.
Volume checkedVolume(Volume v, const LoadOptions& options);

/// The volume files (NRRD, NIfTI, MetaImage, NumPy, OpenVDB: a whole volume each) of a folder, or
/// those a glob pattern matches, in natural order (s2 before s10): the steps of a time series
/// (docs/contract.md §13). Empty when it holds none, or holds slices or DICOM files instead.
std::vector<std::string> volumeSeriesFiles(const std::string& folderOrGlob);

/// Whether loadVolume reads the folder `path` as DICOM (not a store, an InVesalius project, image
/// slices or volume files).
bool isDicomFolder(const std::string& path);

/// Checked product of three positive dims times a voxel size; throws InputError (naming `what`)
/// on a non-positive dim, overflow or a size over kMaxVolumeBytes.
std::size_t checkedVolumeBytes(const std::array<long long, 3>& dims, std::size_t voxelBytes,
                               const std::string& what);

}  // namespace tfs
