// Drawing helpers shared by the TF editor and the preset browser. They keep the geometry small:
// the UI is drawn again every frame, and a software rasteriser (llvmpipe) pays per triangle (the
// editor and the preset list once drew nearly all of a frame's vertices).
#pragma once

#include <imgui.h>

#include <functional>
#include <string>
#include <vector>

namespace tfs::ui {

/// The breakpoints over the screen columns [x0, x1] of a function that is piecewise linear with
/// its pieces meeting at `at`: x0, the positions inside (sorted; none dropped, however close, so
/// a step stays a step), x1. With more pieces than columns, every column instead.
std::vector<float> breakpoints(float x0, float x1, const std::vector<float>& at);

/// A horizontal gradient over [min, max]: between neighbouring breakpoints `xs` (screen x, sorted)
/// one rectangle whose colour runs linearly from colourAt(left) to colourAt(right), so a colour
/// that is piecewise linear with those breakpoints is drawn exactly, in as many quads as pieces.
void addGradient(ImDrawList* dl, ImVec2 min, ImVec2 max, const std::vector<float>& xs,
                 const std::function<ImU32(float)>& colourAt);

/// The area under a polyline down to `bottom`, one quad per segment, each vertex coloured by
/// `colours` (one per point).
void addFilledUnder(ImDrawList* dl, const std::vector<ImVec2>& points,
                    const std::vector<ImU32>& colours, float bottom);

/// `text` as it fits in `width` pixels of the current font: whole, or its start (cut between
/// UTF-8 sequences) followed by "...".
std::string fitText(const std::string& text, float width);

}  // namespace tfs::ui
