// TF interchange: the files of ParaView, Slicer, Inviwo, Voreen and ImageVis3D in tests/fixtures/tf
// (their origins in its README), round trips through small files written here, and errors.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/core/error.h"
#include "renderer/formats/tf/tf_formats.h"
#include "test_support.h"

using namespace tfs;
using tfs::test::messageOf;
namespace fs = std::filesystem;

namespace {
std::string fixture(const std::string& name) { return std::string(TFS_TF_FIXTURES) + "/" + name; }

void expectContains(const std::string& msg, const std::string& part) {
  EXPECT_NE(msg.find(part), std::string::npos) << "message: " << msg << "\nexpected: " << part;
}

void expectSameSamples(const TransferFunction& a, const TransferFunction& b, double lo, double hi,
                       double tol) {
  for (int i = 0; i <= 50; ++i) {
    const double v = lo + (hi - lo) * i / 50.0;
    const glm::dvec4 sa = a.sample(a.toTfX(v, lo, hi));
    const glm::dvec4 sb = b.sample(b.toTfX(v, lo, hi));
    for (int c = 0; c < 4; ++c) {
      EXPECT_NEAR(sa[c], sb[c], tol) << "value " << v << " channel " << c;
    }
  }
}
}  // namespace

TEST(TfFixtures, EveryParaViewMapImports) {
  const TfImport imp = importTransferFunctions(fixture("paraview-ColorMaps.json"));
  EXPECT_EQ(imp.format, "paraview");
  EXPECT_EQ(imp.tfs.size(), 199u);  // README: 199 maps, indexed ones included
  int indexed = 0;
  for (const auto& w : imp.warnings) {
    indexed += w.find("indexed") != std::string::npos ? 1 : 0;
  }
  EXPECT_GT(indexed, 0);
  for (const auto& tf : imp.tfs) {
    EXPECT_NO_THROW(tf.validate(tf.name));
  }
  const TransferFunction v = loadAnyTransferFunction(fixture("paraview-ColorMaps.json#Viridis"));
  EXPECT_EQ(v.space, TfSpace::Normalized);
  EXPECT_NEAR(v.sampleColor(0.0).r, 0.267, 0.01);  // viridis starts dark purple
}

TEST(TfFixtures, EverySlicerPresetAndTheVpImport) {
  const TfImport presets = importTransferFunctions(fixture("slicer-presets.xml"));
  EXPECT_EQ(presets.tfs.size(), 31u);
  bool bone = false;
  for (const auto& tf : presets.tfs) {
    bone |= tf.name == "CT-Bone";
  }
  EXPECT_TRUE(bone);
  const TfImport vp = importTransferFunctions(fixture("slicer-VolumeProperty.vp"));
  ASSERT_EQ(vp.tfs.size(), 1u);
  // 8 -17 0 13 0 103 1 235 1: opacity 0 up to 13, 1 from 103.
  EXPECT_DOUBLE_EQ(vp.tfs[0].sampleOpacity(13.0), 0.0);
  EXPECT_DOUBLE_EQ(vp.tfs[0].sampleOpacity(150.0), 1.0);
  EXPECT_EQ(vp.tfs[0].space, TfSpace::Data);
}

TEST(TfFixtures, VoreenInviwoAndImageVis3D) {
  for (const char* f : {"voreen-rainbow.tfi", "voreen-bone.tfi", "voreen-split.tfi"}) {
    const TfImport imp = importTransferFunctions(fixture(f));
    EXPECT_EQ(imp.format, "voreen") << f;
    EXPECT_GT(imp.tfs[0].opacity.size(), 1u) << f;
  }
  const TfImport inviwo =
      importTransferFunctions(fixture("inviwo-turbo-like.itf"), {128, 128, 300});
  EXPECT_EQ(inviwo.format, "inviwo");
  EXPECT_DOUBLE_EQ(inviwo.tfs[0].referenceStep, 2.0);  // 300 / 150 voxels
  const TfImport c60 = importTransferFunctions(fixture("imagevis3d-c60.1dt"));
  EXPECT_EQ(c60.format, "imagevis3d-1dt");
  EXPECT_EQ(c60.tfs[0].opacity.size(), 256u);
}

TEST(TfRoundTrip, ParaViewJson) {
  const fs::path dir = test::scratchDir();
  TransferFunction tf;
  tf.name = "round";
  tf.color = {{-100.0, {0.1, 0.2, 0.3}}, {50.0, {0.9, 0.5, 0.1}}, {300.0, {1, 1, 1}}};
  tf.opacity = {{-100.0, 0.0}, {80.0, 0.4}, {300.0, 0.9}};
  test::writeText(dir / "a.json", exportParaViewJson(tf, -100.0, 300.0));
  const TransferFunction back = loadAnyTransferFunction((dir / "a.json").string());
  EXPECT_EQ(back.name, "round");
  // ParaView maps come back normalized over their own span, which here is the data range.
  expectSameSamples(tf, back, -100.0, 300.0, 1e-9);
}

