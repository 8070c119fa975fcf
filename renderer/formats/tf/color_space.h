// ParaView's (VTK's) colour interpolation between two stops of a colour map, for the colour
// spaces its presets name: "Lab" (CIELAB, linear in L*, a*, b*) and "Diverging" (Moreland's
// Msh space, with white between two saturated hues). TF Studio's colour curve is linear in RGB,
// so a map in such a space is imported with extra stops that follow the curve (resampled).
#pragma once

#include <glm/vec3.hpp>

#include <string>
#include <vector>

#include "renderer/tf/transfer_function.h"

namespace tfs {

enum class ColorSpace { Rgb, Lab, Diverging };

/// The colour a fraction `t` in [0, 1] of the way from `a` to `b` (sRGB in [0, 1]), as VTK's
/// vtkColorTransferFunction interpolates in `space`.
glm::dvec3 interpolateColor(ColorSpace space, const glm::dvec3& a, const glm::dvec3& b, double t);

/// `stops` (sorted by x) with stops added inside each segment where linear RGB interpolation
/// strays more than `tolerance` per channel from `space`'s curve (halving pieces until it does
/// not, down to 1/4096 of a segment; 8192 stops added at most in all). Colours are taken clamped
/// to [0, 1]; a segment with a non-finite value is left as it is. `error`, when given, receives
/// the largest deviation left (checked at 7 points per piece).
std::vector<ColorPoint> resampleColors(ColorSpace space, const std::vector<ColorPoint>& stops,
                                       double tolerance, double* error = nullptr);

}  // namespace tfs
