// Label maps in the ray caster (docs/contract.md §9): the mask mode against closed forms and the
// CPU reference, hidden labels, the boundary between voxels, skipping, MIP and the light.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <optional>

#include "gl_test_support.h"
#include "renderer/render/ray_probe.h"
#include "renderer/volume/labels.h"
#include "renderer/volume/synthetic.h"
#include "tests/support/cpu_reference.h"

using namespace tfs;
using namespace tfs::test;

namespace {

/// A label map on `v`'s grid, each voxel's id from `idOf(x, y, z)`, made as the loader makes one.
LabelMap makeLabels(const Volume& v, const std::function<int(int, int, int)>& idOf) {
  Volume ids;
  ids.dims = v.dims;
  ids.spacing = v.spacing;
  ids.type = VoxelType::UInt16;
  ids.source = "labels";
  ids.data.resize(ids.voxelCount() * 2);
  std::size_t i = 0;
  for (int z = 0; z < v.dims[2]; ++z) {
    for (int y = 0; y < v.dims[1]; ++y) {
      for (int x = 0; x < v.dims[0]; ++x, ++i) {
        const auto id = static_cast<std::uint16_t>(idOf(x, y, z));
        std::memcpy(ids.data.data() + i * 2, &id, 2);
      }
    }
  }
  return labelMapFromVolume(ids, v);
}

LabelEntry entry(std::optional<glm::dvec3> colour, double m, bool visible = true) {
  LabelEntry e;
  e.colour = colour;
  e.opacity = m;
  e.visible = visible;
  return e;
}

class Labels : public GlTest {
 protected:
  static constexpr double kAlpha = 0.05;
  const glm::dvec3 kTfColour{0.9, 0.6, 0.3};

  // A homogeneous box 8 x 8 x 40 voxels; seen along z, every central ray crosses 40 voxels.
  static const Volume& box() {
    static const Volume v = makeSynthetic("synthetic:constant:8,8,40:1");
    return v;
  }
  TransferFunction flatTf() const {
    TransferFunction tf;
    tf.color = {{0.0, kTfColour}};
    tf.opacity = {{0.0, kAlpha}};
    return tf;
  }
  /// Renders `v` with `map` under `table` in `mode` (the caster takes the volume first, which
  /// drops any map it held).
  Image renderLabelled(const Volume& v, const LabelMap& map, const LabelTable& table,
                       const TransferFunction& tf, const RenderSettings& s, const Camera& cam,
                       int w, int h, LabelMode mode = LabelMode::Mask) {
    if (uploaded_ != v.id.value()) {
      caster_->setVolume(v);
      uploaded_ = v.id.value();
    }
    caster_->setLabels(map);
    caster_->setLabelTable(table, mode);
    Image img = render(v, tf, s, cam, w, h);
    caster_->clearLabels();
    return img;
  }
  glm::dvec4 centre(const Image& img) const {
    return {img.at(8, 8, 0), img.at(8, 8, 1), img.at(8, 8, 2), img.at(8, 8, 3)};
  }
};

}  // namespace

TEST_F(Labels, AColouredLabelIsItsClosedFormAtEveryStepAndOrder) {
  // α = α_TF·m at the reference step: A = 1 − (1 − m·α)^40 and C = Ĉ_label·A, whatever the step.
  // m = 1 takes the table's Ã as it is (2e-6, as the slab without labels); 0 < m < 1 undoes and
  // redoes the correction in float, whose cancellation in 1 − (1 − Ã)^(1/r) costs up to ~1e-5.
  const LabelMap map = makeLabels(box(), [](int, int, int) { return 3; });
  const glm::dvec3 colour{0.2, 0.4, 0.8};
  for (const double m : {1.0, 0.5}) {
    LabelTable table;
    table.entries[3] = entry(colour, m);
    const double expected = 1.0 - std::pow(1.0 - m * kAlpha, 40.0);
    const double tolerance = m == 1.0 ? 2e-6 : 1e-5;
    for (const Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
      for (const double step : {0.3, 0.7, 1.0, 1.7, 3.0}) {
        RenderSettings s;
        s.step = step;
        s.compositing = order;
        s.earlyTermination = false;
        const glm::dvec4 got =
            centre(renderLabelled(box(), map, table, flatTf(), s, axisCamera(), 16, 16));
        SCOPED_TRACE("m " + std::to_string(m) + ", step " + std::to_string(step));
        EXPECT_NEAR(got.a, expected, tolerance);
        for (int c = 0; c < 3; ++c) {
          EXPECT_NEAR(got[c], colour[c] * expected, tolerance);
        }
      }
    }
  }
}

