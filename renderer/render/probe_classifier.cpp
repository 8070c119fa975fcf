#include "renderer/render/probe_classifier.h"

#include <cstdint>

namespace tfs::probe {

void noteLabel(ProbeSample& s, const Classifier& table, const glm::dvec3& tc) {
  if (table.labels != nullptr) {
    s.label = labelAt(*table.labels, tc);
    s.labelShown = table.labelEntry(tc).a > 0.0f;
  }
}

double volumeGradientMax(const Volume& volume, const BlockRanges& blocks) {
  if (!blocks.empty()) {
    return blocks.gradientMax;
  }
  thread_local std::uint64_t id = 0;
  thread_local double value = 0.0;
  if (id != volume.id.value()) {
    value = computeBlockRanges(volume).gradientMax;
    id = volume.id.value();
  }
  return value;
}

}  // namespace tfs::probe
