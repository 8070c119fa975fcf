// Baseline images of the Marschner-Lobb volume, one per toggle, compared with OpenImageIO.
// A missing baseline writes the actual image and fails; a mismatch writes actual and difference
// images to the build's test-output folder. UPDATE_BASELINES=1 rewrites the baselines.
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cstdlib>
#include <filesystem>

#include "gl_test_support.h"
#include "renderer/formats/volume/readers.h"
#include "renderer/image/image_io.h"
#include "renderer/volume/synthetic.h"

using namespace tfs;
using namespace tfs::test;
namespace fs = std::filesystem;

namespace {

class Baselines : public GlTest {
 protected:
  static const Volume& ml() {
    static const Volume v = makeSynthetic("synthetic:marschner-lobb:40");
    return v;
  }

  /// Compares the 8-bit quantisation of `img` with baselines/NAME.png.
  static void check(const std::string& name, const Image& img, float maxErr, float meanErr) {
    const fs::path baseline = fs::path(TFS_BASELINE_DIR) / (name + ".png");
    const fs::path outDir = fs::path(TFS_TEST_OUTPUT_DIR) / "baselines";
    fs::create_directories(outDir);
    const fs::path actual = outDir / (name + ".actual.png");
    writeImage(actual.string(), img.width, img.height, img.rgba);
    const char* update = std::getenv("UPDATE_BASELINES");
    if (update != nullptr && std::string(update) == "1") {
      fs::copy_file(actual, baseline, fs::copy_options::overwrite_existing);
      return;
    }
    if (!fs::exists(baseline)) {
      FAIL() << "no baseline " << baseline << "; the actual image is " << actual
             << " (look at it, then run with UPDATE_BASELINES=1)";
    }
    // Read both through ImageInput (readImage), not ImageBuf(filename): OpenImageIO's ImageCache
    // would hand back stale pixels for a file rewritten under the same name.
    int bw = 0;
    int bh = 0;
    int aw = 0;
    int ah = 0;
    const auto b = readImage(baseline.string(), bw, bh);
    const auto a = readImage(actual.string(), aw, ah);
    ASSERT_EQ(bw, aw);
    ASSERT_EQ(bh, ah);
    OIIO::ImageSpec spec(aw, ah, 4, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf ab(spec, const_cast<float*>(a.data()));
    OIIO::ImageBuf bb(spec, const_cast<float*>(b.data()));
    const auto result = OIIO::ImageBufAlgo::compare(ab, bb, maxErr, 0.0f);
    if (result.maxerror > maxErr || result.meanerror > meanErr) {
      OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(ab, bb);
      diff = OIIO::ImageBufAlgo::mul(diff, 10.0f);
      diff.write((outDir / (name + ".diff.png")).string());
      ADD_FAILURE() << name << ": max error " << result.maxerror << " (allowed " << maxErr
                    << "), mean " << result.meanerror << " (allowed " << meanErr << "), "
                    << result.nfail << " pixels over; see " << actual << " and the .diff.png";
    }
  }

  static RenderSettings base() {
    RenderSettings s;
    s.background = {0.05, 0.05, 0.08};
    return s;
  }
  static Image shot(const RenderSettings& s, const Camera& c = Camera{}) {
    return render(ml(), marschnerLobbBand(), s, c, 96, 96);
  }
};

// Thresholds: the images are rendered on the same llvmpipe each time; 2/255 absorbs 8-bit
// rounding flips after harmless changes of float evaluation order.
constexpr float kMax = 2.0f / 255.0f;
constexpr float kMean = 0.2f / 255.0f;

}  // namespace

TEST_F(Baselines, Default) { check("ml_default", shot(base()), kMax, kMean); }

TEST_F(Baselines, BackToFront) {
  RenderSettings s = base();
  s.compositing = Compositing::BackToFront;
  check("ml_back_to_front", shot(s), kMax, kMean);
}

TEST_F(Baselines, NonAssociated) {
  RenderSettings s = base();
  s.associated = false;
  check("ml_non_associated", shot(s), kMax, kMean);
}

TEST_F(Baselines, NoOpacityCorrectionAtStep2) {
  RenderSettings s = base();
  s.opacityCorrection = false;
  s.step = 2.0;
  check("ml_no_correction_step2", shot(s), kMax, kMean);
}

TEST_F(Baselines, Jitter) {
  RenderSettings s = base();
  s.jitter = true;
  s.step = 1.5;
  check("ml_jitter_step1.5", shot(s), kMax, kMean);
}

TEST_F(Baselines, EarlyTerminationLowThreshold) {
  RenderSettings s = base();
  s.ertThreshold = 0.3;
  check("ml_ert_0.3", shot(s), kMax, kMean);
}

TEST_F(Baselines, OrthographicTopView) {
  Camera c;
  c.projection = Projection::Orthographic;
  c.elevation = 90;
  c.azimuth = 0;
  check("ml_ortho_top", shot(base(), c), kMax, kMean);
}

TEST_F(Baselines, Shading) {
  RenderSettings s = base();
  s.shading.enabled = true;
  check("ml_shading", shot(s), kMax, kMean);
}

TEST_F(Baselines, MaximumIntensity) {
  RenderSettings s = base();
  s.mode = RenderMode::MaximumIntensity;
  check("ml_mip", shot(s), kMax, kMean);
}
