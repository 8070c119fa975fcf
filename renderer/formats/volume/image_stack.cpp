// Image stacks, multi-page TIFF and OpenVDB through OpenImageIO.
#include <OpenImageIO/imageio.h>

#include <fnmatch.h>
#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>

#include "renderer/core/error.h"
#include "renderer/core/text_util.h"
#include "renderer/formats/volume/io_util.h"
#include "renderer/formats/volume/readers.h"

namespace tfs {
namespace fs = std::filesystem;

namespace {

struct Format {
  VoxelType type;
  OIIO::TypeDesc desc;
};

Format formatOf(const OIIO::ImageSpec& spec) {
  switch (spec.format.basetype) {
    case OIIO::TypeDesc::UINT8:
      return {VoxelType::UInt8, OIIO::TypeDesc::UINT8};
    case OIIO::TypeDesc::UINT16:
      return {VoxelType::UInt16, OIIO::TypeDesc::UINT16};
    case OIIO::TypeDesc::INT16:
      return {VoxelType::Int16, OIIO::TypeDesc::INT16};
    default:
      return {VoxelType::Float32, OIIO::TypeDesc::FLOAT};  // half, float, 32-bit ints, double
  }
}

/// Reads channel 0 of the current subimage of `in` into `dst`.
void readSlice(OIIO::ImageInput& in, const std::string& where, const Format& f, std::uint8_t* dst) {
  if (!in.read_image(in.current_subimage(), 0, 0, 1, f.desc, dst)) {
    throw InputError(where + ": cannot read the pixels: " + in.geterror());
  }
}

}  // namespace

Volume loadImageStack(const std::string& pathOrGlob, LoadControl* control) {
  std::vector<std::string> files;
  std::error_code ec;
  if (fs::is_directory(pathOrGlob, ec)) {
    for (const auto& e : fs::directory_iterator(pathOrGlob, ec)) {
      if (e.is_regular_file(ec) && e.path().filename().string()[0] != '.') {
        files.push_back(e.path().string());
      }
    }
  } else if (pathOrGlob.find_first_of("*?[") != std::string::npos) {
    const fs::path pattern(pathOrGlob);
    const fs::path dir = pattern.has_parent_path() ? pattern.parent_path() : fs::path(".");
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (e.is_regular_file(ec) &&
          fnmatch(pattern.filename().c_str(), e.path().filename().c_str(), 0) == 0) {
        files.push_back(e.path().string());
      }
    }
  } else {
    files.push_back(pathOrGlob);
  }
  if (files.empty()) {
    throw InputError(pathOrGlob + ": no image files found");
  }
  std::sort(files.begin(), files.end(), detail::naturalLess);

  Volume v;
  v.source = pathOrGlob;
  int width = 0;
  int height = 0;
  Format format{};
  std::vector<std::uint8_t> data;
  std::size_t sliceBytes = 0;
  int slices = 0;
  auto addSlice = [&](OIIO::ImageInput& in, const std::string& where) {
    const OIIO::ImageSpec& spec = in.spec();
    if (spec.depth > 1) {
      throw InputError(where + ": a volume image (depth " + std::to_string(spec.depth) +
                       "), not a slice");
    }
    if (slices == 0) {
      width = spec.width;
      height = spec.height;
      format = formatOf(spec);
      checkedVolumeBytes({width, height, 1}, voxelSize(format.type), where);
      sliceBytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                   voxelSize(format.type);
      detail::checkPlausibleSize(where, sliceBytes,
                                 std::to_string(width) + "x" + std::to_string(height));
    } else if (spec.width != width || spec.height != height || formatOf(spec).type != format.type) {
      throw InputError(where + ": " + std::to_string(spec.width) + "x" +
                       std::to_string(spec.height) + " " + spec.format.c_str() +
                       " differs from the first slice (" + std::to_string(width) + "x" +
                       std::to_string(height) + ")");
    }
    checkedVolumeBytes({width, height, slices + 1}, voxelSize(format.type), where);
    data.resize(sliceBytes * static_cast<std::size_t>(slices + 1));
    // Image rows run top to bottom; volume y runs up: store the slice flipped.
    std::vector<std::uint8_t> tmp(sliceBytes);
    readSlice(in, where, format, tmp.data());
    const std::size_t row = static_cast<std::size_t>(width) * voxelSize(format.type);
    for (int y = 0; y < height; ++y) {
      std::copy_n(tmp.data() + static_cast<std::size_t>(height - 1 - y) * row, row,
                  data.data() + sliceBytes * static_cast<std::size_t>(slices) +
                      static_cast<std::size_t>(y) * row);
    }
    ++slices;
  };
  for (std::size_t i = 0; i < files.size(); ++i) {
    detail::checkPngChunks(files[i]);
    auto in = OIIO::ImageInput::open(files[i]);
    if (!in) {
      if (files.size() > 1 && fs::is_directory(pathOrGlob, ec)) {
        continue;  // a folder may hold other files (notes, thumbnails.db)
      }
      throw InputError(files[i] + ": not an image OpenImageIO can read: " + OIIO::geterror());
    }
    int sub = 0;
    do {
      addSlice(*in, files[i] + (sub > 0 ? " page " + std::to_string(sub + 1) : ""));
      ++sub;
      detail::reportProgress(control,
                             static_cast<double>(i + 1) / static_cast<double>(files.size()));
    } while (files.size() == 1 && in->seek_subimage(sub, 0));  // pages of a multi-page TIFF
  }
  if (slices == 0) {
    throw InputError(pathOrGlob + ": no readable image in the folder");
  }
  v.dims = {width, height, slices};
  v.type = format.type;
  v.data = std::move(data);
  v.updateRange();
  return v;
}

}  // namespace tfs