TEST_F(Labels, ALabelWithoutColourKeepsTheTfsAndMOneChangesNothing) {
  const LabelMap map = makeLabels(box(), [](int, int, int) { return 1; });
  LabelTable table;
  table.entries[1] = entry(std::nullopt, 0.25);
  RenderSettings s;
  s.earlyTermination = false;
  const double expected = 1.0 - std::pow(1.0 - 0.25 * kAlpha, 40.0);
  const glm::dvec4 got =
      centre(renderLabelled(box(), map, table, flatTf(), s, axisCamera(), 16, 16));
  EXPECT_NEAR(got.a, expected, 2e-6);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(got[c], kTfColour[c] * expected, 2e-6);
  }
  // m = 1 without a colour, and mode off, are the TF alone, bit for bit.
  const Image plain = render(box(), flatTf(), s, axisCamera(), 16, 16);
  table.entries[1] = entry(std::nullopt, 1.0);
  EXPECT_EQ(maxAbsDiff(plain, renderLabelled(box(), map, table, flatTf(), s, axisCamera(), 16, 16)),
            0.0);
  table.entries[1] = entry(glm::dvec3(1, 0, 0), 0.0, false);
  EXPECT_EQ(maxAbsDiff(plain, renderLabelled(box(), map, table, flatTf(), s, axisCamera(), 16, 16,
                                             LabelMode::Off)),
            0.0);
}

TEST_F(Labels, AHiddenLabelAndLabelZeroAreTransparent) {
  RenderSettings s;
  s.background = {0.1, 0.2, 0.3};
  for (const bool hiddenByFlag : {true, false}) {
    // Label 7 hidden by its flag; or label 0, which is hidden unless the table shows it.
    const int id = hiddenByFlag ? 7 : 0;
    const LabelMap map = makeLabels(box(), [id](int, int, int) { return id; });
    LabelTable table;
    if (hiddenByFlag) {
      table.entries[7] = entry(glm::dvec3(1, 0, 0), 1.0, false);
    }
    table = completeLabelTable(table, map);
    const Image img = renderLabelled(box(), map, table, flatTf(), s, axisCamera(), 16, 16);
    for (int j = 0; j < 16; ++j) {
      for (int i = 0; i < 16; ++i) {
        ASSERT_EQ(img.at(i, j, 3), 0.0f) << "pixel " << i << "," << j;
        ASSERT_NEAR(img.at(i, j, 2), 0.3, 1e-7);
      }
    }
  }
}

TEST_F(Labels, TheBoundaryLiesHalfwayBetweenVoxelCentres) {
  // z < 20 label 1 (shown), z >= 20 label 2 (hidden): the central ray sees 20 voxels of the
  // 40, the boundary at z = 20 exactly, at every step whose samples avoid it.
  const LabelMap map = makeLabels(box(), [](int, int, int z) { return z < 20 ? 1 : 2; });
  LabelTable table;
  table.entries[1] = entry(std::nullopt, 1.0);
  table.entries[2] = entry(std::nullopt, 1.0, false);
  const double expected = 1.0 - std::pow(1.0 - kAlpha, 20.0);
  for (const double step : {1.0, 0.5, 0.25}) {
    RenderSettings s;
    s.step = step;
    s.earlyTermination = false;
    const glm::dvec4 got =
        centre(renderLabelled(box(), map, table, flatTf(), s, axisCamera(), 16, 16));
    EXPECT_NEAR(got.a, expected, 2e-6) << "step " << step;
  }
}

TEST_F(Labels, SixteenBitIdsFindTheirEntries) {
  // Ids past 255 take the 16-bit map and a table of several rows: ids 300 and 65535 (the
  // format's largest) shown in one colour, 257 hidden behind them; an id read one off would find
  // an entry this table lacks, and the TF's colour or no opacity.
  const LabelMap map =
      makeLabels(box(), [](int, int, int z) { return z < 10 ? 300 : (z < 20 ? 65535 : 257); });
  const glm::dvec3 colour{0.2, 0.4, 0.8};
  LabelTable table;
  table.entries[300] = entry(colour, 1.0);
  table.entries[65535] = entry(colour, 1.0);
  table.entries[257] = entry(glm::dvec3(1, 0, 0), 1.0, false);
  RenderSettings s;
  s.earlyTermination = false;
  const double expected = 1.0 - std::pow(1.0 - kAlpha, 20.0);
  const glm::dvec4 got =
      centre(renderLabelled(box(), map, table, flatTf(), s, axisCamera(), 16, 16));
  EXPECT_NEAR(got.a, expected, 2e-6);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(got[c], colour[c] * expected, 2e-6);
  }
}

