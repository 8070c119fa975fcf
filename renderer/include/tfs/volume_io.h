// Volume loaders: raw, NRRD (attached/detached, raw/gzip) and the synthetic test volumes.
// Every loader checks sizes before it allocates and names the file and field in its errors.
#pragma once

#include <atomic>
#include <optional>
#include <string>

#include "tfs/volume.h"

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

/// Largest volume we agree to allocate (bytes); larger headers are refused before allocating.
inline constexpr std::size_t kMaxVolumeBytes = std::size_t{16} << 30;

/// Reads a raw file. Throws InputError if the file cannot be opened, is shorter than the spec
/// needs, or the dims are not positive or overflow.
Volume loadRaw(const std::string& path, const RawSpec& spec, LoadControl* control = nullptr);

/// Reads a NRRD file (attached or detached header; raw or gzip encoding; 3D scalar, or 4D with a
/// leading size-1 axis). Throws InputError naming the file and field on malformed headers,
/// unsupported types or encodings, truncated or corrupt data.
Volume loadNrrd(const std::string& path, LoadControl* control = nullptr);

/// Builds `synthetic:marschner-lobb[:N]`, `synthetic:sphere[:N]` or
/// `synthetic:constant:NX,NY,NZ:V`. Throws InputError on a malformed spec.
Volume makeSynthetic(const std::string& spec);

/// Loads VOLUME as the CLI names it: a synthetic spec, a raw file when `raw` is given, or a file
/// whose format comes from its extension or header. Throws InputError.
Volume loadVolume(const std::string& spec, const std::optional<RawSpec>& raw = std::nullopt,
                  LoadControl* control = nullptr);

/// Checked product of three positive dims times a voxel size; throws InputError (naming `what`)
/// on a non-positive dim, overflow or a size over kMaxVolumeBytes.
std::size_t checkedVolumeBytes(const std::array<long long, 3>& dims, std::size_t voxelBytes,
                               const std::string& what);

}  // namespace tfs
