// The crop box's handles in the view; see crop_handles.h.
#include "ui/crop_handles.h"

#include <algorithm>
#include <cmath>

namespace tfs::ui {

namespace {

/// The frame's image point of p as a screen point; false behind the eye.
bool toScreen(const CameraFrame& frame, const ViewRect& view, const glm::dvec3& p, ImVec2& out) {
  double px = 0.0;
  double py = 0.0;
  if (!frame.project(p, px, py)) {
    return false;
  }
  out.x = view.x + static_cast<float>(px / frame.width) * view.w;
  out.y = view.y + view.h - static_cast<float>(py / frame.height) * view.h;
  return true;
}

constexpr float kGrabRadius = 8.0f;

}  // namespace

std::array<FaceHandle, 6> cropFaceHandles(const CameraFrame& frame, const ViewRect& view,
                                          const glm::dvec3& extent, const std::array<int, 3>& dims,
                                          const std::array<double, 6>& crop) {
  glm::dvec3 lo;
  glm::dvec3 hi;
  clipBounds(extent, dims, crop, lo, hi);
  std::array<FaceHandle, 6> faces{};
  for (int f = 0; f < 6; ++f) {
    const int a = f / 2;
    glm::dvec3 centre = 0.5 * (lo + hi);
    centre[a] = f % 2 == 0 ? lo[a] : hi[a];
    glm::dvec3 out(0.0);
    out[a] = (f % 2 == 0 ? -1.0 : 1.0) * extent[a] / dims[static_cast<std::size_t>(a)];
    FaceHandle& h = faces[static_cast<std::size_t>(f)];
    ImVec2 moved;
    h.visible = toScreen(frame, view, centre, h.at) && toScreen(frame, view, centre + out, moved);
    h.perVoxel = ImVec2(moved.x - h.at.x, moved.y - h.at.y);
  }
  return faces;
}

bool editCropInView(ImDrawList* drawList, const ViewRect& view, const CameraFrame& frame,
                    const glm::dvec3& extent, const std::array<int, 3>& dims,
                    std::array<double, 6>& crop, CropHandles& state, bool mayStart, bool inverse) {
  const ImGuiIO& io = ImGui::GetIO();
  const std::array<FaceHandle, 6> faces = cropFaceHandles(frame, view, extent, dims, crop);
  bool changed = false;
  if (state.dragging >= 0) {
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      state.dragging = -1;
    } else {
      // The pointer's motion along the handle's screen direction, in voxels out of the box.
      const int f = state.dragging;
      const auto a = static_cast<std::size_t>(f / 2);
      const ImVec2 u = state.perVoxel;
      const float m =
          (io.MousePos.x - state.pressAt.x) * u.x + (io.MousePos.y - state.pressAt.y) * u.y;
      const double voxels = m / (u.x * u.x + u.y * u.y);
      const double n = dims[a];
      double v = f % 2 == 0 ? state.pressValue - voxels : state.pressValue + voxels;
      v = f % 2 == 0 ? std::clamp(v, 0.0, crop[2 * a + 1] - 0.5)
                     : std::clamp(v, crop[2 * a] + 0.5, n);
      if (v != crop[static_cast<std::size_t>(f)]) {
        crop[static_cast<std::size_t>(f)] = v;
        changed = true;
      }
    }
  }
  // The handle under the pointer: the nearest within reach, of those that can be dragged (a face
  // seen edge-on, whose handle would not move with the pointer, cannot).
  state.hovered = -1;
  if (state.dragging < 0) {
    float best = kGrabRadius * kGrabRadius;
    for (int f = 0; f < 6; ++f) {
      const FaceHandle& h = faces[static_cast<std::size_t>(f)];
      const float dx = io.MousePos.x - h.at.x;
      const float dy = io.MousePos.y - h.at.y;
      const float grip = h.perVoxel.x * h.perVoxel.x + h.perVoxel.y * h.perVoxel.y;
      if (h.visible && grip > 1e-4f && dx * dx + dy * dy <= best) {
        best = dx * dx + dy * dy;
        state.hovered = f;
      }
    }
    if (state.hovered >= 0 && mayStart && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      state.dragging = state.hovered;
      state.pressAt = io.MousePos;
      state.perVoxel = faces[static_cast<std::size_t>(state.hovered)].perVoxel;
      state.pressValue = crop[static_cast<std::size_t>(state.hovered)];
    }
  }
  if (drawList == nullptr) {
    return changed;
  }
  // The box's twelve edges (those with both ends in front of the eye), then the handles.
  glm::dvec3 lo;
  glm::dvec3 hi;
  clipBounds(extent, dims, crop, lo, hi);
  const ImU32 edge = inverse ? IM_COL32(255, 120, 90, 200) : IM_COL32(255, 210, 90, 200);
  std::array<ImVec2, 8> corner{};
  std::array<bool, 8> shown{};
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 p((c & 1) != 0 ? hi.x : lo.x, (c & 2) != 0 ? hi.y : lo.y,
                       (c & 4) != 0 ? hi.z : lo.z);
    shown[static_cast<std::size_t>(c)] =
        toScreen(frame, view, p, corner[static_cast<std::size_t>(c)]);
  }
  for (int c = 0; c < 8; ++c) {
    for (int bit : {1, 2, 4}) {
      const int d = c | bit;
      if (d != c && shown[static_cast<std::size_t>(c)] && shown[static_cast<std::size_t>(d)]) {
        drawList->AddLine(corner[static_cast<std::size_t>(c)], corner[static_cast<std::size_t>(d)],
                          edge, 1.5f);
      }
    }
  }
  const int lit = state.dragging >= 0 ? state.dragging : state.hovered;
  for (int f = 0; f < 6; ++f) {
    const FaceHandle& h = faces[static_cast<std::size_t>(f)];
    if (!h.visible) {
      continue;
    }
    const bool on = f == lit;
    drawList->AddCircleFilled(h.at, on ? 7.0f : 5.0f, on ? IM_COL32(255, 255, 255, 255) : edge);
    drawList->AddCircle(h.at, on ? 7.0f : 5.0f, IM_COL32(0, 0, 0, 200), 0, 1.0f);
  }
  if (state.hovered >= 0 && state.dragging < 0) {
    ImGui::SetTooltip("Drag to move this face of the crop box");
  }
  return changed;
}

}  // namespace tfs::ui
