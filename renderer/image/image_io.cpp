// Image output through OpenImageIO: linear float for EXR/TIFF, 8-bit without gamma otherwise.
#include "renderer/image/image_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <unistd.h>

#include "renderer/core/error.h"
#include "renderer/core/output_file.h"
#include "renderer/core/text_util.h"

namespace tfs {
namespace fs = std::filesystem;

void checkImageWritable(const std::string& path) {
  if (!OIIO::ImageOutput::create(path)) {
    throw InputError(path + ": cannot write this image format (" + OIIO::geterror() +
                     "); use .png, .exr, .tif, ...");
  }
}

void writeImage(const std::string& path, int width, int height, const std::vector<float>& rgba) {
  const std::string ext = detail::lowerExtension(path);
  const bool isFloat = ext == ".exr" || ext == ".tif" || ext == ".tiff" || ext == ".hdr";
  const OutputTarget target = outputTargetForWriting(path);
  // Keep the extension on the temporary name: OpenImageIO picks the writer from it. The
  // process id makes it unique among concurrent renders to the same folder.
  const fs::path tmp = fs::path(target.tempDir) / ("." + fs::path(target.path).stem().string() +
                                                   ".tmp-" + std::to_string(::getpid()) + ext);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    throw InputError(path + ": cannot write this image format (" + OIIO::geterror() + ")");
  }
  // A format without alpha (.hdr, .jpg) gets the colour alone: the image is associated, so that
  // is the image over black.
  const int channels = out->supports("alpha") ? 4 : 3;
  OIIO::ImageSpec spec(width, height, channels,
                       isFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  if (!out->open(tmp.string(), spec)) {
    throw Error(path + ": cannot open for writing: " + out->geterror());
  }
  // Row by row, top row first (the GL's rows start at the bottom): one row of memory beside the
  // pixels, not a second image, so that the largest images fit where they were rendered.
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  const std::size_t outRow = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  std::vector<float> floats(isFloat ? outRow : 0);
  std::vector<unsigned char> bytes(isFloat ? 0 : outRow);
  bool ok = true;
  for (int y = 0; y < height && ok; ++y) {
    const float* src = rgba.data() + static_cast<std::size_t>(height - 1 - y) * row;
    std::size_t k = 0;
    for (std::size_t i = 0; i < row; ++i) {
      if (i % 4 >= static_cast<std::size_t>(channels)) {
        continue;
      }
      if (isFloat) {
        floats[k++] = src[i];
      } else {
        const float v = std::isfinite(src[i]) ? std::clamp(src[i], 0.0f, 1.0f) : 0.0f;
        bytes[k++] = static_cast<unsigned char>(std::lround(v * 255.0f));
      }
    }
    ok = isFloat ? out->write_scanline(y, 0, OIIO::TypeDesc::FLOAT, floats.data())
                 : out->write_scanline(y, 0, OIIO::TypeDesc::UINT8, bytes.data());
  }
  const std::string err = ok ? "" : out->geterror();
  if (!out->close()) {
    ok = false;
  }
  std::error_code ec;
  if (!ok) {
    fs::remove(tmp, ec);
    throw Error(path + ": writing the image failed: " + err);
  }
  placeOutput(tmp.string(), target);
}

std::vector<float> readImage(const std::string& path, int& width, int& height) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    throw Error(path + ": cannot read image: " + OIIO::geterror());
  }
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width;
  height = spec.height;
  const int channels = spec.nchannels;
  std::vector<float> raw(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                         static_cast<std::size_t>(channels));
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, raw.data())) {
    throw Error(path + ": cannot read pixels: " + in->geterror());
  }
  in->close();
  std::vector<float> rgba(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float* s = raw.data() + (static_cast<std::size_t>(y) * width + x) * channels;
      float* d = rgba.data() + (static_cast<std::size_t>(height - 1 - y) * width + x) * 4;
      for (int c = 0; c < 4; ++c) {
        d[c] = c < channels ? s[c] : (c == 3 ? 1.0f : s[0]);
      }
    }
  }
  return rgba;
}

}  // namespace tfs
