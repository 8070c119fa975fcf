// The crop box's handles in the view: each face's handle sits at the face's centre on the screen,
// and dragging it moves that face along its axis by the voxels the pointer moved, within the
// volume and half a voxel from the opposite face; a face seen edge-on cannot be taken.
#include <gtest/gtest.h>

#include <cmath>

#include "imgui_test_support.h"
#include "ui/crop_handles.h"

namespace tfs::ui {
namespace {

// A 20 x 10 x 10 box seen head-on along z (orthographic), filling a 200 x 100 view.
struct Scene {
  glm::dvec3 extent{20.0, 10.0, 10.0};
  std::array<int, 3> dims{20, 10, 10};
  ViewRect view{0.0f, 0.0f, 200.0f, 100.0f};
  CameraFrame frame = [] {
    Camera c;
    c.azimuth = 0.0;
    c.elevation = 0.0;
    c.projection = Projection::Orthographic;
    return resolveCamera(c, glm::dvec3(20.0, 10.0, 10.0), 200, 100);
  }();
};

TEST(CropHandles, EachHandleSitsAtItsFacesCentre) {
  const Scene sc;
  const auto h = cropFaceHandles(sc.frame, sc.view, sc.extent, sc.dims, {2, 15, 0, 10, 0, 10});
  // x0 lies left of x1 on one row, the whole box's y1 above its y0, and the z faces face the
  // viewer: both at the crop box's centre, with no motion on the screen (edge-on).
  EXPECT_LT(h[0].at.x, h[1].at.x);
  EXPECT_NEAR(h[0].at.y, h[1].at.y, 1e-3f);
  EXPECT_LT(h[3].at.y, h[2].at.y);
  EXPECT_NEAR(h[4].at.x, 0.5f * (h[0].at.x + h[1].at.x), 1e-3f);
  EXPECT_NEAR(std::hypot(h[4].perVoxel.x, h[4].perVoxel.y), 0.0f, 1e-4f);
  // Moving x1 out one voxel moves its handle right, x0's left, by the same amount.
  EXPECT_GT(h[1].perVoxel.x, 0.0f);
  EXPECT_NEAR(h[0].perVoxel.x, -h[1].perVoxel.x, 1e-4f);
  // 13 voxels of crop between the x handles.
  EXPECT_NEAR(h[1].at.x - h[0].at.x, 13.0f * h[1].perVoxel.x, 1e-3f);
}

class CropDrag : public ::testing::Test {
 protected:
  void SetUp() override { test::createTestImGuiContext(ImVec2(400, 300)); }
  void TearDown() override { ImGui::DestroyContext(); }
  /// One frame with the pointer at p, the left button as given.
  bool frame(ImVec2 p, bool down, bool mayStart = true) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = p;
    io.MouseDown[0] = down;
    ImGui::NewFrame();
    const bool changed = editCropInView(ImGui::GetBackgroundDrawList(), sc.view, sc.frame,
                                        sc.extent, sc.dims, crop, state, mayStart, false);
    ImGui::EndFrame();
    return changed;
  }
  Scene sc;
  std::array<double, 6> crop{2, 15, 0, 10, 0, 10};
  CropHandles state;
};

TEST_F(CropDrag, DraggingAHandleMovesItsFaceByTheVoxelsThePointerMoved) {
  const auto h = cropFaceHandles(sc.frame, sc.view, sc.extent, sc.dims, crop);
  const ImVec2 at = h[1].at;
  const float px = h[1].perVoxel.x;
  EXPECT_FALSE(frame(at, false));
  EXPECT_EQ(state.hovered, 1) << "the x1 handle is under the pointer";
  EXPECT_TRUE(state.owns());
  frame(at, true);
  EXPECT_EQ(state.dragging, 1);
  EXPECT_TRUE(frame(ImVec2(at.x + 3.0f * px, at.y + 5.0f), true));
  // ImGui keeps the pointer on whole pixels: to within a pixel's worth of voxels.
  EXPECT_NEAR(crop[1], 18.0, 1.0 / px) << "three voxels out (the pointer's motion across the "
                                          "axis does not count)";
  frame(ImVec2(at.x + 30.0f * px, at.y), true);
  EXPECT_EQ(crop[1], 20.0) << "not beyond the volume";
  frame(ImVec2(at.x - 30.0f * px, at.y), true);
  EXPECT_EQ(crop[1], 2.5) << "half a voxel from x0";
  frame(ImVec2(at.x - 30.0f * px, at.y), false);
  EXPECT_EQ(state.dragging, -1) << "let go";
  EXPECT_EQ(crop[0], 2.0);
  EXPECT_EQ(crop[2], 0.0);
  EXPECT_EQ(crop[3], 10.0);
}

TEST_F(CropDrag, AClickAwayFromTheHandlesOrWhenDragsMayNotStartMovesNothing) {
  const auto h = cropFaceHandles(sc.frame, sc.view, sc.extent, sc.dims, crop);
  const std::array<double, 6> before = crop;
  const ImVec2 away(h[1].at.x + 20.0f, h[1].at.y + 20.0f);
  frame(away, false);
  EXPECT_FALSE(state.owns());
  frame(away, true);
  EXPECT_FALSE(frame(ImVec2(away.x + 40.0f, away.y), true));
  frame(away, false);
  // On the handle, but a dialog is open: hovered, not taken.
  frame(h[0].at, false, false);
  frame(h[0].at, true, false);
  EXPECT_FALSE(frame(ImVec2(h[0].at.x - 20.0f, h[0].at.y), true, false));
  EXPECT_EQ(state.dragging, -1);
  EXPECT_EQ(crop, before);
  // The z handles face the viewer: they cannot be taken.
  frame(ImVec2(0.0f, 0.0f), false);
  frame(h[4].at, false);
  EXPECT_NE(state.hovered, 4);
  EXPECT_NE(state.hovered, 5);
}

}  // namespace
}  // namespace tfs::ui
