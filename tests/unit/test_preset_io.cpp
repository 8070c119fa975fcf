// Preset JSON: round trip with unknown keys, one clear error per kind of malformed file, atomic
// save.
#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "renderer/core/error.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/tf/preset_library.h"
#include "renderer/volume/synthetic.h"
#include "test_support.h"

using namespace tfs;
using tfs::test::messageOf;
namespace fs = std::filesystem;

namespace {
const char* kGood = R"({
  "format": "tfstudio.transfer-function",
  "version": 1,
  "name": "CT bone",
  "space": "data",
  "referenceStep": 0.5,
  "author": {"who": "someone", "tool": "other"},
  "color":   [ {"x": -1000, "rgb": [0.0, 0.0, 0.0]}, {"x": 3000, "rgb": [1.0, 1.0, 0.9]} ],
  "opacity": [ {"x": -1000, "alpha": 0.0}, {"x": 150, "alpha": 0.0}, {"x": 3000, "alpha": 0.8} ],
  "gaussians": [ {"center": 400, "width": 50, "height": 0.3} ],
  "zzz-later": [1, 2, 3]
})";

std::string loadError(const std::string& text) {
  const fs::path p = test::scratchDir() / "bad.json";
  test::writeText(p, text);
  const std::string msg = messageOf<InputError>([&] { loadPreset(p.string()); });
  EXPECT_NE(msg.find(p.string()), std::string::npos) << "message must name the file: " << msg;
  return msg;
}

std::string withOpacity(const std::string& opacity) {
  return R"({"format": "tfstudio.transfer-function", "version": 1,
             "color": [{"x": 0, "rgb": [1, 1, 1]}], "opacity": )" +
         opacity + "}";
}

void expectContains(const std::string& msg, const std::string& part) {
  EXPECT_NE(msg.find(part), std::string::npos) << "message: " << msg << "\nexpected: " << part;
}
}  // namespace

TEST(PresetIo, LoadsAllFields) {
  const fs::path p = test::scratchDir() / "bone.json";
  test::writeText(p, kGood);
  const TransferFunction tf = loadPreset(p.string());
  EXPECT_EQ(tf.name, "CT bone");
  EXPECT_EQ(tf.space, TfSpace::Data);
  EXPECT_DOUBLE_EQ(tf.referenceStep, 0.5);
  ASSERT_EQ(tf.color.size(), 2u);
  ASSERT_EQ(tf.opacity.size(), 3u);
  EXPECT_DOUBLE_EQ(tf.opacity[2].alpha, 0.8);
  EXPECT_DOUBLE_EQ(tf.color[1].rgb.b, 0.9);
  ASSERT_EQ(tf.gaussians.size(), 1u);
  EXPECT_DOUBLE_EQ(tf.gaussians[0].width, 50.0);
}

TEST(PresetIo, RoundTripKeepsUnknownKeys) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "in.json", kGood);
  const TransferFunction tf = loadPreset((dir / "in.json").string());
  savePreset(tf, (dir / "out.json").string());
  const TransferFunction again = loadPreset((dir / "out.json").string());
  EXPECT_TRUE(again.sameContent(tf));
  const auto doc = nlohmann::json::parse(test::readText(dir / "out.json"));
  EXPECT_EQ(doc["author"]["who"], "someone");
  EXPECT_EQ(doc["zzz-later"], nlohmann::json::array({1, 2, 3}));
  EXPECT_EQ(doc["format"], "tfstudio.transfer-function");
}

TEST(PresetIo, BadJsonSaysWhere) {
  const auto msg = loadError("{\"format\": \"tfstudio.transfer-function\",\n \"version\": 1,, }");
  expectContains(msg, "invalid JSON at line 2");
}

TEST(PresetIo, WrongTypeNamesThePath) {
  expectContains(loadError(withOpacity(R"([{"x": 0, "alpha": "high"}])")),
                 "opacity[0].alpha: expected a number, got a string");
  expectContains(loadError(withOpacity(R"({"x": 0})")),
                 "opacity: expected an array, got an object");
}

TEST(PresetIo, NaNIsRejectedClearly) {
  expectContains(loadError(withOpacity(R"([{"x": 0, "alpha": NaN}])")),
                 "NaN is not a number JSON allows");
}

