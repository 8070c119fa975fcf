// The transfer function between two keyframes (docs/contract.md §8): the one blend the movie
// command, the GUI's animation panel and the tests share.
#pragma once

#include "renderer/tf/transfer_function.h"

namespace tfs {

/// Opacity `alpha` of one sample at reference step `fromStep`, as the opacity of one sample at
/// `toStep`: 1 − (1 − α)^(toStep / fromStep) (docs/contract.md §1's correction, applied to a
/// preset).
double convertOpacity(double alpha, double fromStep, double toStep);

/// The TF at u ∈ [0, 1] between `a` and `b` on a volume whose values span [rangeLo, rangeHi]:
/// - b is first brought to a's space (data or normalized) and to a's reference step;
/// - every curve (colour, opacity, gradient opacity) is sampled at the union of both curves'
///   x positions and blended linearly there: colour in RGB, opacity in α, so the result at any x
///   is (1 − u)·a(x) + u·b'(x) exactly (piecewise-linear curves on common knots);
/// - Gaussians and 2D widgets are paired by index and their numbers blended; one without a
///   partner fades in or out (its height or α times u or 1 − u); a widget's shape is a's;
/// - the name, shading and unknown keys are a's.
/// u = 0 returns a and u = 1 returns b, exactly (switches hold until the next keyframe).
TransferFunction blendTransferFunctions(const TransferFunction& a, const TransferFunction& b,
                                        double u, double rangeLo, double rangeHi);

}  // namespace tfs
