// How a sample is classified, as the GPU ray caster and the CPU ray probe both do it: the TF
// table's bake for given settings, pre-integration's rules, the table's data-value domain.
// GL-free, so that the probe (and anything else of the GL-free core) needs nothing of the caster.
#pragma once

#include <array>

#include "renderer/render/render_settings.h"
#include "renderer/tf/transfer_function.h"

namespace tfs {

/// Effective reference step: the settings' override, else the TF's.
double effectiveReferenceStep(const TransferFunction& tf, const RenderSettings& settings);
/// How the caster bakes its table for `settings` (opacity correction only when compositing; MIP
/// always associated), and how many entries: the one rule the GPU and the ray probe share.
BakeSettings tableBakeSettings(const TransferFunction& tf, const RenderSettings& settings);
int tableEntries(const RenderSettings& settings);
/// Whether `settings` classify pre-integrated (composite mode only: MIP looks up one value).
bool preIntegrated(const RenderSettings& settings);
/// Whether the render reads a light volume: shadows on in volume mode, compositing (MIP has no
/// shadows).
bool usesLightVolume(const RenderSettings& settings);
/// Pre-integrated classification's 1D table is the TF itself (no correction, not associated); the
/// 2D table is built for segments of this many reference steps: Δt̃/Δt_ref with opacity
/// correction, 1 without (the caster and the ray probe share both rules).
BakeSettings preIntegrationRawBake(const BakeSettings& bake);
double preIntegrationLength(const BakeSettings& bake);
/// The table over (value, gradient) of a TF that classifies by gradient (docs/contract.md §6): this
/// many values over the same domain as the 1D table, and gradients from 0 to gradientDomainFor().
inline constexpr int kGradientTableValues = 1024;
inline constexpr int kGradientTableGradients = 256;
/// The gradient axis's top for a volume whose largest voxel gradient is `gradientMax` (per mm,
/// BlockRanges::gradientMax): that bound itself, which no sample's g exceeds, so that every row
/// is a gradient some sample can have; 1 for a volume without any gradient.
double gradientDomainFor(double gradientMax);
/// Throws InputError when `tf` and `settings` ask for what the renderer cannot do: a TF with
/// gradient opacity or widgets under pre-integrated classification (no 2D pre-integration).
void checkClassification(const TransferFunction& tf, const RenderSettings& settings);

/// The data-value domain a table is baked over for a volume of value range `range`: the range,
/// widened when it is empty.
std::array<double, 2> tableDomainFor(const std::array<double, 2>& range);

}  // namespace tfs
