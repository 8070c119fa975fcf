// Writing a volume as an OME-Zarr multiresolution pyramid (`tfstudio convert`; docs/contract.md
// §12): NGFF 0.4 on zarr v2, that Python's zarr and napari open. GL-free.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "renderer/volume/volume.h"

namespace tfs::zarr {

enum class WriteCodec { BloscZstd, BloscLz4, Zlib, None };
inline constexpr const char* kWriteCodecNames[] = {"blosc-zstd", "blosc-lz4", "zlib", "none"};
/// Parses the names above; false on anything else.
bool parseWriteCodec(const std::string& name, WriteCodec& out);

struct WriteOptions {
  int chunk = 64;  ///< chunks of chunk^3 voxels, and levels until the largest side is <= chunk
  int levels = 0;  ///< at most this many levels (0: until the largest side is <= chunk)
  WriteCodec codec = WriteCodec::BloscZstd;
  bool labels = false;  ///< a label map: levels take the most frequent id, not the mean
  /// Called with the fraction written so far, from the writing thread.
  std::function<void(double)> progress;
};

/// What was written, for the command's report.
struct WriteReport {
  std::vector<std::array<int, 3>> levels;  ///< each level's dims, finest first
  std::size_t chunksWritten = 0;
  std::size_t chunksEmpty = 0;  ///< all fill value: left out (a reader reads the fill value)
  std::uintmax_t bytes = 0;
};

/// Level k+1 of a pyramid from level k (one channel): each voxel averages the 2x2x2 block it
/// covers (at an odd edge, the voxels that exist); integer types round half up; with `labels`,
/// the most frequent id of the block (a tie: the smallest id).
Volume downsample(const Volume& level, bool labels);

/// Writes `volume` (its channels as a `c` axis) to the store `out`, under `out`.partial, renamed
/// to `out` when every chunk is written; `out` must not exist. Throws InputError naming the
/// problem, Error when a write fails (the partial store is removed).
WriteReport writeOmeZarr(const Volume& volume, const std::string& out, const WriteOptions& options);

}  // namespace tfs::zarr
