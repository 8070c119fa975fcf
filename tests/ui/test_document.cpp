// The document and the soak driver, without a window: a scene opened and saved again is the same
// scene, and a long soak leaves a document whose every setting and TF is still valid.
#include <gtest/gtest.h>

#include "app/document.h"
#include "app/soak_driver.h"
#include "renderer/formats/tf/preset_library.h"
#include "renderer/render/setting_fields.h"
#include "tests/support/field_values.h"

namespace tfs::app {
namespace {

Scene sceneAwayFromDefaults() {
  Scene s;
  s.volume.path = "head.nrrd";
  s.tf = TransferFunction::defaultRamp(0.0, 100.0);
  s.tf->name = "scene's";
  s.settings = test::awayFromDefaults(renderFields());
  s.camera = test::awayFromDefaults(cameraFields());
  s.document = {{"note", "kept"}};
  s.width = 320;
  s.height = 200;
  return s;
}

TEST(Document, ASceneOpenedAndSavedAgainIsTheSameScene) {
  Document doc;
  const Scene in = sceneAwayFromDefaults();
  EXPECT_TRUE(doc.apply(in));
  EXPECT_FALSE(doc.tfIsDefault);
  doc.volumeSpec = "/data/head.nrrd";
  const Scene out = doc.toScene("/data/view.scene.json", 320, 200);
  EXPECT_EQ(out.volume.path, "head.nrrd") << "relative to the scene's folder";
  EXPECT_TRUE(out.settings == in.settings);
  EXPECT_TRUE(out.camera == in.camera);
  ASSERT_TRUE(out.tf);
  EXPECT_EQ(out.tf->name, "scene's");
  EXPECT_EQ(out.document["note"], "kept");
  EXPECT_EQ(out.width, 320);
  EXPECT_EQ(doc.toScene("/elsewhere/v.json", 0, 0).volume.path, "/data/head.nrrd");
  EXPECT_EQ(doc.toScene("/elsewhere/v.json", 0, 0).width, 1);
}

TEST(Document, ASceneWithoutATfKeepsTheDocumentsTf) {
  Document doc;
  doc.tf = TransferFunction::defaultRamp(0.0, 1.0);
  doc.tf.name = "mine";
  Scene in = sceneAwayFromDefaults();
  in.tf.reset();
  EXPECT_FALSE(doc.apply(in));
  EXPECT_EQ(doc.tf.name, "mine");
  EXPECT_TRUE(doc.settings == in.settings) << "the settings and camera still apply";
}

TEST(SoakDriver, ThousandsOfStepsKeepEverySettingAndTheTfValid) {
  Document doc;
  doc.tf = TransferFunction::defaultRamp(0.0, 255.0);
  ui::TfHistory history;
  history.reset(doc.tf);
  CompareState compare;
  const auto presets = builtInPresets();
  SoakDriver soak({"synthetic:sphere:8", "synthetic:marschner-lobb:8"});
  int loads = 0;
  RenderSettings before = doc.settings;
  int settingChanges = 0;
  for (int i = 0; i < 5000; ++i) {
    const auto step = soak.step(i * 0.05, doc, compare, history, presets);
    loads += step.load.empty() ? 0 : 1;
    settingChanges += doc.settings == before ? 0 : 1;
    before = doc.settings;
    for (const auto& f : renderFields()) {
      ASSERT_FALSE(fieldProblem(f, f.get(doc.settings))) << f.name << " after step " << i;
    }
    ASSERT_NO_THROW(doc.tf.validate("soak")) << "after step " << i;
  }
  EXPECT_EQ(soak.actions(), 5000);
  EXPECT_EQ(soak.loads(), loads);
  EXPECT_GT(loads, 10) << "at least one load every 20 s of its clock";
  EXPECT_GT(settingChanges, 500);
}

}  // namespace
}  // namespace tfs::app
