// The GUI's settings file: switches are written by name, and files written before (the compare
// choice as an enum index, unknown or bad values) still load.
#include <gtest/gtest.h>

#include "app/persist.h"
#include "tests/support/field_values.h"

namespace tfs::app {
namespace {

// The first window fits the screen: 1280 x 800 on a 1024 x 640 work area opens at 1024 x 640;
// a size that fits is kept; a monitor that reports no work area changes nothing.
TEST(Persist, TheWindowFitsTheWorkArea) {
  int w = 1280;
  int h = 800;
  fitWindowToWorkArea(w, h, 1024, 640);
  EXPECT_EQ(w, 1024);
  EXPECT_EQ(h, 640);
  w = 900;
  h = 600;
  fitWindowToWorkArea(w, h, 1920, 1050);
  EXPECT_EQ(w, 900);
  EXPECT_EQ(h, 600);
  w = 1280;
  h = 800;
  fitWindowToWorkArea(w, h, 1280, 770);  // a panel takes 30 px of an 800-line screen
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 770);
  fitWindowToWorkArea(w, h, 0, 0);
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 770);
}

TEST(Persist, SwitchesAreWrittenByName) {
  Persisted p;
  p.settings.compositing = Compositing::BackToFront;
  p.settings.mode = RenderMode::MaximumIntensity;
  p.camera.projection = Projection::Orthographic;
  p.compare.what = CompareWhat::Filtering;
  p.fourViews = true;
  p.sliceWindow = true;
  const nlohmann::json j = toJson(p);
  EXPECT_EQ(j["panels"]["layout"], "four");
  EXPECT_EQ(j["settings"]["compositing"], "back-to-front");
  EXPECT_EQ(j["settings"]["mode"], "mip");
  EXPECT_EQ(j["camera"]["projection"], "orthographic");
  EXPECT_EQ(j["compare"]["what"], "filtering");
  const Persisted back = persistedFromJson(j);
  EXPECT_EQ(back.settings.compositing, Compositing::BackToFront);
  EXPECT_EQ(back.settings.mode, RenderMode::MaximumIntensity);
  EXPECT_EQ(back.camera.projection, Projection::Orthographic);
  EXPECT_EQ(back.compare.what, CompareWhat::Filtering);
  EXPECT_TRUE(back.fourViews);
  EXPECT_TRUE(back.sliceWindow);
  EXPECT_FALSE(persistedFromJson(nlohmann::json::object()).fourViews);
}

TEST(Persist, OldFilesWithAnIndexStillLoad) {
  // Before names, "what" was the enum's index: 2 was opacity correction, 5 the step.
  auto j = nlohmann::json::parse(R"({"compare": {"enabled": true, "what": 5}})");
  EXPECT_EQ(persistedFromJson(j).compare.what, CompareWhat::Step);
  EXPECT_TRUE(persistedFromJson(j).compare.enabled);
  j = nlohmann::json::parse(R"({"compare": {"what": 99}, "settings": {"compositing": "sideways",
                                "step": -3}, "camera": {"zoom": 0}})");
  const Persisted p = persistedFromJson(j);
  const Persisted defaults;
  EXPECT_EQ(p.compare.what, defaults.compare.what);
  EXPECT_EQ(p.settings.compositing, defaults.settings.compositing);
  EXPECT_EQ(p.settings.step, defaults.settings.step);
  EXPECT_EQ(p.camera.zoom, defaults.camera.zoom);
}

TEST(Persist, EverySettingSurvivesARelaunch) {
  // Every field of the tables away from its default, the whole structs compared: the remembered
  // settings are read and written by walking the same tables, so none can be left out.
  Persisted p;
  p.settings = test::awayFromDefaults(renderFields());
  p.camera = test::awayFromDefaults(cameraFields());
  ASSERT_TRUE(p.settings.crop && p.settings.referenceStep && !p.settings.emptySpaceSkipping);
  const Persisted back = persistedFromJson(nlohmann::json::parse(toJson(p).dump()));
  EXPECT_TRUE(back.settings == p.settings);
  EXPECT_TRUE(back.camera == p.camera);
}

TEST(Persist, ValuesOutsideTheirRangeKeepTheDefault) {
  const auto j = nlohmann::json::parse(
      R"({"settings": {"shading": {"ambient": 1e300, "diffuse": 0.5}, "background": [2, 0, 0]},
          "camera": {"elevation": 400, "zoom": 3}})");
  const Persisted p = persistedFromJson(j);
  EXPECT_EQ(p.settings.shading.ambient, Shading{}.ambient);
  EXPECT_EQ(p.settings.shading.diffuse, 0.5);
  EXPECT_EQ(p.settings.background, RenderSettings{}.background);
  EXPECT_EQ(p.camera.elevation, Camera{}.elevation);
  EXPECT_EQ(p.camera.zoom, 3.0);
}

TEST(Persist, FileNamesThatAreNotUtf8AreRemembered) {
  Persisted p;
  p.lastVolume = "/data/caf\xe9.nrrd";
  p.recentVolumes = {p.lastVolume};
  p.importedPresets = {"/data/presets.xml", "/data/paraview maps.json"};
  const Persisted back = persistedFromJson(nlohmann::json::parse(toJson(p).dump()));
  EXPECT_EQ(back.lastVolume, p.lastVolume);
  EXPECT_EQ(back.recentVolumes, p.recentVolumes);
  EXPECT_EQ(back.importedPresets, p.importedPresets) << "the browser's files come back";
}

}  // namespace
}  // namespace tfs::app
