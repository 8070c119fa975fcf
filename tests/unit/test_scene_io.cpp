// Scene files (docs/contract.md §5): round trip, defaults for missing keys, unknown keys kept,
// errors that name the file and the JSON path, and where a scene's volume path leads.
#include <gtest/gtest.h>

#include <cstdlib>

#include "renderer/core/error.h"
#include "renderer/formats/scene/scene_io.h"
#include "renderer/formats/tf/preset_io.h"
#include "renderer/formats/volume/volume_loader.h"
#include "test_support.h"

namespace tfs {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using test::messageOf;

void expectContains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << text << "' lacks '" << part << "'";
}

Scene exampleScene() {
  Scene s;
  s.volume.path = "ct/head.nrrd";
  TransferFunction tf = TransferFunction::defaultRamp(-1000.0, 3000.0);
  tf.name = "bone";
  tf.shading = Shading{true, 0.1, 0.8, 0.5, 40.0};
  s.tf = tf;
  s.settings.mode = RenderMode::MaximumIntensity;
  s.settings.step = 0.25;
  s.settings.referenceStep = 2.0;
  s.settings.compositing = Compositing::BackToFront;
  s.settings.earlyTermination = false;
  s.settings.ertThreshold = 0.9;
  s.settings.opacityCorrection = false;
  s.settings.associated = false;
  s.settings.jitter = true;
  s.settings.exactFiltering = false;
  s.settings.emptySpaceSkipping = false;
  s.settings.classification = Classification::PreIntegrated;
  s.settings.background = {0.1, 0.2, 0.3};
  s.settings.shading = Shading{true, 0.25, 0.6, 0.2, 12.0};
  s.settings.crop = std::array<double, 6>{1, 7, 0, 8, 2.5, 30};
  s.camera.projection = Projection::Orthographic;
  s.camera.azimuth = -90.0;
  s.camera.elevation = 45.0;
  s.camera.zoom = 1.5;
  s.camera.pan = {0.1, -0.2};
  s.width = 320;
  s.height = 200;
  return s;
}

TEST(SceneIo, RoundTripKeepsEverySetting) {
  const fs::path file = test::scratchDir() / "view.scene.json";
  const Scene s = exampleScene();
  saveScene(s, file.string());
  const Scene back = loadScene(file.string());
  EXPECT_EQ(back.volume.path, s.volume.path);
  EXPECT_FALSE(back.volume.raw);
  ASSERT_TRUE(back.tf);
  EXPECT_EQ(back.tf->name, "bone");
  EXPECT_EQ(back.tf->opacity.size(), s.tf->opacity.size());
  EXPECT_EQ(back.tf->shading, s.tf->shading);
  EXPECT_EQ(back.settings, s.settings);
  EXPECT_EQ(back.camera, s.camera);
  EXPECT_EQ(back.width, 320);
  EXPECT_EQ(back.height, 200);
  // Switches are written by name, never by enum index.
  const json doc = json::parse(test::readText(file));
  EXPECT_EQ(doc["render"]["mode"], "mip");
  EXPECT_EQ(doc["render"]["compositing"], "back-to-front");
  EXPECT_EQ(doc["render"]["classification"], "pre-integrated");
  EXPECT_EQ(doc["camera"]["projection"], "orthographic");
  EXPECT_EQ(doc["format"], kSceneFormat);
}

TEST(SceneIo, RawVolumeLayoutRoundTrips) {
  const fs::path file = test::scratchDir() / "raw.json";
  Scene s;
  s.volume.path = "/data/vol.raw";
  RawSpec raw;
  raw.dims = {10, 20, 30};
  raw.type = VoxelType::UInt16;
  raw.spacing = {0.5, 0.5, 2.0};
  raw.bigEndian = true;
  s.volume.raw = raw;
  saveScene(s, file.string());
  const Scene back = loadScene(file.string());
  ASSERT_TRUE(back.volume.raw);
  EXPECT_EQ(back.volume.raw->dims, raw.dims);
  EXPECT_EQ(back.volume.raw->type, VoxelType::UInt16);
  EXPECT_EQ(back.volume.raw->spacing, raw.spacing);
  EXPECT_TRUE(back.volume.raw->bigEndian);
  EXPECT_FALSE(back.tf);
}

