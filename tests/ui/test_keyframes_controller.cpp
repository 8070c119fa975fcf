// The keyframes' controller without a window: views become keyframes a segment apart, one volume
// per movie, the tab's time puts the blended scene into the document, and keyframes from a file
// keep their export size and name their volume so that it loads from anywhere.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <stdexcept>

#include "app/keyframes_controller.h"
#include "tests/ui/document_support.h"

namespace tfs::app {
namespace {

TEST(KeyframesController, ViewsBecomeKeyframesASegmentApartOfOneVolume) {
  KeyframesController c;
  Document none;
  EXPECT_THROW(c.addView(none, -1), std::exception);
  EXPECT_TRUE(c.empty());
  Document doc = test::documentOf("synthetic:sphere:16");
  doc.camera.azimuth = 0.0;
  c.addView(doc, -1);
  EXPECT_DOUBLE_EQ(c.panel.time, kSecondsPerSegment) << "the next one goes a segment later";
  doc.camera.azimuth = 90.0;
  const std::string said = c.addView(doc, -1);
  EXPECT_NE(said.find("keyframe 2"), std::string::npos) << said;
  ASSERT_EQ(c.animation.keyframes.size(), 2u);
  EXPECT_DOUBLE_EQ(c.animation.keyframes[1].time, kSecondsPerSegment);
  doc.camera.azimuth = 60.0;
  c.addView(doc, 1);
  EXPECT_EQ(c.animation.keyframes.size(), 2u) << "replaced, not added";
  EXPECT_DOUBLE_EQ(c.animation.keyframes[1].scene.camera.azimuth, 60.0);
  Document other = test::documentOf("synthetic:marschner-lobb:16");
  EXPECT_THROW(c.addView(other, -1), std::exception) << "a movie shows one volume";
  EXPECT_EQ(c.animation.keyframes.size(), 2u);
}

TEST(KeyframesController, TheTabsTimePutsTheBlendedSceneIntoTheDocument) {
  KeyframesController c;
  Document doc = test::documentOf("synthetic:sphere:16");
  doc.camera.azimuth = 0.0;
  c.addView(doc, -1);
  doc.camera.azimuth = 80.0;
  doc.tf.opacity.back().alpha = 0.25;
  doc.tf.markChanged();
  c.addView(doc, -1);
  c.panel.time = 0.0;
  EXPECT_TRUE(c.showTime(doc)) << "the TF of the first keyframe comes back";
  EXPECT_DOUBLE_EQ(doc.camera.azimuth, 0.0);
  c.panel.time = 0.5 * kSecondsPerSegment;
  c.showTime(doc);
  EXPECT_GT(doc.camera.azimuth, 0.0);
  EXPECT_LT(doc.camera.azimuth, 80.0);
  c.panel.time = kSecondsPerSegment;
  c.showTime(doc);
  EXPECT_FALSE(c.showTime(doc)) << "the same time again changes no TF";
}

TEST(KeyframesController, KeyframesFromAFileKeepTheirSizeAndGetADefaultTf) {
  KeyframesController c;
  Animation anim;
  Keyframe k;
  k.scene.volume.path = "head.nrrd";  // relative: made absolute, so that it loads from anywhere
  anim.keyframes.push_back(k);
  anim.size = std::array<int, 2>{320, 180};
  c.panel.playing = true;
  c.take(anim);
  EXPECT_FALSE(c.panel.playing);
  EXPECT_EQ(c.panel.exportWidth, 320);
  EXPECT_EQ(c.saved().size, (std::array<int, 2>{320, 180}));
  EXPECT_TRUE(std::filesystem::path(c.animation.keyframes[0].scene.volume.path).is_absolute());
  EXPECT_FALSE(c.animation.keyframes[0].scene.tf);
  c.complete(test::documentOf("synthetic:sphere:16"));
  EXPECT_TRUE(c.animation.keyframes[0].scene.tf) << "the volume's default ramp";
  EXPECT_EQ(keyframeVolumePath("synthetic:sphere:8"), "synthetic:sphere:8");
}

}  // namespace
}  // namespace tfs::app
