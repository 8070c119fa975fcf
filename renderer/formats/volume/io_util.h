// Helpers the volume readers share (private to renderer/formats/volume): progress reporting,
// chunked reads, one zlib/gzip inflater, number parsing with field names, type conversion.
#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "renderer/formats/volume/volume_loader.h"

namespace tfs::detail {

/// Stores `fraction` as the load's progress and throws LoadCancelled when the load was cancelled.
/// A null control does nothing.
void reportProgress(LoadControl* control, double fraction);
/// Says in `v`'s warnings that it is step 0 of a series of `steps` `what` read from `source`
/// (`shown`, when given, names the step), as every reader of a series does when loadVolume
/// reads one whole; nothing for a single volume.
void noteFirstStep(Volume& v, const std::string& source, std::size_t steps, const char* what,
                   const std::string& shown = "");

/// Size of the file at `path`; throws InputError naming it when it cannot be read.
std::uintmax_t fileSizeOrThrow(const std::string& path);

/// The data file `name` that header `header` names in `field`, resolved against the header's
/// folder. Throws DataOutsideFolder when it lies outside that folder (after symlinks) and that
/// is not allowed.
/// The options of the loadVolume call running on this thread (readers run on the caller's
/// thread); set for the call's length by a ScopedLoadOptions.
const LoadOptions& currentLoadOptions();
class ScopedLoadOptions {
 public:
  explicit ScopedLoadOptions(const LoadOptions& options);
  ~ScopedLoadOptions();
  ScopedLoadOptions(const ScopedLoadOptions&) = delete;
  ScopedLoadOptions& operator=(const ScopedLoadOptions&) = delete;

 private:
  const LoadOptions* previous_;
};
std::string detachedDataPath(const std::string& header, const std::string& field,
                             const std::string& name);

/// Reverses the byte order of every `width`-byte voxel.
void swapBytes(std::vector<std::uint8_t>& data, std::size_t width);

/// Reads `bytes` at `offset` in chunks, so progress is reported and a cancel is seen promptly.
/// Throws InputError ("truncated data") when the file ends early.
void readExactly(std::ifstream& in, std::uint8_t* dst, std::size_t bytes, const std::string& path,
                 std::size_t offset, LoadControl* control = nullptr);

/// The whole file in memory. Throws InputError when it cannot be opened.
std::vector<std::uint8_t> readWholeFile(const std::string& path);

/// Inflates a zlib or gzip stream (several gzip members allowed) into `out`, `expected` bytes (the
/// size the header claims): `out` grows with the data, stops there, the checksum is verified, and
/// InputError ("corrupt KIND data", "truncated KIND data") is thrown when the stream is bad or
/// ends early. `kind` names the encoding in messages ("gzip").
void inflateInto(const std::string& path, const std::vector<std::uint8_t>& compressed,
                 std::size_t expected, std::vector<std::uint8_t>& out, LoadControl* control,
                 const char* kind);

/// The next chunk of a compressed stream ({nullptr, 0} at its end).
using CompressedChunks = std::function<std::pair<const std::uint8_t*, std::size_t>()>;
/// inflateInto with the input in chunks from `next` (`compressedBytes` in all, for the bound).
void inflateFrom(const std::string& path, std::size_t compressedBytes, const CompressedChunks& next,
                 std::size_t expected, std::vector<std::uint8_t>& out, LoadControl* control,
                 const char* kind);
/// inflateInto reading `compressedBytes` at `offset` of `in` through a 4 MiB buffer: the
/// compressed bytes are never held whole, the voxels inflate into `out` in place.
void inflateFileInto(const std::string& path, std::ifstream& in, std::size_t offset,
                     std::size_t compressedBytes, std::size_t expected,
                     std::vector<std::uint8_t>& out, LoadControl* control, const char* kind);

/// std::getline for text headers, with a bound: a line longer than 64 KiB (a binary file, or
/// zeros, where a header was expected) throws InputError naming `path` instead of growing the
/// buffer without end. False at the end of the stream.
bool readHeaderLine(std::istream& in, std::string& line, const std::string& path);

/// Refuses a header's claim of `bytes` of pixels that the file at `path` cannot hold even
/// compressed (more than 4096 times its size, beyond what deflate, LZW or JPEG reach): InputError
/// "PATH: claims WHAT (N bytes), more than its M bytes can hold". `path` may carry a suffix
/// (" page 2"); the file is the part before it that exists.
void checkPlausibleSize(const std::string& path, std::size_t bytes, const std::string& what);

/// For a PNG file (by its signature; anything else passes): walks its chunks and refuses one whose
/// length runs past the end of the file, before a decoder believes it (libpng allocates and clears
/// what a text chunk claims: 1.7 GB and seconds for a 242-byte file). InputError "PATH: PNG chunk
/// TYPE at byte N claims L bytes, more than the file's M".
void checkPngChunks(const std::string& path);

/// Parses `text` as a finite number; throws InputError "PATH: FIELD: 'TEXT' is not a number".
double parseNumber(const std::string& path, const std::string& field, const std::string& text);

template <typename T>
void putValue(std::uint8_t* dst, std::size_t i, T v) {
  std::memcpy(dst + i * sizeof(T), &v, sizeof(T));
}

/// Converts `count` voxels of a type the GPU path does not keep (int8, int32, uint32, float64,
/// int64) into v.type: float32 (or int16 for int8, which is exact).
template <typename Src>
void convertVoxels(const std::uint8_t* src, std::size_t count, Volume& v) {
  v.data.resize(count * voxelSize(v.type));
  for (std::size_t i = 0; i < count; ++i) {
    Src s;
    std::memcpy(&s, src + i * sizeof(Src), sizeof(Src));
    if (v.type == VoxelType::Int16) {
      putValue<std::int16_t>(v.data.data(), i, static_cast<std::int16_t>(s));
    } else {
      putValue<float>(v.data.data(), i, static_cast<float>(s));
    }
  }
}

}  // namespace tfs::detail
