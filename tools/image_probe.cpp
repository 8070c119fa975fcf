// A test tool for tests/cli: prints an image's size, channel count, pixel type and the RGBA of one
// pixel (x right, y down from the top row), so shell tests can check values, not just exit codes;
// or the largest channel difference between two images of the same size; or (--compare) the mean
// RGB difference and the overlap of the two silhouettes (pixels brighter than 8/255 in a channel
// sum), for images from different renderers.
// Or (--preview) how a reduced-resolution preview stands against the final image it previews:
// the preview upsampled bilinearly to the final's size (as the view draws it), the mean |RGB|
// difference over pixels and channels, and the "holes": pixels where the final's alpha is at
// least 0.5 but the preview's below 0.3, as a fraction of all pixels and of the final's opaque
// ones. Usage: tfs_image_probe IMAGE X Y
//        tfs_image_probe --max-diff A B
//        tfs_image_probe --compare A B   prints "MEAN_RGB_DIFF SILHOUETTE_IOU"
//        tfs_image_probe --preview FINAL PREVIEW   prints "MEAN_RGB_DIFF HOLES HOLES_OF_OPAQUE"
//        tfs_image_probe --finite IMAGE   prints the count of NaN or infinite channel values;
//                                         exit 1 when there is one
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

/// `px` (w x h, n channels) sampled bilinearly at pixel-centre coordinates (x, y), channel c.
float bilinear(const std::vector<float>& px, int w, int h, int n, double x, double y, int c) {
  const double fx = std::clamp(x, 0.0, static_cast<double>(w - 1));
  const double fy = std::clamp(y, 0.0, static_cast<double>(h - 1));
  const int x0 = static_cast<int>(fx);
  const int y0 = static_cast<int>(fy);
  const int x1 = std::min(x0 + 1, w - 1);
  const int y1 = std::min(y0 + 1, h - 1);
  const double tx = fx - x0;
  const double ty = fy - y0;
  const auto at = [&](int i, int j) {
    return static_cast<double>(px[(static_cast<std::size_t>(j) * w + i) * n + c]);
  };
  return static_cast<float>((1 - ty) * ((1 - tx) * at(x0, y0) + tx * at(x1, y0)) +
                            ty * ((1 - tx) * at(x0, y1) + tx * at(x1, y1)));
}

int preview(const char* finalPath, const char* previewPath) {
  OIIO::ImageSpec sf;
  OIIO::ImageSpec sp;
  std::vector<float> pf;
  std::vector<float> pp;
  if (!readAll(finalPath, sf, pf, true) || !readAll(previewPath, sp, pp, true)) {
    return 2;
  }
  if (sf.nchannels < 4 || sp.nchannels < 4 || sp.width > sf.width || sp.height > sf.height) {
    std::fprintf(stderr, "%s (%dx%dx%d) and %s (%dx%dx%d): RGBA, the preview no larger\n",
                 finalPath, sf.width, sf.height, sf.nchannels, previewPath, sp.width, sp.height,
                 sp.nchannels);
    return 2;
  }
  double sum = 0.0;
  std::size_t holes = 0;
  std::size_t opaque = 0;
  const double kx = static_cast<double>(sp.width) / sf.width;
  const double ky = static_cast<double>(sp.height) / sf.height;
  for (int y = 0; y < sf.height; ++y) {
    for (int x = 0; x < sf.width; ++x) {
      const float* f = &pf[(static_cast<std::size_t>(y) * sf.width + x) * sf.nchannels];
      const double px = (x + 0.5) * kx - 0.5;
      const double py = (y + 0.5) * ky - 0.5;
      for (int c = 0; c < 3; ++c) {
        sum += std::fabs(static_cast<double>(f[c]) -
                         bilinear(pp, sp.width, sp.height, sp.nchannels, px, py, c));
      }
      const float a = bilinear(pp, sp.width, sp.height, sp.nchannels, px, py, 3);
      opaque += f[3] >= 0.5f ? 1 : 0;
      holes += f[3] >= 0.5f && a < 0.3f ? 1 : 0;
    }
  }
  const double n = static_cast<double>(sf.width) * sf.height;
  std::printf("%.6f %.6f %.6f\n", sum / (3.0 * n), static_cast<double>(holes) / n,
              opaque > 0 ? static_cast<double>(holes) / static_cast<double>(opaque) : 0.0);
  return 0;
}

int finite(const char* path) {
  OIIO::ImageSpec spec;
  std::vector<float> px;
  if (!readAll(path, spec, px, true)) {
    return 2;
  }
  const auto bad = std::count_if(px.begin(), px.end(), [](float v) { return !std::isfinite(v); });
  std::printf("%td\n", bad);
  return bad == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--finite") == 0) {
    return finite(argv[2]);
  }
  if (argc == 4 && std::strcmp(argv[1], "--preview") == 0) {
    return preview(argv[2], argv[3]);
  }
  if (argc == 4 && std::strcmp(argv[1], "--max-diff") == 0) {
    return maxDiff(argv[2], argv[3]);
  }
  if (argc == 4 && std::strcmp(argv[1], "--compare") == 0) {
    return compare(argv[2], argv[3]);
  }
  if (argc != 4) {
    std::fputs(
        "usage: tfs_image_probe IMAGE X Y | --max-diff A B | --compare A B | --preview FINAL "
        "PREVIEW | --finite IMAGE\n",
        stderr);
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
