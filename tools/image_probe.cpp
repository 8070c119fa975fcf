// A test tool for tests/cli: prints an image's size, channel count, pixel type and the RGBA of one
// pixel (x right, y down from the top row), so shell tests can check values, not just exit codes;
// or the largest channel difference between two images of the same size; or (--compare) the mean
// RGB difference and the overlap of the two silhouettes (pixels brighter than 8/255 in a channel
// sum), for images from different renderers.
// Usage: tfs_image_probe IMAGE X Y
//        tfs_image_probe --max-diff A B
//        tfs_image_probe --compare A B   prints "MEAN_RGB_DIFF SILHOUETTE_IOU"
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

// `asStored`: the channels as the file stores them (OpenImageIO otherwise multiplies a PNG's colour
// by its alpha).
bool readAll(const char* path, OIIO::ImageSpec& spec, std::vector<float>& px,
             bool asStored = false) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", asStored ? 1 : 0);
  auto in = OIIO::ImageInput::open(path, &config);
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

int compare(const char* a, const char* b) {
  OIIO::ImageSpec sa;
  OIIO::ImageSpec sb;
  std::vector<float> pa;
  std::vector<float> pb;
  if (!readAll(a, sa, pa, true) || !readAll(b, sb, pb, true)) {
    return 2;
  }
  if (sa.width != sb.width || sa.height != sb.height || sa.nchannels < 3 || sb.nchannels < 3) {
    std::fprintf(stderr, "%s is %dx%dx%d, %s is %dx%dx%d\n", a, sa.width, sa.height, sa.nchannels,
                 b, sb.width, sb.height, sb.nchannels);
    return 2;
  }
  double sum = 0.0;
  std::size_t both = 0;
  std::size_t either = 0;
  const std::size_t n = static_cast<std::size_t>(sa.width) * static_cast<std::size_t>(sa.height);
  for (std::size_t i = 0; i < n; ++i) {
    const float* x = &pa[i * static_cast<std::size_t>(sa.nchannels)];
    const float* y = &pb[i * static_cast<std::size_t>(sb.nchannels)];
    double lx = 0.0;
    double ly = 0.0;
    for (int c = 0; c < 3; ++c) {
      sum += std::fabs(static_cast<double>(x[c]) - y[c]);
      lx += x[c];
      ly += y[c];
    }
    const bool ix = lx > 8.0 / 255.0;
    const bool iy = ly > 8.0 / 255.0;
    both += ix && iy ? 1 : 0;
    either += ix || iy ? 1 : 0;
  }
  std::printf("%.6f %.6f\n", sum / static_cast<double>(3 * n),
              either > 0 ? static_cast<double>(both) / static_cast<double>(either) : 1.0);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--max-diff") == 0) {
    return maxDiff(argv[2], argv[3]);
  }
  if (argc == 4 && std::strcmp(argv[1], "--compare") == 0) {
    return compare(argv[2], argv[3]);
  }
  if (argc != 4) {
    std::fputs("usage: tfs_image_probe IMAGE X Y | --max-diff A B | --compare A B\n", stderr);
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
