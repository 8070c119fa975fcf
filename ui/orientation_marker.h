// The orientation marker drawn in a corner of the volume view: the display axes projected onto
// the screen, labelled with patient directions (L/R, S/I, A/P) for oriented volumes and with the
// voxel axes (+x/-x, ...) otherwise, so a user always sees which way the data faces.
#pragma once

#include <imgui.h>

#include <array>

#include "renderer/render/render_settings.h"

namespace tfs::ui {

/// One end of a projected axis: its label and its screen offset (x right, y down, unit length
/// for an axis in the view plane; shorter the more it points at or away from the viewer).
struct MarkerAxis {
  const char* label;
  float dx;
  float dy;
  float depth;  ///< > 0: toward the viewer
};

/// The six axis ends for `camera` (its angles only), patient labels when `oriented`.
std::array<MarkerAxis, 6> markerAxes(const Camera& camera, bool oriented);

/// Draws the marker with its centre at `centre`, axes `radius` pixels long.
void drawOrientationMarker(ImDrawList* drawList, ImVec2 centre, float radius, const Camera& camera,
                           bool oriented);

}  // namespace tfs::ui