namespace {
/// Marschner–Lobb cut into octants 0..7 by voxel position; the table gives them colours,
/// factors and a hidden one.
struct Octants {
  Volume volume = makeSynthetic("synthetic:marschner-lobb:24");
  LabelMap map = makeLabels(volume, [](int x, int y, int z) {
    return (x >= 12 ? 1 : 0) + (y >= 12 ? 2 : 0) + (z >= 12 ? 4 : 0);
  });
  LabelTable table = [] {
    LabelTable t;
    t.entries[0] = entry(std::nullopt, 1.0);  // shown: the TF's colour
    t.entries[1] = entry(glm::dvec3(1.0, 0.2, 0.2), 0.6);
    t.entries[2] = entry(glm::dvec3(0.2, 1.0, 0.2), 1.0);
    t.entries[3] = entry(glm::dvec3(0.2, 0.2, 1.0), 0.3);
    t.entries[4] = entry(std::nullopt, 0.5);
    t.entries[5] = entry(glm::dvec3(1.0, 1.0, 0.2), 1.0, false);
    t.entries[6] = entry(glm::dvec3(0.2, 1.0, 1.0), 0.9);
    t.entries[7] = entry(glm::dvec3(1.0, 0.2, 1.0), 0.0);
    return t;
  }();
};
}  // namespace

TEST_F(Labels, GpuMatchesTheCpuReference) {
  const Octants o;
  Camera cam;
  cam.azimuth = 40;
  cam.elevation = 25;
  for (const bool associated : {true, false}) {
    for (const Compositing order : {Compositing::FrontToBack, Compositing::BackToFront}) {
      RenderSettings s;
      s.earlyTermination = false;
      s.emptySpaceSkipping = false;
      s.associated = associated;
      s.compositing = order;
      s.step = 0.7;
      const Image gpu =
          renderLabelled(o.volume, o.map, o.table, marschnerLobbBand(), s, cam, 32, 32);
      double worst = 0.0;
      for (int j = 0; j < 32; ++j) {
        for (int i = 0; i < 32; ++i) {
          const glm::dvec4 r = referencePixel(o.volume, marschnerLobbBand(), s, cam, 32, 32, i, j,
                                              {&o.map, &o.table})
                                   .rgba;
          for (int c = 0; c < 4; ++c) {
            worst = std::max(worst, std::abs(r[c] - gpu.at(i, j, c)));
          }
        }
      }
      std::cout << "labels, " << (associated ? "associated" : "non-associated") << ", "
                << (order == Compositing::FrontToBack ? "front-to-back" : "back-to-front")
                << ": max |GPU - CPU| = " << worst << "\n";
      EXPECT_LE(worst, 2e-3);
    }
  }
}

TEST_F(Labels, SkippingOnAndOffGiveTheSameImage) {
  const Octants o;
  Camera cam;
  cam.azimuth = -30;
  cam.elevation = 35;
  RenderSettings s;
  s.emptySpaceSkipping = false;
  const Image all = renderLabelled(o.volume, o.map, o.table, marschnerLobbBand(), s, cam, 48, 48);
  s.emptySpaceSkipping = true;
  const Image skipped =
      renderLabelled(o.volume, o.map, o.table, marschnerLobbBand(), s, cam, 48, 48);
  EXPECT_GT(skipped.stats.samplesSkipped, 0u);
  EXPECT_LE(maxAbsDiff(all, skipped), 1e-6);
}

