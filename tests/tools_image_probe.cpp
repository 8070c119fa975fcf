// A test tool for tests/cli: prints an image's size, channel count, pixel type and the RGBA of one
// pixel (x right, y down from the top row), so shell tests can check values, not just exit codes.
// Usage: tfs_image_probe IMAGE X Y
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fputs("usage: tfs_image_probe IMAGE X Y\n", stderr);
    return 2;
  }
  auto in = OIIO::ImageInput::open(argv[1]);
  if (!in) {
    std::fprintf(stderr, "%s: cannot read: %s\n", argv[1], OIIO::geterror().c_str());
    return 2;
  }
  const OIIO::ImageSpec& spec = in->spec();
  const int x = std::atoi(argv[2]);
  const int y = std::atoi(argv[3]);
  if (x < 0 || y < 0 || x >= spec.width || y >= spec.height) {
    std::fprintf(stderr, "%s: pixel %d,%d outside %dx%d\n", argv[1], x, y, spec.width, spec.height);
    return 2;
  }
  std::vector<float> px(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data())) {
    std::fprintf(stderr, "%s: %s\n", argv[1], in->geterror().c_str());
    return 2;
  }
  const float* p = &px[(static_cast<std::size_t>(y) * spec.width + x) * spec.nchannels];
  std::printf("%d %d %d %s", spec.width, spec.height, spec.nchannels, spec.format.c_str());
  for (int c = 0; c < spec.nchannels; ++c) {
    std::printf(" %.7g", static_cast<double>(p[c]));
  }
  std::printf("\n");
  return 0;
}
