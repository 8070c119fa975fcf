// The ray inspector's controller without a window: the pin keeps its ray when the panel narrows
// the view, the probe is made again only when what it depends on changes (coarse while the user
// drags, fine once the input settles), a held ray keeps its camera, and the GPU's pixel is asked
// for only of the very ray probed.
#include <gtest/gtest.h>

#include <memory>

#include "app/inspector_controller.h"
#include "tests/ui/document_support.h"

namespace tfs::app {
namespace {

const ViewRect kView{100.0f, 20.0f, 200.0f, 100.0f};
const BlockRanges kNoBlocks;

TEST(InspectorController, ThePinnedPixelIsTheOneUnderThePointerAndStaysWhenTheViewNarrows) {
  InspectorController c;
  EXPECT_FALSE(c.active());
  c.pinAt(150.5f, 30.5f, kView);  // 50 right of the view's left, 10 below its top
  EXPECT_TRUE(c.active());
  int i = -1;
  int j = -1;
  EXPECT_TRUE(c.pixel(kView, 200, 100, i, j));
  EXPECT_EQ(i, 50);
  EXPECT_EQ(j, 100 - 1 - 10) << "j counts up from the bottom";
  EXPECT_TRUE(c.pixel(kView, 400, 200, i, j)) << "twice the pixels (a HiDPI framebuffer)";
  EXPECT_EQ(i, 101);
  // The inspector's panel narrows the view by 40 on the right: the pin keeps its offset from
  // the centre, so it stays over the same ray.
  const ViewRect narrower{100.0f, 20.0f, 160.0f, 100.0f};
  EXPECT_TRUE(c.pixel(narrower, 160, 100, i, j));
  EXPECT_EQ(i, 30);
  c.pinAt(99.0f, 30.0f, kView);
  EXPECT_FALSE(c.pixel(kView, 200, 100, i, j)) << "left of the view";
  c.close();
  EXPECT_FALSE(c.active());
}

TEST(InspectorController, TheProbeIsMadeAgainOnlyWhenItsInputsChange) {
  Document doc = test::documentOf("synthetic:sphere:16");
  InspectorController c;
  EXPECT_FALSE(c.update(doc, 0, kView, 200, 100, false, kNoBlocks)) << "nothing pinned";
  c.pinAt(200.0f, 70.0f, kView);  // the centre
  ASSERT_TRUE(c.update(doc, 0, kView, 200, 100, false, kNoBlocks));
  ASSERT_TRUE(c.probe());
  EXPECT_FALSE(c.probe()->samples.empty()) << "the centre's ray crosses the sphere";
  EXPECT_FALSE(c.update(doc, 0, kView, 200, 100, false, kNoBlocks)) << "nothing changed";
  doc.tf.markChanged();
  EXPECT_TRUE(c.update(doc, 0, kView, 200, 100, false, kNoBlocks)) << "the TF changed";
  doc.settings.step *= 0.5;
  EXPECT_TRUE(c.update(doc, 0, kView, 200, 100, false, kNoBlocks)) << "the settings changed";
  doc.camera.azimuth += 10.0;
  EXPECT_TRUE(c.update(doc, 0, kView, 200, 100, true, kNoBlocks)) << "the camera moves";
  EXPECT_FALSE(c.update(doc, 0, kView, 200, 100, true, kNoBlocks))
      << "while the drag lasts, the coarse probe stays";
  EXPECT_TRUE(c.update(doc, 0, kView, 200, 100, false, kNoBlocks))
      << "once the input settles, the fine integral is made";
  EXPECT_FALSE(c.update(doc, 0, kView, 200, 100, false, kNoBlocks));
  c.pinAt(50.0f, 70.0f, kView);
  EXPECT_FALSE(c.update(doc, 0, kView, 200, 100, false, kNoBlocks));
  EXPECT_FALSE(c.probe()) << "a pin outside the view probes nothing";
}

TEST(InspectorController, AHeldRayKeepsItsCameraAndTheGpuPixelIsAskedForOfThatRayOnly) {
  Document doc = test::documentOf("synthetic:sphere:16");
  InspectorController c;
  c.pinAt(200.0f, 70.0f, kView);
  ASSERT_TRUE(c.update(doc, 0, kView, 200, 100, false, kNoBlocks));
  EXPECT_TRUE(c.wantsGpuPixel(doc, 200, 100));
  EXPECT_FALSE(c.wantsGpuPixel(doc, 100, 100)) << "an image of another size";
  c.gpuPixel = glm::dvec4(0.5);
  EXPECT_FALSE(c.wantsGpuPixel(doc, 200, 100)) << "read once";
  c.panel.holdRay = true;
  const Camera pinned = doc.camera;
  doc.camera.azimuth += 30.0;
  EXPECT_FALSE(c.update(doc, 0, kView, 200, 100, false, kNoBlocks))
      << "the held ray does not follow the camera";
  EXPECT_TRUE(c.inputs().camera == pinned);
  EXPECT_TRUE(c.heldRayMoved(doc.camera));
  EXPECT_FALSE(c.wantsGpuPixel(doc, 200, 100)) << "the view no longer shows the held ray";
}

TEST(InspectorController, APinGivenOnTheCommandLineIsPlacedWhenTheViewIsLaidOut) {
  Document doc = test::documentOf("synthetic:sphere:16");
  InspectorController c;
  c.pinPixelLater(10, 20);
  EXPECT_TRUE(c.active());
  ASSERT_TRUE(c.update(doc, 0, kView, 200, 100, false, kNoBlocks));
  EXPECT_EQ(c.inputs().i, 10);
  EXPECT_EQ(c.inputs().j, 100 - 1 - 20);
}

}  // namespace
}  // namespace tfs::app
