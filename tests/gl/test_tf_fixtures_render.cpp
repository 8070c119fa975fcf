// Every transfer function of the other tools' files renders as it says: a few pixels of each
// render equal the CPU reference of the same discrete model (which samples the TF exactly, no
// table), so a map that imported as nonsense or baked wrongly fails, not only one that gives NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "gl_test_support.h"
#include "renderer/formats/tf/tf_formats.h"
#include "renderer/formats/volume/readers.h"
#include "renderer/volume/synthetic.h"
#include "tests/support/cpu_reference.h"

using namespace tfs;
using namespace tfs::test;

namespace {
class FixtureRenders : public GlTest {};
}  // namespace

TEST_F(FixtureRenders, EveryImportedMapRenders) {
  const std::string dir = TFS_TF_FIXTURES;
  const Volume ml = makeSynthetic("synthetic:marschner-lobb:24");
  int rendered = 0;
  double maxDiff = 0.0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".md") {
      continue;
    }
    const TfImport imp = importTransferFunctions(e.path().string(), ml.dims);
    for (TransferFunction tf : imp.tfs) {
      // Data-space maps (Slicer's Hounsfield units, Voreen) are moved onto this volume's range so
      // that the render exercises them; normalized maps apply as they are.
      if (tf.space == TfSpace::Data) {
        const double lo = std::min(tf.opacity.front().x, tf.color.front().x);
        const double hi = std::max(tf.opacity.back().x, tf.color.back().x);
        for (auto& p : tf.opacity) {
          p.x = (p.x - lo) / std::max(hi - lo, 1e-9) * 255.0;
        }
        for (auto& p : tf.color) {
          p.x = (p.x - lo) / std::max(hi - lo, 1e-9) * 255.0;
        }
        tf.markChanged();
      }
      RenderSettings s;
      const Image img = render(ml, tf, s, Camera{}, 16, 16);
      bool finite = true;
      for (float v : img.rgba) {
        finite &= std::isfinite(v);
      }
      EXPECT_TRUE(finite) << e.path().filename() << ": " << tf.name;
      // The 4096-entry table against exact sampling: 0.02 leaves room for steps in indexed maps.
      double worst = 0.0;
      for (const auto& [i, j] : {std::pair{8, 8}, {5, 9}, {10, 6}, {7, 11}, {12, 8}}) {
        const glm::dvec4 ref = referencePixel(ml, tf, s, Camera{}, 16, 16, i, j).rgba;
        for (int c = 0; c < 4; ++c) {
          worst = std::max(worst, std::abs(img.at(i, j, c) - ref[c]));
        }
      }
      EXPECT_LT(worst, 0.02) << e.path().filename() << ": " << tf.name;
      maxDiff = std::max(maxDiff, worst);
      ++rendered;
    }
  }
  std::cout << "rendered " << rendered << " imported transfer functions; max |GPU - CPU| "
            << maxDiff << " over 5 pixels each\n";
  EXPECT_GE(rendered, 199 + 31 + 1 + 3 + 1 + 1);
}
