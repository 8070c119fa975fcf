// Keyframes (docs/contract.md §8, §10): the interpolation's closed forms (shorter arc, log zoom, TF
// curves on the union of knots, the reference-step conversion, widgets paired or fading,
// switches held), the frame count and times, the orbit, animation files and their errors, and
// the movie file names.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/core/error.h"
#include "renderer/formats/scene/animation.h"
#include "renderer/image/movie_file.h"
#include "renderer/tf/tf_blend.h"
#include "test_support.h"

namespace tfs {
namespace {

using nlohmann::json;
using test::expectContains;
using test::messageOf;

TransferFunction ramp(double lo, double hi, double alpha, glm::dvec3 rgb) {
  TransferFunction tf;
  tf.color = {{lo, rgb}, {hi, glm::dvec3(1.0) - rgb}};
  tf.opacity = {{lo, 0.0}, {hi, alpha}};
  return tf;
}

TEST(AnimationCamera, AzimuthTakesTheShorterArcZoomIsLogLinearTheRestLinear) {
  Camera a;
  a.azimuth = 350.0;
  a.elevation = 10.0;
  a.roll = 0.0;
  a.zoom = 1.0;
  a.pan = {0.0, 0.2};
  a.projection = Projection::Orthographic;
  Camera b = a;
  b.azimuth = 30.0;
  b.elevation = 50.0;
  b.roll = 90.0;
  b.zoom = 4.0;
  b.pan = {0.4, 0.0};
  b.projection = Projection::Perspective;
  const Camera h = blendCameras(a, b, 0.5);
  EXPECT_NEAR(h.azimuth, 10.0, 1e-12);  // through 0, not back through 190
  EXPECT_NEAR(blendCameras(a, b, 0.25).azimuth, 0.0, 1e-12);
  EXPECT_NEAR(h.elevation, 30.0, 1e-12);
  EXPECT_NEAR(h.roll, 45.0, 1e-12);
  EXPECT_NEAR(h.zoom, 2.0, 1e-12);  // sqrt(1 * 4)
  EXPECT_NEAR(blendCameras(a, b, 0.25).zoom, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(h.pan.x, 0.2, 1e-12);
  EXPECT_NEAR(h.pan.y, 0.1, 1e-12);
  EXPECT_EQ(blendCameras(a, b, 0.999).projection, Projection::Orthographic);
  EXPECT_EQ(blendCameras(a, b, 1.0), b);
  EXPECT_EQ(blendCameras(a, b, 0.0), a);
  // The other way round goes back along the same arc.
  EXPECT_NEAR(blendCameras(b, a, 0.5).azimuth, 10.0, 1e-12);
}

TEST(AnimationSettings, NumbersBlendSwitchesHoldUntilTheNextKeyframe) {
  RenderSettings a;
  a.step = 0.5;
  a.background = {0.0, 0.0, 0.0};
  a.crop = std::array<double, 6>{0, 10, 0, 10, 0, 10};
  a.mode = RenderMode::Composite;
  a.shading.enabled = false;
  a.shading.ambient = 0.2;
  a.shadows.light = {LightFrame::Camera, {350.0, 0.0, 0.0}};
  RenderSettings b = a;
  b.step = 1.5;
  b.background = {1.0, 0.5, 0.0};
  b.crop = std::array<double, 6>{2, 8, 0, 10, 4, 10};
  b.mode = RenderMode::MaximumIntensity;
  b.shading.enabled = true;
  b.shading.ambient = 0.6;
  b.referenceStep = 2.0;  // set in b only: a's (unset) holds
  b.shadows.light = {LightFrame::Camera, {10.0, 40.0, 0.0}};
  const RenderSettings h = blendRenderSettings(a, b, 0.25);
  EXPECT_DOUBLE_EQ(h.step, 0.75);
  EXPECT_DOUBLE_EQ(h.background.x, 0.25);
  EXPECT_DOUBLE_EQ(h.background.y, 0.125);
  EXPECT_DOUBLE_EQ(h.shading.ambient, 0.3);
  ASSERT_TRUE(h.crop.has_value());
  EXPECT_DOUBLE_EQ((*h.crop)[0], 0.5);
  EXPECT_DOUBLE_EQ((*h.crop)[1], 9.5);
  EXPECT_DOUBLE_EQ((*h.crop)[4], 1.0);
  EXPECT_EQ(h.mode, RenderMode::Composite);
  EXPECT_FALSE(h.shading.enabled);
  EXPECT_FALSE(h.referenceStep.has_value());
  EXPECT_NEAR(h.shadows.light.value.x, 355.0, 1e-12);  // the shorter arc through 0
  EXPECT_NEAR(h.shadows.light.value.y, 10.0, 1e-12);
  EXPECT_EQ(blendRenderSettings(a, b, 0.999).mode, RenderMode::Composite);
  EXPECT_EQ(blendRenderSettings(a, b, 1.0), b);
}

TEST(AnimationTf, CurvesBlendOnTheUnionOfKnotsExactly) {
  TransferFunction a = ramp(0.0, 100.0, 0.4, {1.0, 0.0, 0.0});
  a.opacity.insert(a.opacity.begin() + 1, {30.0, 0.1});
  TransferFunction b = ramp(20.0, 80.0, 0.8, {0.0, 0.0, 1.0});
  b.color.insert(b.color.begin() + 1, {50.0, {0.0, 1.0, 0.0}});
  for (const double u : {0.1, 0.5, 0.9}) {
    const TransferFunction h = blendTransferFunctions(a, b, u, 0.0, 100.0);
    // The union: 0, 20, 30, 50 (colour), 80, 100.
    EXPECT_EQ(h.opacity.size(), 5u);
    EXPECT_EQ(h.color.size(), 5u);
    for (double x = -10.0; x <= 110.0; x += 0.75) {
      const double alpha = (1.0 - u) * a.sampleOpacity(x) + u * b.sampleOpacity(x);
      EXPECT_NEAR(h.sampleOpacity(x), alpha, 1e-12) << "x " << x << " u " << u;
      const glm::dvec3 c = (1.0 - u) * a.sampleColor(x) + u * b.sampleColor(x);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(h.sampleColor(x)[i], c[i], 1e-12) << "x " << x << " u " << u;
      }
    }
  }
  EXPECT_TRUE(blendTransferFunctions(a, b, 0.0, 0.0, 100.0).sameContent(a));
  EXPECT_TRUE(blendTransferFunctions(a, b, 1.0, 0.0, 100.0).sameContent(b));
}

TEST(AnimationTf, TheLaterKeyframeIsBroughtToTheEarliersReferenceStep) {
  TransferFunction a;
  a.referenceStep = 1.0;
  a.opacity = {{0.0, 0.3}};
  TransferFunction b = a;
  b.referenceStep = 0.5;
  b.opacity = {{0.0, 0.3}};
  // b's 0.3 per half voxel is 1 − 0.7² = 0.51 per voxel.
  EXPECT_NEAR(convertOpacity(0.3, 0.5, 1.0), 0.51, 1e-15);
  const TransferFunction h = blendTransferFunctions(a, b, 0.5, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(h.referenceStep, 1.0);
  EXPECT_NEAR(h.sampleOpacity(0.0), (0.3 + 0.51) / 2.0, 1e-15);
}

TEST(AnimationTf, ANormalizedKeyframeIsMovedToTheEarliersDataSpace) {
  const TransferFunction a = ramp(0.0, 1000.0, 0.5, {1.0, 1.0, 1.0});
  TransferFunction b = ramp(0.25, 0.75, 0.5, {1.0, 1.0, 1.0});
  b.space = TfSpace::Normalized;
  const TransferFunction h = blendTransferFunctions(a, b, 0.5, 0.0, 1000.0);
  EXPECT_EQ(h.space, TfSpace::Data);
  for (const double v : {0.0, 100.0, 250.0, 500.0, 750.0, 900.0}) {
    const double alpha = 0.5 * a.sampleOpacity(v) + 0.5 * b.sampleOpacity(v / 1000.0);
    EXPECT_NEAR(h.sampleOpacity(v), alpha, 1e-12) << v;
  }
}

TEST(AnimationTf, WidgetsAndGaussiansPairByIndexAndTheUnpairedFade) {
  TransferFunction a = ramp(0.0, 1.0, 0.0, {1.0, 1.0, 1.0});
  TransferFunction b = a;
  TfWidget w;
  w.v0 = 0.0;
  w.v1 = 0.4;
  w.alpha = 0.2;
  a.widgets = {w};
  TfWidget w2 = w;
  w2.v0 = 0.2;
  w2.v1 = 0.6;
  w2.alpha = 0.6;
  w2.rgb = {0.0, 0.0, 1.0};
  TfWidget extra = w;
  extra.alpha = 0.8;
  b.widgets = {w2, extra};
  a.gaussians = {{0.5, 0.1, 0.4}};
  const TransferFunction h = blendTransferFunctions(a, b, 0.25, 0.0, 1.0);
  ASSERT_EQ(h.widgets.size(), 2u);
  EXPECT_DOUBLE_EQ(h.widgets[0].v0, 0.05);
  EXPECT_DOUBLE_EQ(h.widgets[0].v1, 0.45);
  EXPECT_DOUBLE_EQ(h.widgets[0].alpha, 0.3);
  EXPECT_DOUBLE_EQ(h.widgets[0].rgb.x, 0.75);
  EXPECT_DOUBLE_EQ(h.widgets[1].alpha, 0.2);  // fades in: 0.8 · u
  ASSERT_EQ(h.gaussians.size(), 1u);
  EXPECT_DOUBLE_EQ(h.gaussians[0].height, 0.3);  // fades out: 0.4 · (1 − u)
}

Animation twoKeys(double t0, double t1) {
  Animation anim;
  Keyframe k;
  k.scene.volume.path = "synthetic:sphere:8";
  k.scene.tf = ramp(0.0, 1.0, 0.5, {1.0, 1.0, 1.0});
  k.time = t0;
  k.scene.camera.azimuth = 0.0;
  anim.keyframes.push_back(k);
  k.time = t1;
  k.scene.camera.azimuth = 90.0;
  k.scene.settings.mode = RenderMode::MaximumIntensity;
  anim.keyframes.push_back(k);
  return anim;
}

TEST(AnimationFrames, BothEndsAreFramesAndTheOrbitAddsOnTop) {
  Animation anim = twoKeys(0.0, 2.5);
  anim.fps = 30.0;
  EXPECT_EQ(frameCount(anim), 76);  // round(2.5 · 30) + 1
  EXPECT_DOUBLE_EQ(frameScene(anim, 0, 0, 1).camera.azimuth, 0.0);
  EXPECT_DOUBLE_EQ(frameScene(anim, 75, 0, 1).camera.azimuth, 90.0);
  EXPECT_EQ(frameScene(anim, 74, 0, 1).settings.mode, RenderMode::Composite);
  EXPECT_EQ(frameScene(anim, 75, 0, 1).settings.mode, RenderMode::MaximumIntensity);
  EXPECT_NEAR(frameScene(anim, 30, 0, 1).camera.azimuth, 36.0, 1e-12);
  anim.orbit = 360.0;
  anim.duration = 5.0;  // the last keyframe holds from 2.5 s
  EXPECT_EQ(frameCount(anim), 151);
  EXPECT_NEAR(frameScene(anim, 30, 0, 1).camera.azimuth, 36.0 + 72.0, 1e-9);
  EXPECT_NEAR(frameScene(anim, 120, 0, 1).camera.azimuth, std::remainder(90.0 + 288.0, 360.0),
              1e-9);
  // One keyframe: a turntable of kSecondsPerSegment.
  anim.keyframes.pop_back();
  anim.duration.reset();
  EXPECT_DOUBLE_EQ(animationDuration(anim), kSecondsPerSegment);
  EXPECT_NEAR(frameScene(anim, 30, 0, 1).camera.azimuth, 180.0, 1e-9);
}

TEST(AnimationFrames, TimesMustIncreaseAndTheVolumeBeOne) {
  Animation anim = twoKeys(1.0, 1.0);
  expectContains(messageOf<InputError>([&] { checkAnimation(anim, "anim.json"); }),
                 "anim.json: keyframe 1: time 1 does not come after keyframe 0's 1");
  anim = twoKeys(0.0, 1.0);
  anim.keyframes[1].scene.volume.path = "synthetic:sphere:16";
  expectContains(messageOf<InputError>([&] { checkAnimation(anim, "--scene"); }),
                 "keyframe 1: its volume synthetic:sphere:16 is not keyframe 0's");
  anim = twoKeys(0.0, 1.0);
  anim.keyframes[0].time = -1.0;
  expectContains(messageOf<InputError>([&] { checkAnimation(anim, "x"); }),
                 "keyframe 0: time: expected a number in [0, 1e+06], got -1");
}

TEST(AnimationFrames, KeyframesWithLabelsNameOneMapAndTheirTablesDoNotBlend) {
  Animation anim = twoKeys(0.0, 1.0);
  anim.keyframes[1].scene.volume.labels =
      SceneLabels{"/data/seg.nrrd", "", std::nullopt, LabelMode::Off};
  EXPECT_NO_THROW(checkAnimation(anim, "anim.json"));  // keyframe 0 shows the TF alone
  ASSERT_NE(animationLabelMap(anim), nullptr);
  EXPECT_EQ(*animationLabelMap(anim), "/data/seg.nrrd");
  anim.fps = 10.0;
  EXPECT_FALSE(frameScene(anim, 9, 0, 1).volume.labels) << "keyframe 0's until keyframe 1";
  EXPECT_EQ(frameScene(anim, 10, 0, 1).volume.labels->mode, LabelMode::Off);
  anim.keyframes[0].scene.volume.labels =
      SceneLabels{"/data/other.nrrd", "", std::nullopt, LabelMode::Mask};
  expectContains(messageOf<InputError>([&] { checkAnimation(anim, "anim.json"); }),
                 "anim.json: keyframe 1: its label map /data/seg.nrrd is not the other keyframes' "
                 "/data/other.nrrd (a movie shows one label map");
}

TEST(AnimationFile, LabelPathsResolveAgainstTheKeyframesFileAndSaveRelativeToTheAnimation) {
  const auto dir = test::scratchDir();
  std::filesystem::create_directories(dir / "scenes");
  test::writeText(dir / "scenes" / "a.scene.json", R"({"format": "tfstudio.scene", "version": 1,
    "volume": {"path": "synthetic:sphere:8",
               "labels": {"path": "seg.nrrd", "table": "seg.ctbl", "mode": "off"}}})");
  test::writeText(dir / "anim.json", R"({"format": "tfstudio.animation", "version": 1,
    "keyframes": [{"time": 0, "scene": "scenes/a.scene.json"}]})");
  const Animation a = loadAnimation((dir / "anim.json").string());
  const SceneLabels& l = *a.keyframes[0].scene.volume.labels;
  EXPECT_EQ(std::filesystem::path(l.path), dir / "scenes" / "seg.nrrd");
  EXPECT_EQ(std::filesystem::path(l.tablePath), dir / "scenes" / "seg.ctbl");
  EXPECT_EQ(l.mode, LabelMode::Off);
  saveAnimation(a, (dir / "again.json").string());
  const Animation b = loadAnimation((dir / "again.json").string());
  EXPECT_EQ(std::filesystem::path(b.keyframes[0].scene.volume.labels->path),
            dir / "scenes" / "seg.nrrd");
  const std::string text = test::readText(dir / "again.json");
  expectContains(text, "scenes/seg.nrrd");
}

TEST(AnimationFile, RoundTripsWithScenesByPathAndKeepsUnknownKeys) {
  const auto dir = test::scratchDir();
  test::writeText(dir / "b.scene.json", R"({"format": "tfstudio.scene", "version": 1,
    "volume": {"path": "synthetic:sphere:8"}, "camera": {"azimuth": 45}})");
  test::writeText(dir / "anim.json", R"({"format": "tfstudio.animation", "version": 1,
    "fps": 24, "orbit": 90, "size": [320, 240], "note": {"kept": true},
    "keyframes": [
      {"time": 0, "scene": {"format": "tfstudio.scene", "version": 1,
                            "volume": {"path": "synthetic:sphere:8"}}},
      {"time": 1.5, "scene": "b.scene.json"}]})");
  const Animation a = loadAnimation((dir / "anim.json").string());
  ASSERT_EQ(a.keyframes.size(), 2u);
  EXPECT_DOUBLE_EQ(a.fps, 24.0);
  EXPECT_DOUBLE_EQ(a.orbit, 90.0);
  EXPECT_EQ(a.size, (std::array<int, 2>{320, 240}));
  EXPECT_DOUBLE_EQ(a.keyframes[1].time, 1.5);
  EXPECT_DOUBLE_EQ(a.keyframes[1].scene.camera.azimuth, 45.0);
  saveAnimation(a, (dir / "again.json").string());
  const Animation b = loadAnimation((dir / "again.json").string());
  EXPECT_DOUBLE_EQ(b.keyframes[1].scene.camera.azimuth, 45.0);
  EXPECT_EQ(b.document["note"]["kept"], true);
  EXPECT_EQ(frameCount(b), 37);  // round(1.5 · 24) + 1
}

