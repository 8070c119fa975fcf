// The four-view layout end to end: the real app under Xvfb shows the three slices; a Ctrl+click
// on a voxel of the coronal slice moves the cursor there and pins the ray inspector on the 3D
// view's pixel through that voxel's centre, where the camera projects it.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gui_test_support.h"
#include "renderer/render/slice.h"
#include "renderer/volume/synthetic.h"

namespace fs = std::filesystem;
using tfs::test::runCommand;

TEST(GuiSlices, ACtrlClickOnASliceMovesTheCursorAndPinsTheRayThroughIt) {
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "slices";
  fs::remove_all(out);
  fs::create_directories(out);
  // Seen from the front, orthographic: the 3D view's x is the box's x, its y the box's y.
  {
    std::ofstream scene(out / "front.scene.json");
    scene << R"({"format": "tfstudio.scene", "version": 1,
      "volume": {"path": "synthetic:sphere:32"},
      "camera": {"projection": "orthographic", "azimuth": 0, "elevation": 0, "zoom": 1}})";
  }
  int rc = 0;
  // Where the slices lie: the screenshot run prints each image's corner and voxel size.
  const std::string shot =
      runCommand("XDG_CONFIG_HOME='" + (out / "config").string() +
                     "' bash '" TFS_SOURCE_DIR "/tests/gui/with_xvfb.sh' '" TFS_APP "' --scene '" +
                     (out / "front.scene.json").string() + "' --layout four --screenshot '" +
                     (out / "four.png").string() + "' --size 1280x800 --frames 2 2>&1",
                 rc);
  ASSERT_EQ(rc, 0) << shot;
  const std::size_t at = shot.find("slices:");
  ASSERT_NE(at, std::string::npos) << shot;
  double pane[3][4];
  int cursor[3];
  ASSERT_EQ(std::sscanf(shot.c_str() + at,
                        "slices: %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf cursor %d %d %d",
                        &pane[0][0], &pane[0][1], &pane[0][2], &pane[0][3], &pane[1][0],
                        &pane[1][1], &pane[1][2], &pane[1][3], &pane[2][0], &pane[2][1],
                        &pane[2][2], &pane[2][3], &cursor[0], &cursor[1], &cursor[2]),
            15)
      << shot;
  EXPECT_EQ(cursor[0], 16);
  EXPECT_EQ(cursor[2], 16);
  // The coronal slice (seen from the front: x to the right, y up) at voxel i = 8, j = 25.
  const int i = 8;
  const int j = 25;
  const int row = 31 - j;
  const int x = static_cast<int>(std::lround(pane[1][0] + (i + 0.5) * pane[1][2]));
  const int y = static_cast<int>(std::lround(pane[1][1] + (row + 0.5) * pane[1][3]));
  const std::string line =
      runCommand("bash '" TFS_SOURCE_DIR "/tests/gui/pin_by_click.sh' '" TFS_APP "' '" +
                     (out / "click").string() + "' " + std::to_string(x) + " " + std::to_string(y) +
                     " -- --scene '" + (out / "front.scene.json").string() + "' --layout four 2>&1",
                 rc);
  ASSERT_EQ(rc, 0) << line;
  int w = 0;
  int h = 0;
  int px = 0;
  int py = 0;
  ASSERT_EQ(std::sscanf(line.c_str(), "probe size %dx%d pixel %d,%d", &w, &h, &px, &py), 4) << line;
  // The voxel's centre (i + 0.5 - 16, j + 0.5 - 16) mm from the box's centre; the box's bounding
  // sphere (radius 16·√3) fits the view's height.
  const double perMm = 0.5 * h / (16.0 * std::sqrt(3.0));
  EXPECT_NEAR(px, 0.5 * w + (i + 0.5 - 16.0) * perMm, 1.5) << line;
  EXPECT_NEAR(py, 0.5 * h - (j + 0.5 - 16.0) * perMm, 1.5) << line;
}

