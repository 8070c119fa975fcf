// The document and the soak driver, without a window: a scene opened and saved again is the same
// scene, and a long soak leaves a document whose every setting and TF is still valid.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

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

std::shared_ptr<Volume> volumeOf(const std::string& source, double lo, double hi,
                                 const std::string& modality) {
  auto v = std::make_shared<Volume>();
  v->source = source;
  v->range = {lo, hi};
  v->modality = modality;
  return v;
}

const TransferFunction& builtIn(const std::vector<PresetEntry>& presets, const char* name) {
  for (const PresetEntry& p : presets) {
    if (p.name == name) {
      return p.tf;
    }
  }
  throw std::runtime_error(std::string("no built-in ") + name);
}

// The head CT on CT bone, then an MRI of values 0..130: CT bone does not suit it (a solid brown
// box), so the MRI gets its default and CT bone is offered back; another CT keeps it.
TEST(Document, ATfInHounsfieldUnitsDoesNotSuitAnMri) {
  const auto presets = builtInPresets();
  const TransferFunction& bone = builtIn(presets, "CT bone");
  const auto ct = volumeOf("head.dcm", -1024.0, 3071.0, "CT");
  EXPECT_TRUE(tfSuits(bone, nullptr, *ct));
  EXPECT_FALSE(tfSuits(bone, ct.get(), *volumeOf("ch2.nii.gz", 0.0, 130.0, "")));
  EXPECT_FALSE(tfSuits(bone, nullptr, *volumeOf("ch2.nii.gz", 0.0, 130.0, "")))
      << "the value ranges alone tell";
  EXPECT_FALSE(tfSuits(bone, ct.get(), *volumeOf("mr.dcm", -1024.0, 3071.0, "MR")))
      << "another modality";
  EXPECT_TRUE(tfSuits(bone, ct.get(), *volumeOf("ct2.nrrd", -1000.0, 2000.0, "")));
  TransferFunction band;
  band.color = {{0.0, {1.0, 1.0, 1.0}}};
  band.opacity = {{0.0, 0.0}, {100.0, 0.0}, {130.0, 0.8}, {160.0, 0.0}, {255.0, 0.0}};
  EXPECT_TRUE(tfSuits(band, nullptr, *volumeOf("ramp.nrrd", 0.0, 255.0, "")))
      << "a narrow band inside the data";
  TransferFunction normalized = TransferFunction::defaultRamp(0.0, 1.0);
  normalized.space = TfSpace::Normalized;
  EXPECT_TRUE(tfSuits(normalized, ct.get(), *volumeOf("ch2.nii.gz", 0.0, 130.0, "")));
}

// Each volume keeps its own TF (as in Slicer): a user's TF that does not suit the new volume is
// set aside to offer back; returning to a volume brings back the TF it had.
TEST(Document, EachVolumeKeepsItsOwnTf) {
  const auto presets = builtInPresets();
  Document doc;
  doc.tf = builtIn(presets, "CT bone");
  doc.tfIsDefault = false;
  EXPECT_EQ(doc.openVolume(*volumeOf("ch2.nii.gz", 0.0, 130.0, "")), TfOnOpen::Keep)
      << "the first volume keeps the TF chosen for it (--tf)";
  doc.volume = volumeOf("head.dcm", -1024.0, 3071.0, "CT");
  doc.tf = builtIn(presets, "CT bone");
  doc.tfIsDefault = false;
  const auto mri = volumeOf("ch2.nii.gz", 0.0, 130.0, "");
  EXPECT_EQ(doc.openVolume(*mri), TfOnOpen::Default);
  ASSERT_TRUE(doc.previousTf);
  EXPECT_EQ(doc.previousTf->name, "CT bone") << "offered with Keep the previous TF";
  doc.volume = mri;
  doc.tf = TransferFunction::defaultRamp(0.0, 130.0);
  doc.tf.name = "my MRI ramp";
  doc.tfIsDefault = false;
  EXPECT_EQ(doc.openVolume(*volumeOf("head.dcm", -1024.0, 3071.0, "CT")), TfOnOpen::Remembered);
  EXPECT_EQ(doc.tf.name, "CT bone");
  EXPECT_FALSE(doc.previousTf);
  doc.volume = volumeOf("head.dcm", -1024.0, 3071.0, "CT");
  EXPECT_EQ(doc.openVolume(*mri), TfOnOpen::Remembered);
  EXPECT_EQ(doc.tf.name, "my MRI ramp");
  doc.volume = mri;
  EXPECT_EQ(doc.openVolume(*volumeOf("other-mri.nii", 0.0, 140.0, "")), TfOnOpen::Keep)
      << "a TF that suits the new volume stays";
  doc.tfIsDefault = true;
  EXPECT_EQ(doc.openVolume(*volumeOf("third.nii", 0.0, 1.0, "")), TfOnOpen::Default);
  EXPECT_FALSE(doc.previousTf) << "a default TF is not offered back";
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