// A spacing given over the file's own (--spacing, the GUI's Spacing field) goes with the scene,
// so that the CLI renders the scene as the GUI showed it; a bad one names its key.
TEST(SceneIo, AGivenSpacingRoundTripsAndABadOneIsRefused) {
  const fs::path file = test::scratchDir() / "spacing.json";
  Scene s;
  s.volume.path = "/data/stack";
  s.volume.spacing = glm::dvec3(0.25, 0.25, 1.5);
  saveScene(s, file.string());
  const Scene back = loadScene(file.string());
  ASSERT_TRUE(back.volume.spacing);
  EXPECT_EQ(*back.volume.spacing, glm::dvec3(0.25, 0.25, 1.5));
  s.volume.spacing.reset();
  saveScene(s, file.string());
  EXPECT_FALSE(loadScene(file.string()).volume.spacing) << "none: the file's own";
  const nlohmann::json bad = {{"format", "tfstudio.scene"},
                              {"version", 1},
                              {"volume", {{"path", "a.nrrd"}, {"spacing", {1, 0, 1}}}}};
  try {
    sceneFromJson(bad, "bad.json");
    ADD_FAILURE() << "a zero spacing was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: volume.spacing"), std::string::npos)
        << e.what();
  }
}

// The loader applies a given spacing over the file's own and says so in the volume's warnings.
TEST(SceneIo, AGivenSpacingReplacesTheFilesOwnWithANote) {
  LoadOptions options;
  options.spacing = glm::dvec3(1.0, 1.0, 3.0);
  const Volume v = loadVolume("synthetic:constant:4,4,8:1", std::nullopt, nullptr, options);
  EXPECT_EQ(v.spacing, glm::dvec3(1.0, 1.0, 3.0));
  EXPECT_EQ(v.extent(), glm::dvec3(4.0, 4.0, 24.0));
  ASSERT_FALSE(v.warnings.empty());
  EXPECT_NE(v.warnings.back().find(
                "spacing 1 x 1 x 3 mm as given (--spacing), over the file's 1 x 1 x 1"),
            std::string::npos)
      << v.warnings.back();
  const Volume same = loadVolume("synthetic:constant:4,4,8:1", std::nullopt, nullptr,
                                 LoadOptions{false, glm::dvec3(1.0)});
  EXPECT_TRUE(same.warnings.empty()) << "the file's own spacing again: nothing to say";
}

TEST(SceneIo, MissingKeysTakeTheCliDefaults) {
  const json doc = {{"format", kSceneFormat},
                    {"version", kSceneVersion},
                    {"volume", {{"path", "synthetic:sphere"}}}};
  const Scene s = sceneFromJson(doc, "min.json");
  EXPECT_EQ(s.settings, RenderSettings{});
  EXPECT_EQ(s.camera, Camera{});
  EXPECT_EQ(s.width, 512);
  EXPECT_EQ(s.height, 512);
  EXPECT_FALSE(s.tf);
}

TEST(SceneIo, MissingShadingTakesThePresetsElseOff) {
  TransferFunction tf = TransferFunction::defaultRamp(0.0, 1.0);
  tf.shading = Shading{true, 0.1, 0.9, 0.4, 20.0};
  json doc = {{"format", kSceneFormat}, {"version", 1}, {"transferFunction", presetToJson(tf)}};
  EXPECT_EQ(sceneFromJson(doc, "a.json").settings.shading, *tf.shading);
  doc["render"] = {{"shading", {{"enabled", false}}}};
  const Shading s = sceneFromJson(doc, "a.json").settings.shading;
  EXPECT_FALSE(s.enabled);
  EXPECT_DOUBLE_EQ(s.diffuse, 0.9) << "the terms not given still come from the preset";
}

TEST(SceneIo, UnknownKeysSurviveLoadAndSave) {
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "in.json", R"({"format": "tfstudio.scene", "version": 1,
    "volume": {"path": "a.nrrd", "checksum": "abc"},
    "render": {"step": 1.0, "futureSwitch": "on"},
    "camera": {"azimuth": 5, "roll": 12},
    "image": {"width": 64, "height": 32, "dpi": 300},
    "transferFunction": {"color": [{"x": 0, "rgb": [1, 1, 1]}], "opacity": [{"x": 0, "alpha": 0.5}],
                         "author": "me"},
    "annotations": [1, 2, 3]})");
  Scene s = loadScene((dir / "in.json").string());
  s.camera.azimuth = 50.0;
  saveScene(s, (dir / "out.json").string());
  const json out = json::parse(test::readText(dir / "out.json"));
  EXPECT_EQ(out["annotations"], json::array({1, 2, 3}));
  EXPECT_EQ(out["volume"]["checksum"], "abc");
  EXPECT_EQ(out["render"]["futureSwitch"], "on");
  EXPECT_EQ(out["camera"]["roll"], 12);
  EXPECT_DOUBLE_EQ(out["camera"]["azimuth"].get<double>(), 50.0);
  EXPECT_EQ(out["image"]["dpi"], 300);
  EXPECT_EQ(out["transferFunction"]["author"], "me");
}