TEST(GuiSlices, ARightDragOnAGreySliceMovesItsWindowAndLevel) {
  // A session left in the four-view layout with grey slices: the window starts from the TF's
  // visible span (not from nothing), and a right-drag on the axial slice, 100 pixels right and
  // 50 up, widens it and raises its level at one rate a pixel (so the width moves twice as far
  // as the level), a rate in proportion to the window it started from: the drag moves the
  // window by a part of itself, not by the volume's whole range.
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "slice-window";
  fs::create_directories(out.parent_path());
  const fs::path seed = out.parent_path() / "slice-window.settings.json";
  {
    std::ofstream s(seed);
    s << R"({"panels": {"layout": "four", "sliceWindow": true}})";
  }
  int rc = 0;
  const std::string log =
      runCommand("DRAG_BUTTON=3 DRAG_SETTINGS='" + seed.string() +
                     "' bash '" TFS_SOURCE_DIR "/tests/gui/drag.sh' '" TFS_APP "' '" +
                     out.string() + "' 1000 180 1100 130 -- synthetic:sphere:32 2>&1",
                 rc);
  ASSERT_EQ(rc, 0) << log;
  double c[2] = {0, 0};
  double w[2] = {0, 0};
  const std::size_t first = log.find("slice window");
  const std::size_t last = log.rfind("slice window");
  ASSERT_NE(first, std::string::npos) << log;
  ASSERT_NE(first, last) << "the drag logged no window: " << log;
  ASSERT_EQ(std::sscanf(log.c_str() + first, "slice window %lf %lf", &c[0], &w[0]), 2) << log;
  ASSERT_EQ(std::sscanf(log.c_str() + last, "slice window %lf %lf", &c[1], &w[1]), 2) << log;
  EXPECT_GT(w[0], 0.02) << "the window starts from the TF's span: " << log;
  const double dw = w[1] - w[0];
  const double dc = c[1] - c[0];
  EXPECT_GT(dw, 0.0) << log;
  EXPECT_GT(dc, 0.0) << log;
  EXPECT_NEAR(dw / dc, 2.0, 0.3) << log;
  EXPECT_GT(dw / w[0], 0.05) << log;
  EXPECT_LT(dw / w[0], 0.6) << "100 px moves the window by a part of itself: " << log;
}

TEST(GuiSlices, PageUpAndPageDownStepTheSliceUnderThePointer) {
  // Page Up twice and Page Down once over the axial slice, Page Down over the coronal one and
  // Page Up over the sagittal one: each key moves the cursor one voxel along the normal of the
  // slice under the pointer, and only along it.
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "slice-keys";
  fs::create_directories(out.parent_path());
  int rc = 0;
  const std::string log = runCommand(
      "bash '" TFS_SOURCE_DIR "/tests/gui/slice_input.sh' '" TFS_APP "' '" + out.string() +
          "' 1050,140,Prior 1050,140,Prior 1050,140,Next 600,380,Next 1050,380,Prior"
          " -- synthetic:sphere:32 --layout four 2>&1",
      rc);
  ASSERT_EQ(rc, 0) << log;
  const tfs::Volume v = tfs::makeSynthetic("synthetic:sphere:32");
  const int axial = tfs::sliceAxes(v, tfs::SlicePlane::Axial).normal;
  const int coronal = tfs::sliceAxes(v, tfs::SlicePlane::Coronal).normal;
  const int sagittal = tfs::sliceAxes(v, tfs::SlicePlane::Sagittal).normal;
  const struct {
    int axis;
    int step;
  } taps[] = {{axial, 1}, {axial, 1}, {axial, -1}, {coronal, -1}, {sagittal, 1}};
  std::array<int, 3> cursor{16, 16, 16};  // the volume's centre voxel
  std::size_t at = 0;
  for (const auto& t : taps) {
    at = log.find("slice cursor", at);
    ASSERT_NE(at, std::string::npos) << "fewer cursor moves than taps: " << log;
    std::array<int, 3> got{};
    ASSERT_EQ(std::sscanf(log.c_str() + at, "slice cursor %d %d %d", &got[0], &got[1], &got[2]), 3)
        << log;
    cursor[static_cast<std::size_t>(t.axis)] += t.step;
    EXPECT_EQ(got, cursor) << log;
    ++at;
  }
}

TEST(GuiSlices, ACtWindowFromTheViewMenuTurnsTheSlicesGrey) {
  // View > Slice window > CT Bone on a CT: the slices turn grey through W 1800, L 400 (menu rows
  // at 1280x800 with DejaVu Sans 15 px: View at 63,10, Slice window the fifth row, its submenu's
  // rows 18 pixels apart).
  const fs::path out = fs::path(TFS_TEST_OUTPUT_DIR) / "gui" / "slice-menu";
  fs::create_directories(out.parent_path());
  // The head CT sample (scripts/fetch-samples): its modality makes its values Hounsfield units.
  const char* dir = std::getenv("TFS_SAMPLES_DIR");
  const std::string home = std::getenv("HOME") != nullptr ? std::getenv("HOME") : "";
  const std::string ct =
      (dir != nullptr && *dir != '\0' ? std::string(dir) : home + "/.cache/tfstudio/samples") +
      "/cranium";
  ASSERT_TRUE(fs::exists(ct)) << ct << ": run scripts/fetch-samples";
  int rc = 0;
  const std::string log = runCommand(
      "bash '" TFS_SOURCE_DIR "/tests/gui/slice_input.sh' '" TFS_APP "' '" + out.string() +
          "' 63,10,menu 100,107,hover 200,107,hover 345,107,hover 400,107,hover 400,179,click -- "
          "'" +
          ct + "' --layout four 2>&1",
      rc);
  ASSERT_EQ(rc, 0) << log;
  double centre = 0.0;
  double width = 0.0;
  const std::size_t at = log.rfind("slice window");
  ASSERT_NE(at, std::string::npos) << log;
  ASSERT_EQ(std::sscanf(log.c_str() + at, "slice window %lf %lf", &centre, &width), 2) << log;
  EXPECT_EQ(centre, 400.0) << log;
  EXPECT_EQ(width, 1800.0) << log;
}