TEST(TfRoundTrip, ParaViewMidpointAndSharpnessAreFollowed) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "m.json",
                  R"([{"Name": "shaped", "ColorSpace": "RGB", "RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1],
      "Points": [0, 0, 0.25, 0, 1, 1, 0.5, 0]}])");
  std::vector<std::string> warnings;
  const TransferFunction tf = loadAnyTransferFunction((dir / "m.json").string(), &warnings);
  // Midpoint 0.25: the curve reaches half its rise at a quarter of the segment.
  EXPECT_NEAR(tf.sampleOpacity(0.25), 0.5, 1e-9);
  ASSERT_FALSE(warnings.empty());
  expectContains(warnings[0], "midpoint/sharpness");
}

// ParaView stretches a map over the data when it applies it (our import does too); "use preset
// range" (--tf-range preset) puts its points back at the values the file gives, exactly.
TEST(TfRoundTrip, AParaViewMapAtItsPresetRangeKeepsItsValues) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "ct.json",
                  R"([{"Name": "ct", "ColorSpace": "RGB",
      "RGBPoints": [-200, 0, 0, 0, 100, 1, 0, 0, 300, 1, 1, 0, 600, 1, 1, 1],
      "Points": [-200, 0, 0.5, 0, 100, 0.1, 0.5, 0, 300, 0.6, 0.5, 0, 600, 0.9, 0.5, 0]}])");
  TransferFunction tf = loadAnyTransferFunction((dir / "ct.json").string(), nullptr);
  ASSERT_EQ(tf.space, TfSpace::Normalized) << "stretched to the data by default";
  // Over data -1000..3000 the point written at 100 lands where ParaView puts it by default.
  EXPECT_NEAR(tf.toDataX(tf.opacity[1].x, -1000.0, 3000.0), -1000.0 + 0.375 * 4000.0, 1e-9);
  ASSERT_TRUE(usePresetRange(tf));
  EXPECT_EQ(tf.space, TfSpace::Data);
  const double want[] = {-200.0, 100.0, 300.0, 600.0};
  ASSERT_EQ(tf.opacity.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(tf.opacity[i].x, want[i], 1e-9);
    EXPECT_NEAR(tf.color[i].x, want[i], 1e-9);
  }
  EXPECT_NEAR(tf.sampleOpacity(300.0), 0.6, 1e-12);
  EXPECT_FALSE(usePresetRange(tf)) << "once only: it is in data units now";
  TransferFunction ramp = TransferFunction::defaultRamp(0.0, 1.0);
  EXPECT_FALSE(usePresetRange(ramp)) << "a TF that is no stretched ParaView map stays";
}

// ParaView's cool-warm in its Diverging space: white half way, as ParaView shows it (0.865 per
// channel), not the grey-purple that linear RGB between the two ends gives; Lab likewise.
TEST(TfRoundTrip, ParaViewLabAndDivergingMapsFollowParaViewsCurve) {
  const fs::path dir = test::scratchDir();
  for (const char* space : {"Diverging", "Lab"}) {
    test::writeText(dir / "cw.json",
                    std::string(R"([{"Name": "cw", "ColorSpace": ")") + space +
                        R"(", "RGBPoints": [0, 0.23, 0.299, 0.754, 1, 0.706, 0.016, 0.15]}])");
    std::vector<std::string> warnings;
    const TransferFunction tf = loadAnyTransferFunction((dir / "cw.json").string(), &warnings);
    EXPECT_GT(tf.color.size(), 2u) << space << ": stops added";
    const glm::dvec3 mid = tf.sampleColor(0.5);
    const glm::dvec3 want = std::string(space) == "Diverging"
                                ? glm::dvec3(0.865395, 0.86541, 0.865396)
                                : glm::dvec3(0.580618, 0.203233, 0.443999);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(mid[c], want[c], 1.0 / 255.0) << space << " channel " << c;
    }
    ASSERT_FALSE(warnings.empty());
    expectContains(warnings[0], "within 0.5/255 of ParaView's curve");
  }
}

TEST(TfRoundTrip, ImageVis3D1dt) {
  const fs::path dir = test::scratchDir();
  TransferFunction tf;
  tf.space = TfSpace::Normalized;
  tf.color = {{0.0, {0, 0, 1}}, {1.0, {1, 0, 0}}};
  tf.opacity = {{0.0, 0.0}, {0.5, 0.2}, {1.0, 0.6}};
  test::writeText(dir / "a.1dt", export1dt(tf, 257, 0.0, 1.0));
  const TransferFunction back = loadAnyTransferFunction((dir / "a.1dt").string());
  expectSameSamples(tf, back, 0.0, 1.0, 1e-6);
}

