// Headerless raw volumes (dims, type, spacing and byte order given by the user), and the size
// check every loader runs before it allocates.
#include "renderer/formats/volume/readers.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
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

std::size_t checkedVolumeBytes(const std::array<long long, 3>& dims, std::size_t voxelBytes,
                               const std::string& what) {
  std::size_t total = voxelBytes;
  for (int a = 0; a < 3; ++a) {
    if (dims[a] <= 0) {
      throw InputError(what + ": dimension " + std::to_string(a) + " is " +
                       std::to_string(dims[a]) + "; expected a positive size");
    }
    if (dims[a] > (1LL << 31) - 1) {
      throw InputError(what + ": dimension " + std::to_string(a) + " = " + std::to_string(dims[a]) +
                       " is too large");
    }
    const auto d = static_cast<std::size_t>(dims[a]);
    if (total > kMaxVolumeBytes / d) {
      throw InputError(what + ": sizes " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) +
                       "x" + std::to_string(dims[2]) + " overflow or exceed the " +
                       std::to_string(kMaxVolumeBytes >> 30) + " GiB volume limit");
    }
    total *= d;
  }
  return total;
}

Volume loadRaw(const std::string& path, const RawSpec& spec, LoadControl* control) {
  const std::size_t bytes =
      checkedVolumeBytes({spec.dims[0], spec.dims[1], spec.dims[2]}, voxelSize(spec.type), path);
  for (int a = 0; a < 3; ++a) {
    if (!(spec.spacing[a] > 0.0) || !std::isfinite(spec.spacing[a])) {
      throw InputError(path + ": spacing must be positive and finite");
    }
  }
  const auto size = fileSizeOrThrow(path);
  if (size < spec.headerBytes + bytes) {
    throw InputError(path + ": truncated data: " + std::to_string(spec.dims[0]) + "x" +
                     std::to_string(spec.dims[1]) + "x" + std::to_string(spec.dims[2]) + " " +
                     voxelTypeName(spec.type) + " needs " + std::to_string(bytes) +
                     " bytes after a " + std::to_string(spec.headerBytes) +
                     "-byte header, the file has " + std::to_string(size));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open file");
  }
  Volume v;
  v.dims = spec.dims;
  v.spacing = spec.spacing;
  v.type = spec.type;
  v.data.resize(bytes);
  readExactly(in, v.data.data(), bytes, path, spec.headerBytes, control);
  if (spec.bigEndian) {
    swapBytes(v.data, voxelSize(spec.type));
  }
  v.source = path;
  v.updateRange();
  return v;
}

}  // namespace tfs
