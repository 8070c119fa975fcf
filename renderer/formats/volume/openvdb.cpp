// OpenVDB through OpenImageIO's openvdb reader: the first grid, dense over its active box.
#include "renderer/formats/volume/readers.h"

#include <OpenImageIO/imageio.h>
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
#include "renderer/formats/volume/isolated.h"

namespace tfs {
namespace fs = std::filesystem;
using namespace detail;  // NOLINT(google-build-using-namespace): the loaders' own helpers

Volume detail::readOpenVdbInProcess(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    throw InputError(path + ": cannot read the OpenVDB file: " + OIIO::geterror());
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.depth < 1) {
    throw InputError(path + ": not a volume grid");
  }
  // The data window is tile-aligned; the full window is the grid's active bounding box: read the
  // tiles, keep the box.
  const std::array<long long, 3> data{spec.width, spec.height, spec.depth};
  const std::array<long long, 3> full{spec.full_width, spec.full_height, spec.full_depth};
  const std::size_t readBytes = checkedVolumeBytes(data, 4, path + " (dense grid of its tiles)");
  const std::size_t bytes = checkedVolumeBytes(full, 4, path + " (dense grid)");
  // A sparse grid may be much larger dense than its file, but not beyond any reason: a 10 KB
  // mutant claiming 11 GB dense took two minutes to refuse.
  checkPlausibleSize(path, readBytes,
                     "a dense grid of " + std::to_string(data[0]) + "x" + std::to_string(data[1]) +
                         "x" + std::to_string(data[2]) + " voxels");
  std::vector<float> tiles(readBytes / 4);
  if (!in->read_image(0, 0, 0, 1, OIIO::TypeDesc::FLOAT, tiles.data())) {
    throw InputError(path + ": cannot read the grid: " + in->geterror());
  }
  Volume v;
  v.source = path;
  v.type = VoxelType::Float32;
  v.dims = {spec.full_width, spec.full_height, spec.full_depth};
  v.data.assign(bytes, 0);
  auto* out = reinterpret_cast<float*>(v.data.data());
  for (long long z = 0; z < full[2]; ++z) {
    for (long long y = 0; y < full[1]; ++y) {
      for (long long x = 0; x < full[0]; ++x) {
        const long long sx = spec.full_x + x - spec.x;
        const long long sy = spec.full_y + y - spec.y;
        const long long sz = spec.full_z + z - spec.z;
        if (sx < 0 || sy < 0 || sz < 0 || sx >= data[0] || sy >= data[1] || sz >= data[2]) {
          continue;
        }
        out[static_cast<std::size_t>((z * full[1] + y) * full[0] + x)] =
            tiles[static_cast<std::size_t>((sz * data[1] + sy) * data[0] + sx)];
      }
    }
  }
  v.updateRange();
  return v;
}

Volume loadOpenVdb(const std::string& path, LoadControl* control) {
  // OpenVDB asserts (aborts) on some corrupt files: read in a child process (isolated.h).
  return readVolumeIsolated(
      path, "the OpenVDB library", {"vdb", path}, [&] { return readOpenVdbInProcess(path); },
      control);
}

}  // namespace tfs
