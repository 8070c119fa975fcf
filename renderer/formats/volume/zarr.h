// OME-Zarr (OME-NGFF 0.4 over zarr v2; docs/contract.md §12): the store's metadata, read without
// touching a chunk, and one chunk at a time, decoded. What a whole-level load (loadOmeZarr) and a
// chunk cache both build on. GL-free.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "renderer/formats/volume/volume_loader.h"
#include "renderer/volume/volume.h"

namespace tfs::zarr {

enum class Codec { None, Blosc, Zlib, Gzip, Zstd };

/// One zarr v2 array, from its `.zarray`: every field checked when it is read.
struct Array {
  std::filesystem::path folder;
  std::vector<long long> shape;   ///< slowest axis first, as zarr stores it
  std::vector<long long> chunks;  ///< the chunk's shape, same order
  char kind = 'u';                ///< 'u', 'i' or 'f'
  int itemBytes = 1;
  bool bigEndian = false;
  bool fortranOrder = false;  ///< "order": "F": a chunk's first axis varies fastest
  Codec codec = Codec::None;
  std::string separator = ".";  ///< "dimension_separator"
  double fill = 0.0;            ///< "fill_value" (null reads as 0)

  std::size_t chunkVoxels() const;
  /// Chunks along each axis (the last one may reach past the shape).
  std::vector<long long> chunkGrid() const;
  /// The chunk's file: `folder`/i.j.k (or i/j/k).
  std::filesystem::path chunkPath(const std::vector<long long>& index) const;
  /// The voxel type this array is kept as (u1 -> uint8, i1 and i2 -> int16, u2 -> uint16,
  /// everything else -> float32).
  VoxelType voxelType() const;
};

/// Reads and checks `folder`/.zarray. Throws InputError naming the file and the field.
Array readArray(const std::filesystem::path& folder);

/// A chunk, decoded and converted to `array.voxelType()` in C order (native byte order), the
/// full chunk shape even at an edge. A missing file is the fill value (`missing` says so).
/// Throws InputError naming the chunk's file when it does not decode.
std::vector<std::uint8_t> readChunk(const Array& array, const std::vector<long long>& index,
                                    bool* missing = nullptr);

/// A chunk of `array`'s fill value, as readChunk gives a missing one.
std::vector<std::uint8_t> fillChunk(const Array& array);

/// Decodes `bytes` of a chunk of `array` into exactly `expected` bytes (its raw size); throws
/// InputError naming `what`. Exposed for the fuzz target.
std::vector<std::uint8_t> decode(const Array& array, const std::vector<std::uint8_t>& bytes,
                                 std::size_t expected, const std::string& what);

/// One level of a multiscale image.
struct Level {
  Array array;
  glm::dvec3 spacing{1.0};           ///< x, y, z in millimetres
  glm::dvec3 offset{0.0};            ///< the translation, x, y, z in millimetres
  std::array<int, 3> dims{0, 0, 0};  ///< x, y, z
};

/// A store: an NGFF image group (`.zattrs` with `multiscales`), or a bare zarr array.
struct Store {
  std::filesystem::path root;
  std::vector<Level> levels;  ///< finest first
  int timeAxis = -1;          ///< index into the array's axes, -1: none
  int channelAxis = -1;
  int timeSteps = 1;
  int channelCount = 1;
  std::vector<std::string> channelNames;  ///< omero labels, when given
  bool labels = false;                    ///< an NGFF `image-label` (or tfstudio labels)
  // What the tfstudio key adds (NGFF has no direction matrix nor value scaling).
  bool oriented = false;
  glm::dmat3 directions{1.0};
  glm::dvec3 origin{0.0};
  double slope = 1.0;
  double intercept = 0.0;
  std::string modality;
  /// Level 0's stored value range (channel 0), from the tfstudio key's chunk ranges.
  bool hasRange = false;
  double rangeLo = 0.0;
  double rangeHi = 0.0;
  std::vector<std::string> warnings;
};

/// Whether `folder` holds a zarr group or array (a `.zattrs`, `.zgroup` or `.zarray`).
bool isZarr(const std::filesystem::path& folder);
/// Reads the metadata only (< 1 ms per level; no chunk is opened). Throws InputError naming the
/// file and the field.
Store openStore(const std::filesystem::path& root);

/// Level `level` read whole (every chunk, on all cores) as a Volume, time step `time`, the
/// channels as Volume::channels. A chunk that does not decode is the fill value, with a warning
/// naming it.
Volume readLevel(const Store& store, int level, int time = 0, LoadControl* control = nullptr);
/// The finest level whose voxels (every channel read) fit a quarter of the RAM and
/// kMaxVolumeBytes: the level that commands reading a volume whole read.
int wholeLevel(const Store& store);

}  // namespace tfs::zarr
