// The crop box in the volume view, as 3D Slicer's ROI: its edges drawn over the picture and a
// handle at the centre of each face, dragged to move that face along its axis (the planes the
// Render panel's crop rows type). ImGui only; the view's camera comes in as the renderer's frame.
#pragma once

#include <imgui.h>

#include <array>

#include <glm/vec3.hpp>

#include "renderer/render/camera.h"

namespace tfs::ui {

/// Where the view lies on the screen (ImGui coordinates, y down).
struct ViewRect {
  float x = 0.0f;
  float y = 0.0f;
  float w = 1.0f;
  float h = 1.0f;
};

/// The handle of one face on the screen: x0, x1, y0, y1, z0, z1 (the crop array's order).
struct FaceHandle {
  ImVec2 at{};        ///< the face's centre
  ImVec2 perVoxel{};  ///< how far the centre moves on the screen when the face moves one voxel out
  bool visible = false;  ///< in front of the eye
};

/// The six handles of `crop` (voxels from the low corner) for a volume of `dims` in a box of
/// `extent`, seen through `frame` (in the box's own axes, its image the size of the view).
std::array<FaceHandle, 6> cropFaceHandles(const CameraFrame& frame, const ViewRect& view,
                                          const glm::dvec3& extent, const std::array<int, 3>& dims,
                                          const std::array<double, 6>& crop);

/// What a drag of a handle remembers between frames.
struct CropHandles {
  int hovered = -1;  ///< the face whose handle is under the pointer, or -1
  int dragging = -1;
  ImVec2 pressAt{};
  ImVec2 perVoxel{};  ///< the dragged handle's motion per voxel when the drag began
  double pressValue = 0.0;
  /// The pointer is the handles': hovering one or dragging it (the view's camera keeps still).
  bool owns() const { return hovered >= 0 || dragging >= 0; }
};

/// Draws the crop box and its handles into `drawList` and moves a face while its handle is dragged
/// with the left button, keeping each plane within the volume and half a voxel from its partner.
/// `mayStart`: a drag may begin now (no dialog open, the pointer free). `inverse`: the inside is
/// cropped away (drawn in another colour). Returns true when the crop changed.
bool editCropInView(ImDrawList* drawList, const ViewRect& view, const CameraFrame& frame,
                    const glm::dvec3& extent, const std::array<int, 3>& dims,
                    std::array<double, 6>& crop, CropHandles& state, bool mayStart, bool inverse);

}  // namespace tfs::ui
