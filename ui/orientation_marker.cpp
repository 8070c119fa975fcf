// The orientation marker; see orientation_marker.h.
#include "ui/orientation_marker.h"

#include <glm/geometric.hpp>

#include <algorithm>

#include "renderer/render/camera.h"

namespace tfs::ui {

std::array<MarkerAxis, 6> markerAxes(const Camera& camera, bool oriented) {
  // Only the directions matter: any extent and size give the same right/up/forward.
  const CameraFrame f = resolveCamera(camera, glm::dvec3(1.0), 1, 1);
  // Display frame (docs/contract.md §2): +x patient Left, +y Superior, +z Anterior.
  const char* patient[6] = {"L", "R", "S", "I", "A", "P"};
  const char* voxel[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  std::array<MarkerAxis, 6> out{};
  for (int a = 0; a < 3; ++a) {
    for (int sign = 0; sign < 2; ++sign) {
      glm::dvec3 e(0.0);
      e[a] = sign == 0 ? 1.0 : -1.0;
      const int i = a * 2 + sign;
      out[static_cast<std::size_t>(i)] = {
          oriented ? patient[i] : voxel[i], static_cast<float>(glm::dot(e, f.right)),
          static_cast<float>(-glm::dot(e, f.up)), static_cast<float>(-glm::dot(e, f.forward))};
    }
  }
  return out;
}

void drawOrientationMarker(ImDrawList* drawList, ImVec2 centre, float radius, const Camera& camera,
                           bool oriented) {
  std::array<MarkerAxis, 6> axes = markerAxes(camera, oriented);
  // Far ends first, so the near ones are drawn over them.
  std::sort(axes.begin(), axes.end(),
            [](const MarkerAxis& a, const MarkerAxis& b) { return a.depth < b.depth; });
  const ImU32 colours[3] = {IM_COL32(240, 90, 80, 255), IM_COL32(110, 220, 110, 255),
                            IM_COL32(100, 150, 255, 255)};
  for (const MarkerAxis& m : axes) {
    const char c = m.label[0] == '+' || m.label[0] == '-' ? m.label[1] : m.label[0];
    const int axis = (c == 'L' || c == 'R' || c == 'x')   ? 0
                     : (c == 'S' || c == 'I' || c == 'y') ? 1
                                                          : 2;
    if (m.dx * m.dx + m.dy * m.dy < 0.04f) {
      // Along the line of sight: only the end toward the viewer is named, beside the centre.
      if (m.depth > 0.0f) {
        drawList->AddCircleFilled(centre, 3.0f, colours[axis]);
        drawList->AddText(ImVec2(centre.x + 5.0f, centre.y + 3.0f), colours[axis], m.label);
      }
      continue;
    }
    const ImVec2 end(centre.x + m.dx * radius, centre.y + m.dy * radius);
    const bool positive =
        m.label[0] == 'L' || m.label[0] == 'S' || m.label[0] == 'A' || m.label[0] == '+';
    const ImU32 colour = positive ? colours[axis] : (colours[axis] & 0x80FFFFFFu);
    drawList->AddLine(centre, end, colour, positive ? 2.0f : 1.0f);
    const ImVec2 size = ImGui::CalcTextSize(m.label);
    const ImVec2 at(centre.x + m.dx * (radius + 8.0f) - size.x * 0.5f,
                    centre.y + m.dy * (radius + 8.0f) - size.y * 0.5f);
    drawList->AddText(at, colour, m.label);
  }
}

}  // namespace tfs::ui