TEST(AnimationFile, ErrorsNameTheFileAndTheJsonPath) {
  const auto dir = test::scratchDir();
  const auto load = [&](const std::string& text) {
    test::writeText(dir / "bad.json", text);
    return messageOf<InputError>([&] { loadAnimation((dir / "bad.json").string()); });
  };
  const std::string head = R"({"format": "tfstudio.animation", "version": 1, )";
  const std::string scene = R"({"format": "tfstudio.scene", "version": 1})";
  expectContains(load(head + R"("keyframes": [{"time": "x", "scene": )" + scene + "}]}"),
                 "bad.json: keyframes[0].time: expected a number");
  expectContains(load(head + R"("keyframes": [{"time": 0, "scene": )" + scene +
                      R"(}, {"time": 0, "scene": )" + scene + "}]}"),
                 "keyframe 1: time 0 does not come after");
  expectContains(load(head + R"("keyframes": [{"time": 0, "scene": {"format": "tfstudio.scene",
                      "version": 1, "render": {"step": -1}}}]})"),
                 "keyframes[0].scene: render.step");
  expectContains(load(head + R"("fps": 0, "keyframes": [{"time": 0, "scene": )" + scene + "}]}"),
                 "bad.json: fps: expected a number in [0.01, 1000], got 0");
  // Every number has its flag's range (--orbit's ±36000, --duration's (0, 1e6]), from a file too.
  expectContains(
      load(head + R"("orbit": 1e308, "keyframes": [{"time": 0, "scene": )" + scene + "}]}"),
      "bad.json: orbit: expected a number in [-36000, 36000], got 1e+308");
  expectContains(
      load(head + R"("duration": 2e6, "keyframes": [{"time": 0, "scene": )" + scene + "}]}"),
      "bad.json: duration: expected a number in (0, 1e+06], got 2000000");
  expectContains(load(head + R"("keyframes": [{"time": 1e7, "scene": )" + scene + "}]}"),
                 "keyframe 0: time: expected a number in [0, 1e+06], got 10000000");
  expectContains(load(head + R"("keyframes": [{"time": 0, "scene": "missing.scene.json"}]})"),
                 "missing.scene.json");
  expectContains(load(head + R"("size": [641], "keyframes": []})"), "bad.json: size: expected");
  expectContains(load(R"({"format": "tfstudio.scene", "version": 1})"),
                 "bad.json: format: expected \"tfstudio.animation\"");
}

