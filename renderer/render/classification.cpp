// The classification rules the GPU ray caster and the CPU ray probe share; see classification.h.
#include "renderer/render/classification.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/error.h"

namespace tfs {

double effectiveReferenceStep(const TransferFunction& tf, const RenderSettings& settings) {
  return settings.referenceStep.value_or(tf.referenceStep);
}

BakeSettings tableBakeSettings(const TransferFunction& tf, const RenderSettings& settings) {
  BakeSettings bake;
  bake.step = settings.step;
  bake.referenceStep = effectiveReferenceStep(tf, settings);
  bake.opacityCorrection = settings.opacityCorrection && settings.mode == RenderMode::Composite;
  // MIP shows the TF's colour at the maximum, weighted by its opacity: an associated table,
  // whatever the association switch (which is about compositing).
  bake.associated = settings.associated || settings.mode == RenderMode::MaximumIntensity;
  return bake;
}

int tableEntries(const RenderSettings& settings) {
  return std::clamp(settings.tableSize, 1024, 16384);
}

bool usesLightVolume(const RenderSettings& settings) {
  return settings.shadows.enabled && settings.shadows.mode == ShadowMode::Volume &&
         settings.mode == RenderMode::Composite;
}

bool preIntegrated(const RenderSettings& settings) {
  return settings.classification == Classification::PreIntegrated &&
         settings.mode == RenderMode::Composite;
}

BakeSettings preIntegrationRawBake(const BakeSettings& bake) {
  BakeSettings raw = bake;
  raw.opacityCorrection = false;
  raw.associated = false;
  return raw;
}

double preIntegrationLength(const BakeSettings& bake) {
  return bake.opacityCorrection ? bake.step / bake.referenceStep : 1.0;
}

double gradientDomainFor(double gradientMax) {
  return gradientMax > 0.0 && std::isfinite(gradientMax) ? gradientMax : 1.0;
}

void checkClassification(const TransferFunction& tf, const RenderSettings& settings) {
  if (settings.shadows.enabled && preIntegrated(settings) &&
      settings.mode == RenderMode::Composite) {
    throw InputError(
        "shadows take post-classification: the shadow rays classify samples, not segments "
        "(choose --classification post, or shadows off)");
  }
  if (tf.usesGradient() && preIntegrated(settings)) {
    throw InputError(
        "pre-integrated classification does not take a transfer function with gradient opacity "
        "or 2D widgets (\"" +
        tf.name + "\"): choose post-classification, or a TF without them");
  }
}

std::array<double, 2> tableDomainFor(const std::array<double, 2>& range) {
  double lo = range[0];
  double hi = range[1];
  if (!(hi > lo)) {
    // A constant volume: any non-empty domain around the value classifies it exactly.
    lo -= 0.5;
    hi += 0.5;
  }
  return {lo, hi};
}

}  // namespace tfs
