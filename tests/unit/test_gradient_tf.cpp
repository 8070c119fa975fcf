// The 2D classification's model without GL (docs/contract.md §6): widgets, γ, the union rule, the
// 2D table, preset version 2, and the block gradient bounds that keep skipping exact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include "renderer/core/error.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/tf/tf_formats.h"
#include "renderer/render/empty_space.h"
#include "renderer/tf/tf_blend.h"
#include "renderer/volume/synthetic.h"

using namespace tfs;
using nlohmann::json;

namespace {

TransferFunction flat(double alpha, glm::dvec3 rgb) {
  TransferFunction tf;
  tf.color = {{0.0, rgb}};
  tf.opacity = {{0.0, alpha}};
  return tf;
}

TfWidget rect(double v0, double v1, double g0, double g1, glm::dvec3 rgb, double alpha) {
  TfWidget w;
  w.v0 = v0;
  w.v1 = v1;
  w.g0 = g0;
  w.g1 = g1;
  w.rgb = rgb;
  w.alpha = alpha;
  return w;
}

std::string errorOf(const json& doc) {
  try {
    presetFromJson(doc, "p.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

json v2(json widgets) {
  return {{"format", kPresetFormat},
          {"version", 2},
          {"color", {{{"x", 0}, {"rgb", {1, 1, 1}}}}},
          {"opacity", {{{"x", 0}, {"alpha", 0}}}},
          {"widgets", std::move(widgets)}};
}

}  // namespace

TEST(GradientModel, WidgetShapesFollowTheirFormulas) {
  TfWidget t;
  t.shape = WidgetShape::Triangle;
  t.c = 100.0;
  t.w = 20.0;
  t.g0 = 10.0;
  t.g1 = 40.0;
  t.alpha = 0.8;
  // At g = 20 the half width is 10: half way out, half the peak.
  EXPECT_DOUBLE_EQ(t.opacityAt(105.0, 20.0), 0.4);
  EXPECT_DOUBLE_EQ(t.opacityAt(100.0, 40.0), 0.8);
  EXPECT_DOUBLE_EQ(t.opacityAt(111.0, 20.0), 0.0);  // outside the half width at that g
  EXPECT_DOUBLE_EQ(t.opacityAt(100.0, 5.0), 0.0);   // below g0
  EXPECT_DOUBLE_EQ(t.opacityAt(100.0, 41.0), 0.0);  // above g1
  TfWidget g;
  g.shape = WidgetShape::Gaussian;
  g.cv = 10.0;
  g.cg = 5.0;
  g.sv = 2.0;
  g.sg = 1.0;
  g.alpha = 0.5;
  EXPECT_DOUBLE_EQ(g.opacityAt(10.0, 5.0), 0.5);
  EXPECT_NEAR(g.opacityAt(12.0, 6.0), 0.5 * std::exp(-1.0), 1e-15);
  const TfWidget r = rect(0, 10, 1, 2, glm::dvec3(1), 0.3);
  EXPECT_DOUBLE_EQ(r.opacityAt(5, 1.5), 0.3);
  EXPECT_DOUBLE_EQ(r.opacityAt(5, 2.5), 0.0);
  EXPECT_DOUBLE_EQ(r.opacityAt(11, 1.5), 0.0);
}

TEST(GradientModel, TheUnionRuleMixesColoursByOpacity) {
  const glm::dvec3 c1(0.0, 0.0, 1.0);
  const glm::dvec3 cw(1.0, 0.0, 0.0);
  TransferFunction tf = flat(0.2, c1);
  tf.gradientOpacity = {{0.0, 0.0}, {10.0, 1.0}};
  tf.widgets = {rect(0, 10, 0, 100, cw, 0.6)};
  // γ(5) = 0.5: α1 = 0.1; α = 1 - 0.9·0.4 = 0.64; Ĉ = (0.1·c1 + 0.6·cw) / 0.7.
  const glm::dvec4 s = tf.sample2D(5.0, 5.0);
  EXPECT_NEAR(s.a, 0.64, 1e-15);
  EXPECT_NEAR(s.r, 0.6 / 0.7, 1e-15);
  EXPECT_NEAR(s.b, 0.1 / 0.7, 1e-15);
  // Where every term is 0, the 1D colour.
  const glm::dvec4 none = tf.sample2D(50.0, 0.0);
  EXPECT_EQ(none.a, 0.0);
  EXPECT_EQ(glm::dvec3(none), c1);
  // Without γ and widgets, sample2D is sample().
  const TransferFunction plain = flat(0.3, c1);
  EXPECT_FALSE(plain.usesGradient());
  EXPECT_EQ(plain.sample2D(1.0, 123.0), plain.sample(1.0));
}

TEST(GradientModel, TheTwoDimensionalTableIsCorrectedAndAssociatedPerEntry) {
  TransferFunction tf = flat(0.0, glm::dvec3(1.0));
  tf.widgets = {rect(-1e9, 1e9, 2.0, 4.0, glm::dvec3(0.5, 1.0, 0.25), 0.3)};
  BakeSettings bake;
  bake.step = 0.5;
  bake.referenceStep = 1.0;
  const BakedTable2D t = tf.bake2D(8, 5, 0.0, 7.0, 8.0, bake, 0.0, 7.0);
  ASSERT_EQ(t.rgba.size(), 8u * 5u * 4u);
  // Rows g = 0, 2, 4, 6, 8: rows 1 and 2 inside the rectangle.
  const double a = 1.0 - std::pow(0.7, 0.5);
  for (int j = 0; j < 5; ++j) {
    const float* e = t.rgba.data() + (static_cast<std::size_t>(j) * 8 + 3) * 4;
    const double want = j == 1 || j == 2 ? a : 0.0;
    EXPECT_NEAR(e[3], want, 1e-7) << "row " << j;
    EXPECT_NEAR(e[0], 0.5 * want, 1e-7) << "row " << j;
    EXPECT_NEAR(e[2], 0.25 * want, 1e-7) << "row " << j;
  }
}

TEST(GradientModel, BadWidgetsAndCurvesAreNamedByTheirPath) {
  TransferFunction tf = flat(0.1, glm::dvec3(1.0));
  tf.widgets = {rect(5, 4, 0, 1, glm::dvec3(1), 0.5)};
  EXPECT_THROW(tf.validate("t"), InputError);
  try {
    tf.validate("t");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("widgets[0].v1"), std::string::npos) << e.what();
  }
  tf.widgets = {};
  tf.gradientOpacity = {{5.0, 0.5}, {5.0, 1.0}};
  try {
    tf.validate("t");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gradientOpacity[1].g"), std::string::npos) << e.what();
  }
}

TEST(PresetV2, RoundTripsWidgetsAndGradientOpacity) {
  TransferFunction tf = flat(0.1, glm::dvec3(0.5));
  tf.name = "two";
  tf.gradientOpacity = {{0.0, 0.0}, {150.0, 1.0}};
  tf.widgets = {rect(-100, 50, 20, 400, glm::dvec3(1, 0.8, 0.6), 0.4)};
  TfWidget t;
  t.shape = WidgetShape::Triangle;
  t.c = 300;
  t.w = 80;
  t.g0 = 10;
  t.g1 = 500;
  t.rgb = {1, 1, 0.9};
  t.alpha = 0.7;
  TfWidget g;
  g.shape = WidgetShape::Gaussian;
  g.cv = 40;
  g.cg = 60;
  g.sv = 10;
  g.sg = 20;
  g.rgb = {0.2, 0.3, 0.4};
  g.alpha = 0.2;
  tf.widgets.push_back(t);
  tf.widgets.push_back(g);
  const json doc = presetToJson(tf);
  EXPECT_EQ(doc["version"], 2);
  EXPECT_EQ(doc["widgets"][1]["type"], "triangle");
  EXPECT_EQ(doc["widgets"][2]["sg"], 20);
  const TransferFunction back = presetFromJson(doc, "two.json");
  EXPECT_TRUE(back.sameContent(tf));
  // A TF without them stays version 1, which every reader of version 1 takes.
  EXPECT_EQ(presetToJson(flat(0.1, glm::dvec3(0.5)))["version"], 1);
}

TEST(PresetV2, ErrorsNameTheFileAndTheJsonPath) {
  EXPECT_NE(errorOf(v2({{{"type", "hexagon"}}})).find("p.json: widgets[0].type"),
            std::string::npos);
  EXPECT_NE(errorOf(v2({{{"type", "rectangle"},
                         {"v0", 0},
                         {"v1", 1},
                         {"g0", 0},
                         {"rgb", {1, 1, 1}},
                         {"alpha", 0.5}}}))
                .find("widgets[0]: missing key \"g1\""),
            std::string::npos);
  EXPECT_NE(errorOf(v2({{{"type", "gaussian"},
                         {"cv", 0},
                         {"cg", 1},
                         {"sv", 0},
                         {"sg", 1},
                         {"rgb", {1, 1, 1}},
                         {"alpha", 0.5}}}))
                .find("widgets[0].sv"),
            std::string::npos);
  EXPECT_NE(errorOf(v2({{{"type", "triangle"},
                         {"c", 0},
                         {"w", 1},
                         {"g0", 0},
                         {"g1", 1},
                         {"rgb", {1, 1}},
                         {"alpha", 0.5}}}))
                .find("widgets[0].rgb"),
            std::string::npos);
  json bad = v2(json::array());
  bad["gradientOpacity"] = {{{"g", 0}, {"factor", 1.5}}};
  EXPECT_NE(errorOf(bad).find("gradientOpacity[0].factor"), std::string::npos) << errorOf(bad);
  bad["version"] = 3;
  EXPECT_NE(errorOf(bad).find("versions 1 and 2"), std::string::npos) << errorOf(bad);
}

TEST(PresetV2, AVersionOneFileKeepsAWidgetsKeyAsSomeoneElses) {
  json doc = v2({{{"type", "rectangle"},
                  {"v0", 0},
                  {"v1", 1},
                  {"g0", 0},
                  {"g1", 1},
                  {"rgb", {1, 1, 1}},
                  {"alpha", 0.5}}});
  doc["version"] = 1;
  const TransferFunction tf = presetFromJson(doc, "one.json");
  EXPECT_FALSE(tf.usesGradient());
  ASSERT_EQ(tf.extra.count("widgets"), 1u);
  EXPECT_EQ(presetToJson(tf)["widgets"], doc["widgets"]);
}

TEST(BlockGradients, EverySamplesGradientLiesWithinItsBlocksBounds) {
  // Random samples of the Marschner-Lobb volume (anisotropic spacing): g from the same central
  // differences the GPU takes, against the block that holds the sample.
  Volume v = makeSynthetic("synthetic:marschner-lobb:20");
  v.spacing = {0.7, 1.0, 1.6};
  const BlockRanges r = computeBlockRanges(v);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double tightest = 1e9;
  for (int k = 0; k < 20000; ++k) {
    const glm::dvec3 tc(u(rng), u(rng), u(rng));
    const double g = glm::length(sampleGradient(v, tc));
    std::array<int, 3> b{};
    for (int a = 0; a < 3; ++a) {
      b[static_cast<std::size_t>(a)] =
          std::min(static_cast<int>(tc[a] * v.dims[static_cast<std::size_t>(a)]) / 8,
                   r.blocks[static_cast<std::size_t>(a)] - 1);
    }
    const std::size_t i =
        (static_cast<std::size_t>(b[2]) * r.blocks[1] + b[1]) * r.blocks[0] + b[0];
    ASSERT_LE(g, r.gradMax[i] * (1 + 1e-6) + 1e-9) << "sample " << k;
    ASSERT_GE(g, r.gradMin[i] * (1 - 1e-6) - 1e-9) << "sample " << k;
    ASSERT_LE(g, r.gradientMax * (1 + 1e-6));
    tightest = std::min(tightest, r.gradMax[i] - g);
  }
  EXPECT_LT(tightest, 0.05 * r.gradientMax) << "the bound is loose everywhere";
}

TEST(SlicerGradientOpacity, ACurveThatChangesSomethingIsImportedAsGamma) {
  const std::string presets = std::string(TFS_TF_FIXTURES) + "/slicer-presets.xml";
  // "10 0 1 0 1 46.96 0.1 128.36 1 255 1": a dip to 0.1 at g = 47 per mm (the repeated 0 is a
  // step, as in VTK).
  const TransferFunction skull = loadAnyTransferFunction(presets + "#uCT-Skull");
  ASSERT_TRUE(skull.usesGradient());
  EXPECT_NEAR(skull.gradientFactor(46.9644546508789), 0.1, 1e-9);
  EXPECT_NEAR(skull.gradientFactor(0.0), 1.0, 1e-9);
  EXPECT_NEAR(skull.gradientFactor(300.0), 1.0, 1e-9);
  // "4 0 1 255 1" and US-Fetal's curve, 1 at every g >= 0: nothing to carry, the TF stays 1D.
  EXPECT_FALSE(loadAnyTransferFunction(presets + "#CT-AAA").usesGradient());
  EXPECT_FALSE(loadAnyTransferFunction(presets + "#US-Fetal").usesGradient());
  EXPECT_FALSE(loadAnyTransferFunction(std::string(TFS_TF_FIXTURES) + "/slicer-VolumeProperty.vp")
                   .usesGradient());
}

TEST(SlicerGradientOpacity, AVpFileCarriesItsLineEight) {
  const std::string path = std::string(TFS_TEST_OUTPUT_DIR) + "/gradient.vp";
  {
    std::ofstream out(path);
    out << "1\n1\n0.2\n0.7\n0.3\n20\n4 0 0 100 1\n4 0 0 200 1\n8 0 0 0 0 100 1 1 1\n";
  }
  const TransferFunction tf = loadAnyTransferFunction(path);
  ASSERT_EQ(tf.gradientOpacity.size(), 2u);
  EXPECT_DOUBLE_EQ(tf.gradientFactor(50.0), 0.25);
  {
    std::ofstream out(path);
    out << "1\n1\n0.2\n0.7\n0.3\n20\n4 0 0 100 1\n3 0 0 200\n8 0 0 0 0 100 1 1 1\n";
  }
  try {
    loadAnyTransferFunction(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gradient.vp: line 8: gradientOpacity"), std::string::npos)
        << e.what();
  }
}

TEST(PresetV2, AScenesTransferFunctionCarriesItsWidgets) {
  Scene scene;
  scene.volume.path = "synthetic:marschner-lobb:32";
  TransferFunction tf = flat(0.1, glm::dvec3(0.5));
  tf.widgets = {rect(10, 60, 2, 9, glm::dvec3(1, 0, 0), 0.4)};
  tf.gradientOpacity = {{0.0, 0.5}, {10.0, 1.0}};
  scene.tf = tf;
  const json doc = sceneToJson(scene);
  EXPECT_EQ(doc["transferFunction"]["version"], 2);
  const Scene back = sceneFromJson(doc, "s.scene.json");
  ASSERT_TRUE(back.tf.has_value());
  EXPECT_TRUE(back.tf->sameContent(tf));
  // An embedded preset may leave the header out: its widgets still load (as version 2).
  json bare = doc;
  bare["transferFunction"].erase("format");
  bare["transferFunction"].erase("version");
  EXPECT_EQ(sceneFromJson(bare, "s.scene.json").tf->widgets.size(), 1u);
}

TEST(BlockGradients, GradientsBeyondTheFloatRangeAreInfiniteAndBoundNothing) {
  // ±3e38 a voxel apart at a spacing of 1e-30 mm: differences no float (nor int) holds.
  Volume v;
  v.dims = {3, 2, 2};
  v.spacing = {1e-30, 1.0, 1.0};
  v.type = VoxelType::Float32;
  const float values[12] = {-3e38f, 3e38f,  -3e38f, 1.0f, 2.0f, 3.0f,
                            3e38f,  -3e38f, 0.0f,   5.0f, 6.0f, 7.0f};
  v.data.resize(sizeof values);
  std::memcpy(v.data.data(), values, sizeof values);
  v.updateRange();
  const BlockRanges r = computeBlockRanges(v);
  EXPECT_TRUE(std::isfinite(r.gradientMax));
  const JointHistogram h = computeJointHistogram(v, 16, 8, r.gradientMax);
  std::uint64_t total = 0;
  for (const auto c : h.counts) {
    total += c;
  }
  EXPECT_LE(total, 12u);
}

namespace {
std::string write2dt(const std::string& name, const std::string& text) {
  std::string path = std::string(TFS_TEST_OUTPUT_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}
std::string importErrorOf(const std::string& path, double gradientMax) {
  try {
    importTransferFunctions(path, {0, 0, 0}, gradientMax);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

// ImageVis3D's layout (Tuvok's TransferFunction2D): canvas size, the 1D TF, then swatches in
// normalized (value, gradient) coordinates, gradient 1 being the volume's largest.
TEST(ImageVis3D2dt, ABoxSwatchIsARectangleOverTheVolumesGradientRange) {
  const std::string path = write2dt("box.2dt",
                                    "256 128\n"
                                    "2\n0 0 0 0\n1 1 1 0.25\n"
                                    "2\n"
                                    "0\n4\n0.25 0.1\n0.5 0.1\n0.5 0.6\n0.25 0.6\n"
                                    "0.25 0.1 0.5 0.1\n2\n0  1 0.5 0 0.8\n1  1 0.5 0 0.8\n"
                                    "1\n3\n0.7 0.2\n0.9 0.2\n0.8 0.5\n"
                                    "0.8 0.3 0.8 0.4\n2\n0  0 0 1 0.6\n1  0 0 1 0\n");
  const TfImport imp = importTransferFunctions(path, {0, 0, 0}, 1000.0);
  EXPECT_EQ(imp.format, "imagevis3d-2dt");
  const TransferFunction& tf = imp.tfs.front();
  EXPECT_EQ(tf.space, TfSpace::Normalized);
  EXPECT_DOUBLE_EQ(tf.sampleOpacity(1.0), 0.25);  // the 1D part, over every gradient
  ASSERT_EQ(tf.widgets.size(), 2u);
  const TfWidget& box = tf.widgets[0];
  EXPECT_EQ(box.shape, WidgetShape::Rectangle);
  EXPECT_DOUBLE_EQ(box.v0, 0.25);
  EXPECT_DOUBLE_EQ(box.v1, 0.5);
  EXPECT_DOUBLE_EQ(box.g0, 100.0);
  EXPECT_DOUBLE_EQ(box.g1, 600.0);
  EXPECT_DOUBLE_EQ(box.alpha, 0.8);
  EXPECT_EQ(box.rgb, glm::dvec3(1.0, 0.5, 0.0));
  // The radial swatch: a Gaussian at its centre, σ half its radius (0.1 of 128 pixels = 12.8).
  const TfWidget& blob = tf.widgets[1];
  EXPECT_EQ(blob.shape, WidgetShape::Gaussian);
  EXPECT_DOUBLE_EQ(blob.cv, 0.8);
  EXPECT_DOUBLE_EQ(blob.cg, 300.0);
  EXPECT_NEAR(blob.sv, 6.4 / 256.0, 1e-12);
  EXPECT_NEAR(blob.sg, 0.05 * 1000.0, 1e-9);
  EXPECT_DOUBLE_EQ(blob.alpha, 0.6);
  // What was approximated is said: the Gaussian and the painter's order against the union.
  std::string all;
  for (const std::string& w : imp.warnings) {
    all += w + "\n";
  }
  EXPECT_NE(all.find("swatch 1: a radial swatch, approximated by a Gaussian"), std::string::npos)
      << all;
  EXPECT_NE(all.find("united"), std::string::npos) << all;
  EXPECT_EQ(all.find("swatch 0"), std::string::npos) << all;  // the box is exact
}

TEST(ImageVis3D2dt, TheOlderLayoutWithoutRadialFlagsReadsToo) {
  const std::string path = write2dt("old.2dt",
                                    "64 64\n1\n0 0 0 0\n1\n"
                                    "3\n0.1 0\n0.3 0\n0.2 0.5\n"
                                    "0.1 0 0.3 0\n3\n0  1 1 1 0\n0.5  1 1 1 0.5\n1  1 1 1 0\n");
  const TfImport imp = importTransferFunctions(path, {0, 0, 0}, 10.0);
  ASSERT_EQ(imp.tfs.front().widgets.size(), 1u);
  const TfWidget& w = imp.tfs.front().widgets[0];
  EXPECT_EQ(w.shape, WidgetShape::Rectangle);  // a triangle, by its bounding rectangle
  EXPECT_DOUBLE_EQ(w.v0, 0.1);
  EXPECT_DOUBLE_EQ(w.v1, 0.3);
  EXPECT_DOUBLE_EQ(w.g1, 5.0);
  EXPECT_DOUBLE_EQ(w.alpha, 0.5);
  ASSERT_EQ(imp.warnings.size(), 2u);
  EXPECT_NE(imp.warnings[0].find("bounding rectangle"), std::string::npos) << imp.warnings[0];
  EXPECT_NE(imp.warnings[1].find("one colour at its peak"), std::string::npos) << imp.warnings[1];
}

TEST(ImageVis3D2dt, BadFilesNameTheFileAndWhatIsWrong) {
  const std::string swatch = "0\n4\n0 0\n1 0\n1 1\n0 1\n0 0 1 0\n1\n0 1 1 1 1\n";
  const std::string good = write2dt("good.2dt", "8 8\n0\n1\n" + swatch);
  EXPECT_NE(importErrorOf(good, 0.0).find("good.2dt: an ImageVis3D 2D TF's gradient axis"),
            std::string::npos)
      << "without the volume's gradients there is no g axis";
  EXPECT_EQ(importErrorOf(good, 5.0), "(no error)");
  auto expectError = [](const std::string& name, const std::string& text, const std::string& part) {
    const std::string msg = importErrorOf(write2dt(name, text), 5.0);
    EXPECT_NE(msg.find(name + ": " + part), std::string::npos) << name << ": " << msg;
  };
  expectError("cut.2dt", "8 8\n0\n1\n0\n4\n0 0\n1 0\n", "the swatch count 1 is not a count");
  expectError("count.2dt", "8 8\n1e300\n", "the 1D TF's number of entries 1e+300");
  expectError("size.2dt", "0 8\n0\n0\n", "line 1: expected the canvas size");
  expectError("flag.2dt", "8 8\n0\n1\n7\n" + swatch.substr(2), "swatch 0: radial flag 7");
  expectError("word.2dt", "8 8\nzero\n", "'zero' is not a number");
  expectError("nan.2dt", "8 8\n0\n1\n0\n4\n0 0\n1 nan\n1 1\n0 1\n0 0 1 0\n1\n0 1 1 1 1\n",
              "swatch 0 point 1: nan is not a finite number");
  expectError("more.2dt", "8 8\n0\n1\n" + swatch + "3\n", "numbers left over");
}

TEST(PresetV1, AnotherProgramsWidgetsKeyNeverReachesTheModel) {
  // A version-1 file's "widgets" is not ours: kept for saving, never classified. Blended with a
  // version-2 TF (gradient opacity, no widgets), the frame's TF is written as version 2, where
  // "widgets" means ours: it must not come back as a widget there.
  json doc = {{"format", kPresetFormat},
              {"version", 1},
              {"color", {{{"x", 0}, {"rgb", {1, 1, 1}}}}},
              {"opacity", {{{"x", 0}, {"alpha", 0.1}}}},
              {"widgets",
               {{{"type", "rectangle"},
                 {"v0", 0},
                 {"v1", 1},
                 {"g0", 0},
                 {"g1", 1e9},
                 {"rgb", {1, 0, 0}},
                 {"alpha", 1}}}}};
  const TransferFunction foreign = presetFromJson(doc, "v1.json");
  EXPECT_TRUE(foreign.widgets.empty());
  ASSERT_EQ(foreign.extra.count("widgets"), 1u);
  EXPECT_EQ(presetToJson(foreign)["version"], 1);
  EXPECT_TRUE(presetToJson(foreign).contains("widgets")) << "kept for saving as version 1";
  TransferFunction gradient = flat(0.1, glm::dvec3(1.0));
  gradient.gradientOpacity = {{0.0, 0.5}, {10.0, 1.0}};
  for (const double u : {0.0, 0.5}) {
    const TransferFunction blend = blendTransferFunctions(foreign, gradient, u, 0.0, 1.0);
    const json written = presetToJson(blend);
    const TransferFunction back = presetFromJson(written, "frame.json");
    EXPECT_TRUE(back.widgets.empty()) << "u = " << u << ": " << written.dump();
    EXPECT_DOUBLE_EQ(back.sample2D(0.5, 5.0).a, blend.sample2D(0.5, 5.0).a) << "u = " << u;
  }
}

TEST(GradientModel, TheBakeVisitsOnlyCoveredEntriesAndEqualsTheUnionEverywhere) {
  // Many small widgets of every shape, some past the table's edges: each entry of the bake is
  // sample2D's union there (the bake skips the entries a widget cannot reach, nothing more).
  TransferFunction tf = flat(0.05, glm::dvec3(0.2, 0.4, 0.6));
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  for (int k = 0; k < 60; ++k) {
    TfWidget w;
    w.shape = k % 3 == 0   ? WidgetShape::Rectangle
              : k % 3 == 1 ? WidgetShape::Triangle
                           : WidgetShape::Gaussian;
    w.v0 = u(random);
    w.v1 = w.v0 + 0.01 + 0.1 * std::abs(u(random));
    w.g0 = 10.0 * std::abs(u(random));
    w.g1 = w.g0 + 0.5 + 3.0 * std::abs(u(random));
    w.c = u(random);
    w.w = 0.01 + 0.05 * std::abs(u(random));
    w.cv = u(random);
    w.cg = 10.0 * std::abs(u(random));
    w.sv = 0.005 + 0.02 * std::abs(u(random));
    w.sg = 0.1 + std::abs(u(random));
    w.rgb = glm::dvec3(std::abs(u(random)) / 1.2, 0.5, 1.0 - std::abs(u(random)) / 1.2);
    w.alpha = 0.2 + 0.6 * std::abs(u(random)) / 1.2;
    tf.widgets.push_back(w);
  }
  tf.validate("random");
  BakeSettings raw;
  raw.opacityCorrection = false;
  raw.associated = false;
  const int nv = 257;
  const int ng = 65;
  const double gHi = 12.0;
  const BakedTable2D t = tf.bake2D(nv, ng, 0.0, 1.0, gHi, raw, 0.0, 1.0);
  double worst = 0.0;
  for (int j = 0; j < ng; ++j) {
    for (int i = 0; i < nv; ++i) {
      const double x = static_cast<double>(i) / (nv - 1);
      const double g = gHi * static_cast<double>(j) / (ng - 1);
      const glm::dvec4 want = tf.sample2D(x, g);
      const float* e = t.rgba.data() + (static_cast<std::size_t>(j) * nv + i) * 4;
      worst = std::max(worst, std::abs(e[3] - want.a));
      if (want.a > 0.0) {
        for (int c = 0; c < 3; ++c) {
          worst = std::max(worst, std::abs(e[c] - want[c]));
        }
      }
    }
  }
  EXPECT_LT(worst, 1e-6) << "float rounding only";
  // More than a TF may hold is refused, naming the count.
  tf.widgets.resize(kMaxWidgets + 1, tf.widgets.front());
  try {
    tf.validate("many.json");
    FAIL() << "257 widgets validated";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("many.json: widgets: 257 widgets; a TF holds at most 256"),
              std::string::npos)
        << e.what();
  }
}
