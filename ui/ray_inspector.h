// The ray inspector: one pixel's ray as plots along its length (the interpolated value over the
// TF's opacity, each sample's opacity, colour and share of the pixel, the accumulation, where
// early termination stopped and where skipping leapt) and the pixel's numbers (GPU, CPU model,
// fine integral), and each sample's gradient magnitude g (a click there asks for a 2D triangle
// at that sample's value and gradient). Its value plot picks: hover shows the value (the app marks
// it in the TF editor), a click asks for a bump at that value, a drag selects a value interval.
// Draws a ProbeResult (renderer/render/ray_probe.h); the app computes it and applies the actions.
#pragma once

#include <imgui.h>

#include <array>
#include <optional>

#include <glm/vec4.hpp>

#include "renderer/render/ray_probe.h"
#include "renderer/tf/transfer_function.h"

namespace tfs::ui {

struct RayInspectorState {
  bool holdRay = false;    ///< keep the pinned ray while the camera moves (drawn as a line)
  int shape = 0;           ///< BumpShape of the bump a click adds
  float bumpWidth = 0.0f;  ///< data units; 0: 2% of the data range, set on the first draw
  float bumpHeight = 0.5f;
  float bumpColor[3] = {1.0f, 0.85f, 0.7f};
  /// This frame: the value of the ray's sample under the cursor on the value plot.
  std::optional<double> hoverValue;
  /// The value interval a drag on the value plot selected (highlighted in the TF editor).
  std::optional<std::array<double, 2>> selection;
  bool selecting = false;
  double dragFromT = 0.0;
  double dragToT = 0.0;
  // Where the plots were drawn last (screen coordinates), for input mapping and tests.
  ImVec2 valueMin{0, 0}, valueMax{0, 0};
  ImVec2 gradientMin{0, 0}, gradientMax{0, 0};
  double tSpan = 1.0;      ///< the x axis: 0 .. tSpan voxels from the ray's entry
  float plotScale = 1.0f;  ///< plot heights fitted to the panel's height
  std::array<double, 2> widthRange{0.0, 0.0};  ///< the data range bumpWidth's default was set for
};

struct RayInspectorInput {
  const ProbeResult* probe = nullptr;
  const TransferFunction* tf = nullptr;
  double rangeLo = 0.0;  ///< the volume's data range
  double rangeHi = 1.0;
  int pixelX = 0;  ///< the pinned pixel, X right and Y down from the top row
  int pixelY = 0;
  bool backToFront = false;
  bool mip = false;
  bool preIntegrated = false;          ///< samples are segments, shown at their front values
  bool shadows = false;                ///< each sample's T_L toward the light is plotted
  std::optional<glm::dvec4> gpuPixel;  ///< the rendered pixel, once read back
  const char* gpuNote = "";            ///< why there is none yet
  double probeMs = 0.0;                ///< what computing the probe took
};

struct RayInspectorActions {
  std::optional<Bump> addBump;  ///< a click on the value plot
  /// A click on the gradient plot: the (v, g) of the sample there, for a 2D widget over it.
  std::optional<std::array<double, 2>> addTriangle;
  bool exportCsv = false;
  bool close = false;
};

/// Draws the inspector into the current ImGui window.
RayInspectorActions drawRayInspector(RayInspectorState& state, const RayInspectorInput& input);

/// Distance along the ray (voxels) <-> screen x of the plots drawn last.
float rayTToScreenX(const RayInspectorState& state, double t);
double screenXToRayT(const RayInspectorState& state, float x);
/// The sample nearest to distance t (voxels); -1 when there is none.
int nearestSample(const ProbeResult& probe, double t);

}  // namespace tfs::ui