TEST(PresetIo, UnsortedX) {
  expectContains(loadError(withOpacity(R"([{"x": 5, "alpha": 0}, {"x": 2, "alpha": 0}])")),
                 "opacity[1].x: 2 is less than opacity[0].x = 5 (unsorted)");
}

TEST(PresetIo, DuplicateX) {
  expectContains(loadError(withOpacity(R"([{"x": 5, "alpha": 0}, {"x": 5, "alpha": 1}])")),
                 "opacity[1].x: duplicate x = 5");
}

TEST(PresetIo, AlphaOutsideUnitRange) {
  expectContains(loadError(withOpacity(R"([{"x": 0, "alpha": 1.5}])")),
                 "opacity[0].alpha: expected a number in [0, 1], got 1.5");
  expectContains(loadError(withOpacity(R"([{"x": 0, "alpha": -0.1}])")),
                 "opacity[0].alpha: expected a number in [0, 1], got -0.1");
}

TEST(PresetIo, EmptyCurve) {
  expectContains(loadError(withOpacity("[]")), "opacity: expected at least one point");
}

TEST(PresetIo, UnknownVersion) {
  expectContains(loadError(R"({"format": "tfstudio.transfer-function", "version": 3,
                                "color": [], "opacity": []})"),
                 "version: unknown version 3; this TF Studio reads versions 1 and 2");
}

TEST(PresetIo, WrongFormatAndMissingKeys) {
  expectContains(loadError(R"({"format": "something-else", "version": 1})"), "format: expected");
  expectContains(
      loadError(R"({"format": "tfstudio.transfer-function", "version": 1, "color": []})"),
      "missing key \"opacity\"");
  expectContains(loadError(withOpacity(R"([{"alpha": 0.5}])")), "opacity[0]: missing key \"x\"");
  expectContains(loadError(R"({"format": "tfstudio.transfer-function", "version": 1,
      "color": [{"x": 0, "rgb": [1, 1]}], "opacity": [{"x": 0, "alpha": 0}]})"),
                 "color[0].rgb: expected 3 numbers");
}

TEST(PresetIo, MissingFileNamesIt) {
  const std::string msg = messageOf<InputError>([] { loadPreset("/nonexistent/x.json"); });
  expectContains(msg, "/nonexistent/x.json: cannot open preset");
}

TEST(PresetIo, SaveIsAtomicAndKeepsTheOldFileOnFailure) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "in.json", kGood);
  TransferFunction tf = loadPreset((dir / "in.json").string());
  const fs::path target = dir / "saved.json";
  savePreset(tf, target.string());
  const std::string before = test::readText(target);

  // An invalid TF is refused before anything is written: the old file stays as it was.
  TransferFunction broken = tf;
  broken.opacity[1].x = broken.opacity[0].x;
  EXPECT_THROW(savePreset(broken, target.string()), InputError);
  EXPECT_EQ(test::readText(target), before);

  // A folder that does not exist: an error, no file appears.
  EXPECT_THROW(savePreset(tf, (dir / "missing" / "x.json").string()), Error);
  EXPECT_FALSE(fs::exists(dir / "missing"));

  // No temporary files are left behind.
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) {
    ++files;
  }
  EXPECT_EQ(files, 2);
}

TEST(PresetLibrary, BuiltInPresetsParseAndCoverTheRequiredSet) {
  const auto presets = builtInPresets();
  std::set<std::string> names;
  for (const auto& p : presets) {
    names.insert(p.name);
    EXPECT_NO_THROW(p.tf.validate(p.name));
  }
  for (const char* required :
       {"CT bone", "CT skin + bone", "CT soft tissue", "MRI head", "Marschner-Lobb band", "viridis",
        "magma", "grayscale", "cool-warm"}) {
    EXPECT_TRUE(names.count(required)) << required;
  }
}