TEST(TfRoundTrip, SlicerVpVoreenAndInviwoFilesWrittenHere) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "a.vp",
                  "1\n0\n0.1\n0.9\n0.2\n10\n4 0 0 100 0.5\n4 0 1 255 1\n8 0 1 0 0 100 0 0 1\n");
  const TransferFunction vp = loadAnyTransferFunction((dir / "a.vp").string());
  EXPECT_DOUBLE_EQ(vp.sampleOpacity(50.0), 0.25);
  EXPECT_DOUBLE_EQ(vp.sampleColor(50.0).b, 0.5);
  test::writeText(
      dir / "a.tfi",
      R"(<?xml version="1.0" ?><VoreenData version="1"><TransFuncIntensity type="TransFuncIntensity">
    <domain x="0" y="200" /><Keys>
    <key type="TransFuncMappingKey"><intensity value="0" /><split value="false" /><colorL r="255" g="0" b="0" a="0" /></key>
    <key type="TransFuncMappingKey"><intensity value="0.5" /><split value="true" /><colorL r="0" g="255" b="0" a="51" /><colorR r="0" g="0" b="255" a="255" /></key>
    <key type="TransFuncMappingKey"><intensity value="1" /><split value="false" /><colorL r="0" g="0" b="255" a="255" /></key>
    </Keys></TransFuncIntensity></VoreenData>)");
  const TransferFunction tfi = loadAnyTransferFunction((dir / "a.tfi").string());
  EXPECT_NEAR(tfi.sampleOpacity(50.0), 0.1,
              1e-9);  // halfway to 51/255 at intensity 0.5 = value 100
  EXPECT_NEAR(tfi.sampleOpacity(101.0), 1.0, 1e-6);  // the split: opaque right of 100
  test::writeText(dir / "a.itf", R"(<?xml version="1.0" ?><InviwoWorkspace version="3"><Points>
    <Point><pos content="0" /><rgba x="0" y="0" z="0" w="0" /></Point>
    <Point><pos content="1" /><rgba x="1" y="1" z="1" w="0.5" /></Point></Points></InviwoWorkspace>)");
  const TransferFunction itf = loadAnyTransferFunction((dir / "a.itf").string());
  EXPECT_EQ(itf.space, TfSpace::Normalized);
  EXPECT_DOUBLE_EQ(itf.sampleOpacity(0.5), 0.25);
}

TEST(TfImportErrors, EachNamesTheFileAndTheProblem) {
  const fs::path dir = test::scratchDir();
  auto error = [&](const std::string& name, const std::string& content) {
    test::writeText(dir / name, content);
    const std::string msg =
        messageOf<InputError>([&] { importTransferFunctions((dir / name).string()); });
    expectContains(msg, (dir / name).string());
    return msg;
  };
  expectContains(error("a.json", "[{\"Name\": \"x\", \"RGBPoints\": [0, 1, 1]}]"),
                 "expected groups of x, r, g, b");
  expectContains(error("b.json", "[{\"Name\": \"x\"}]"), "neither RGBPoints nor IndexedColors");
  expectContains(error("c.json", "[{\"Name\": \"x\", \"RGBPoints\": [0, 1, 1, \"red\"]}]"),
                 "expected numbers");
  expectContains(error("d.vp", "1\n0\n"), "has 9 lines");
  expectContains(error("e.vp", "1\n0\n0\n0\n0\n0\n5 0 0 1 1\n4 0 1 1 1\n4 0 1 1 1\n"),
                 "scalarOpacity");
  expectContains(error("f.1dt", "3\n0 0 0 0\n"), "expected 3 lines of r g b a");
  expectContains(error("g.xml", "<svg></svg>"), "XML root <svg>");
  expectContains(
      error("h.tfi",
            "<VoreenData><TransFuncIntensity><Keys></Keys></TransFuncIntensity></VoreenData>"),
      "has no Keys/key");
  expectContains(error("i.xml", "<MRML><VolumeProperty name=\"x\" /></MRML>"),
                 "missing scalarOpacity");
  expectContains(error("j.txt", ""), "the file is empty");
  expectContains(error("k.xml", "<MRML><"), "invalid XML");
  test::writeText(dir / "many.json", exportParaViewJson(TransferFunction::defaultRamp(0, 1), 0, 1));
  expectContains(
      messageOf<InputError>([&] { loadAnyTransferFunction((dir / "many.json#nope").string()); }),
      "no transfer function named 'nope'");
}

TEST(TfFixtures, SlicerShadingIsImported) {
  const TransferFunction bone = loadAnyTransferFunction(fixture("slicer-presets.xml") + "#CT-Bone");
  ASSERT_TRUE(bone.shading.has_value());
  EXPECT_TRUE(bone.shading->enabled);
  EXPECT_DOUBLE_EQ(bone.shading->ambient, 0.1);
  EXPECT_DOUBLE_EQ(bone.shading->diffuse, 0.9);
  EXPECT_DOUBLE_EQ(bone.shading->specular, 0.2);
  EXPECT_DOUBLE_EQ(bone.shading->shininess, 10.0);
  // .vp lines 2-6: shade 1, ambient 0.42, diffuse 0.44, specular 0.46, power 38.5.
  const TransferFunction vp = loadAnyTransferFunction(fixture("slicer-VolumeProperty.vp"));
  ASSERT_TRUE(vp.shading.has_value());
  EXPECT_TRUE(vp.shading->enabled);
  EXPECT_DOUBLE_EQ(vp.shading->ambient, 0.42);
  EXPECT_DOUBLE_EQ(vp.shading->shininess, 38.5);
}
