#include "renderer/render/probe_classifier.h"

#include <algorithm>

#include <cmath>

#include <cstdint>
#include <glm/vector_relational.hpp>

namespace tfs::probe {

namespace {
/// −ln(1 − a), as the shader's depthPerOpacity() · a: finite (69) for an opaque step.
double opticalDepth(double a) { return a >= 1.0 ? -std::log(1e-30) : -std::log1p(-a); }
}  // namespace

glm::dvec4 Classifier::mixed(const glm::dvec4& e0, double value0, const glm::dvec3& tc,
                             bool associated, double stepVoxels, ProbeSample& s,
                             int& strongest) const {
  double keep = 1.0;
  double tau = 0.0;
  double most = -1.0;
  glm::dvec3 sum(0.0);
  s.channels.clear();
  for (std::size_t k = 0; k <= mix.size(); ++k) {
    ProbeChannelSample c;
    glm::dvec4 e = e0;
    c.value = value0;
    if (k > 0) {
      const Mix& m = mix[k - 1];
      const glm::dvec3 own = m.fused ? glm::dvec3(m.toChannel * glm::dvec4(tc, 1.0)) : tc;
      const bool inside = glm::all(glm::greaterThanEqual(own, glm::dvec3(0.0))) &&
                          glm::all(glm::lessThanEqual(own, glm::dvec3(1.0)));
      c.value = inside ? sampleTrilinear(*m.volume, own) : std::nan("");
      e = lookupTable(m.table, c.value);
    }
    c.alpha = e.a;
    c.color = associated ? (e.a > 0.0 ? glm::dvec3(e) / e.a : glm::dvec3(0.0)) : glm::dvec3(e);
    const double t = opticalDepth(e.a);
    c.kappa = t / stepVoxels;
    keep *= 1.0 - e.a;
    sum += t * c.color;
    tau += t;
    if (t > most && (k == 0 || !mix[k - 1].fused)) {
      most = t;
      strongest = static_cast<int>(k);
    }
    s.channels.push_back(c);
  }
  const double a = 1.0 - keep;
  const glm::dvec3 colour = tau > 0.0 ? sum / tau : glm::dvec3(0.0);
  return {associated ? colour * a : colour, a};
}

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