// --tf and scenes name a preset by the name the browser shows or by its file stem, in any case;
// a near miss lists the near ones, the nearest first.
TEST(PresetLibrary, PresetsAreFoundByNameOrStem) {
  const auto presets = builtInPresets();
  for (const char* text : {"CT skin + bone", "ct skin + bone", "ct-skin-bone", " CT-Skin-Bone "}) {
    const PresetLookup found = findPreset(presets, text);
    ASSERT_NE(found.entry, nullptr) << text;
    EXPECT_EQ(found.entry->name, "CT skin + bone") << text;
    EXPECT_EQ(found.entry->stem, "ct-skin-bone");
    EXPECT_EQ(presetSource(*found.entry), "built-in");
  }
  const PresetLookup miss = findPreset(presets, "skin bone");
  EXPECT_EQ(miss.entry, nullptr);
  ASSERT_FALSE(miss.near.empty());
  EXPECT_EQ(miss.near.front()->name, "CT skin + bone");
  const PresetLookup typo = findPreset(presets, "viridsi");
  ASSERT_FALSE(typo.near.empty());
  EXPECT_EQ(typo.near.front()->stem, "viridis");
  EXPECT_TRUE(findPreset(presets, "qqqqqqqqqqqqqqqq").near.empty()) << "nothing near";
  EXPECT_LE(findPreset(presets, "ct").near.size(), 5u);
}

TEST(PresetLibrary, ASavedPresetIsNamedAsItsFile) {
  EXPECT_EQ(presetNameForFile("/home/u/presets/my xray turbo.json"), "my xray turbo");
  EXPECT_EQ(presetNameForFile("bone.v2.json"), "bone.v2");
  EXPECT_EQ(presetNameForFile("noext"), "noext");
}

TEST(PresetLibrary, UserFolderIsScannedAndBadFilesReported) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "good.json", kGood);
  test::writeText(dir / "bad.json", "{");
  test::writeText(dir / "notes.txt", "ignored");
  std::vector<std::string> errors;
  const auto found = scanPresetDir(dir, errors);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].name, "CT bone");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("bad.json"), std::string::npos);
}

TEST(PresetLibrary, ColourMapReplacesOnlyTheColourCurve) {
  PresetEntry viridis;
  for (const auto& p : builtInPresets()) {
    if (p.name == "viridis") {
      viridis = p;
    }
  }
  ASSERT_TRUE(viridis.colormapOnly);
  TransferFunction tf = TransferFunction::defaultRamp(100.0, 300.0);
  const auto opacity = tf.opacity;
  applyPreset(viridis, tf, 0.0, 1000.0);
  EXPECT_EQ(tf.opacity, opacity);
  // Over the data's range, as ParaView rescales a colour map to the data, not the opacity's span.
  EXPECT_DOUBLE_EQ(tf.color.front().x, 0.0);
  EXPECT_DOUBLE_EQ(tf.color.back().x, 1000.0);
  EXPECT_NEAR(tf.color.back().rgb.r, 0.993248, 1e-9);
}

TEST(PresetIo, ShadingTravelsWithThePreset) {
  const fs::path p = test::scratchDir() / "shaded.json";
  TransferFunction tf = TransferFunction::defaultRamp(0.0, 1.0);
  Shading s;
  s.enabled = true;
  s.ambient = 0.15;
  s.shininess = 12.0;
  tf.shading = s;
  savePreset(tf, p.string());
  const TransferFunction back = loadPreset(p.string());
  ASSERT_TRUE(back.shading.has_value());
  EXPECT_EQ(*back.shading, s);
  EXPECT_FALSE(back.extra.count("shading")) << "shading is a known key now";
  // Old presets without it load as before; bad values are named.
  EXPECT_FALSE(loadPreset(TFS_SOURCE_DIR "/resources/presets/grayscale.json").shading.has_value());
  // The CT and MR built-ins are shaded (tuned on the sample scans).
  for (const char* name : {"ct-bone", "ct-skin-bone", "ct-soft-tissue", "mri-head"}) {
    const TransferFunction b =
        loadPreset(std::string(TFS_SOURCE_DIR "/resources/presets/") + name + ".json");
    ASSERT_TRUE(b.shading.has_value()) << name;
    EXPECT_TRUE(b.shading->enabled) << name;
  }
  expectContains(loadError(R"({"format": "tfstudio.transfer-function", "version": 1,
      "color": [{"x": 0, "rgb": [1, 1, 1]}], "opacity": [{"x": 0, "alpha": 0.5}],
      "shading": {"enabled": "yes"}})"),
                 "shading.enabled: expected true or false");
  expectContains(loadError(R"({"format": "tfstudio.transfer-function", "version": 1,
      "color": [{"x": 0, "rgb": [1, 1, 1]}], "opacity": [{"x": 0, "alpha": 0.5}],
      "shading": {"shininess": 0}})"),
                 "shading.shininess: expected a number in (0, 10000]");
}

