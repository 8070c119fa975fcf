// The GUI's settings file: switches are written by name, and files written before (the compare
// choice as an enum index, unknown or bad values) still load.
#include <gtest/gtest.h>

#include "app/persist.h"

namespace tfs::app {
namespace {

TEST(Persist, SwitchesAreWrittenByName) {
  Persisted p;
  p.settings.compositing = Compositing::BackToFront;
  p.settings.mode = RenderMode::MaximumIntensity;
  p.camera.projection = Projection::Orthographic;
  p.compare.what = CompareWhat::Filtering;
  const nlohmann::json j = toJson(p);
  EXPECT_EQ(j["settings"]["compositing"], "back-to-front");
  EXPECT_EQ(j["settings"]["mode"], "mip");
  EXPECT_EQ(j["camera"]["projection"], "orthographic");
  EXPECT_EQ(j["compare"]["what"], "filtering");
  const Persisted back = persistedFromJson(j);
  EXPECT_EQ(back.settings.compositing, Compositing::BackToFront);
  EXPECT_EQ(back.settings.mode, RenderMode::MaximumIntensity);
  EXPECT_EQ(back.camera.projection, Projection::Orthographic);
  EXPECT_EQ(back.compare.what, CompareWhat::Filtering);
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

}  // namespace
}  // namespace tfs::app