TEST_F(Labels, MipTakesTheLargestValueOfTheShownLabels) {
  // Values rise along z; the upper half (z >= 20) hidden: MIP along z shows the value at the
  // last shown voxel, not the box's largest.
  Volume v;
  v.dims = {4, 4, 40};
  v.type = VoxelType::UInt8;
  v.source = "ramp";
  v.data.resize(v.voxelCount());
  for (std::size_t i = 0; i < v.data.size(); ++i) {
    v.data[i] = static_cast<std::uint8_t>(i / 16 * 5);
  }
  v.updateRange();
  TransferFunction tf;
  tf.color = {{0.0, {0.0, 0.0, 0.0}}, {195.0, {1.0, 1.0, 1.0}}};
  tf.opacity = {{0.0, 1.0}, {195.0, 1.0}};
  const LabelMap map = makeLabels(v, [](int, int, int z) { return z < 20 ? 1 : 2; });
  LabelTable table;
  table.entries[1] = entry(std::nullopt, 1.0);
  table.entries[2] = entry(std::nullopt, 1.0, false);
  RenderSettings s;
  s.mode = RenderMode::MaximumIntensity;
  const Image img = renderLabelled(v, map, table, tf, s, axisCamera(), 16, 16);
  // The largest shown sample lies in voxel 19 (value 95), interpolated toward voxel 20 (100)
  // by at most half a voxel: between 95 and 97.5, far below the box's 195.
  const double r = img.at(8, 8, 0) * 195.0;
  EXPECT_GE(r, 95.0 - 1e-3);
  EXPECT_LE(r, 97.5 + 1e-3);
  EXPECT_NEAR(img.at(8, 8, 3), 1.0, 1e-6);
}

TEST_F(Labels, ShadowsSeeTheLabelsAsTheCpuReferenceDoes) {
  // Exact shadows: each sample's shadow ray is classified by label too (a hidden label casts no
  // shadow, a faint one a faint shadow), as the reference marches it.
  const Octants o;
  RenderSettings s;
  s.shadows.enabled = true;
  s.shadows.mode = ShadowMode::Exact;
  s.step = 1.0;
  s.earlyTermination = false;
  s.emptySpaceSkipping = false;
  Camera cam;
  cam.azimuth = 20;
  const Image gpu = renderLabelled(o.volume, o.map, o.table, marschnerLobbBand(), s, cam, 16, 16);
  double worst = 0.0;
  for (int j = 0; j < 16; ++j) {
    for (int i = 0; i < 16; ++i) {
      const glm::dvec4 r =
          referencePixel(o.volume, marschnerLobbBand(), s, cam, 16, 16, i, j, {&o.map, &o.table})
              .rgba;
      for (int c = 0; c < 4; ++c) {
        worst = std::max(worst, std::abs(r[c] - gpu.at(i, j, c)));
      }
    }
  }
  std::cout << "labels with exact shadows: max |GPU - CPU| = " << worst << "\n";
  EXPECT_LE(worst, 2e-3);
}

TEST_F(Labels, TheProbesPixelIsTheRenderedOneWithLabels) {
  // The ray inspector's CPU march knows the labels as the shader does: its pixel is the GPU's,
  // in mask mode with skipping, MIP and pre-integration, and each sample names its label.
  const Octants o;
  Camera cam;
  cam.azimuth = 35;
  cam.elevation = -20;
  for (int k = 0; k < 3; ++k) {
    RenderSettings s;
    s.mode = k == 1 ? RenderMode::MaximumIntensity : RenderMode::Composite;
    s.classification = k == 2 ? Classification::PreIntegrated : Classification::Post;
    const Image gpu = renderLabelled(o.volume, o.map, o.table, marschnerLobbBand(), s, cam, 24, 24);
    caster_->setLabels(o.map);  // the caster's blocks, as the inspector takes them
    double worst = 0.0;
    int labelled = 0;
    for (int j = 1; j < 24; j += 3) {
      for (int i = 1; i < 24; i += 3) {
        ProbeRequest req{24, 24, i, j};
        req.integralStep = 0.0;
        req.labels = &o.map;
        req.labelTable = &o.table;
        const ProbeResult p =
            probeRay(o.volume, marschnerLobbBand(), s, cam, req, caster_->blocks());
        for (const ProbeSample& smp : p.samples) {
          labelled += smp.label >= 0 ? 1 : 0;
        }
        for (int c = 0; c < 4; ++c) {
          worst = std::max(worst, std::abs(p.pixel[c] - gpu.at(i, j, c)));
        }
      }
    }
    caster_->clearLabels();
    std::cout << "probe with labels, case " << k << ": max |probe - GPU| = " << worst << "\n";
    EXPECT_GT(labelled, 0);
    EXPECT_LE(worst, 1e-5) << "case " << k;
  }
}