TEST(AnimationEditing, KeyframesInsertInOrderReplaceAtTheSameTimeAndRetimeBetweenNeighbours) {
  Animation anim = twoKeys(0.0, 2.0);
  Keyframe k = anim.keyframes[0];
  k.scene.camera.azimuth = 45.0;
  k.time = 1.0;
  EXPECT_EQ(insertKeyframe(anim, k), 1u);
  ASSERT_EQ(anim.keyframes.size(), 3u);
  k.scene.camera.azimuth = 50.0;
  k.time = 1.0004;  // within the gap: replaces
  EXPECT_EQ(insertKeyframe(anim, k), 1u);
  EXPECT_EQ(anim.keyframes.size(), 3u);
  EXPECT_DOUBLE_EQ(anim.keyframes[1].scene.camera.azimuth, 50.0);
  EXPECT_DOUBLE_EQ(anim.keyframes[1].time, 1.0);
  k.time = 5.0;
  EXPECT_EQ(insertKeyframe(anim, k), 3u);
  retimeKeyframe(anim, 1, 2.5);  // not past keyframe 2 at 2 s
  EXPECT_DOUBLE_EQ(anim.keyframes[1].time, 2.0 - kMinKeyframeGap);
  retimeKeyframe(anim, 0, -3.0);
  EXPECT_DOUBLE_EQ(anim.keyframes[0].time, 0.0);
  swapKeyframes(anim, 0, 1);
  EXPECT_DOUBLE_EQ(anim.keyframes[0].scene.camera.azimuth, 50.0);
  EXPECT_DOUBLE_EQ(anim.keyframes[0].time, 0.0);
  EXPECT_NO_THROW(checkAnimation(anim, "edited"));
}

