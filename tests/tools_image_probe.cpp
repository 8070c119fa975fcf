// A test tool for tests/cli: prints an image's size, channel count, pixel type and the RGBA of one
// pixel (x right, y down from the top row), so shell tests can check values, not just exit codes;
// or the largest channel difference between two images of the same size.
// Usage: tfs_image_probe IMAGE X Y
//        tfs_image_probe --max-diff A B
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

bool readAll(const char* path, OIIO::ImageSpec& spec, std::vector<float>& px) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    std::fprintf(stderr, "%s: cannot read: %s\n", path, OIIO::geterror().c_str());
    return false;
  }
  spec = in->spec();
  px.resize(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data())) {
    std::fprintf(stderr, "%s: %s\n", path, in->geterror().c_str());
    return false;
  }
  return true;
}

int maxDiff(const char* a, const char* b) {
  OIIO::ImageSpec sa;
  OIIO::ImageSpec sb;
  std::vector<float> pa;
  std::vector<float> pb;
  if (!readAll(a, sa, pa) || !readAll(b, sb, pb)) {
    return 2;
  }
  if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels) {
    std::fprintf(stderr, "%s is %dx%dx%d, %s is %dx%dx%d\n", a, sa.width, sa.height, sa.nchannels,
                 b, sb.width, sb.height, sb.nchannels);
    return 2;
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    worst = std::max(worst, static_cast<double>(std::fabs(pa[i] - pb[i])));
  }
  std::printf("%.7g\n", worst);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--max-diff") == 0) {
    return maxDiff(argv[2], argv[3]);
  }
  if (argc != 4) {
    std::fputs("usage: tfs_image_probe IMAGE X Y | --max-diff A B\n", stderr);
    return 2;
  }
  OIIO::ImageSpec spec;
  std::vector<float> px;
  if (!readAll(argv[1], spec, px)) {
    return 2;
  }
  const int x = std::atoi(argv[2]);
  const int y = std::atoi(argv[3]);
  if (x < 0 || y < 0 || x >= spec.width || y >= spec.height) {
    std::fprintf(stderr, "%s: pixel %d,%d outside %dx%d\n", argv[1], x, y, spec.width, spec.height);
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