TEST(SceneIo, BadValuesNameTheFileAndTheJsonPath) {
  const auto fails = [](const std::string& text) {
    return messageOf<InputError>([&] { sceneFromJson(json::parse(text), "bad.json"); });
  };
  const std::string head = R"({"format": "tfstudio.scene", "version": 1, )";
  expectContains(fails(head + R"("render": {"step": -1}})"), "bad.json: render.step: expected");
  expectContains(fails(head + R"("render": {"mode": 2}})"), "render.mode: expected \"composite\"");
  expectContains(fails(head + R"("render": {"jitter": "yes"}})"), "render.jitter: expected true");
  expectContains(fails(head + R"("render": {"classification": "pre"}})"),
                 "render.classification: expected \"post\" or \"pre-integrated\"");
  expectContains(fails(head + R"("render": {"background": [0, 0]}})"), "render.background");
  expectContains(fails(head + R"("render": {"shading": {"shininess": 0}}})"),
                 "render.shading.shininess");
  expectContains(fails(head + R"("render": {"crop": [0, 1, 0, 1, 0]}})"), "render.crop");
  expectContains(fails(head + R"("render": {"crop": [0, 1, 5, 2, 0, 1]}})"), "render.crop");
  expectContains(fails(head + R"("camera": {"elevation": 120}})"), "camera.elevation");
  expectContains(fails(head + R"("camera": {"pan": [0, "x"]}})"), "camera.pan[1]");
  expectContains(fails(head + R"("image": {"width": 0}})"), "image.width");
  expectContains(fails(head + R"("volume": {}})"), "volume.path: missing");
  expectContains(fails(head + R"("volume": {"path": "a.raw", "raw": {"dims": [1, 2, 3]}}})"),
                 "volume.raw.type");
  expectContains(
      fails(head + R"("transferFunction": {"color": [], "opacity": [{"x": 0, "alpha": 2}]}})"),
      "bad.json: transferFunction.opacity[0].alpha: expected a number in [0, 1]");
  expectContains(fails(R"({"format": "tfstudio.transfer-function", "version": 1})"),
                 "bad.json: format: expected \"tfstudio.scene\"");
  expectContains(fails(R"({"format": "tfstudio.scene", "version": 2})"), "version");
  expectContains(fails("[1]"), "(document)");
  const fs::path dir = test::scratchDir();
  test::writeText(dir / "broken.json", "{\"format\": ");
  expectContains(messageOf<InputError>([&] { loadScene((dir / "broken.json").string()); }),
                 "invalid JSON at line 1");
  expectContains(messageOf<InputError>([&] { loadScene((dir / "none.json").string()); }),
                 "cannot open scene");
}

TEST(SceneIo, SavingIsAtomicAndKeepsTheOldFileOnFailure) {
  const fs::path dir = test::scratchDir();
  const fs::path file = dir / "s.json";
  saveScene(exampleScene(), file.string());
  const std::string before = test::readText(file);
  EXPECT_THROW(saveScene(exampleScene(), (dir / "missing-folder" / "s.json").string()), Error);
  EXPECT_EQ(test::readText(file), before);
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

TEST(SceneIo, VolumePathsRelativeToTheSceneThenTheSamples) {
  const fs::path dir = test::scratchDir();
  fs::create_directories(dir / "scenes" / "data");
  fs::create_directories(dir / "samples" / "ct");
  test::writeText(dir / "scenes" / "data" / "v.nrrd", "x");
  test::writeText(dir / "samples" / "ct" / "head.nrrd", "x");
  const std::string scene = (dir / "scenes" / "a.json").string();
  EXPECT_EQ(resolveSceneVolume("data/v.nrrd", scene),
            (dir / "scenes" / "data" / "v.nrrd").string());
  EXPECT_EQ(resolveSceneVolume("synthetic:sphere:32", scene), "synthetic:sphere:32");
  EXPECT_EQ(resolveSceneVolume("/abs/x.nii", scene), "/abs/x.nii");
  setenv("TFS_SAMPLES_DIR", (dir / "samples").c_str(), 1);
  EXPECT_EQ(resolveSceneVolume("ct/head.nrrd", scene),
            (dir / "samples" / "ct" / "head.nrrd").string());
  unsetenv("TFS_SAMPLES_DIR");
  EXPECT_EQ(resolveSceneVolume("ct/head.nrrd", scene),
            (dir / "scenes" / "ct" / "head.nrrd").string());

  EXPECT_EQ(sceneRelativeVolume((dir / "scenes" / "data" / "v.nrrd").string(), scene),
            "data/v.nrrd");
  EXPECT_EQ(sceneRelativeVolume((dir / "samples" / "ct").string(), scene),
            (dir / "samples" / "ct").lexically_normal().string());
  EXPECT_EQ(sceneRelativeVolume("synthetic:marschner-lobb", scene), "synthetic:marschner-lobb");
}

}  // namespace
}  // namespace tfs