TEST(MovieFiles, PatternsTakeOneFrameNumberAndMp4SizesAreEven) {
  EXPECT_EQ(framePath("out/f%04d.png", 7), "out/f0007.png");
  EXPECT_EQ(framePath("f%d.exr", 12), "f12.exr");
  EXPECT_EQ(framePath("100%%-%3d.png", 5), "100%-  5.png");
  expectContains(messageOf<InputError>([] { checkFramePattern("frames.png"); }),
                 "frames.png: an image sequence needs exactly one %04d");
  expectContains(messageOf<InputError>([] { checkFramePattern("f%04d-%04d.png"); }), "has 2");
  expectContains(messageOf<InputError>([] { checkFramePattern("f%s.png"); }), "one %d");
  expectContains(messageOf<InputError>([] { checkFramePattern("f%099d.png"); }), "one %d");
  EXPECT_NO_THROW(checkMp4Size("m.mp4", 1280, 720));
  expectContains(messageOf<InputError>([] { checkMp4Size("m.mp4", 641, 480); }),
                 "m.mp4: H.264 in yuv420p needs an even width and height, and 641x480 is not "
                 "(try --size 642x480");
  EXPECT_EQ(movieOutputFor("out/frame.png", ".exr"), "out/frame-%04d.png");
  EXPECT_EQ(movieOutputFor("out/frame", ".exr"), "out/frame-%04d.exr");
  EXPECT_EQ(movieOutputFor("out/m.mp4", ".png"), "out/m.mp4");
  EXPECT_TRUE(isMp4Path("a/B.MP4"));
  EXPECT_FALSE(isMp4Path("a/f%04d.png"));
}

}  // namespace
}  // namespace tfs