TEST(PresetLibrary, TheDefaultTfFollowsWhatTheFileSays) {
  const auto builtIns = builtInPresets();
  Volume ct;
  ct.dims = {4, 1, 1};
  ct.type = VoxelType::Int16;
  ct.data.resize(ct.byteSize());
  const std::int16_t hu[4] = {-1024, 0, 400, 2000};
  std::memcpy(ct.data.data(), hu, sizeof hu);
  ct.updateRange();
  const Histogram h = computeHistogram(ct, 64);
  EXPECT_EQ(defaultTransferFunction(ct, h, builtIns).reason,
            "CT skin + bone (a Hounsfield-like value range)");
  ct.modality = "CT";
  EXPECT_EQ(defaultTransferFunction(ct, h, builtIns).reason, "CT skin + bone (modality CT)");
  ct.modality = "MR";
  ct.range = {0.0, 800.0};
  EXPECT_EQ(defaultTransferFunction(ct, h, builtIns).reason, "MRI head (modality MR)");
  const Volume ml = makeSynthetic("synthetic:marschner-lobb:8");
  EXPECT_EQ(defaultTransferFunction(ml, computeHistogram(ml, 64), builtIns).tf.name,
            "Marschner-Lobb band");
  // The sphere's first picture is its surface, not an opaque box: opacity peaks at distance 0
  // and the outside (positive distances) is clear.
  const Volume sphere = makeSynthetic("synthetic:sphere:16");
  const DefaultChoice surface =
      defaultTransferFunction(sphere, computeHistogram(sphere, 512), builtIns);
  EXPECT_EQ(surface.tf.name, "sphere surface");
  EXPECT_NEAR(surface.tf.sample(0.0).a, 0.6, 1e-9);
  EXPECT_EQ(surface.tf.sample(0.5 * sphere.range[1]).a, 0.0);
  EXPECT_EQ(surface.tf.sample(0.5 * sphere.range[0]).a, 0.0) << "the inside is clear too";
  // Anything else: a grey ramp over the 1-99 % range, not the extremes.
  Volume f = makeSynthetic("synthetic:sphere:32");
  f.source = "distance.nrrd";
  for (std::size_t i = 0; i < f.voxelCount(); ++i) {  // the distance field turned inside out
    float v = 0.0f;
    std::memcpy(&v, f.data.data() + 4 * i, 4);
    v = -v;
    std::memcpy(f.data.data() + 4 * i, &v, 4);
  }
  f.updateRange();
  const Histogram fh = computeHistogram(f, 512);
  const DefaultChoice grey = defaultTransferFunction(f, fh, builtIns);
  EXPECT_EQ(grey.reason, "grey ramp over the 1-99 % range of the values");
  EXPECT_GT(grey.tf.opacity.front().x, f.range[0]);
  EXPECT_LT(grey.tf.opacity.back().x, f.range[1]);
  EXPECT_EQ(grey.tf.opacity.front().alpha, 0.0) << "the low end (the background here) is clear";
  // A field whose most common value is at the top (the distance outside a ball): the ramp
  // falls to that value, so the box around the structure stays clear.
  Volume d = makeSynthetic("synthetic:sphere:32");
  d.source = "distance.nrrd";
  const DefaultChoice falling = defaultTransferFunction(d, computeHistogram(d, 512), builtIns);
  EXPECT_EQ(falling.reason,
            "grey ramp falling from the 1 % value to the most common one (the background)");
  EXPECT_EQ(falling.tf.opacity.back().alpha, 0.0);
  EXPECT_GT(falling.tf.opacity.front().alpha, 0.0);
  EXPECT_EQ(falling.tf.sample(d.range[1]).a, 0.0) << "the box's corners are clear";
}
