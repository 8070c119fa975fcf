// The four-view layout's controller without a window: the panes tile the view, the grey window
// starts from the TF's visible span and follows a right-drag (right widens, up raises the level),
// the cursor stays inside the volume, and a pane's image is remade exactly when what it shows
// changed.
#include <gtest/gtest.h>

#include <memory>

#include "app/slice_views.h"
#include "tests/ui/document_support.h"

namespace tfs::app {
namespace {

TEST(SliceViews, ThePanesTileTheViewWithTheThreeDViewTopLeft) {
  SliceViews s;
  const ViewRect view = s.layout({10.0f, 20.0f, 400.0f, 300.0f});
  EXPECT_FLOAT_EQ(view.x, 10.0f);
  EXPECT_FLOAT_EQ(view.w, 199.0f);
  EXPECT_FLOAT_EQ(view.h, 149.0f);
  EXPECT_TRUE(s.panes[0].contains(300.0f, 30.0f)) << "axial: top right";
  EXPECT_TRUE(s.panes[1].contains(20.0f, 300.0f)) << "coronal: bottom left";
  EXPECT_TRUE(s.panes[2].contains(300.0f, 300.0f)) << "sagittal: bottom right";
  EXPECT_FALSE(s.panes[0].contains(100.0f, 100.0f));
}

TEST(SliceViews, GreyStartsFromTheTfsVisibleSpanAndACtWindowReplacesIt) {
  Document doc = test::documentOf("synthetic:sphere:16");
  doc.tf.opacity = {{0.25, 0.0}, {0.5, 0.6}, {0.75, 0.0}, {1.0, 0.0}};
  doc.tf.markChanged();
  SliceViews s;
  EXPECT_FALSE(s.ensureWindow(doc)) << "not grey";
  s.toggleGrey();
  ASSERT_TRUE(s.ensureWindow(doc));
  const auto [lo, hi] = visibleSpan(doc.tf);
  const double dlo = doc.tf.toDataX(lo, doc.volume->range[0], doc.volume->range[1]);
  const double dhi = doc.tf.toDataX(hi, doc.volume->range[0], doc.volume->range[1]);
  EXPECT_DOUBLE_EQ(s.windowCentre(), 0.5 * (dlo + dhi));
  EXPECT_DOUBLE_EQ(s.windowWidth(), dhi - dlo);
  EXPECT_FALSE(s.ensureWindow(doc)) << "set once";
  s.setWindow(80.0, 40.0);
  EXPECT_DOUBLE_EQ(s.windowWidth(), 80.0);
  EXPECT_DOUBLE_EQ(s.windowCentre(), 40.0);
  s.forgetWindow();
  EXPECT_TRUE(s.ensureWindow(doc)) << "a new volume starts again from the TF";
}

TEST(SliceViews, ARightDragWidensToTheRightAndRaisesTheLevelUpward) {
  SliceViews s;
  s.layout({0.0f, 0.0f, 400.0f, 400.0f});
  EXPECT_FALSE(s.beginWindowDrag(300.0f, 100.0f)) << "not grey";
  s.setWindow(100.0, 50.0);
  EXPECT_FALSE(s.beginWindowDrag(50.0f, 50.0f)) << "the 3D view is no pane";
  ASSERT_TRUE(s.beginWindowDrag(300.0f, 100.0f));
  s.dragWindowTo(320.0f, 80.0f, 1000.0, false);
  EXPECT_GT(s.windowWidth(), 100.0);
  EXPECT_GT(s.windowCentre(), 50.0);
  const double coarse = s.windowWidth() - 100.0;
  s.dragWindowTo(320.0f, 100.0f, 1000.0, true);
  EXPECT_NEAR(s.windowWidth() - 100.0, coarse / 5.0, 1e-9) << "Shift: a fifth of the rate";
  EXPECT_DOUBLE_EQ(s.windowCentre(), 50.0);
  s.dragWindowTo(-1e6f, 100.0f, 1000.0, false);
  EXPECT_GT(s.windowWidth(), 0.0) << "never narrower than nothing";
  s.endWindowDrag();
  EXPECT_FALSE(s.windowDragging());
}

TEST(SliceViews, TheCursorStaysInsideAndAPaneIsRemadeWhenWhatItShowsChanged) {
  SliceViews s;
  s.keepCursorInside({16, 8, 4});
  EXPECT_EQ(s.cursor, (std::array<int, 3>{8, 4, 2})) << "none yet: the centre voxel";
  s.stepCursor(2, 5, 4);
  EXPECT_EQ(s.cursor[2], 3);
  s.stepCursor(2, -10, 4);
  EXPECT_EQ(s.cursor[2], 0);
  s.cursor = {20, 1, 1};
  s.keepCursorInside({16, 8, 4});
  EXPECT_EQ(s.cursor, (std::array<int, 3>{8, 4, 2}));

  Document doc = test::documentOf("synthetic:sphere:16");
  const std::string k0 = s.paneKey(doc, 0, 3, 0);
  EXPECT_EQ(s.paneKey(doc, 0, 3, 7), k0) << "no labels: their version does not matter";
  EXPECT_NE(s.paneKey(doc, 0, 4, 0), k0);
  EXPECT_NE(s.paneKey(doc, 1, 3, 0), k0);
  doc.tf.markChanged();
  const std::string k1 = s.paneKey(doc, 0, 3, 0);
  EXPECT_NE(k1, k0);
  s.toggleGrey();
  EXPECT_NE(s.paneKey(doc, 0, 3, 0), k1);
  // With labels in mask mode, their fill and outline are part of what the image shows.
  doc.labels = std::make_shared<const LabelMap>();
  const std::string withLabels = s.paneKey(doc, 0, 3, 0);
  s.labelFill = 0.2;
  const std::string filled = s.paneKey(doc, 0, 3, 0);
  EXPECT_NE(filled, withLabels);
  s.labelOutline = false;
  EXPECT_NE(s.paneKey(doc, 0, 3, 0), filled);
  EXPECT_NE(s.paneKey(doc, 0, 3, 1), s.paneKey(doc, 0, 3, 0)) << "the table's version counts now";
}

}  // namespace
}  // namespace tfs::app
